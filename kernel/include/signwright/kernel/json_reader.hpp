#pragma once
// The one way documents are checked as they are read: every problem is a line "path: why", the path
// the JSON path of the value (`handConfigurations[3].hand.index.pipFE`), and all of a document's
// problems are reported at once. The kernel's, the lexicon's and the plugins' readers share it, so
// that a wrong type, a missing member, an unknown key and a number out of range read the same
// everywhere ("expected a number, found a string", "missing", "unknown field", "170 is outside
// [-12, 101]"). Numbers are printed with formatFloat and compared with insideLimits
// (number_format.hpp).

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/dof.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright {

// "an object", "an array", "a string", "a boolean", "null" or "a number": what a value is, for
// "expected ..., found ..." (the same for nlohmann::json and ordered_json).
std::string_view jsonTypeName(nlohmann::json::value_t type);
template <typename Json>
std::string_view jsonTypeName(const Json& value) {
  return jsonTypeName(value.type());
}

// The path of member `key` below `path` ("a.b"; only `key` at the top), and of item `index`
// ("a[3]").
std::string jsonMemberPath(std::string_view path, std::string_view key);
std::string jsonItemPath(std::string_view path, std::size_t index);

// Appends `line` to `problems`, one problem per line.
void appendProblem(std::string& problems, std::string_view line);
// Appends each line of `lines` with `prefix` before it.
void appendProblems(std::string& problems, std::string_view prefix, std::string_view lines);

// "170 is outside [-12, 101]", or "(0, 1]" with an open lower limit: the numbers as formatFloat
// prints them.
std::string outsideMessage(double value, double min, double max, bool minOpen = false);
std::string outsideMessage(std::int64_t value, std::int64_t min, std::int64_t max);

// The one DOF range check: nothing when `value` lies inside the schema limits of `dof`
// (insideLimits), else why not ("170 is outside [-12, 101]"). With `staticLimitsOff` (the posture
// switched its static limits off), an angle may leave its anatomical range but stays within a
// full turn, [-360, 360], so that a file cannot hold an absurd angle.
std::optional<std::string> checkDofValue(Dof dof, double value, bool staticLimitsOff = false);

// The problems of one document. It writes to a text of its own or to one the caller gives (to
// which other readers append too); with a `prefix`, every path it is given starts with it (the
// place of a document inside another one: "keyframes[2].posture.").
class JsonProblems {
 public:
  JsonProblems() = default;
  explicit JsonProblems(std::string& sink, std::string prefix = {})
      : sink_(&sink), prefix_(std::move(prefix)) {}
  JsonProblems(const JsonProblems&) = delete;
  JsonProblems& operator=(const JsonProblems&) = delete;

  void add(std::string_view path, std::string_view why);
  // One line "path: why" whose path gets this reader's prefix.
  void addPrefixed(std::string_view line) {
    std::string prefixed = prefix_;
    prefixed += line;
    appendProblem(text(), prefixed);
  }
  // Lines that already carry their paths (from another reader).
  void addLines(std::string_view lines) {
    if (!lines.empty()) appendProblem(text(), lines);
  }
  // "expected <what>, found <the value's type>".
  template <typename Json>
  void expected(std::string_view path, std::string_view what, const Json& value) {
    add(path, expectedMessage(what, jsonTypeName(value)));
  }

  bool empty() const { return text().empty(); }
  // Grows with every problem: compare two counts to see whether problems were added.
  std::size_t count() const { return text().size(); }
  std::string& text() { return sink_ != nullptr ? *sink_ : own_; }
  const std::string& text() const { return sink_ != nullptr ? *sink_ : own_; }
  // Success, or an Error of every problem.
  Status status() const;

  static std::string expectedMessage(std::string_view what, std::string_view found);

 private:
  std::string own_;
  std::string* sink_ = nullptr;
  std::string prefix_;
};

// A value read as a number, reporting at `path` when it is not one ("expected a number, found
// a string") or when it lies outside [min, max] (`minOpen`: (min, max]).
template <typename Json>
std::optional<double> readJsonNumber(const Json& value, const std::string& path,
                                     JsonProblems& problems, double min, double max,
                                     bool minOpen = false);
// An integer within [min, max] ("expected an integer, found a fraction").
template <typename Json>
std::optional<std::int64_t> readJsonInteger(const Json& value, const std::string& path,
                                            JsonProblems& problems, std::int64_t min,
                                            std::int64_t max);
// A DOF's value: a number that checkDofValue accepts.
template <typename Json>
std::optional<float> readDofValue(const Json& value, Dof dof, const std::string& path,
                                  JsonProblems& problems, bool staticLimitsOff = false);

// Reports every key of `object` that is not one of `known` as "unknown field".
template <typename Json>
void rejectUnknownKeys(const Json& object, std::string_view path,
                       std::initializer_list<std::string_view> known, JsonProblems& problems) {
  if (!object.is_object()) return;
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) == known.end())
      problems.add(jsonMemberPath(path, it.key()), "unknown field");
  }
}

