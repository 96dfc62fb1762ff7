#include "signwright/lexicon/interchange.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "base64.hpp"
#include "document_checks.hpp"
#include "interchange_internal.hpp"
#include "json_reader.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/json_reader.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace signwright::lexicon {

using Json = nlohmann::ordered_json;

namespace {

constexpr std::uint8_t kPngMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

using Problems = JsonProblems;
using EntryReader = JsonObjectReader;
constexpr auto kRequired = JsonObjectReader::Required;
constexpr auto kOptional = JsonObjectReader::Optional;

// note, source, approximation: the metadata every entry carries.
EntryInfo readInfo(EntryReader& reader) {
  EntryInfo info;
  if (auto text = reader.string("note", kOptional, false)) info.description = *text;
  if (auto text = reader.string("source", kOptional, false)) info.source = *text;
  if (const Json* approximation = reader.find("approximation")) {
    if (!approximation->is_boolean()) {
      reader.problems().add(reader.at("approximation"),
                            "expected true (to be reviewed by signers) or false (reviewed)");
    } else {
      info.review = approximation->get<bool>() ? Review::Approximation : Review::Reviewed;
    }
  }
  return info;
}

std::vector<Notation> readNotations(EntryReader& reader) {
  std::vector<Notation> notations;
  const Json* object = reader.object("notations");
  if (object == nullptr) return notations;
  for (auto it = object->begin(); it != object->end(); ++it) {
    auto where = [&] { return reader.at("notations") + "." + it.key(); };
    if (!isNotationSystem(it.key())) {
      reader.problems().add(
          where(), "a notation system is a lower-case word (stokoe, hamnosys, signwriting, ...)");
      continue;
    }
    const std::string* code = it.value().get_ptr<const std::string*>();
    if (code == nullptr || code->empty()) {
      reader.problems().add(where(), "expected the code as a non-empty string");
      continue;
    }
    notations.push_back({it.key(), *code});
  }
  return notations;
}

Json notationsToJson(const std::vector<Notation>& notations) {
  Json object = Json::object();
  for (const Notation& notation : notations) object[notation.system] = notation.code;
  return object;
}

void writeInfo(Json& object, const EntryInfo& info) {
  if (!info.description.empty()) object["note"] = info.description;
  if (!info.source.empty()) object["source"] = info.source;
  object["approximation"] = info.review == Review::Approximation;
}

std::optional<HandConfigurationEntry> readHandConfiguration(const Json& value,
                                                            const std::string& path,
                                                            Problems& problems) {
  if (!value.is_object()) {
    problems.expected(path, "an object", value);
    return std::nullopt;
  }
  EntryReader reader(value, path, problems);
  HandConfigurationEntry entry;
  if (auto name = reader.string("name", kRequired)) entry.name = *name;
  if (const Json* hand = reader.object("hand")) {
    if (auto angles = readHandAngles(*hand, reader.at("hand"), problems.text()))
      entry.angles = *angles;
  } else if (reader.find("hand") == nullptr) {
    problems.add(reader.at("hand"), "missing (the joint angles of a right hand)");
  }
  if (const Json* contacts = reader.find("contacts")) {
    std::string found;
    entry.contacts = readThumbContacts(*contacts, reader.at("contacts"), found);
    if (!found.empty()) problems.addLines(found);
  }
  entry.notations = readNotations(reader);
  if (auto icon = reader.string("icon", kOptional)) {
    auto bytes = base64Decode(*icon);
    if (!bytes) {
      problems.add(reader.at("icon"), "not valid base64");
    } else if (bytes->size() < 8 || !std::equal(kPngMagic, kPngMagic + 8, bytes->begin())) {
      problems.add(reader.at("icon"), "not a PNG image");
    } else {
      entry.icon = std::move(*bytes);
    }
  }
  entry.info = readInfo(reader);
  reader.rejectUnknown();
  if (entry.name.empty()) return std::nullopt;
  return entry;
}

std::optional<PostureEntry> readPostureEntry(const Json& value, const std::string& path,
                                             Problems& problems) {
  if (!value.is_object()) {
    problems.expected(path, "an object", value);
    return std::nullopt;
  }
  EntryReader reader(value, path, problems);
  PostureEntry entry;
  if (auto name = reader.string("name", kRequired)) entry.name = *name;
  if (const Json* posture = reader.object("posture")) {
    PostureJsonOptions options;
    options.requireFormat = false;
    options.pathPrefix = reader.at("posture") + ".";
    auto parsed = postureFromJson(*posture, options);
    if (parsed) {
      entry.posture = std::move(parsed).value();
      fillComputedFields(entry.posture);
      entry.locations = classifyLocations(entry.posture.computed);
    } else {
      problems.addLines(parsed.error().message);
    }
  } else if (reader.find("posture") == nullptr) {
    problems.add(reader.at("posture"), "missing (a posture document)");
  }
  entry.info = readInfo(reader);
  reader.rejectUnknown({"locations"});
  if (entry.name.empty()) return std::nullopt;
  return entry;
}

std::optional<FacialSignalEntry> readFacialSignal(const Json& value, const std::string& path,
                                                  Problems& problems) {
  if (!value.is_object()) {
    problems.expected(path, "an object", value);
    return std::nullopt;
  }
  EntryReader reader(value, path, problems);
  FacialSignalEntry entry;
  if (auto name = reader.string("name", kRequired)) entry.name = *name;
  if (const Json* expression = reader.find("expression");
      expression != nullptr && !expression->is_null()) {
    if (!expression->is_string()) {
      problems.add(reader.at("expression"), "expected a string or null");
    } else if (auto parsed = parseExpression(expression->get<std::string>())) {
      entry.expression = parsed;
    } else {
      problems.add(reader.at("expression"),
                   "\"" + expression->get<std::string>() +
                       "\" is not a basic expression (expected anger, disgust, fear, "
                       "happiness, sadness or surprise)");
    }
  }
  const DofInfo& degreeInfo = dofInfo(Dof::head_facialDegree);
  if (auto degree = reader.number("degree", degreeInfo.min, degreeInfo.max))
    entry.degree = static_cast<float>(*degree);
  if (const Json* features = reader.object("features")) {
    for (auto it = features->begin(); it != features->end(); ++it) {
      const std::string where = reader.at("features") + "." + it.key();
      std::int64_t* target = it.key() == "rEyeID"    ? &entry.rEyeId
                             : it.key() == "lEyeID"  ? &entry.lEyeId
                             : it.key() == "mouthID" ? &entry.mouthId
                                                     : nullptr;
      if (target == nullptr) {
        problems.add(where, "unknown feature (expected rEyeID, lEyeID, mouthID)");
        continue;
      }
      const FieldInfo& info = fieldInfo(*findField("head." + it.key()));
      if (auto id = readJsonInteger(it.value(), where, problems, info.min, info.max)) *target = *id;
    }
  }
  if (const Json* head = reader.object("head")) {
    for (auto it = head->begin(); it != head->end(); ++it) {
      const std::string where = reader.at("head") + "." + it.key();
      const auto dof = findDof("head." + it.key());
      if (!dof || *dof == Dof::head_facialDegree) {
        problems.add(where,
                     "unknown head angle (expected nodA, tiltA, turnA, gazeTurnA, gazeRaiseA)");
        continue;
      }
      if (auto angle = readDofValue(it.value(), *dof, where, problems))
        entry.head.emplace_back(*dof, *angle);
    }
  }
  entry.info = readInfo(reader);
  reader.rejectUnknown();
  if (entry.name.empty()) return std::nullopt;
  return entry;
}

// The members of an entry that are the lexicon's, not its document's.
constexpr std::string_view kGestureMetadata[] = {"note", "source", "approximation"};
constexpr std::string_view kSignMetadata[] = {
    "notations", "keywords", "related", "relatedSigns", "note", "source", "approximation", "id"};

// Splits an entry into the lexicon's metadata (read by `reader`) and the document the kernel reads
// (everything else). With `owned` (the entry itself, from a document the caller gave up), the
// document's values are moved out of the entry instead of copied; the metadata stays.
Json documentPart(const Json& value, Json* owned, std::span<const std::string_view> metadata) {
  auto isMetadata = [&](std::string_view key) {
    return std::find(metadata.begin(), metadata.end(), key) != metadata.end();
  };
  // The keys are unique already; room for all of them up front, because an ordered_json object
  // that grows copies its members (see ValueBuilder).
  Json document = Json::object();
  auto& members = document.get_ref<Json::object_t&>();
  members.reserve(value.size());
  if (owned != nullptr) {
    for (auto it = owned->begin(); it != owned->end(); ++it) {
      if (!isMetadata(it.key())) members.emplace_back(it.key(), std::move(it.value()));
    }
    return document;
  }
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (!isMetadata(it.key())) members.emplace_back(it.key(), it.value());
  }
  return document;
}

