// Reading a lexicon document from its text as it is parsed, entry by entry, and a large one in two
// halves at once; the document text of a sign entry as written.
#include <algorithm>
#include <array>
#include <exception>
#include <iterator>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "interchange_internal.hpp"
#include "json_reader.hpp"
#include "signwright/kernel/json_reader.hpp"
#include "signwright/lexicon/interchange.hpp"

namespace signwright::lexicon {

using Json = nlohmann::ordered_json;

namespace {

// Builds JSON values from parser events, as nlohmann's own parser does (a key given twice keeps its
// first place and takes the last value). The members of an object are gathered first and moved
// into it at once: an ordered_json object that grows member by member copies the members it holds
// (their keys are const, so its vector cannot move them), which copied the parts of every sign
// several times over.
class ValueBuilder {
 public:
  bool building() const { return depth_ > 0; }

  // A complete value when it was the outermost one, else nullopt.
  std::optional<Json> scalar(Json&& value) { return put(std::move(value)); }
  void start(bool object) {
    if (frames_.size() == depth_) frames_.emplace_back();
    frames_[depth_].object = object;
    ++depth_;
  }
  void key(const std::string& key) {
    Frame& frame = frames_[depth_ - 1];
    auto& members = frame.members;
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (members[i].first == key) {
        frame.slot = i;
        return;
      }
    }
    frame.slot = members.size();
    members.emplace_back(key, Json());
  }
  std::optional<Json> end() {
    Frame& frame = frames_[--depth_];
    Json value;
    if (frame.object) {
      value = Json::object();
      auto& object = value.get_ref<Json::object_t&>();
      object.reserve(frame.members.size());
      for (auto& [key, member] : frame.members)
        object.emplace_back(std::move(key), std::move(member));
      frame.members.clear();  // keeps its capacity for the next object at this depth
    } else {
      value = Json::array();
      auto& array = value.get_ref<Json::array_t&>();
      array.reserve(frame.items.size());
      for (Json& item : frame.items) array.push_back(std::move(item));
      frame.items.clear();
    }
    return put(std::move(value));
  }

 private:
  struct Frame {
    bool object = false;
    std::vector<std::pair<std::string, Json>> members;
    std::vector<Json> items;
    std::size_t slot = 0;  // the member the next value goes to
  };

  std::optional<Json> put(Json&& value) {
    if (depth_ == 0) return std::move(value);
    Frame& frame = frames_[depth_ - 1];
    if (frame.object) {
      frame.members[frame.slot].second = std::move(value);
    } else {
      frame.items.push_back(std::move(value));
    }
    return std::nullopt;
  }

  std::vector<Frame> frames_;  // frames_[d] is reused by every container at depth d
  std::size_t depth_ = 0;
};

// Reads a lexicon document while it is parsed (nlohmann's SAX interface): each entry of a top-level
// list is built as a JSON value of its own, read as readContent reads it and then dropped, so the
// document never exists as one tree. Building, walking and freeing that tree took most of the time
// of importing a large document. Problems come out as readContent reports them: the document's own
// fields first, then each list in the order of kLists.
class StreamReader {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;
  static constexpr bool kNumberText = false;  // number_float's text is not read (json::Reader)

  StreamReader() = default;
  // A reader of part of a document's signs: `{"signs": [...]}` whose first entry is entry
  // `firstSign` of the whole document. The document's own fields are not checked.
  explicit StreamReader(std::size_t firstSign) : part_(true), firstSign_(firstSign) {}

  // Follows where `cursor` is in the text, to keep the text of every sign entry (signTexts()).
  void follow(const json::Cursor* cursor) { cursor_ = cursor; }
  // Room for this many signs (for a reader that knows how many come).
  void reserveSigns(std::size_t count) {
    content_.signs.reserve(count);
    content_.origins.signs.reserve(count);
    if (cursor_ != nullptr) signTexts_.reserve(count);
  }
  // The text of each sign in the content finish() gives (empty unless followed).
  std::vector<std::string_view> takeSignTexts() { return std::move(signTexts_); }

  bool null() { return value(Json(nullptr)); }
  bool boolean(bool b) { return value(Json(b)); }
  bool number_integer(number_integer_t n) { return value(Json(n)); }
  bool number_unsigned(number_unsigned_t n) { return value(Json(n)); }
  bool number_float(number_float_t n, const string_t&) { return value(Json(n)); }
  bool string(string_t& text) { return value(Json(text)); }
  bool binary(binary_t& bytes) { return value(Json::binary(bytes)); }

