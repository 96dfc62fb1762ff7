#pragma once
// Helpers the interfaces' precondition checks share.

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "signwright/kernel/dof.hpp"
#include "signwright/kernel/json_reader.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::plugin {

// Collects "where: why" lines into one Error: the kernel's problem list (json_reader.hpp), given
// whole lines.
class Problems : public JsonProblems {
 public:
  using JsonProblems::add;
  void add(std::string_view line) { addLines(line); }
};

inline bool isFinite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool isFinite(glm::vec4 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

// "posture: rHand.index.pipFE is not a finite number" for the first such DOF.
inline Status checkFinite(const Posture& posture) {
  for (std::size_t i = 0; i < kDofCount; ++i) {
    if (!std::isfinite(posture.dofs[i])) {
      return Error{"posture: " + dofDisplayPath(static_cast<Dof>(i)) + " is not a finite number"};
    }
  }
  return {};
}

// "'a', 'b', 'c'" ("none" for an empty list).
inline std::string joinQuoted(std::span<const std::string> items) {
  if (items.empty()) return "none";
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "'" : ", '") + item + "'";
  return text;
}

}  // namespace signwright::plugin