// Reads the members of one object, remembering which were asked for, so that the others can be
// refused (a typo would otherwise drop a value silently). Its path is made only for a problem when
// the reader is an item of a list (most items have none). Missing members take the caller's
// default: a typed read gives nullopt for them, after reporting one that is `Required`. The keys
// asked for are kept as views: they must outlive the reader (string literals do).
template <typename Json>
class BasicJsonObjectReader {
 public:
  enum Presence : std::uint8_t { Optional, Required };

  BasicJsonObjectReader(const Json& object, std::string path, JsonProblems& problems)
      : object_(object), path_(std::move(path)), problems_(problems), before_(problems.count()) {}
  // Item `index` of the list `key` of `parent`.
  BasicJsonObjectReader(const Json& object, const BasicJsonObjectReader& parent,
                        std::string_view key, std::size_t index, JsonProblems& problems)
      : object_(object),
        parent_(&parent),
        key_(key),
        index_(index),
        problems_(problems),
        before_(problems.count()) {}

  const std::string& path() const {
    if (parent_ != nullptr && path_.empty()) path_ = parent_->itemAt(key_, index_);
    return path_;
  }
  std::string at(std::string_view key) const { return jsonMemberPath(path(), key); }
  std::string itemAt(std::string_view key, std::size_t index) const {
    return jsonItemPath(at(key), index);
  }
  // Whether a problem was reported since this reader was made.
  bool failed() const { return problems_.count() != before_; }
  JsonProblems& problems() { return problems_; }
  const Json& json() const { return object_; }

