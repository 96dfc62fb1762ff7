#include "database_resolver.hpp"

#include <sstream>

#include "document_checks.hpp"
#include "signwright/kernel/json_reader.hpp"

#include "store_writes.hpp"

namespace signwright::lexicon {

namespace {

template <typename T, typename Load>
std::optional<T> cached(bool enabled, std::unordered_map<std::string, std::optional<T>>& cache,
                        std::string key, Load load) {
  if (!enabled) return load();
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  auto value = load();
  cache.emplace(std::move(key), value);
  return value;
}

template <typename Entries, typename KeyOf>
std::unordered_map<std::string, std::size_t> indexOf(const Entries& entries, KeyOf key) {
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < entries.size(); ++i) index.emplace(key(entries[i]), i);
  return index;
}

std::string signKey(std::string_view gloss, std::string_view language) {
  return std::string(gloss) + '\n' + std::string(language);
}

// Prefixes every line of a multi-line message.
std::string prefixed(const std::string& prefix, const std::string& lines) {
  std::istringstream in(lines);
  std::string line, out;
  while (std::getline(in, line)) out += (out.empty() ? "" : "\n") + prefix + line;
  return out;
}

template <typename Read>
auto readById(sql::Database& db, EntryKind kind, std::string_view name, std::string_view language,
              Read read) -> decltype(read(db, std::int64_t{})) {
  const auto id = store::findId(db, kind, name, language);
  if (!id) return std::nullopt;
  return read(db, *id);
}

}  // namespace

std::optional<PostureEntry> SqliteEntryReader::postureNamed(std::string_view name) {
  return readById(db_, EntryKind::Posture, name, {}, store::readPosture);
}
std::optional<HandConfigurationEntry> SqliteEntryReader::handConfigurationNamed(
    std::string_view name) {
  return readById(db_, EntryKind::HandConfiguration, name, {}, store::readHandConfiguration);
}
std::optional<FacialSignalEntry> SqliteEntryReader::facialSignalNamed(std::string_view name) {
  return readById(db_, EntryKind::FacialSignal, name, {}, store::readFacialSignal);
}
std::optional<GestureEntry> SqliteEntryReader::gestureNamed(std::string_view name) {
  return readById(db_, EntryKind::Gesture, name, {}, store::readGesture);
}
std::optional<SignEntry> SqliteEntryReader::signNamed(std::string_view gloss,
                                                      std::string_view language) {
  return readById(db_, EntryKind::Sign, gloss, language, store::readSign);
}

OverlayResolver::OverlayResolver(EntryReader& reader, const LexiconContent* overlay, bool cache)
    : reader_(reader), overlay_(overlay), cache_(cache) {
  if (overlay_ == nullptr) return;
  overlayPostures_ = indexOf(overlay_->postures, [](const PostureEntry& e) { return e.name; });
  overlayHands_ =
      indexOf(overlay_->handConfigurations, [](const HandConfigurationEntry& e) { return e.name; });
  overlayFacial_ =
      indexOf(overlay_->facialSignals, [](const FacialSignalEntry& e) { return e.name; });
  overlayGestures_ = indexOf(overlay_->gestures, [](const GestureEntry& e) { return e.name; });
  overlaySigns_ =
      indexOf(overlay_->signs, [](const SignEntry& e) { return signKey(e.gloss, e.language); });
}

std::optional<Posture> OverlayResolver::posture(std::string_view name) const {
  return cached(cache_, postures_, std::string(name), [&]() -> std::optional<Posture> {
    if (const auto it = overlayPostures_.find(std::string(name)); it != overlayPostures_.end()) {
      return overlay_->postures[it->second].posture;
    }
    auto entry = reader_.postureNamed(name);
    if (!entry) return std::nullopt;
    return entry->posture;
  });
}

// One read of the entry answers both its angles and its contacts.
std::optional<OverlayResolver::HandShape> OverlayResolver::hand(std::string_view name) const {
  return cached(cache_, hands_, std::string(name), [&]() -> std::optional<HandShape> {
    if (const auto it = overlayHands_.find(std::string(name)); it != overlayHands_.end()) {
      const HandConfigurationEntry& entry = overlay_->handConfigurations[it->second];
      return HandShape{entry.angles, entry.contacts};
    }
    auto entry = reader_.handConfigurationNamed(name);
    if (!entry) return std::nullopt;
    return HandShape{entry->angles, entry->contacts};
  });
}

std::optional<HandConfiguration> OverlayResolver::handConfiguration(std::string_view name) const {
  const auto shape = hand(name);
  return shape ? std::optional(shape->angles) : std::nullopt;
}

ThumbContacts OverlayResolver::handContacts(std::string_view name) const {
  const auto shape = hand(name);
  return shape ? shape->contacts : ThumbContacts{0};
}

std::optional<PostureOverrides> OverlayResolver::facialSignal(std::string_view name) const {
  return cached(cache_, facial_, std::string(name), [&]() -> std::optional<PostureOverrides> {
    if (const auto it = overlayFacial_.find(std::string(name)); it != overlayFacial_.end()) {
      return facialOverrides(overlay_->facialSignals[it->second]);
    }
    auto entry = reader_.facialSignalNamed(name);
    if (!entry) return std::nullopt;
    return facialOverrides(*entry);
  });
}

