#pragma once
// Subcommands of the `signwright` executable. Each lives in its own command_*.cpp and registers
// itself with a static CommandRegistration, so adding a command touches no other file.

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/app/files.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::cli {

// Exit status of the command line (DESIGN.md): 0 done, 1 could not be done, 2 bad input or usage.
enum ExitCode : int { kExitOk = 0, kExitFailed = 1, kExitBadInput = 2 };

struct GlobalOptions {
  std::optional<std::string> database;         // --db PATH
  std::vector<std::string> pluginDirectories;  // --plugins DIR (repeatable)
};

struct CommandContext {
  std::string name;               // "posture", for messages
  std::vector<std::string> args;  // arguments after the command name
  GlobalOptions global;
  std::ostream& out;
  std::ostream& err;
  std::istream& in;

  // "signwright: <what>: <why>" on stderr; returns `code` so callers can `return ctx.fail(...)`.
  int fail(int code, std::string_view why) const;
  // fail() for each line of `lines`.
  int failLines(int code, std::string_view lines) const;
};

struct Command {
  std::string name;
  std::string summary;  // one line for `signwright help`
  std::string help;     // full text for `signwright help <name>`
  std::function<int(CommandContext&)> run;
};

class CommandRegistry {
 public:
  static CommandRegistry& instance();
  void add(Command command);
  const Command* find(std::string_view name) const;
  const std::vector<Command>& commands() const { return commands_; }

 private:
  std::vector<Command> commands_;
};

struct CommandRegistration {
  explicit CommandRegistration(Command command) {
    CommandRegistry::instance().add(std::move(command));
  }
};

// A small argument parser shared by the commands: flags (--json), options with a value
// (--active X or --active=X), and positionals. Unknown options are usage errors.
class Arguments {
 public:
  Arguments(std::vector<std::string> args, std::vector<std::string> flags,
            std::vector<std::string> options);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  bool flag(std::string_view name) const;
  std::optional<std::string> option(std::string_view name) const;
  std::vector<std::string> all(std::string_view name) const;  // a repeatable option
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  std::vector<std::pair<std::string, std::string>> values_;
  std::vector<std::string> positionals_;
  std::string error_;
};

// Reads FILE, or standard input for "-". Returns nullopt and reports on failure (exit 1).
std::optional<std::string> readInput(const CommandContext& ctx, const std::string& path);
bool stdinIsTerminal();

// An optional FILE|- argument, by one rule for every command that takes one: FILE when given;
// otherwise standard input ("-", or no FILE at all). Standard input that is a terminal (with no
// FILE) or that is empty or blank is no input: `text` is nullopt, and the command uses its
// default (the neutral posture). `ok` is false, reported (exit 1), when FILE cannot be read.
struct OptionalInput {
  bool ok = true;
  std::optional<std::string> text;
  std::string source;  // "stdin" or the path, for messages
};
OptionalInput readOptionalInput(const CommandContext& ctx, const std::optional<std::string>& path);

// Files for people (app/files.hpp): checked before long work, written whole, recovered.
using app::outputFileProblem;
using app::saveRecoveryFile;
using app::writeFileAtomically;

}  // namespace signwright::cli
