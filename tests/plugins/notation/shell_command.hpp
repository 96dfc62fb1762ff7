#pragma once
// Runs a shell command for the tests that compare with the Sutton packages under node.
#include <cstdio>
#include <string>

namespace signwright::test {

// The command's standard output; `status` receives pclose()'s status (-1 when it did not start).
inline std::string runShellCommand(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    status = -1;
    return out;
  }
  char buffer[65536];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  status = ::pclose(pipe);
  return out;
}

}  // namespace signwright::test
