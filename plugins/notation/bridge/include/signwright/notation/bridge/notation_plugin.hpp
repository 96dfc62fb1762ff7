#pragma once
// What the notation plugins share: the hand shape catalog read from a lexicon, a NotationSystem
// base that implements info(), transcribe() and seed() through the phonological description (each
// plugin gives its motion library's reader and writer of descriptions), its factory, and validate()
// from a first error.

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/kernel/plugin/notation_system.hpp"
#include "signwright/notation/bridge/phonology.hpp"

namespace signwright::notation {

// A lexicon opened read only for a notation system: its hand configurations as a catalog, and
// its names (postures, hand configurations, facial signals, gestures, signs) for the signs it
// transcribes. `path` is the host's choice (an empty one is refused: the plugin has no rule of
// its own for which lexicon a person works on).
// Nothing is written.
class NotationLexicon;
Result<std::unique_ptr<NotationLexicon>> openNotationLexicon(const std::string& path);

// What a notation system built on MotionNotationSystem says of itself (info() adds that it
// transcribes and seeds), and its motion library's reader and writer of descriptions.
struct MotionNotation {
  std::string_view id;  // info().id, also the system the catalog's codes are read in
  std::string_view name;
  std::string_view description;
  std::string_view documentFormat;
  // The text as a description (hand shape codes as the catalog knows them).
  Result<SignDescription> (*describe)(std::string_view text, const HandShapeCatalog& catalog);
  // A description as text in the system's usual encoding.
  Result<std::string> (*write)(const SignDescription& description);
};

class MotionNotationSystem : public plugin::NotationSystem {
 public:
  // `lexiconPath` as for openNotationLexicon; the lexicon is read on first use.
  MotionNotationSystem(std::string lexiconPath, const MotionNotation& notation);
  ~MotionNotationSystem() override;

 protected:
  Result<const HandShapeCatalog*> catalog() const;

 private:
  Result<const NotationLexicon*> lexicon() const;
  plugin::NotationInfo doInfo() const noexcept override;
  Result<std::string> doTranscribePosture(const Posture& posture) const noexcept override;
  Result<std::string> doTranscribeSign(const nlohmann::ordered_json& sign) const noexcept override;
  Result<nlohmann::ordered_json> doSeed(std::string_view text) const noexcept override;

  std::string lexiconPath_;
  MotionNotation notation_;
  mutable std::once_flag loaded_;
  mutable std::unique_ptr<Result<std::unique_ptr<NotationLexicon>>> lexicon_;
};

// The factory of a notation plugin whose system derives from MotionNotationSystem, inherits its
// constructor and says what it is in `static constexpr MotionNotation kNotation`: it reads
// configuration.lexicon (the metadata's "lexicon" key, "" for the default).
//
//   SIGNWRIGHT_PLUGIN_NOTATION_SYSTEM(signwright::notation::createMotionNotation<MyNotation>)
template <class System>
Result<std::unique_ptr<System>> createMotionNotation(const plugin::PluginContext& context) {
  const auto& lexicon = context.configuration.at("lexicon");
  if (!lexicon.is_string())
    return Error{"configuration.lexicon: expected a path (\"\" for the default)"};
  return std::make_unique<System>(lexicon.get<std::string>(), System::kNotation);
}

// validate() of a system whose check answers its first error (an optional with offset, length
// and reason) or nothing: that error as the one issue.
template <class Check>
std::vector<plugin::NotationIssue> validateFirstError(Check check) noexcept {
  return plugin::guarded("validate",
                         [&]() -> Result<std::vector<plugin::NotationIssue>> {
                           std::vector<plugin::NotationIssue> issues;
                           if (auto error = check())
                             issues.push_back({error->offset, error->length, error->reason});
                           return issues;
                         })
      .value();
}

}  // namespace signwright::notation
