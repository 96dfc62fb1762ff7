// Reading a lexicon document that is a JSON value: each entry of its lists, and the document's own
// fields (interchange_stream.cpp reads a document's text with the same entry readers).
#include <algorithm>
#include <optional>
#include <set>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "base64.hpp"
#include "document_checks.hpp"
#include "interchange_internal.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/json_reader.hpp"
#include "signwright/kernel/posture_json.hpp"
#include "signwright/lexicon/interchange.hpp"

namespace signwright::lexicon {

using Json = nlohmann::ordered_json;

namespace {

constexpr std::uint8_t kPngMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

constexpr auto kRequired = JsonObjectReader::Required;
constexpr auto kOptional = JsonObjectReader::Optional;

// note, source, approximation: the metadata every entry carries.
EntryInfo readInfo(JsonObjectReader& reader) {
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

std::vector<Notation> readNotations(JsonObjectReader& reader) {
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

std::optional<HandConfigurationEntry> readHandConfiguration(const Json& value,
                                                            const std::string& path,
                                                            JsonProblems& problems) {
  if (!value.is_object()) {
    problems.expected(path, "an object", value);
    return std::nullopt;
  }
  JsonObjectReader reader(value, path, problems);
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
                                             JsonProblems& problems) {
  if (!value.is_object()) {
    problems.expected(path, "an object", value);
    return std::nullopt;
  }
  JsonObjectReader reader(value, path, problems);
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
                                                  JsonProblems& problems) {
  if (!value.is_object()) {
    problems.expected(path, "an object", value);
    return std::nullopt;
  }
  JsonObjectReader reader(value, path, problems);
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

// The members of a gesture entry that are the lexicon's, not its document's.
constexpr std::string_view kGestureMetadata[] = {"note", "source", "approximation"};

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
                                             const std::string& path, JsonProblems& problems) {
  if (!value.is_object()) {
    problems.expected(path, "a signwright.gesture/1 document", value);
    return std::nullopt;
  }
  JsonObjectReader reader(value, path, problems);
  GestureEntry entry;
  entry.info = readInfo(reader);
  entry.document = documentPart(value, owned, kGestureMetadata);
  if (auto name = gestureDocumentName(entry.document, path, problems.text())) entry.name = *name;
  if (entry.name.empty()) return std::nullopt;
  return entry;
}

std::optional<SignEntry> readSignEntry(const Json& value, Json* owned, const std::string& path,
                                       JsonProblems& problems) {
  if (!value.is_object()) {
    problems.expected(path, "a signwright.sign/1 document", value);
    return std::nullopt;
  }
  JsonObjectReader reader(value, path, problems);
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
        JsonObjectReader wordReader(item, reader, key, i, problems);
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
      JsonObjectReader linkReader((*links)[i], where, problems);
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
                                             JsonProblems& problems) {
  if (!value.is_object()) {
    problems.add(path, "expected {\"code\", \"name\"}");
    return std::nullopt;
  }
  JsonObjectReader reader(value, path, problems);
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

}  // namespace

std::optional<std::size_t> listIndex(std::string_view key) {
  for (std::size_t list = 0; list < std::size(kLists); ++list) {
    if (kLists[list] == key) return list;
  }
  return std::nullopt;
}

void readEntry(std::size_t list, const Json& value, Json* owned, std::size_t index,
               JsonProblems& problems, LexiconContent& content) {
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

void checkDocumentFields(const Json& document, JsonProblems& problems) {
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

namespace {

// Reads a signwright.lexicon/1 document; `Document` is const Json, or Json when the entries may be
// taken apart.
template <typename Document>
LexiconContent readContent(Document& document, std::string& sink) {
  JsonProblems problems(sink);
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

}  // namespace signwright::lexicon