  // Member `key`, or nullptr when it is missing (or the value is not an object).
  const Json* find(std::string_view key) {
    markKnown(key);
    if (!object_.is_object()) return nullptr;
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      if (it.key() == key) return &it.value();
    }
    return nullptr;
  }
  // ... after reporting "missing" when it is.
  const Json* require(std::string_view key) {
    const Json* value = find(key);
    if (value == nullptr && object_.is_object()) problems_.add(at(key), "missing");
    return value;
  }

  std::optional<std::string> string(std::string_view key, Presence presence, bool nonEmpty = true) {
    const Json* value = presence == Required ? require(key) : find(key);
    if (value == nullptr) return std::nullopt;
    if (!value->is_string()) {
      problems_.expected(at(key), "a string", *value);
      return std::nullopt;
    }
    std::string text = value->template get<std::string>();
    if (nonEmpty && text.empty()) {
      problems_.add(at(key), "must not be empty");
      return std::nullopt;
    }
    return text;
  }
  std::optional<double> number(std::string_view key, double min, double max, bool minOpen = false,
                               Presence presence = Optional) {
    const Json* value = presence == Required ? require(key) : find(key);
    if (value == nullptr) return std::nullopt;
    return readJsonNumber(*value, at(key), problems_, min, max, minOpen);
  }
  std::optional<std::int64_t> integer(std::string_view key, std::int64_t min, std::int64_t max,
                                      Presence presence = Optional) {
    const Json* value = presence == Required ? require(key) : find(key);
    if (value == nullptr) return std::nullopt;
    return readJsonInteger(*value, at(key), problems_, min, max);
  }
  std::optional<bool> boolean(std::string_view key, Presence presence = Optional) {
    const Json* value = presence == Required ? require(key) : find(key);
    if (value == nullptr) return std::nullopt;
    if (!value->is_boolean()) {
      problems_.expected(at(key), "true or false", *value);
      return std::nullopt;
    }
    return value->template get<bool>();
  }
  const Json* object(std::string_view key, Presence presence = Optional) {
    return ofType(key, presence, /*object=*/true);
  }
  const Json* array(std::string_view key, Presence presence = Optional) {
    return ofType(key, presence, /*object=*/false);
  }

  // Every key that was not asked for is "unknown field"; `ignored` are keys allowed without
  // being read (computed fields: written on output, ignored on input).
  void rejectUnknown(std::initializer_list<std::string_view> ignored = {}) {
    if (!object_.is_object()) return;
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      if (known(it.key()) || std::find(ignored.begin(), ignored.end(), it.key()) != ignored.end()) {
        continue;
      }
      problems_.add(at(it.key()), "unknown field");
    }
  }

 private:
  const Json* ofType(std::string_view key, Presence presence, bool object) {
    const Json* value = presence == Required ? require(key) : find(key);
    if (value != nullptr && (object ? !value->is_object() : !value->is_array())) {
      problems_.expected(at(key), object ? "an object" : "an array", *value);
      return nullptr;
    }
    return value;
  }
  void markKnown(std::string_view key) {
    if (known(key)) return;
    if (knownCount_ < known_.size()) {
      known_[knownCount_++] = key;
    } else {
      moreKnown_.push_back(key);
    }
  }
  bool known(std::string_view key) const {
    for (std::size_t i = 0; i < knownCount_; ++i) {
      if (known_[i] == key) return true;
    }
    return std::find(moreKnown_.begin(), moreKnown_.end(), key) != moreKnown_.end();
  }

  const Json& object_;
  const BasicJsonObjectReader* parent_ = nullptr;  // with key_ and index_: where path_ comes from
  std::string_view key_;
  std::size_t index_ = 0;
  mutable std::string path_;
  JsonProblems& problems_;
  std::size_t before_;
  // The keys asked for: string literals, few per object (a list in place, no allocation).
  std::array<std::string_view, 12> known_;
  std::size_t knownCount_ = 0;
  std::vector<std::string_view> moreKnown_;
};

using JsonObjectReader = BasicJsonObjectReader<nlohmann::ordered_json>;

// What every document a person hands in may hold, checked before it is parsed so that a hostile
// text costs little time and memory: its size, how deep arrays and objects nest, and that no
// object has a key twice, no number is beyond a double (1e999, a million digits) and no string
// holds U+0000. maxBytes 0: any size (the lexicon interchange, which streams).
struct JsonLimits {
  std::size_t maxBytes = std::size_t{64} << 20;
  std::size_t maxDepth = 64;
};

// The first thing in `text` that breaks `limits`, as "path: why" ("(document)" for the size and
// the depth, with the byte offset), or nothing. A text that is not JSON is scanned only as far as
// it reads; the parser says what is wrong with it.
std::optional<std::string> jsonLimitProblem(std::string_view text, const JsonLimits& limits = {});

// `text` shortened to at most `max` bytes (at a character's start) with "... (N more bytes)", for
// quoting what a person wrote in a message.
std::string capQuoted(std::string_view text, std::size_t max = 200);

// The parser's message (nlohmann's what()), its quotation of the text capped (capQuoted).
std::string jsonParseMessage(std::string_view message);

// `text` read as JSON, or nullopt after reporting "(document): not valid JSON: ..." (where the
// parser stopped) or what breaks `limits` (jsonLimitProblem).
template <typename Json = nlohmann::ordered_json>
std::optional<Json> parseJsonDocument(std::string_view text, JsonProblems& problems,
                                      const JsonLimits& limits = {}) {
  if (auto problem = jsonLimitProblem(text, limits)) {
    problems.addPrefixed(*problem);
    return std::nullopt;
  }
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& error) {
    problems.add("(document)", "not valid JSON: " + jsonParseMessage(error.what()));
    return std::nullopt;
  }
}