std::optional<GestureEntry> readGestureEntry(const Json& value, Json* owned,
                                             const std::string& path, Problems& problems) {
  if (!value.is_object()) {
    problems.expected(path, "a signwright.gesture/1 document", value);
    return std::nullopt;
  }
  EntryReader reader(value, path, problems);
  GestureEntry entry;
  entry.info = readInfo(reader);
  entry.document = documentPart(value, owned, kGestureMetadata);
  if (auto name = gestureDocumentName(entry.document, path, problems.text())) entry.name = *name;
  if (entry.name.empty()) return std::nullopt;
  return entry;
}

std::optional<SignEntry> readSignEntry(const Json& value, Json* owned, const std::string& path,
                                       Problems& problems) {
  if (!value.is_object()) {
    problems.expected(path, "a signwright.sign/1 document", value);
    return std::nullopt;
  }
  EntryReader reader(value, path, problems);
  SignEntry entry;
  entry.document = documentPart(value, owned, kSignMetadata);
  if (auto identity = signDocumentIdentity(entry.document, path, problems.text())) {
    entry.gloss = identity->first;
    entry.language = identity->second;
  }
  reader.find("id");  // the id a lexicon gave the sign: written on output, ignored on input
  entry.notations = readNotations(reader);
  std::set<std::pair<WordRelation, std::string>> seenWords;
  auto readWords = [&](std::string_view key, bool related) {
    const Json* list = reader.array(key);
    if (list == nullptr) return;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const Json& item = (*list)[i];
      auto where = [&] { return reader.itemAt(key, i); };
      SignWord word;
      word.relation = related ? WordRelation::Related : WordRelation::Keyword;
      if (item.is_string() && !related) {
        word.word = item.get<std::string>();
      } else if (item.is_object()) {
        EntryReader wordReader(item, reader, key, i, problems);
        if (auto text = wordReader.string("word", kRequired)) word.word = *text;
        if (auto weight = wordReader.number("weight", 0.0, 1.0, true)) word.weight = *weight;
        if (related) {
          if (auto relation = wordReader.string("relation", kRequired)) {
            auto parsed = parseWordRelation(*relation);
            if (!parsed || *parsed == WordRelation::Keyword) {
              problems.add(wordReader.at("relation"),
                           "\"" + *relation +
                               "\" is not a relation (expected synonym, antonym, "
                               "compound or related)");
            } else {
              word.relation = *parsed;
            }
          }
        }
        wordReader.rejectUnknown();
        if (wordReader.failed()) continue;
      } else {
        problems.add(where(), related ? "expected {\"word\", \"relation\", \"weight\"}"
                                      : "expected a word or {\"word\", \"weight\"}");
        continue;
      }
      if (word.word.empty()) {
        problems.add(where(), "the word must not be empty");
        continue;
      }
      if (!seenWords.emplace(word.relation, foldText(word.word)).second) {
        problems.add(where(), "\"" + word.word + "\" is listed twice as " +
                                  std::string(wordRelationName(word.relation)));
        continue;
      }
      entry.words.push_back(std::move(word));
    }
  };
  readWords("keywords", false);
  readWords("related", true);
  if (const Json* links = reader.array("relatedSigns")) {
    for (std::size_t i = 0; i < links->size(); ++i) {
      const std::string where = reader.at("relatedSigns") + "[" + std::to_string(i) + "]";
      if (!(*links)[i].is_object()) {
        problems.add(where, "expected {\"gloss\", \"relation\"}");
        continue;
      }
      EntryReader linkReader((*links)[i], where, problems);
      SignLink link;
      if (auto gloss = linkReader.string("gloss", kRequired)) link.gloss = *gloss;
      if (auto language = linkReader.string("language", kOptional)) {
        if (!isLanguageCode(*language)) {
          problems.add(linkReader.at("language"),
                       "\"" + *language + "\" is not an ISO 639-3 code (three lower-case letters)");
        }
        link.language = *language;
      } else {
        link.language = entry.language;
      }
      if (auto relation = linkReader.string("relation", kOptional)) {
        if (auto parsed = parseLinkRelation(*relation)) {
          link.relation = *parsed;
        } else {
          problems.add(linkReader.at("relation"),
                       "\"" + *relation +
                           "\" is not a link relation (expected synonym, antonym, compound, "
                           "variant or related)");
        }
      }
      linkReader.rejectUnknown();
      if (!linkReader.failed()) entry.links.push_back(std::move(link));
    }
  }
  entry.info = readInfo(reader);
  if (entry.gloss.empty() || entry.language.empty()) return std::nullopt;
  return entry;
}

