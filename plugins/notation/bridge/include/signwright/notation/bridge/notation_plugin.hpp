#pragma once
// What the three notation plugins share: the hand shape catalog read from a lexicon, and a
// NotationSystem base that implements transcribe() and seed() through the phonological
// description, so that each plugin only reads text into a description and writes one as text.

#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "signwright/kernel/plugin/notation_system.hpp"
#include "signwright/notation/bridge/phonology.hpp"

namespace signwright::notation {

// A lexicon opened read only for a notation system: its hand configurations as a catalog, and
// its names (postures, hand configurations, facial signals, gestures, signs) for the signs it
// transcribes. `path` empty: the user's lexicon when it exists, else the bundled default lexicon.
// Nothing is written.
class NotationLexicon;
Result<std::unique_ptr<NotationLexicon>> openNotationLexicon(const std::string& path);

class MotionNotationSystem : public plugin::NotationSystem {
 public:
  // `lexiconPath` as for openNotationLexicon; the lexicon is read on first use.
  explicit MotionNotationSystem(std::string lexiconPath);
  ~MotionNotationSystem() override;

 protected:
  // The text as a description (hand shape codes as the catalog knows them).
  virtual Result<SignDescription> describeText(std::string_view text,
                                               const HandShapeCatalog& catalog) const = 0;
  // A description as text in the system's usual encoding.
  virtual Result<std::string> writeDescription(const SignDescription& description) const = 0;
  virtual std::string_view systemId() const = 0;

  Result<const HandShapeCatalog*> catalog() const;

 private:
  Result<const NotationLexicon*> lexicon() const;
  Result<std::string> doTranscribePosture(const Posture& posture) const noexcept override;
  Result<std::string> doTranscribeSign(const nlohmann::ordered_json& sign) const noexcept override;
  Result<nlohmann::ordered_json> doSeed(std::string_view text) const noexcept override;

  std::string lexiconPath_;
  mutable std::once_flag loaded_;
  mutable std::unique_ptr<Result<std::unique_ptr<NotationLexicon>>> lexicon_;
};

}  // namespace signwright::notation
