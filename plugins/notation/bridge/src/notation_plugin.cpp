#include "signwright/notation/bridge/notation_plugin.hpp"

#include <filesystem>

#include "signwright/lexicon/lexicon.hpp"

namespace signwright::notation {

class NotationLexicon {
 public:
  NotationLexicon(lexicon::Lexicon lexicon, HandShapeCatalog catalog)
      : lexicon_(std::move(lexicon)), catalog_(std::move(catalog)), names_(lexicon_.resolver()) {}
  const HandShapeCatalog& catalog() const { return catalog_; }

  // The sign's timed postures, its names resolved in this lexicon. One caller at a time: the
  // lexicon's connection is not shared between threads.
  Result<std::vector<TimedPosture>> signKeys(const nlohmann::ordered_json& sign) const {
    std::lock_guard lock(mutex_);
    return notation::signKeys(sign, names_.get());
  }

 private:
  lexicon::Lexicon lexicon_;
  HandShapeCatalog catalog_;
  std::unique_ptr<LexiconResolver> names_;
  mutable std::mutex mutex_;
};

Result<std::unique_ptr<NotationLexicon>> openNotationLexicon(const std::string& path) {
  // Which lexicon is the host's choice (Signwright's session rule, ui/app/session.hpp): the
  // plugin has no rule of its own.
  if (path.empty()) {
    return Error{
        "no lexicon was given to the notation system (its \"lexicon\" setting); hand shapes "
        "and names come from the host's lexicon"};
  }
  const std::filesystem::path file = path;
  lexicon::OpenOptions options;
  options.readOnly = true;
  auto opened = lexicon::Lexicon::open(file, options);
  if (!opened) return Error{"lexicon " + file.string() + ": " + opened.error().message};
  auto content = opened->exportContent();
  if (!content) return Error{"lexicon " + file.string() + ": " + content.error().message};
  return std::make_unique<NotationLexicon>(
      std::move(opened).value(), HandShapeCatalog(std::move(content->handConfigurations)));
}

MotionNotationSystem::MotionNotationSystem(std::string lexiconPath, const MotionNotation& notation)
    : lexiconPath_(std::move(lexiconPath)), notation_(notation) {}
MotionNotationSystem::~MotionNotationSystem() = default;

plugin::NotationInfo MotionNotationSystem::doInfo() const noexcept {
  return {std::string(notation_.id),
          std::string(notation_.name),
          std::string(notation_.description),
          std::string(notation_.documentFormat),
          true,
          true};
}

Result<const NotationLexicon*> MotionNotationSystem::lexicon() const {
  std::call_once(loaded_, [this] {
    lexicon_ = std::make_unique<Result<std::unique_ptr<NotationLexicon>>>(
        plugin::guarded("lexicon", [this]() { return openNotationLexicon(lexiconPath_); }));
  });
  if (!lexicon_->ok()) return lexicon_->error();
  return lexicon_->value().get();
}

Result<const HandShapeCatalog*> MotionNotationSystem::catalog() const {
  auto opened = lexicon();
  if (!opened) return opened.error();
  return &(*opened)->catalog();
}

Result<std::string> MotionNotationSystem::doTranscribePosture(
    const Posture& posture) const noexcept {
  return plugin::guarded("transcribe", [&]() -> Result<std::string> {
    auto shapes = catalog();
    if (!shapes) return shapes.error();
    return notation_.write(describeMotion({{0.0, posture}}, **shapes, notation_.id));
  });
}

Result<std::string> MotionNotationSystem::doTranscribeSign(
    const nlohmann::ordered_json& sign) const noexcept {
  return plugin::guarded("transcribe", [&]() -> Result<std::string> {
    auto opened = lexicon();
    if (!opened) return opened.error();
    auto keys = (*opened)->signKeys(sign);
    if (!keys) return keys.error();
    return notation_.write(describeMotion(*keys, (*opened)->catalog(), notation_.id));
  });
}

Result<nlohmann::ordered_json> MotionNotationSystem::doSeed(std::string_view text) const noexcept {
  return plugin::guarded("seed", [&]() -> Result<nlohmann::ordered_json> {
    auto shapes = catalog();
    if (!shapes) return shapes.error();
    auto description = notation_.describe(text, **shapes);
    if (!description) return description.error();
    return seedSign(*description, **shapes);
  });
}

}  // namespace signwright::notation
