#include "command.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "signwright/lexicon/user_lexicon.hpp"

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

std::string outputFileProblem(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return "an empty file name";
  std::error_code ec;
  const fs::path file(path);
  if (fs::is_directory(file, ec)) return path + ": is a folder, not a file";
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec))
    return path + ": the folder " + folder.string() + " does not exist";
  if (::access(folder.c_str(), W_OK) != 0)
    return path + ": the folder " + folder.string() + " cannot be written";
  if (fs::exists(file, ec) && ::access(file.c_str(), W_OK) != 0)
    return path + ": cannot be written";
  return "";
}

Status writeFileAtomically(const std::string& path, std::string_view text) {
  namespace fs = std::filesystem;
  const std::string temporary = path + ".writing";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!file.flush()) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      return Error{path + ": cannot be written"};
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return Error{path + ": cannot be written: " + ec.message()};
  }
  return {};
}

std::string saveRecoveryFile(std::string_view what, std::string_view text) {
  namespace fs = std::filesystem;
  std::vector<fs::path> folders;
  // Beside the user lexicon: the user's data folder, found by the lexicon's own rule.
  if (auto user = lexicon::userLexiconPath()) folders.push_back(user->parent_path() / "recovered");
  std::error_code ec;
  if (auto temporary = fs::temp_directory_path(ec); !ec) folders.push_back(temporary);
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  for (const fs::path& folder : folders) {
    fs::create_directories(folder, ec);
    // A new name each time (created exclusively): a recovery file is never overwritten.
    for (int attempt = 0; attempt < 100; ++attempt) {
      const fs::path file =
          folder / (std::string(what) + "-" + stamp + "-" + std::to_string(::getpid()) +
                    (attempt ? "-" + std::to_string(attempt) : "") + ".json");
      const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      if (fd < 0 && errno == EEXIST) continue;
      if (fd < 0) break;
      std::size_t written = 0;
      while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        written += static_cast<std::size_t>(n);
      }
      const bool synced = written == text.size() && ::fsync(fd) == 0;
      ::close(fd);
      if (synced) return file.string();
      fs::remove(file, ec);
      break;
    }
  }
  return "";
}

}  // namespace signwright::cli
