#include "signwright/app/files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <vector>

#include "signwright/lexicon/user_lexicon.hpp"

namespace signwright::app {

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

}  // namespace signwright::app
