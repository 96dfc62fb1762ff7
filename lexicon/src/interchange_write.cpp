// Writing lexicon content as a signwright.lexicon/1 document.
#include "base64.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/posture_json.hpp"
#include "signwright/lexicon/interchange.hpp"

namespace signwright::lexicon {

using Json = nlohmann::ordered_json;

namespace {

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

}  // namespace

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