std::optional<SignLanguage> readSignLanguage(const Json& value, const std::string& path,
                                             Problems& problems) {
  if (!value.is_object()) {
    problems.add(path, "expected {\"code\", \"name\"}");
    return std::nullopt;
  }
  EntryReader reader(value, path, problems);
  SignLanguage language;
  if (auto code = reader.string("code", kRequired)) {
    if (!isLanguageCode(*code)) {
      problems.add(reader.at("code"),
                   "\"" + *code + "\" is not an ISO 639-3 code (three lower-case letters)");
    }
    language.code = *code;
  }
  if (auto name = reader.string("name", kOptional, false)) language.name = *name;
  reader.rejectUnknown();
  if (reader.failed()) return std::nullopt;
  return language;
}

// The top-level lists, in the order their problems are reported.
constexpr std::string_view kLists[] = {"signLanguages", "handConfigurations", "postures",
                                       "facialSignals", "gestures",           "signs"};

std::optional<std::size_t> listIndex(std::string_view key) {
  for (std::size_t list = 0; list < std::size(kLists); ++list) {
    if (kLists[list] == key) return list;
  }
  return std::nullopt;
}

// Calls `use(entries, origins)` with list `list` of `content` and the origins of its entries.
template <typename Use>
void withList(std::size_t list, LexiconContent& content, Use use) {
  auto& origins = content.origins;
  switch (list) {
    case 0:
      return use(content.signLanguages, origins.signLanguages);
    case 1:
      return use(content.handConfigurations, origins.handConfigurations);
    case 2:
      return use(content.postures, origins.postures);
    case 3:
      return use(content.facialSignals, origins.facialSignals);
    case 4:
      return use(content.gestures, origins.gestures);
    default:
      return use(content.signs, origins.signs);
  }
}

