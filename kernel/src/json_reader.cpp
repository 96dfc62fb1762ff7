#include "signwright/kernel/json_reader.hpp"

namespace signwright {

std::string_view jsonTypeName(nlohmann::json::value_t type) {
  using Type = nlohmann::json::value_t;
  switch (type) {
    case Type::object:
      return "an object";
    case Type::array:
      return "an array";
    case Type::string:
      return "a string";
    case Type::boolean:
      return "a boolean";
    case Type::null:
      return "null";
    default:
      return "a number";
  }
}

std::string jsonMemberPath(std::string_view path, std::string_view key) {
  std::string member;
  member.reserve(path.size() + 1 + key.size());
  if (!path.empty()) {
    member += path;
    member += '.';
  }
  member += key;
  return member;
}

std::string jsonItemPath(std::string_view path, std::size_t index) {
  return std::string(path) + "[" + std::to_string(index) + "]";
}

void appendProblem(std::string& problems, std::string_view line) {
  if (!problems.empty()) problems += '\n';
  problems += line;
}

void appendProblems(std::string& problems, std::string_view prefix, std::string_view lines) {
  while (!lines.empty()) {
    const std::size_t end = std::min(lines.find('\n'), lines.size());
    appendProblem(problems, std::string(prefix) + std::string(lines.substr(0, end)));
    lines.remove_prefix(std::min(end + 1, lines.size()));
  }
}

std::string outsideMessage(double value, double min, double max, bool minOpen) {
  return formatFloat(static_cast<float>(value)) + " is outside " + (minOpen ? "(" : "[") +
         formatFloat(static_cast<float>(min)) + ", " + formatFloat(static_cast<float>(max)) + "]";
}

std::string outsideMessage(std::int64_t value, std::int64_t min, std::int64_t max) {
  return std::to_string(value) + " is outside [" + std::to_string(min) + ", " +
         std::to_string(max) + "]";
}

std::optional<std::string> checkDofValue(Dof dof, double value, bool staticLimitsOff) {
  const DofInfo& info = dofInfo(dof);
  const bool turn = staticLimitsOff && info.unit == Unit::Degree;
  const double min = turn ? -360.0 : info.min;
  const double max = turn ? 360.0 : info.max;
  if (insideLimits(value, min, max)) return std::nullopt;
  return outsideMessage(value, min, max);
}

void JsonProblems::add(std::string_view path, std::string_view why) {
  std::string& problems = text();
  if (!problems.empty()) problems += '\n';
  problems += prefix_;
  problems += path;
  problems += ": ";
  problems += why;
}

Status JsonProblems::status() const {
  if (empty()) return {};
  return Error{text()};
}

std::string JsonProblems::expectedMessage(std::string_view what, std::string_view found) {
  std::string message = "expected ";
  message += what;
  message += ", found ";
  message += found;
  return message;
}

}  // namespace signwright
