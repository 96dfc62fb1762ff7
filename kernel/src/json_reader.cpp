#include "signwright/kernel/json_reader.hpp"

#include <cstdio>
#include <cstdlib>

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

std::vector<std::string> readDataFileHeader(JsonObjectReader& document, std::string_view format) {
  JsonProblems& problems = document.problems();
  if (auto found = document.string("format", JsonObjectReader::Required); found && *found != format)
    problems.add("format", "expected \"" + std::string(format) + "\"");
  document.string("about", JsonObjectReader::Optional);
  std::vector<std::string> sources;
  if (const auto* list = document.object("sources", JsonObjectReader::Required)) {
    for (auto it = list->begin(); it != list->end(); ++it) {
      if (!it->is_string() || it->get<std::string>().empty()) {
        problems.add(jsonMemberPath("sources", it.key()), "expected the source's description");
      } else {
        sources.push_back(it.key());
      }
    }
  }
  return sources;
}

std::optional<std::string> readDataSource(JsonObjectReader& group,
                                          const std::vector<std::string>& sources) {
  group.string("note", JsonObjectReader::Optional);
  auto source = group.string("source", JsonObjectReader::Required);
  if (source && std::find(sources.begin(), sources.end(), *source) == sources.end()) {
    group.problems().add(group.at("source"), "\"" + *source + "\" is not in \"sources\"");
    return std::nullopt;
  }
  return source;
}

namespace {

const nlohmann::ordered_json& groupIn(JsonObjectReader& document, std::string_view key) {
  static const nlohmann::ordered_json kMissing = nlohmann::ordered_json::object();
  const auto* group = document.object(key, JsonObjectReader::Required);
  return group != nullptr ? *group : kMissing;
}

}  // namespace

DataGroup::DataGroup(JsonObjectReader& document, const std::vector<std::string>& sources,
                     std::string_view key)
    : present_(document.json().is_object() && document.json().contains(key) &&
               document.json()[std::string(key)].is_object()),
      members_(groupIn(document, key), std::string(key), document.problems()) {
  if (!present_) return;
  members_.string("about", JsonObjectReader::Optional);
  readDataSource(members_, sources);
}

void stopOnBundledData(const char* file, const Error& error) {
  std::fprintf(stderr, "signwright: %s: %s\n", file, error.message.c_str());
  std::abort();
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
