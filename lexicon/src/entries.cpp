#include "signwright/lexicon/entries.hpp"

namespace signwright::lexicon {

namespace {

template <typename Enum, std::size_t N>
std::optional<Enum> findName(std::string_view name,
                             const std::pair<Enum, std::string_view> (&table)[N]) {
  for (const auto& [value, text] : table) {
    if (text == name) return value;
  }
  return std::nullopt;
}

template <typename Enum, std::size_t N>
std::string_view nameOf(Enum value, const std::pair<Enum, std::string_view> (&table)[N]) {
  for (const auto& [entry, text] : table) {
    if (entry == value) return text;
  }
  return "?";
}

constexpr std::pair<EntryKind, std::string_view> kKinds[] = {
    {EntryKind::HandConfiguration, "handConfiguration"},
    {EntryKind::Posture, "posture"},
    {EntryKind::FacialSignal, "facialSignal"},
    {EntryKind::Gesture, "gesture"},
    {EntryKind::Sign, "sign"},
};
constexpr std::pair<Review, std::string_view> kReviews[] = {
    {Review::Approximation, "approximation"},
    {Review::Reviewed, "reviewed"},
};
constexpr std::pair<FacialExpression, std::string_view> kExpressions[] = {
    {FacialExpression::Anger, "anger"},     {FacialExpression::Disgust, "disgust"},
    {FacialExpression::Fear, "fear"},       {FacialExpression::Happiness, "happiness"},
    {FacialExpression::Sadness, "sadness"}, {FacialExpression::Surprise, "surprise"},
};
constexpr std::pair<WordRelation, std::string_view> kWordRelations[] = {
    {WordRelation::Keyword, "keyword"}, {WordRelation::Synonym, "synonym"},
    {WordRelation::Antonym, "antonym"}, {WordRelation::Compound, "compound"},
    {WordRelation::Related, "related"},
};
constexpr std::pair<LinkRelation, std::string_view> kLinkRelations[] = {
    {LinkRelation::Synonym, "synonym"},   {LinkRelation::Antonym, "antonym"},
    {LinkRelation::Compound, "compound"}, {LinkRelation::Variant, "variant"},
    {LinkRelation::Related, "related"},
};

}  // namespace

// The name of each value of an enumeration, and the value of a name, from its table.
#define SW_NAMES(Type, nameFunction, parseFunction, table)   \
  std::string_view nameFunction(Type value) {                \
    return nameOf(value, table);                             \
  }                                                          \
  std::optional<Type> parseFunction(std::string_view name) { \
    return findName(name, table);                            \
  }

SW_NAMES(EntryKind, entryKindName, parseEntryKind, kKinds)
SW_NAMES(Review, reviewName, parseReview, kReviews)
SW_NAMES(FacialExpression, expressionName, parseExpression, kExpressions)
SW_NAMES(WordRelation, wordRelationName, parseWordRelation, kWordRelations)
SW_NAMES(LinkRelation, linkRelationName, parseLinkRelation, kLinkRelations)

#undef SW_NAMES

bool isLanguageCode(std::string_view code) {
  if (code.size() != 3) return false;
  for (char c : code) {
    if (c < 'a' || c > 'z') return false;
  }
  return true;
}

void FacialSignalEntry::applyTo(Posture& posture) const {
  posture[Field::head_facialID] = expression ? static_cast<std::int64_t>(*expression) : 0;
  posture[Dof::head_facialDegree] = expression ? degree : 0.0f;
  posture[Field::head_rEyeID] = rEyeId;
  posture[Field::head_lEyeID] = lEyeId;
  posture[Field::head_mouthID] = mouthId;
  for (const auto& [dof, value] : head) posture[dof] = value;
  posture.computed.valid = false;
}

}  // namespace signwright::lexicon