std::optional<Gesture> OverlayResolver::gesture(std::string_view name) const {
  return cached(cache_, gestures_, std::string(name), [&]() -> std::optional<Gesture> {
    const nlohmann::ordered_json* document = nullptr;
    std::optional<GestureEntry> stored;
    if (const auto it = overlayGestures_.find(std::string(name)); it != overlayGestures_.end()) {
      document = &overlay_->gestures[it->second].document;
    } else if ((stored = reader_.gestureNamed(name))) {
      document = &stored->document;
    }
    if (document == nullptr) return std::nullopt;
    auto gesture = readGestureDocument(*document, *this, "");
    if (!gesture) return std::nullopt;
    return std::move(gesture).value();
  });
}

std::optional<SignDocument> OverlayResolver::sign(std::string_view gloss,
                                                  std::string_view language) const {
  return cached(cache_, signs_, signKey(gloss, language), [&]() -> std::optional<SignDocument> {
    const nlohmann::ordered_json* document = nullptr;
    std::optional<SignEntry> stored;
    if (const auto it = overlaySigns_.find(signKey(gloss, language)); it != overlaySigns_.end()) {
      document = &overlay_->signs[it->second].document;
    } else if ((stored = reader_.signNamed(gloss, language))) {
      document = &stored->document;
    }
    if (document == nullptr) return std::nullopt;
    SignJsonOptions options;
    options.requireFormat = false;
    auto sign = signFromJson(*document, options);
    if (!sign) return std::nullopt;
    return std::move(sign).value();
  });
}

namespace {
std::string inQuotes(std::string_view name) {
  return "\"" + std::string(name) + "\"";
}
}  // namespace

// The gesture's name must be the document's, and every name it uses must resolve.
Status checkGestureEntry(const GestureEntry& entry, const LexiconResolver& resolver) {
  const auto name = entry.document.find("name");
  if (name == entry.document.end() || !name->is_string() ||
      name->get<std::string>() != entry.name) {
    return Error{"gesture " + inQuotes(entry.name) +
                 ": the document's \"name\" must be the entry's name"};
  }
  auto gesture =
      readGestureDocument(entry.document, resolver, "gesture " + inQuotes(entry.name) + ": ");
  if (!gesture) return gesture.error();
  return {};
}

Status checkSignEntry(const SignEntry& entry, const LexiconResolver& resolver,
                      const std::function<bool(const std::string&)>& languageExists) {
  const auto gloss = entry.document.find("gloss");
  const auto language = entry.document.find("language");
  if (gloss == entry.document.end() || *gloss != entry.gloss || language == entry.document.end() ||
      *language != entry.language) {
    return Error{"sign " + inQuotes(entry.gloss) +
                 ": the document's \"gloss\" and \"language\" must be the entry's"};
  }
  if (Status valid =
          checkSignDocument(entry.document, resolver, "sign " + inQuotes(entry.gloss) + ": ");
      !valid) {
    return valid;
  }
  if (const std::string problems = signListsProblem(entry); !problems.empty()) {
    std::string message;
    appendProblems(message, "sign " + inQuotes(entry.gloss) + ": ", problems);
    return Error{message};
  }
  if (!isLanguageCode(entry.language)) {
    return Error{"sign " + inQuotes(entry.gloss) + ": \"" + entry.language +
                 "\" is not an ISO 639-3 code"};
  }
  if (!languageExists(entry.language)) {
    return Error{"sign " + inQuotes(entry.gloss) + ": the sign language \"" + entry.language +
                 "\" is not in the lexicon (add it first)"};
  }
  return {};
}

PostureOverrides facialOverrides(const FacialSignalEntry& entry) {
  PostureOverrides overrides;
  overrides.fields.emplace_back(
      Field::head_facialID, entry.expression ? static_cast<std::int64_t>(*entry.expression) : 0);
  overrides.dofs.emplace_back(Dof::head_facialDegree, entry.expression ? entry.degree : 0.0f);
  overrides.fields.emplace_back(Field::head_rEyeID, entry.rEyeId);
  overrides.fields.emplace_back(Field::head_lEyeID, entry.lEyeId);
  overrides.fields.emplace_back(Field::head_mouthID, entry.mouthId);
  for (const auto& [dof, value] : entry.head) overrides.dofs.emplace_back(dof, value);
  return overrides;
}

Result<Gesture> readGestureDocument(const nlohmann::ordered_json& document,
                                    const LexiconResolver& resolver, const std::string& prefix) {
  GestureJsonOptions options;
  options.requireFormat = false;
  options.pathPrefix = prefix;
  options.resolver = &resolver;
  auto gesture = gestureFromJson(document, options);
  if (!gesture) return gesture.error();
  if (Status valid = validateGesture(*gesture); !valid) {
    return Error{prefixed(options.pathPrefix, valid.error().message)};
  }
  return gesture;
}

Status checkSignDocument(const nlohmann::ordered_json& document, const LexiconResolver& resolver,
                         const std::string& prefix) {
  SignJsonOptions options;
  options.requireFormat = false;
  options.pathPrefix = prefix;
  auto sign = signFromJson(document, options);
  if (!sign) return sign.error();
  auto timeline = flattenSign(*sign, &resolver);
  if (!timeline) return Error{prefixed(options.pathPrefix, timeline.error().message)};
  return {};
}

}  // namespace signwright::lexicon