  bool start_object(std::size_t) { return start(true); }
  bool start_array(std::size_t) { return start(false); }
  bool end_object() { return end(); }
  bool end_array() { return end(); }

  bool key(string_t& key) {
    if (builder_.building()) {
      builder_.key(key);
    } else {  // a key of the document itself
      key_ = key;
      list_ = listIndex(key);
      if (list_) {  // given again: the last one counts, as in a parsed document
        clearList(*list_);
      }
    }
    return true;
  }

  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& error) {
    error_ = error.what();
    return false;
  }

  const std::string& error() const { return error_; }

  // The content read, with every problem appended to `sink`.
  LexiconContent finish(std::string& sink) {
    JsonProblems problems(sink);
    if (!rootType_.empty()) {
      problems.add("(document)", JsonProblems::expectedMessage("a JSON object", rootType_));
      return {};
    }
    if (!part_) checkDocumentFields(fields_, problems);
    for (const std::string& lines : listProblems_) problems.addLines(lines);
    return std::move(content_);
  }

 private:
  // Where the parser is: in the document (depth 1), in one of its lists (depth 2), or below.
  bool inList() const { return depth_ == 2 && listArray_; }

  bool start(bool object) {
    // depth_ counts the levels that are not built as values: the document and the array of a list
    // (and every level of a document that is not an object, which is not read). Below them, an
    // entry, a field's value or a list that is not an array is built as one value.
    const bool ownLevel = depth_ == 0 || !rootType_.empty() || (depth_ == 1 && list_ && !object);
    if (builder_.building() || !ownLevel) {
      if (cursor_ != nullptr && !builder_.building() && inList()) entryStart_ = cursor_->token;
      builder_.start(object);
      return true;
    }
    if (depth_ == 0 && !object) rootType_ = "an array";
    if (depth_ == 1 && rootType_.empty()) listArray_ = true;  // a list: its entries follow
    ++depth_;
    return true;
  }

  bool end() {
    if (builder_.building()) {
      if (auto done = builder_.end()) complete(std::move(*done));
      return true;
    }
    --depth_;
    if (depth_ == 1) listArray_ = false;
    return true;
  }

  bool value(Json&& value) {
    if (builder_.building()) {
      if (auto done = builder_.scalar(std::move(value))) complete(std::move(*done));
    } else if (depth_ == 0) {
      rootType_ = jsonTypeName(value);
    } else if (rootType_.empty()) {
      complete(std::move(value));
    }
    return true;
  }

  // A whole value at the top of the builder: an entry of a list, or a value of the document.
  void complete(Json&& value) {
    if (inList()) {
      JsonProblems problems(listProblems_[*list_]);
      const std::size_t signs = content_.signs.size();
      readEntry(*list_, value, &value, entries_[*list_]++, problems, content_);
      if (cursor_ != nullptr && content_.signs.size() > signs) {
        // An entry that is an object ends at the bracket the cursor is at.
        signTexts_.push_back(
            entryStart_ != nullptr
                ? std::string_view(entryStart_,
                                   static_cast<std::size_t>(cursor_->token + 1 - entryStart_))
                : std::string_view());
      }
      entryStart_ = nullptr;
    } else if (list_) {
      JsonProblems(listProblems_[*list_]).expected(kLists[*list_], "an array", value);
    } else {
      fields_[key_] = std::move(value);
    }
  }

  void clearList(std::size_t list) {
    withList(list, content_, [](auto& entries, std::vector<std::size_t>& origins) {
      entries.clear();
      origins.clear();
    });
    listProblems_[list].clear();
    entries_[list] = withSigns(list) ? firstSign_ : 0;
    if (withSigns(list)) signTexts_.clear();
  }

  ValueBuilder builder_;
  std::size_t depth_ = 0;
  std::string rootType_;             // set when the document is not an object
  std::string key_;                  // the document's key being read
  std::optional<std::size_t> list_;  // ... when it names a list
  bool listArray_ = false;           // ... and its value is an array
  Json fields_ = Json::object();     // the document's values other than its lists
  LexiconContent content_;
  std::string listProblems_[std::size(kLists)];
  std::size_t entries_[std::size(kLists)] = {};
  std::string error_;
  bool part_ = false;
  std::size_t firstSign_ = 0;
  const json::Cursor* cursor_ = nullptr;
  const char* entryStart_ = nullptr;  // the entry being built, when followed
  std::vector<std::string_view> signTexts_;

  static bool withSigns(std::size_t list) { return kLists[list] == "signs"; }
};