// Reads entry `index` of the top-level list `list` into `content`. `owned` is the entry itself when
// it may be taken apart: the sign and gesture documents are then moved out of it, not copied.
void readEntry(std::size_t list, const Json& value, Json* owned, std::size_t index,
               Problems& problems, LexiconContent& content) {
  const std::string path = std::string(kLists[list]) + "[" + std::to_string(index) + "]";
  withList(list, content, [&](auto& entries, std::vector<std::size_t>& origins) {
    using Entry = typename std::decay_t<decltype(entries)>::value_type;
    std::optional<Entry> entry;
    if constexpr (std::is_same_v<Entry, SignLanguage>) {
      entry = readSignLanguage(value, path, problems);
    } else if constexpr (std::is_same_v<Entry, HandConfigurationEntry>) {
      entry = readHandConfiguration(value, path, problems);
    } else if constexpr (std::is_same_v<Entry, PostureEntry>) {
      entry = readPostureEntry(value, path, problems);
    } else if constexpr (std::is_same_v<Entry, FacialSignalEntry>) {
      entry = readFacialSignal(value, path, problems);
    } else if constexpr (std::is_same_v<Entry, GestureEntry>) {
      entry = readGestureEntry(value, owned, path, problems);
    } else {
      entry = readSignEntry(value, owned, path, problems);
    }
    if (!entry) return;
    entries.push_back(std::move(*entry));
    origins.push_back(index);
  });
}

