#include "posture_input.hpp"

#include <iostream>
#include <sstream>

#include "signwright/kernel/posture_json.hpp"

namespace signwright::cli {

void reportProblems(const CommandContext& ctx, const std::string& source,
                    const std::string& message) {
  std::istringstream lines(message);
  std::string line;
  std::size_t shown = 0, more = 0;
  while (std::getline(lines, line)) {
    if (shown == kProblemsShown) {
      ++more;
      continue;
    }
    ++shown;
    ctx.err << "signwright: " << ctx.name << ": " << source << ": " << line << '\n';
  }
  if (more > 0) {
    ctx.err << "signwright: " << ctx.name << ": " << source << ": and " << more << " more problem"
            << (more == 1 ? "" : "s") << '\n';
  }
}

std::optional<Posture> loadPostureArgument(const CommandContext& ctx,
                                           const std::optional<std::string>& path, int& exitCode) {
  const OptionalInput input = readOptionalInput(ctx, path);
  if (!input.ok) {
    exitCode = kExitFailed;
    return std::nullopt;
  }
  if (!input.text) {
    ctx.err << "signwright: " << ctx.name << ": no posture given, using the neutral posture\n";
    return Posture::neutral();
  }
  const std::string& source = input.source;
  const auto& text = input.text;
  auto posture = parsePosture(*text);
  if (!posture) {
    reportProblems(ctx, source, posture.error().message);
    exitCode = kExitBadInput;
    return std::nullopt;
  }
  return std::move(posture).value();
}

}  // namespace signwright::cli