// Where a large document's signs can be split in two for two parsers: the second half of the
// array's entries, found by a scan that follows strings and nesting only. Nothing when the
// document is not plainly an object with one "signs" array (a key written with an escape, a list
// given twice, a scan that does not end where the object does): then one parser reads it all.
struct SignsSplit {
  std::size_t cutFrom = 0;    // the comma before the second half's first entry
  std::size_t cutTo = 0;      // the array's closing bracket
  std::size_t firstSign = 0;  // the index of the second half's first entry
  std::size_t signs = 0;      // the array's entries
};

std::optional<SignsSplit> findSignsSplit(std::string_view text, std::size_t minimumSigns) {
  const std::size_t n = text.size();
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  std::size_t i = 0;
  while (i < n && space(text[i])) ++i;
  if (i == n || text[i] != '{') return std::nullopt;
  ++i;
  int depth = 1;
  bool expectKey = true, inSigns = false, sawSigns = false, signsKey = false;
  std::string_view key;
  std::vector<std::size_t> commas;  // between the signs' entries
  std::size_t close = 0;
  // The bytes the scan looks at, outside strings and inside them (the rest it passes over).
  static constexpr auto kStructural = [] {
    std::array<bool, 256> is{};
    for (const char c : std::string_view("\"{}[],")) is[static_cast<unsigned char>(c)] = true;
    return is;
  }();
  auto at = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  while (i < n && depth > 0) {
    while (i < n && !kStructural[at(i)]) ++i;
    if (i == n) break;
    const char c = text[i];
    if (c == '"') {
      const std::size_t start = ++i;
      while (true) {
        while (i < n && text[i] != '"' && text[i] != '\\') ++i;
        if (i >= n || text[i] == '"') break;
        i += 2;  // an escape
      }
      if (i >= n) return std::nullopt;
      if (depth == 1 && expectKey) {
        key = text.substr(start, i - start);
        if (key.find('\\') != std::string_view::npos) return std::nullopt;
        if (key == "signs") {
          if (signsKey) return std::nullopt;  // given twice: the last one counts
          signsKey = true;
        }
        expectKey = false;
      }
      ++i;
      continue;
    }
    if (c == '{' || c == '[') {
      if (depth == 1 && c == '[' && key == "signs") sawSigns = inSigns = true;
      ++depth;
    } else if (c == '}' || c == ']') {
      --depth;
      if (inSigns && depth == 1) {
        inSigns = false;
        close = i;
      }
    } else if (c == ',') {
      if (depth == 1) expectKey = true;
      if (inSigns && depth == 2) commas.push_back(i);
    }
    ++i;
  }
  if (depth != 0 || !sawSigns || close == 0 || commas.size() + 1 < minimumSigns)
    return std::nullopt;
  const std::size_t half = (commas.size() + 1) / 2;
  return SignsSplit{commas[half - 1], close, half, commas.size() + 1};
}

// Documents of at least this many signs are read by two parsers at once, each half of the signs.
constexpr std::size_t kSplitFromSigns = 4096;

// Reads the two halves of a document's signs at once, both in place: this thread the document
// without the second half, another thread the second half. Nothing when either part does not
// read (the caller then reads the whole document).
std::optional<LexiconContent> readInTwo(std::string_view text, const SignsSplit& split,
                                        std::string& problems,
                                        std::vector<std::string_view>* signTexts) {
  StreamReader secondReader(split.firstSign);
  json::Reader<StreamReader> secondParser(text, secondReader);
  if (signTexts != nullptr) secondReader.follow(&secondParser.cursor());
  secondReader.reserveSigns(split.signs - split.firstSign);
  bool secondRead = false;
  std::exception_ptr secondFailure;  // what the other thread threw, thrown again here
  std::jthread other([&] {           // joined on the way out, whatever happens on this thread
    try {
      std::string key = "signs";
      secondReader.start_object(static_cast<std::size_t>(-1));
      secondReader.key(key);
      secondReader.start_array(static_cast<std::size_t>(-1));
      secondRead = secondParser.elements(split.cutFrom + 1, split.cutTo);  // with end_array
      secondReader.end_object();
    } catch (...) {
      secondFailure = std::current_exception();
    }
  });
  StreamReader firstReader;
  json::Reader<StreamReader> firstParser(text, firstReader);
  if (signTexts != nullptr) firstReader.follow(&firstParser.cursor());
  firstReader.reserveSigns(split.signs);  // the second half's are appended to them
  firstParser.skip(split.cutFrom, split.cutTo);
  const bool firstRead = firstParser.document();
  other.join();
  if (secondFailure) std::rethrow_exception(secondFailure);
  if (!firstRead || !secondRead) return std::nullopt;
  // The signs are the last list: the second half's problems follow everything else.
  LexiconContent content = firstReader.finish(problems);
  content.append(secondReader.finish(problems));
  if (signTexts != nullptr) {
    *signTexts = firstReader.takeSignTexts();
    std::vector<std::string_view> second = secondReader.takeSignTexts();
    signTexts->insert(signTexts->end(), second.begin(), second.end());
  }
  return content;
}

