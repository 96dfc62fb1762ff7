#pragma once
#include <optional>
#include <string>

#include "command.hpp"
#include "signwright/kernel/posture.hpp"

namespace signwright::cli {

// Reads a posture document from FILE or stdin by the rule of readOptionalInput(); no input (a
// terminal, or an empty stdin) is the neutral posture, which the command says on stderr. On failure
// prints every problem and sets `exitCode` (1 for I/O, 2 for bad input).
std::optional<Posture> loadPostureArgument(const CommandContext& ctx,
                                           const std::optional<std::string>& path, int& exitCode);

// Prints the lines of a multi-line error as "signwright: <command>: <source>: <line>": the first
// kProblemsShown of them, then "and N more problems" (an import of 55,000 duplicates is not
// 55,000 lines).
inline constexpr std::size_t kProblemsShown = 50;
void reportProblems(const CommandContext& ctx, const std::string& source,
                    const std::string& message);

}  // namespace signwright::cli
