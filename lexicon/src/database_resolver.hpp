#pragma once
// Answers the names in gesture and sign documents from the database, optionally looking first at
// content that is about to be imported (so that a document can use entries defined beside it).

#include <map>
#include <optional>
#include <string>
#include <unordered_map>

#include "signwright/kernel/gesture.hpp"
#include "signwright/kernel/posture_reference.hpp"
#include "signwright/kernel/sign_document.hpp"
#include "signwright/lexicon/interchange.hpp"
#include "sqlite.hpp"

namespace signwright::lexicon {

class DatabaseResolver final : public LexiconResolver {
 public:
  // `overlay` (may be null) must outlive the resolver. With `cache`, each name is read once:
  // right for one import or one flattening, wrong across changes.
  DatabaseResolver(sql::Database& db, const LexiconContent* overlay, bool cache);

  std::optional<Posture> posture(std::string_view name) const override;
  std::optional<HandConfiguration> handConfiguration(std::string_view name) const override;
  ThumbContacts handContacts(std::string_view name) const override;
  std::optional<PostureOverrides> facialSignal(std::string_view name) const override;
  std::optional<Gesture> gesture(std::string_view name) const override;
  std::optional<SignDocument> sign(std::string_view gloss,
                                   std::string_view language) const override;

 private:
  template <typename T>
  using Cache = std::unordered_map<std::string, std::optional<T>>;
  struct HandShape {
    HandConfiguration angles{};
    ThumbContacts contacts = 0;
  };
  std::optional<HandShape> hand(std::string_view name) const;

  sql::Database& db_;
  const LexiconContent* overlay_;
  bool cache_;
  std::unordered_map<std::string, std::size_t> overlayPostures_, overlayHands_, overlayFacial_,
      overlayGestures_, overlaySigns_;
  mutable Cache<Posture> postures_;
  mutable Cache<HandShape> hands_;
  mutable Cache<PostureOverrides> facial_;
  mutable Cache<Gesture> gestures_;
  mutable Cache<SignDocument> signs_;
};

// The overrides a facial signal applies to a posture (head.facialID, facialDegree, feature ids,
// head angles).
PostureOverrides facialOverrides(const FacialSignalEntry& entry);

// Reads a stored or imported gesture document with names resolved; `prefix` starts every
// message ("gestures[2]." or "gesture \"wave\": ").
Result<Gesture> readGestureDocument(const nlohmann::ordered_json& document,
                                    const LexiconResolver& resolver, const std::string& prefix);
// Reads a sign document and flattens it, which checks every name and Movement-Hold rule.
Status checkSignDocument(const nlohmann::ordered_json& document, const LexiconResolver& resolver,
                         const std::string& prefix);

}  // namespace signwright::lexicon
