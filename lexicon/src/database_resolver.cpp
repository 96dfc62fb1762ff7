#include "database_resolver.hpp"

#include <sstream>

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

}  // namespace

DatabaseResolver::DatabaseResolver(sql::Database& db, const LexiconContent* overlay, bool cache)
    : db_(db), overlay_(overlay), cache_(cache) {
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

std::optional<Posture> DatabaseResolver::posture(std::string_view name) const {
  return cached(cache_, postures_, std::string(name), [&]() -> std::optional<Posture> {
    if (const auto it = overlayPostures_.find(std::string(name)); it != overlayPostures_.end()) {
      return overlay_->postures[it->second].posture;
    }
    const auto id = store::findId(db_, EntryKind::Posture, name);
    if (!id) return std::nullopt;
    auto entry = store::readPosture(db_, *id);
    if (!entry) return std::nullopt;
    return entry->posture;
  });
}

// One read of the entry answers both its angles and its contacts.
std::optional<DatabaseResolver::HandShape> DatabaseResolver::hand(std::string_view name) const {
  return cached(cache_, hands_, std::string(name), [&]() -> std::optional<HandShape> {
    if (const auto it = overlayHands_.find(std::string(name)); it != overlayHands_.end()) {
      const HandConfigurationEntry& entry = overlay_->handConfigurations[it->second];
      return HandShape{entry.angles, entry.contacts};
    }
    const auto id = store::findId(db_, EntryKind::HandConfiguration, name);
    if (!id) return std::nullopt;
    auto entry = store::readHandConfiguration(db_, *id);
    if (!entry) return std::nullopt;
    return HandShape{entry->angles, entry->contacts};
  });
}

std::optional<HandConfiguration> DatabaseResolver::handConfiguration(std::string_view name) const {
  const auto shape = hand(name);
  return shape ? std::optional(shape->angles) : std::nullopt;
}

ThumbContacts DatabaseResolver::handContacts(std::string_view name) const {
  const auto shape = hand(name);
  return shape ? shape->contacts : ThumbContacts{0};
}

std::optional<PostureOverrides> DatabaseResolver::facialSignal(std::string_view name) const {
  return cached(cache_, facial_, std::string(name), [&]() -> std::optional<PostureOverrides> {
    if (const auto it = overlayFacial_.find(std::string(name)); it != overlayFacial_.end()) {
      return facialOverrides(overlay_->facialSignals[it->second]);
    }
    const auto id = store::findId(db_, EntryKind::FacialSignal, name);
    if (!id) return std::nullopt;
    auto entry = store::readFacialSignal(db_, *id);
    if (!entry) return std::nullopt;
    return facialOverrides(*entry);
  });
}

std::optional<Gesture> DatabaseResolver::gesture(std::string_view name) const {
  return cached(cache_, gestures_, std::string(name), [&]() -> std::optional<Gesture> {
    const nlohmann::ordered_json* document = nullptr;
    std::optional<GestureEntry> stored;
    if (const auto it = overlayGestures_.find(std::string(name)); it != overlayGestures_.end()) {
      document = &overlay_->gestures[it->second].document;
    } else if (const auto id = store::findId(db_, EntryKind::Gesture, name)) {
      stored = store::readGesture(db_, *id);
      if (stored) document = &stored->document;
    }
    if (document == nullptr) return std::nullopt;
    auto gesture = readGestureDocument(*document, *this, "");
    if (!gesture) return std::nullopt;
    return std::move(gesture).value();
  });
}

std::optional<SignDocument> DatabaseResolver::sign(std::string_view gloss,
                                                   std::string_view language) const {
  return cached(cache_, signs_, signKey(gloss, language), [&]() -> std::optional<SignDocument> {
    const nlohmann::ordered_json* document = nullptr;
    std::optional<SignEntry> stored;
    if (const auto it = overlaySigns_.find(signKey(gloss, language)); it != overlaySigns_.end()) {
      document = &overlay_->signs[it->second].document;
    } else if (const auto id = store::findId(db_, EntryKind::Sign, gloss, language)) {
      stored = store::readSign(db_, *id);
      if (stored) document = &stored->document;
    }
    if (document == nullptr) return std::nullopt;
    SignJsonOptions options;
    options.requireFormat = false;
    auto sign = signFromJson(*document, options);
    if (!sign) return std::nullopt;
    return std::move(sign).value();
  });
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