// Copies the JSON value at p (in text that is valid JSON) to `out` without its white space, or only
// finds its end; returns where it ends.
template <bool kCopy>
const char* copyValue(const char* p, const char* end, std::string& out) {
  auto stops = [](char c) {
    return c == '"' || c == '{' || c == '}' || c == '[' || c == ']' || c == ',' || c == ':' ||
           c == ' ' || c == '\n' || c == '\r' || c == '\t';
  };
  int depth = 0;
  do {
    if (p == end) return p;
    const char c = *p;
    const char* from = p;
    if (c == '"') {
      ++p;
      while (p != end && *p != '"') p += *p == '\\' && end - p > 1 ? 2 : 1;
      if (p != end) ++p;
    } else if (c == ' ' || c == '\n' || c == '\r' || c == '\t') {
      ++p;
      continue;
    } else if (stops(c)) {
      depth += c == '{' || c == '[' ? 1 : c == '}' || c == ']' ? -1 : 0;
      ++p;
    } else {  // a number or a literal
      while (p != end && !stops(*p)) ++p;
    }
    if constexpr (kCopy) out.append(from, p);
  } while (depth > 0);
  return p;
}

}  // namespace

std::optional<std::string> signDocumentText(std::string_view entry) {
  const char* p = entry.data();
  const char* const end = p + entry.size();
  auto space = [&] {
    while (p != end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
  };
  space();
  if (p == end || *p != '{') return std::nullopt;
  ++p;
  std::string document;
  document.reserve(entry.size());
  document += '{';
  std::vector<std::string_view> keys;
  space();
  if (p != end && *p == '}') return document + '}';
  std::string ignored;
  while (true) {
    space();
    if (p == end || *p != '"') return std::nullopt;
    const char* const keyStart = ++p;
    while (p != end && *p != '"') {
      if (*p == '\\') return std::nullopt;  // a key written with an escape: not compared here
      ++p;
    }
    if (p == end) return std::nullopt;
    const std::string_view key(keyStart, static_cast<std::size_t>(p - keyStart));
    ++p;
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) return std::nullopt;  // twice
    keys.push_back(key);
    space();
    if (p == end || *p != ':') return std::nullopt;
    ++p;
    space();
    if (std::find(std::begin(kSignMetadata), std::end(kSignMetadata), key) !=
        std::end(kSignMetadata)) {
      p = copyValue<false>(p, end, ignored);
    } else {
      if (document.size() > 1) document += ',';
      document += '"';
      document.append(key);
      document += "\":";
      p = copyValue<true>(p, end, document);
    }
    space();
    if (p == end) return std::nullopt;
    if (*p == '}') break;
    if (*p != ',') return std::nullopt;
    ++p;
  }
  document += '}';
  return document;
}

Result<LexiconContent> readLexiconText(std::string_view text, std::string& problems,
                                       std::vector<std::string_view>* signTexts) {
  if (signTexts != nullptr) signTexts->clear();
  if (const auto split = findSignsSplit(text, kSplitFromSigns)) {
    if (auto content = readInTwo(text, *split, problems, signTexts)) return std::move(*content);
  }
  {
    StreamReader reader;
    json::Reader<StreamReader> parser(text, reader);
    if (signTexts != nullptr) reader.follow(&parser.cursor());
    if (parser.document()) {
      LexiconContent content = reader.finish(problems);
      if (signTexts != nullptr) *signTexts = reader.takeSignTexts();
      return content;
    }
  }
  // Not JSON (or not to the fast reader): nlohmann's parser says where.
  StreamReader reader;
  if (!Json::sax_parse(text.begin(), text.end(), &reader)) {
    return Error{"(document): not valid JSON: " + jsonParseMessage(reader.error())};
  }
  return reader.finish(problems);
}

Result<LexiconContent> readLexiconText(std::string_view text, std::string& problems) {
  return readLexiconText(text, problems, nullptr);
}

Result<LexiconContent> parseLexiconDocument(std::string_view text) {
  std::string problems;
  auto content = readLexiconText(text, problems);
  if (!content) return content;
  if (!problems.empty()) return Error{problems};
  return content;
}

}  // namespace signwright::lexicon
