#include "signwright/kernel/json_reader.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <unordered_set>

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

namespace {

// One open array or object while jsonLimitProblem scans: where it is (for the path of a problem)
// and, for an object, the keys it has had.
struct ScanFrame {
  bool object = false;
  std::size_t index = 0;               // an array's item being read
  std::string_view key;                // an object's member being read
  std::vector<std::string_view> keys;  // an object's keys; `many` holds them once there are many
  std::unordered_set<std::string_view> many;

  void reset(bool isObject) {
    object = isObject;
    index = 0;
    key = {};
    keys.clear();
    many.clear();
  }
  // False when `name` was a key already.
  bool addKey(std::string_view name) {
    constexpr std::size_t kFew = 32;
    if (!many.empty()) return many.insert(name).second;
    if (std::find(keys.begin(), keys.end(), name) != keys.end()) return false;
    keys.push_back(name);
    if (keys.size() > kFew) many.insert(keys.begin(), keys.end());
    return true;
  }
};

bool numberByte(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

class LimitScanner {
 public:
  LimitScanner(std::string_view text, const JsonLimits& limits) : text_(text), limits_(limits) {}

  std::optional<std::string> run() {
    if (limits_.maxBytes != 0 && text_.size() > limits_.maxBytes) {
      return "(document): " + std::to_string(text_.size()) + " bytes, more than the " +
             std::to_string(limits_.maxBytes >> 20) + " MiB a document may have";
    }
    std::size_t p = text_.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // a byte order mark
    const std::size_t n = text_.size();
    bool expectKey = false;
    while (p < n) {
      const char c = text_[p];
      switch (c) {
        case ' ':
        case '\t':
        case '\n':
        case '\r':
          ++p;
          continue;
        case '{':
        case '[': {
          if (depth_ >= limits_.maxDepth) {
            return "(document): arrays and objects nested deeper than " +
                   std::to_string(limits_.maxDepth) + " at offset " + std::to_string(p);
          }
          if (frames_.size() == depth_) frames_.emplace_back();
          frames_[depth_++].reset(c == '{');
          expectKey = c == '{';
          ++p;
          continue;
        }
        case '}':
        case ']':
          if (depth_ == 0 || frames_[depth_ - 1].object != (c == '}')) return std::nullopt;
          --depth_;
          expectKey = false;
          ++p;
          continue;
        case ',':
          if (depth_ == 0) return std::nullopt;
          if (frames_[depth_ - 1].object) {
            expectKey = true;
          } else {
            ++frames_[depth_ - 1].index;
          }
          ++p;
          continue;
        case ':':
          expectKey = false;
          ++p;
          continue;
        case '"': {
          auto problem = string(p, expectKey);
          if (problem || p == std::string_view::npos) return problem;
          expectKey = false;
          continue;
        }
        default:
          break;
      }
      if (numberByte(c)) {
        const std::size_t start = p;
        while (p < n && numberByte(text_[p])) ++p;
        const std::string number(text_.substr(start, p - start));
        char* end = nullptr;
        const double value = std::strtod(number.c_str(), &end);
        if (end == number.c_str() + number.size() && std::isinf(value))
          return path() + ": the number " + capQuoted(number, 40) + " is too large";
        continue;
      }
      if (c == '/' && p + 1 < n && (text_[p + 1] == '/' || text_[p + 1] == '*')) {
        // A comment (the readers that allow them): passed over.
        const bool line = text_[p + 1] == '/';
        const std::size_t end = text_.find(line ? "\n" : "*/", p + 2);
        if (end == std::string_view::npos) return std::nullopt;
        p = end + (line ? 1 : 2);
        continue;
      }
      if (c < 'a' || c > 'z') return std::nullopt;  // not JSON: the parser says why
      while (p < n && text_[p] >= 'a' && text_[p] <= 'z') ++p;
    }
    return std::nullopt;
  }

 private:
  // The string starting at `p`; `p` moves past it (npos: it does not end).
  std::optional<std::string> string(std::size_t& p, bool key) {
    const std::size_t start = p + 1;
    bool escaped = false, nul = false;
    std::size_t q = start;
    while (true) {
      if (q >= text_.size()) {
        p = std::string_view::npos;
        return std::nullopt;
      }
      const char ch = text_[q];
      if (ch == '"') break;
      if (ch == '\\') {
        escaped = true;
        if (text_.substr(q + 1, 5) == "u0000") nul = true;
        q += 2;
        continue;
      }
      ++q;
    }
    p = q + 1;
    std::string_view raw = text_.substr(start, q - start);
    if (!key || depth_ == 0 || !frames_[depth_ - 1].object) {
      if (nul) return path() + ": holds \\u0000, which no text may";
      return std::nullopt;
    }
    ScanFrame& frame = frames_[depth_ - 1];
    if (nul) {
      frame.key = raw;  // as written: the path does not carry a NUL byte
      return path() + ": the key holds \\u0000, which no text may";
    }
    if (escaped) {
      const auto decoded = nlohmann::json::parse("\"" + std::string(raw) + "\"", nullptr,
                                                 /*allow_exceptions=*/false);
      if (!decoded.is_string()) {
        p = std::string_view::npos;  // not JSON: the parser says why
        return std::nullopt;
      }
      decoded_.push_back(decoded.get<std::string>());
      raw = decoded_.back();
    }
    frame.key = raw;
    if (!frame.addKey(raw)) return path() + ": the key appears twice in its object";
    return std::nullopt;
  }

  std::string path() const {
    std::string out;
    for (std::size_t d = 0; d < depth_; ++d) {
      const ScanFrame& frame = frames_[d];
      out = frame.object ? jsonMemberPath(out, capQuoted(frame.key, 40))
                         : jsonItemPath(out, frame.index);
    }
    return out.empty() ? "(document)" : out;
  }

  std::string_view text_;
  const JsonLimits& limits_;
  std::vector<ScanFrame> frames_;  // frames_[d] is reused by every container at depth d
  // Keys written with escapes, decoded: the frames' keys view them, so they live here, where
  // a frame copied as frames_ grows does not take them along.
  std::deque<std::string> decoded_;
  std::size_t depth_ = 0;
};

}  // namespace

std::optional<std::string> jsonLimitProblem(std::string_view text, const JsonLimits& limits) {
  return LimitScanner(text, limits).run();
}

std::string capQuoted(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  std::size_t cut = max;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return std::string(text.substr(0, cut)) + "... (" + std::to_string(text.size() - cut) +
         " more bytes)";
}

std::string jsonParseMessage(std::string_view message) {
  // nlohmann ends a syntax error with "last read: '<the token>'", the token as long as it was.
  constexpr std::string_view kLastRead = "last read: '";
  const auto at = message.find(kLastRead);
  if (at == std::string_view::npos) return capQuoted(message, 400);
  const std::size_t from = at + kLastRead.size();
  std::string_view token = message.substr(from);
  if (!token.empty() && token.back() == '\'') token.remove_suffix(1);
  return std::string(message.substr(0, from)) + capQuoted(token, 80) + "'";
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
