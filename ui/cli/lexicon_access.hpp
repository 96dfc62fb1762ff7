#pragma once
// The lexicon a command works on, by one rule for every command: --db PATH when given, else the
// user lexicon (made from the bundled default on first use, which the command says on stderr).
// Failures are reported through ctx and set exitCode.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "signwright/kernel/gesture.hpp"
#include "signwright/kernel/posture_reference.hpp"
#include "signwright/kernel/sign_document.hpp"
#include "signwright/lexicon/lexicon.hpp"

namespace signwright::cli {

// Why `location` (the value of --db) cannot name a lexicon, or "" when it can. A value that looks
// like a URL ("postgresql://...", "file://...") is not a path: there is no backend for it yet, and
// taking it as a path would make folders named after it.
std::string databaseLocationProblem(const std::string& location);

// Where the command's lexicon is by the rule above, whether or not it exists ('lexicon init').
std::optional<std::filesystem::path> commandLexiconLocation(const CommandContext& ctx,
                                                            int& exitCode);
// The path of the lexicon the command works on; the user lexicon is created from the bundled
// default when it does not exist yet.
std::optional<std::filesystem::path> commandLexiconPath(const CommandContext& ctx, int& exitCode);

std::optional<lexicon::Lexicon> openCommandLexicon(const CommandContext& ctx, bool readOnly,
                                                   int& exitCode);

// A resolver of names for documents that may use them: it opens the command's lexicon (read only)
// the first time a name is asked for, so a document without names needs no lexicon. When the
// lexicon cannot be opened the reason is reported once and every name is unknown; failed() says so
// and exitCode() says how.
class CommandLexiconResolver final : public LexiconResolver {
 public:
  explicit CommandLexiconResolver(const CommandContext& ctx) : ctx_(ctx) {}
  std::optional<Posture> posture(std::string_view name) const override;
  std::optional<HandConfiguration> handConfiguration(std::string_view name) const override;
  ThumbContacts handContacts(std::string_view name) const override;
  std::optional<PostureOverrides> facialSignal(std::string_view name) const override;
  std::optional<Gesture> gesture(std::string_view name) const override;
  std::optional<SignDocument> sign(std::string_view gloss,
                                   std::string_view language) const override;

  bool failed() const { return opened_ && !inner_; }
  int exitCode() const { return exitCode_; }
  // The lexicon, opened now if it was not yet; nullptr (reported) when it cannot be.
  lexicon::Lexicon* lexicon() const;

 private:
  const LexiconResolver* inner() const;

  const CommandContext& ctx_;
  mutable bool opened_ = false;
  mutable int exitCode_ = kExitOk;
  mutable std::optional<lexicon::Lexicon> lexicon_;
  mutable std::unique_ptr<LexiconResolver> inner_;
};

}  // namespace signwright::cli