// The members every reviewed data file of the kernel (kernel/data/*.json) starts with: its
// "format", which must be `format`, an "about" for people, and "sources", each key naming where
// values come from. The keys of the sources.
std::vector<std::string> readDataFileHeader(JsonObjectReader& document, std::string_view format);
// A group's "source", which must be one of `sources`, and its "note" for people.
std::optional<std::string> readDataSource(JsonObjectReader& group,
                                          const std::vector<std::string>& sources);

// A group of a reviewed data file: a required object member whose numbers the caller reads, with
// its source (readDataSource) and an "about" for people. A group that is missing or not an object
// is reported once, and then reads nothing.
class DataGroup {
 public:
  DataGroup(JsonObjectReader& document, const std::vector<std::string>& sources,
            std::string_view key);
  DataGroup(const DataGroup&) = delete;
  DataGroup& operator=(const DataGroup&) = delete;

  bool present() const { return present_; }
  JsonObjectReader& members() { return members_; }
  // A required number in [min, max] ((min, max] with `minOpen`) into `out`.
  template <typename T>
  void number(std::string_view key, double min, double max, bool minOpen, T& out) {
    if (!present_) return;
    if (auto value = members_.number(key, min, max, minOpen, JsonObjectReader::Required))
      out = static_cast<T>(*value);
  }
  // Refuses the keys not read.
  void finish() {
    if (present_) members_.rejectUnknown();
  }

 private:
  bool present_;
  JsonObjectReader members_;
};

// Reads a reviewed data file: its header, then `read(reader, sources, value)` for the rest, and
// refuses unknown keys. What `read` filled in, or every problem.
template <typename T, typename Read>
Result<T> readDataFile(std::string_view text, std::string_view format, Read read) {
  JsonProblems problems;
  const auto document = parseJsonDocument(text, problems);
  if (!document) return Error{problems.text()};
  JsonObjectReader reader(*document, "", problems);
  const std::vector<std::string> sources = readDataFileHeader(reader, format);
  T value{};
  read(reader, sources, value);
  reader.rejectUnknown();
  if (!problems.empty()) return Error{problems.text()};
  return value;
}

// What a bundled data file held, read once at startup: the kernel tests check every bundled file,
// so one that does not read is a build defect, and the program stops naming it.
template <typename T>
T bundledData(Result<T> read, const char* file) {
  if (!read) stopOnBundledData(file, read.error());
  return std::move(read).value();
}
[[noreturn]] void stopOnBundledData(const char* file, const Error& error);

template <typename Json>
std::optional<double> readJsonNumber(const Json& value, const std::string& path,
                                     JsonProblems& problems, double min, double max, bool minOpen) {
  if (!value.is_number()) {
    problems.expected(path, "a number", value);
    return std::nullopt;
  }
  const double number = value.template get<double>();
  // An open lower limit excludes the number that is stored as that limit.
  if (!insideLimits(number, min, max) ||
      (minOpen && static_cast<float>(number) == static_cast<float>(min))) {
    problems.add(path, outsideMessage(number, min, max, minOpen));
    return std::nullopt;
  }
  return number;
}

template <typename Json>
std::optional<std::int64_t> readJsonInteger(const Json& value, const std::string& path,
                                            JsonProblems& problems, std::int64_t min,
                                            std::int64_t max) {
  if (!value.is_number_integer()) {
    problems.add(path, JsonProblems::expectedMessage(
                           "an integer", value.is_number() ? "a fraction" : jsonTypeName(value)));
    return std::nullopt;
  }
  const auto number = value.template get<std::int64_t>();
  if (number < min || number > max) {
    problems.add(path, outsideMessage(number, min, max));
    return std::nullopt;
  }
  return number;
}

template <typename Json>
std::optional<float> readDofValue(const Json& value, Dof dof, const std::string& path,
                                  JsonProblems& problems, bool staticLimitsOff) {
  if (!value.is_number()) {
    problems.expected(path, "a number", value);
    return std::nullopt;
  }
  const double number = value.template get<double>();
  if (auto outside = checkDofValue(dof, number, staticLimitsOff)) {
    problems.add(path, *outside);
    return std::nullopt;
  }
  return static_cast<float>(number);
}

}  // namespace signwright
