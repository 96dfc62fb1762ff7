#pragma once
// Runs the real `signwright` executable for integration tests.
#include <string>
#include <utility>
#include <vector>

namespace signwright::test {

struct CommandResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

// Variables set (or, with an empty value, removed) in the command's environment only.
using Environment = std::vector<std::pair<std::string, std::string>>;

// Runs build/bin/signwright with `args`, feeding `input` on stdin (stdin is a pipe, never a tty),
// in `workingDirectory` when one is given.
CommandResult runSignwright(const std::vector<std::string>& args, const std::string& input = "",
                            const Environment& environment = {},
                            const std::string& workingDirectory = "");

// The bytes of a file ("" when it cannot be read).
std::string readFileBytes(const std::string& path);

// A lexicon of the test process's own, made once with `signwright lexicon init` (the bundled
// default) in the temporary folder under `name` and the process id, so no user's is touched.
const std::string& defaultLexiconCopy(const std::string& name);

}  // namespace signwright::test
