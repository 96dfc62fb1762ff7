#include "run_command.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace signwright::test {

CommandResult runSignwright(const std::vector<std::string>& args, const std::string& input,
                            const Environment& environment, const std::string& workingDirectory) {
  // A command that refuses its input may exit before reading all of it: writing the rest must
  // fail with EPIPE instead of ending the test with SIGPIPE.
  ::signal(SIGPIPE, SIG_IGN);
  int inPipe[2], outPipe[2], errPipe[2];
  if (pipe(inPipe) != 0 || pipe(outPipe) != 0 || pipe(errPipe) != 0)
    throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(inPipe[0], 0);
    dup2(outPipe[1], 1);
    dup2(errPipe[1], 2);
    for (int fd : {inPipe[0], inPipe[1], outPipe[0], outPipe[1], errPipe[0], errPipe[1]}) close(fd);
    ::signal(SIGPIPE, SIG_DFL);  // an ignored signal would stay ignored across exec
    if (!workingDirectory.empty() && ::chdir(workingDirectory.c_str()) != 0) _exit(126);
    for (const auto& [name, value] : environment) {
      if (value.empty())
        ::unsetenv(name.c_str());
      else
        ::setenv(name.c_str(), value.c_str(), 1);
    }
    std::vector<char*> argv;
    std::string exe = SIGNWRIGHT_EXECUTABLE;
    argv.push_back(exe.data());
    std::vector<std::string> copies = args;
    for (std::string& a : copies) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  close(inPipe[0]);
  close(outPipe[1]);
  close(errPipe[1]);
  CommandResult result;
  std::size_t written = 0;
  int writeFd = inPipe[1];
  if (input.empty()) {
    close(writeFd);
    writeFd = -1;
  } else {
    fcntl(writeFd, F_SETFL, O_NONBLOCK);
  }
  bool outOpen = true, errOpen = true;
  char buffer[65536];
  while (outOpen || errOpen) {
    pollfd fds[3];
    int n = 0;
    if (outOpen) fds[n++] = {outPipe[0], POLLIN, 0};
    if (errOpen) fds[n++] = {errPipe[0], POLLIN, 0};
    if (writeFd >= 0) fds[n++] = {writeFd, POLLOUT, 0};
    if (poll(fds, static_cast<nfds_t>(n), 60000) <= 0) break;
    for (int i = 0; i < n; ++i) {
      if (fds[i].revents == 0) continue;
      if (fds[i].fd == writeFd) {
        const ssize_t w = write(writeFd, input.data() + written, input.size() - written);
        if (w > 0) written += static_cast<std::size_t>(w);
        if (w < 0 || written == input.size()) {
          close(writeFd);
          writeFd = -1;
        }
        continue;
      }
      const ssize_t r = read(fds[i].fd, buffer, sizeof buffer);
      if (r <= 0) {
        if (fds[i].fd == outPipe[0])
          outOpen = false;
        else
          errOpen = false;
        continue;
      }
      (fds[i].fd == outPipe[0] ? result.out : result.err)
          .append(buffer, static_cast<std::size_t>(r));
    }
  }
  if (writeFd >= 0) close(writeFd);
  close(outPipe[0]);
  close(errPipe[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

std::string readFileBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

const std::string& defaultLexiconCopy(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, std::string> made;
  const std::lock_guard<std::mutex> lock(mutex);
  auto found = made.find(name);
  if (found != made.end()) return found->second;
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::string file = (folder / "lexicon.sqlite").string();
  const CommandResult result = runSignwright({"lexicon", "init", "--db", file});
  if (result.exitCode != 0) throw std::runtime_error("lexicon init failed: " + result.err);
  return made.emplace(name, file).first->second;
}

}  // namespace signwright::test