// The document's own fields: format, description and source (the lists aside), and no others.
void checkDocumentFields(const Json& document, Problems& problems) {
  const auto format = document.find("format");
  if (format == document.end()) {
    problems.add("format", "missing (expected \"" + std::string(kLexiconFormat) + "\")");
  } else if (!format->is_string() || format->get<std::string>() != kLexiconFormat) {
    problems.add("format", format->dump() + " is not supported (expected \"" +
                               std::string(kLexiconFormat) + "\")");
  }
  for (auto it = document.begin(); it != document.end(); ++it) {
    const std::string& key = it.key();
    const bool field = key == "format" || key == "description" || key == "source";
    if (!field && !listIndex(key)) problems.add(key, "unknown field");
    if ((key == "description" || key == "source") && !it->is_string()) {
      problems.add(key, "expected a string");
    }
  }
}

// Reads a signwright.lexicon/1 document; `Document` is const Json, or Json when the entries may be
// taken apart.
template <typename Document>
LexiconContent readContent(Document& document, std::string& sink) {
  Problems problems(sink);
  LexiconContent content;
  if (!document.is_object()) {
    problems.expected("(document)", "a JSON object", document);
    return content;
  }
  checkDocumentFields(document, problems);
  for (std::size_t list = 0; list < std::size(kLists); ++list) {
    const auto it = document.find(std::string(kLists[list]));
    if (it == document.end()) continue;
    if (!it->is_array()) {
      problems.expected(std::string(kLists[list]), "an array", *it);
      continue;
    }
    withList(list, content, [n = it->size()](auto& entries, std::vector<std::size_t>& origins) {
      entries.reserve(n);
      origins.reserve(n);
    });
    for (std::size_t i = 0; i < it->size(); ++i) {
      auto& value = (*it)[i];
      Json* owned = nullptr;
      if constexpr (!std::is_const_v<Document>) owned = &value;
      readEntry(list, value, owned, i, problems, content);
    }
  }
  return content;
}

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
    Problems problems(sink);
    if (!rootType_.empty()) {
      problems.add("(document)", Problems::expectedMessage("a JSON object", rootType_));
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
      Problems problems(listProblems_[*list_]);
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
      Problems(listProblems_[*list_]).expected(kLists[*list_], "an array", value);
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

}  // namespace

void LexiconContent::append(LexiconContent&& other) {
  auto move = [](auto& into, auto& from) {
    into.insert(into.end(), std::make_move_iterator(from.begin()),
                std::make_move_iterator(from.end()));
  };
  move(signLanguages, other.signLanguages);
  move(handConfigurations, other.handConfigurations);
  move(postures, other.postures);
  move(facialSignals, other.facialSignals);
  move(gestures, other.gestures);
  move(signs, other.signs);
  move(origins.signLanguages, other.origins.signLanguages);
  move(origins.handConfigurations, other.origins.handConfigurations);
  move(origins.postures, other.origins.postures);
  move(origins.facialSignals, other.origins.facialSignals);
  move(origins.gestures, other.origins.gestures);
  move(origins.signs, other.origins.signs);
}

LexiconContent readLexiconDocument(const Json& document, std::string& problems) {
  return readContent(document, problems);
}

LexiconContent readLexiconDocument(Json&& document, std::string& problems) {
  Json owned = std::move(document);
  return readContent(owned, problems);
}

