#include "command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

namespace signwright::cli {

int CommandContext::fail(int code, std::string_view why) const {
  err << "signwright: " << name << ": " << why << '\n';
  return code;
}

int CommandContext::failLines(int code, std::string_view lines) const {
  while (!lines.empty()) {
    const auto end = lines.find('\n');
    fail(code, lines.substr(0, end));
    lines = end == std::string_view::npos ? std::string_view{} : lines.substr(end + 1);
  }
  return code;
}

CommandRegistry& CommandRegistry::instance() {
  static CommandRegistry registry;
  return registry;
}

void CommandRegistry::add(Command command) {
  commands_.push_back(std::move(command));
  std::sort(commands_.begin(), commands_.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
}

const Command* CommandRegistry::find(std::string_view name) const {
  for (const Command& command : commands_) {
    if (command.name == name) return &command;
  }
  return nullptr;
}

Arguments::Arguments(std::vector<std::string> args, std::vector<std::string> flags,
                     std::vector<std::string> options) {
  auto known = [](const std::vector<std::string>& list, const std::string& name) {
    return std::find(list.begin(), list.end(), name) != list.end();
  };
  bool onlyPositionals = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (onlyPositionals || arg == "-" || arg.rfind("--", 0) != 0) {
      positionals_.push_back(arg);
      continue;
    }
    if (arg == "--") {
      onlyPositionals = true;
      continue;
    }
    const auto equals = arg.find('=');
    const std::string name = arg.substr(0, equals);
    if (known(flags, name)) {
      if (equals != std::string::npos) {
        error_ = name + " takes no value";
        return;
      }
      values_.emplace_back(name, "");
    } else if (known(options, name)) {
      if (equals != std::string::npos) {
        values_.emplace_back(name, arg.substr(equals + 1));
      } else if (i + 1 < args.size()) {
        values_.emplace_back(name, args[++i]);
      } else {
        error_ = name + " needs a value";
        return;
      }
    } else {
      error_ = "unknown option " + name;
      return;
    }
  }
}

bool Arguments::flag(std::string_view name) const {
  return std::any_of(values_.begin(), values_.end(),
                     [&](const auto& v) { return v.first == name; });
}

std::optional<std::string> Arguments::option(std::string_view name) const {
  std::optional<std::string> last;
  for (const auto& v : values_) {
    if (v.first == name) last = v.second;
  }
  return last;
}

std::vector<std::string> Arguments::all(std::string_view name) const {
  std::vector<std::string> list;
  for (const auto& v : values_) {
    if (v.first == name) list.push_back(v.second);
  }
  return list;
}

std::optional<std::string> readInput(const CommandContext& ctx, const std::string& path) {
  if (path == "-") {
    return std::string(std::istreambuf_iterator<char>(ctx.in), std::istreambuf_iterator<char>());
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    ctx.fail(kExitFailed, path + ": cannot open for reading");
    return std::nullopt;
  }
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

bool stdinIsTerminal() {
  return ::isatty(STDIN_FILENO) != 0;
}

OptionalInput readOptionalInput(const CommandContext& ctx, const std::optional<std::string>& path) {
  OptionalInput input;
  const bool fromStdin = !path || *path == "-";
  input.source = fromStdin ? "stdin" : *path;
  if (!path && stdinIsTerminal()) return input;
  auto text = readInput(ctx, fromStdin ? "-" : *path);
  if (!text) {
    input.ok = false;
    return input;
  }
  const bool blank = std::all_of(text->begin(), text->end(), [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
  });
  if (fromStdin && blank) return input;
  input.text = std::move(text);
  return input;
}

}  // namespace signwright::cli
