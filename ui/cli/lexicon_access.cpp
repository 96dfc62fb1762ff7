#include "lexicon_access.hpp"

#include <cctype>
#include <filesystem>

#include "signwright/lexicon/user_lexicon.hpp"

namespace signwright::cli {

std::string databaseLocationProblem(const std::string& location) {
  if (location.empty()) return "--db needs a path";
  // scheme "://" as in RFC 3986: a letter, then letters, digits, '+', '-' or '.'.
  const auto colon = location.find("://");
  if (colon != std::string::npos && colon > 0) {
    bool scheme = std::isalpha(static_cast<unsigned char>(location[0])) != 0;
    for (std::size_t i = 1; scheme && i < colon; ++i) {
      const char c = location[i];
      scheme = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '+' || c == '-' || c == '.';
    }
    if (scheme) {
      return "--db: '" + location.substr(0, colon + 3) +
             "...' is a URL, not a path; the lexicon is a SQLite file (--db PATH), and there is "
             "no backend for URLs yet";
    }
  }
  return "";
}

std::optional<std::filesystem::path> commandLexiconLocation(const CommandContext& ctx,
                                                            int& exitCode) {
  // main() refused a --db that is not a path (databaseLocationProblem) before any command ran.
  if (ctx.global.database) return std::filesystem::path(*ctx.global.database);
  auto user = lexicon::userLexiconPath();
  if (!user) {
    exitCode = ctx.fail(kExitFailed, user.error().message);
    return std::nullopt;
  }
  return *user;
}

std::optional<std::filesystem::path> commandLexiconPath(const CommandContext& ctx, int& exitCode) {
  auto user = commandLexiconLocation(ctx, exitCode);
  if (!user) return std::nullopt;
  if (ctx.global.database) return user;
  auto ensured = lexicon::ensureLexiconAt(*user);
  if (!ensured) {
    exitCode = ctx.fail(kExitFailed,
                        ensured.error().message +
                            "; create an empty lexicon with 'signwright lexicon init --empty'");
    return std::nullopt;
  }
  if (ensured->created) {
    ctx.err << "signwright: " << ctx.name << ": created " << ensured->path.string()
            << " from the default lexicon\n";
  }
  return ensured->path;
}

std::optional<lexicon::Lexicon> openCommandLexicon(const CommandContext& ctx, bool readOnly,
                                                   int& exitCode) {
  const auto path = commandLexiconPath(ctx, exitCode);
  if (!path) return std::nullopt;
  lexicon::OpenOptions options;
  options.readOnly = readOnly;
  auto opened = lexicon::Lexicon::open(*path, options);
  if (!opened && readOnly) {
    // A lexicon from an older version is migrated by its first read-write open; a read-only
    // command does that once rather than refusing the user's lexicon. A file that is not a
    // lexicon, or that cannot be written, is refused as before (and left untouched).
    const auto check = lexicon::checkLexiconFile(*path);
    if (check && check->exists) {
      bool migrated = false;
      {
        auto writable = lexicon::Lexicon::open(*path, lexicon::OpenOptions{});
        migrated = writable.ok();
      }  // closed again here
      if (migrated) {
        ctx.err << "signwright: " << ctx.name << ": " << path->string()
                << " migrated to the current lexicon schema\n";
        opened = lexicon::Lexicon::open(*path, options);
      }
    }
  }
  if (!opened) {
    exitCode = ctx.fail(kExitFailed, opened.error().message);
    return std::nullopt;
  }
  return std::move(opened).value();
}

lexicon::Lexicon* CommandLexiconResolver::lexicon() const {
  inner();
  return lexicon_ ? &*lexicon_ : nullptr;
}

const LexiconResolver* CommandLexiconResolver::inner() const {
  if (!opened_) {
    opened_ = true;
    lexicon_ = openCommandLexicon(ctx_, true, exitCode_);
    if (lexicon_) inner_ = lexicon_->resolver();
  }
  return inner_.get();
}

std::optional<Posture> CommandLexiconResolver::posture(std::string_view name) const {
  const LexiconResolver* resolver = inner();
  return resolver ? resolver->posture(name) : std::nullopt;
}

std::optional<HandConfiguration> CommandLexiconResolver::handConfiguration(
    std::string_view name) const {
  const LexiconResolver* resolver = inner();
  return resolver ? resolver->handConfiguration(name) : std::nullopt;
}

ThumbContacts CommandLexiconResolver::handContacts(std::string_view name) const {
  const LexiconResolver* resolver = inner();
  return resolver ? resolver->handContacts(name) : ThumbContacts{0};
}

std::optional<PostureOverrides> CommandLexiconResolver::facialSignal(std::string_view name) const {
  const LexiconResolver* resolver = inner();
  return resolver ? resolver->facialSignal(name) : std::nullopt;
}

std::optional<Gesture> CommandLexiconResolver::gesture(std::string_view name) const {
  const LexiconResolver* resolver = inner();
  return resolver ? resolver->gesture(name) : std::nullopt;
}

std::optional<SignDocument> CommandLexiconResolver::sign(std::string_view gloss,
                                                         std::string_view language) const {
  const LexiconResolver* resolver = inner();
  return resolver ? resolver->sign(gloss, language) : std::nullopt;
}

}  // namespace signwright::cli