namespace {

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
    return Error{"(document): not valid JSON: " + reader.error()};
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

Json handAnglesToJson(const HandConfiguration& angles) {
  Posture posture = Posture::neutral();
  applyHandConfiguration(posture, Side::Right, angles);
  PostureWriteOptions options;
  options.includeFormat = false;
  options.includeComputed = false;
  options.onlyNonDefault = true;
  Json document = postureToJson(posture, options);
  Json hand = Json::object();
  if (document.contains("rHand")) {
    for (auto it = document["rHand"].begin(); it != document["rHand"].end(); ++it) {
      if (it.value().is_object()) hand[it.key()] = it.value();
    }
  }
  return hand;
}

Json handConfigurationToJson(const HandConfigurationEntry& entry) {
  Json object{{"name", entry.name}, {"hand", handAnglesToJson(entry.angles)}};
  if (entry.contacts != 0) object["contacts"] = thumbContactsToJson(entry.contacts);
  if (!entry.notations.empty()) object["notations"] = notationsToJson(entry.notations);
  if (!entry.icon.empty()) object["icon"] = base64Encode(entry.icon);
  writeInfo(object, entry.info);
  return object;
}

Json postureEntryToJson(const PostureEntry& entry) {
  PostureWriteOptions options;
  // With its format, an entry's posture taken out of an export is a posture document that every
  // command reading postures accepts.
  options.includeFormat = true;
  options.includeComputed = false;
  options.onlyNonDefault = true;
  Posture posture = entry.posture;
  posture[Field::ID] = 0;  // the id is the lexicon's own, not part of the entry
  Json object{{"name", entry.name}, {"posture", postureToJson(posture, options)}};
  // Computed, for reviewers: written on output, ignored on input.
  object["locations"] = Json{{"rHand", handLocationText(entry.locations.side(Side::Right).hand)},
                             {"rElbow", className(entry.locations.side(Side::Right).elbowHeight)},
                             {"lHand", handLocationText(entry.locations.side(Side::Left).hand)},
                             {"lElbow", className(entry.locations.side(Side::Left).elbowHeight)}};
  writeInfo(object, entry.info);
  return object;
}

Json facialSignalToJson(const FacialSignalEntry& entry) {
  Json object{{"name", entry.name}};
  object["expression"] = entry.expression ? Json(expressionName(*entry.expression)) : Json(nullptr);
  object["degree"] = shortestDouble(entry.degree);
  Json features = Json::object();
  if (entry.rEyeId != 0) features["rEyeID"] = entry.rEyeId;
  if (entry.lEyeId != 0) features["lEyeID"] = entry.lEyeId;
  if (entry.mouthId != 0) features["mouthID"] = entry.mouthId;
  if (!features.empty()) object["features"] = features;
  if (!entry.head.empty()) {
    Json head = Json::object();
    for (const auto& [dof, value] : entry.head) {
      const std::string path(dofInfo(dof).path);
      head[path.substr(std::string_view("head.").size())] = shortestDouble(value);
    }
    object["head"] = head;
  }
  writeInfo(object, entry.info);
  return object;
}

Json gestureEntryToJson(const GestureEntry& entry) {
  Json object = entry.document;
  writeInfo(object, entry.info);
  return object;
}

Json signEntryToJson(const SignEntry& entry) {
  Json object = entry.document;
  if (!entry.notations.empty()) object["notations"] = notationsToJson(entry.notations);
  Json keywords = Json::array();
  Json related = Json::array();
  for (const SignWord& word : entry.words) {
    if (word.relation == WordRelation::Keyword) {
      if (word.weight == 1.0) {
        keywords.push_back(word.word);
      } else {
        keywords.push_back(Json{{"word", word.word}, {"weight", word.weight}});
      }
    } else {
      related.push_back(Json{{"word", word.word},
                             {"relation", wordRelationName(word.relation)},
                             {"weight", word.weight}});
    }
  }
  if (!keywords.empty()) object["keywords"] = keywords;
  if (!related.empty()) object["related"] = related;
  if (!entry.links.empty()) {
    Json links = Json::array();
    for (const SignLink& link : entry.links) {
      Json item{{"gloss", link.gloss}};
      if (link.language != entry.language) item["language"] = link.language;
      item["relation"] = linkRelationName(link.relation);
      links.push_back(item);
    }
    object["relatedSigns"] = links;
  }
  writeInfo(object, entry.info);
  return object;
}

Json writeLexiconDocument(const LexiconContent& content) {
  Json document{{"format", kLexiconFormat}};
  auto list = [&document](std::string_view key, const auto& entries, auto write) {
    if (entries.empty()) return;
    Json array = Json::array();
    for (const auto& entry : entries) array.push_back(write(entry));
    document[std::string(key)] = std::move(array);
  };
  list("signLanguages", content.signLanguages, [](const SignLanguage& l) {
    return Json{{"code", l.code}, {"name", l.name}};
  });
  list("handConfigurations", content.handConfigurations, handConfigurationToJson);
  list("postures", content.postures, postureEntryToJson);
  list("facialSignals", content.facialSignals, facialSignalToJson);
  list("gestures", content.gestures, gestureEntryToJson);
  list("signs", content.signs, signEntryToJson);
  return document;
}

}  // namespace signwright::lexicon
