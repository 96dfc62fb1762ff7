#include "signwright/kernel/posture_json.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "signwright/kernel/constraint_groups.hpp"
#include "signwright/kernel/json_reader.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/posture_reference.hpp"

namespace signwright {

namespace {

using Json = nlohmann::ordered_json;

// What a JSON path of the posture document holds.
struct Node {
  enum class Kind : std::uint8_t {
    Object = 1,
    Scalar,
    Vector,
    Field,
    Computed
  } kind = Kind::Object;
  Dof dof = Dof::center_x;      // Scalar
  std::array<Dof, 3> vector{};  // Vector (center, orientation)
  Field field = Field::ID;      // Field
};

const std::map<std::string, Node, std::less<>>& documentNodes() {
  static const auto nodes = [] {
    std::map<std::string, Node, std::less<>> map;
    auto addParents = [&map](const std::string& path) {
      for (auto dot = path.find('.'); dot != std::string::npos; dot = path.find('.', dot + 1)) {
        map.try_emplace(path.substr(0, dot), Node{});
      }
    };
    for (std::size_t i = 0; i < kDofCount; ++i) {
      const DofInfo& info = dofTable()[i];
      const std::string path(info.path);
      addParents(path);
      Node& node = map[path];
      if (info.component < 0) {
        node.kind = Node::Kind::Scalar;
        node.dof = static_cast<Dof>(i);
      } else {
        node.kind = Node::Kind::Vector;
        node.vector[static_cast<std::size_t>(info.component)] = static_cast<Dof>(i);
      }
    }
    for (std::size_t i = 0; i < kFieldCount; ++i) {
      const std::string path(fieldTable()[i].path);
      addParents(path);
      map[path] = Node{Node::Kind::Field, Dof::center_x, {}, static_cast<Field>(i)};
    }
    for (const char* computed :
         {"rForearm.elbowCenter", "lForearm.elbowCenter", "rHand.palmCenter", "lHand.palmCenter",
          "rHand.palmOrientation", "lHand.palmOrientation", "rHand.palmDirection",
          "lHand.palmDirection", "joints"}) {
      map[computed] = Node{Node::Kind::Computed};
    }
    return map;
  }();
  return nodes;
}

class Reader {
 public:
  Reader(const PostureJsonOptions& options, Posture& posture)
      : options_(options), posture_(posture), problems_(text_, options.pathPrefix) {}

  void problem(const std::string& path, std::string_view why) { problems_.add(path, why); }
  template <typename Value>
  void expected(const std::string& path, std::string_view what, const Value& value) {
    problems_.expected(path, what, value);
  }
  const std::string& problems() const { return text_; }

  void readDof(const std::string& path, const Json& value, Dof dof) {
    // constraintsOff is read first: with static limits off, an angle may leave its range.
    const bool limitsOff =
        (posture_.constraintsOff & constraintBit(ConstraintGroup::StaticLimits)) != 0;
    if (auto number = readDofValue(value, dof, path, problems_, limitsOff))
      posture_.dofs[index(dof)] = *number;
  }

  void readObject(const std::string& prefix, const Json& object) {
    const auto& nodes = documentNodes();
    for (auto it = object.begin(); it != object.end(); ++it) {
      const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
      if (prefix.empty() &&
          (it.key() == "format" || it.key() == "constraintsOff" || it.key() == "contacts")) {
        continue;
      }
      const auto found = nodes.find(path);
      if (found == nodes.end()) {
        problem(path, "unknown field");
        continue;
      }
      const Node& node = found->second;
      const Json& value = it.value();
      switch (node.kind) {
        case Node::Kind::Object:
          if (!value.is_object()) {
            expected(path, "an object", value);
          } else {
            readObject(path, value);
          }
          break;
        case Node::Kind::Scalar:
          readDof(path, value, node.dof);
          break;
        case Node::Kind::Vector:
          if (!value.is_array() || value.size() != 3) {
            problem(path, JsonProblems::expectedMessage(
                              "an array of 3 numbers",
                              value.is_array() ? "an array of " + std::to_string(value.size())
                                               : std::string(jsonTypeName(value))));
          } else {
            for (std::size_t k = 0; k < 3; ++k)
              readDof(path + "[" + std::to_string(k) + "]", value[k], node.vector[k]);
          }
          break;
        case Node::Kind::Field: {
          const FieldInfo& info = fieldInfo(node.field);
          if (const auto number = readJsonInteger(value, path, problems_, info.min, info.max)) {
            posture_.fields[index(node.field)] = *number;
          }
          break;
        }
        case Node::Kind::Computed:
          break;  // written on output, ignored on input
      }
    }
  }

  void readConstraintsOff(const Json& document) {
    const auto it = document.find("constraintsOff");
    if (it == document.end()) return;
    if (!it->is_array()) {
      expected("constraintsOff", "an array of constraint group names", *it);
      return;
    }
    for (std::size_t k = 0; k < it->size(); ++k) {
      const Json& name = (*it)[k];
      const std::string path = "constraintsOff[" + std::to_string(k) + "]";
      if (!name.is_string()) {
        expected(path, "a constraint group name", name);
        continue;
      }
      const auto group = findConstraintGroup(name.get<std::string>());
      if (!group) {
        std::string known;
        for (ConstraintGroup g : allConstraintGroups())
          known += (known.empty() ? "" : ", ") + std::string(constraintGroupName(g));
        problem(path, "unknown constraint group \"" + name.get<std::string>() +
                          "\" (known: " + known + ")");
        continue;
      }
      posture_.constraintsOff |= constraintBit(*group);
    }
  }

  void readContacts(const Json& document) {
    const auto it = document.find("contacts");
    if (it == document.end()) return;
    if (!it->is_object()) {
      expected("contacts", "an object of hands (rHand, lHand)", *it);
      return;
    }
    for (auto hand = it->begin(); hand != it->end(); ++hand) {
      const std::string path = "contacts." + hand.key();
      if (hand.key() != "rHand" && hand.key() != "lHand") {
        problems_.add(path, "unknown hand (expected rHand or lHand)");
        continue;
      }
      const Side side = hand.key() == "rHand" ? Side::Right : Side::Left;
      posture_.thumbContacts[sideIndex(side)] =
          readThumbContacts(hand.value(), options_.pathPrefix + path, text_);
    }
  }

 private:
  const PostureJsonOptions& options_;
  Posture& posture_;
  std::string text_;
  JsonProblems problems_;
};

}  // namespace

Result<Posture> postureFromJson(const Json& document, const PostureJsonOptions& options) {
  Posture posture = Posture::neutral();
  Reader reader(options, posture);
  if (!document.is_object()) {
    reader.expected("(document)", "a posture object", document);
    return Error{reader.problems()};
  }
  const auto format = document.find("format");
  if (format == document.end()) {
    if (options.requireFormat)
      reader.problem("format", "missing (expected \"" + std::string(kPostureFormat) + "\")");
  } else if (!format->is_string() || format->get<std::string>() != kPostureFormat) {
    reader.problem("format", format->dump() + " is not supported (expected \"" +
                                 std::string(kPostureFormat) + "\")");
  }
  // constraintsOff first: it decides which ranges the angles are checked against.
  reader.readConstraintsOff(document);
  reader.readContacts(document);
  reader.readObject("", document);
  if (!reader.problems().empty()) return Error{reader.problems()};
  return posture;
}

Result<Posture> parsePosture(std::string_view text, const PostureJsonOptions& options) {
  Json document;
  try {
    document = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& error) {
    return Error{options.pathPrefix + "(document): not valid JSON: " + error.what()};
  }
  return postureFromJson(document, options);
}

Json postureToJson(const Posture& posture, const PostureWriteOptions& options) {
  Json document = Json::object();
  if (options.includeFormat) document["format"] = kPostureFormat;
  auto slot = [&document](std::string_view path) -> Json& {
    Json* node = &document;
    std::size_t start = 0;
    while (true) {
      const auto dot = path.find('.', start);
      const std::string key(
          path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
      node = &(*node)[key];
      if (dot == std::string_view::npos) return *node;
      start = dot + 1;
    }
  };
  for (std::size_t i = 0; i < kFieldCount; ++i) {
    const FieldInfo& info = fieldTable()[i];
    if (info.path.find('.') != std::string_view::npos)
      continue;  // nested fields go with their object
    if (options.onlyNonDefault && posture.fields[i] == info.defaultValue) continue;
    slot(info.path) = posture.fields[i];
  }
  for (std::size_t i = 0; i < kDofCount; ++i) {
    const DofInfo& info = dofTable()[i];
    const float value = posture.dofs[i];
    if (info.component >= 0) {
      // Vectors are written whole, so that a reader sees all three components together.
      if (options.onlyNonDefault && info.component == 0) {
        bool allDefault = true;
        for (std::size_t k = 0; k < 3; ++k)
          allDefault &= posture.dofs[i + k] == dofTable()[i + k].defaultValue;
        if (allDefault) {
          i += 2;
          continue;
        }
      }
      slot(info.path)[static_cast<std::size_t>(info.component)] = shortestDouble(value);
      continue;
    }
    if (options.onlyNonDefault && value == info.defaultValue) continue;
    slot(info.path) = shortestDouble(value);
  }
  for (std::size_t i = 0; i < kFieldCount; ++i) {
    const FieldInfo& info = fieldTable()[i];
    if (info.path.find('.') == std::string_view::npos) continue;
    if (options.onlyNonDefault && posture.fields[i] == info.defaultValue) continue;
    slot(info.path) = posture.fields[i];
  }
  if (posture.constraintsOff != 0) {
    Json groups = Json::array();
    for (ConstraintGroup group : allConstraintGroups()) {
      if (posture.constraintsOff & constraintBit(group))
        groups.push_back(constraintGroupName(group));
    }
    document["constraintsOff"] = std::move(groups);
  }
  if (posture.thumbContacts != std::array<ThumbContacts, 2>{}) {
    Json contacts = Json::object();
    for (Side side : {Side::Right, Side::Left}) {
      const ThumbContacts bits = posture.thumbContacts[sideIndex(side)];
      if (bits != 0) contacts[std::string(sidePrefix(side)) + "Hand"] = thumbContactsToJson(bits);
    }
    document["contacts"] = std::move(contacts);
  }
  if (options.includeComputed && posture.computed.valid) {
    auto vec = [](glm::vec3 v) {
      return Json::array({shortestDouble(v.x), shortestDouble(v.y), shortestDouble(v.z)});
    };
    for (Side side : {Side::Right, Side::Left}) {
      const std::string p(sidePrefix(side));
      const std::size_t s = sideIndex(side);
      document[p + "Forearm"]["elbowCenter"] = vec(posture.computed.elbowCenter[s]);
      Json& hand = document[p + "Hand"];
      hand["palmCenter"] = vec(posture.computed.palmCenter[s]);
      hand["palmOrientation"] = vec(posture.computed.palmOrientation[s]);
      hand["palmDirection"] = vec(posture.computed.palmDirection[s]);
    }
  }
  return document;
}

ThumbContacts readThumbContacts(const Json& list, const std::string& path, std::string& problems) {
  JsonProblems found(problems);
  if (!list.is_array()) {
    found.expected(path, "a list of contacts", list);
    return 0;
  }
  ThumbContacts contacts = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const Json& entry = list[k];
    const std::string at = jsonItemPath(path, k);
    if (!entry.is_object()) {
      found.expected(at, "a contact object", entry);
      continue;
    }
    bool ok = true;
    for (auto it = entry.begin(); it != entry.end(); ++it) {
      if (it.key() != "thumb" && it.key() != "finger" && it.key() != "at") {
        found.add(at + "." + it.key(), "unknown field (thumb, finger, at)");
        ok = false;
      }
    }
    for (const char* part : {"thumb", "at"}) {
      const auto it = entry.find(part);
      if (it != entry.end() && !(it->is_string() && it->get<std::string>() == "tip")) {
        found.add(at + "." + part, it->dump() + " is not a part that can touch (only \"tip\")");
        ok = false;
      }
    }
    const auto finger = entry.find("finger");
    std::optional<Digit> digit;
    if (finger == entry.end()) {
      found.add(at + ".finger", "missing (index, middle, ring or pinky)");
      continue;
    }
    for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
      if (finger->is_string() && finger->get<std::string>() == digitName(d)) digit = d;
    }
    if (!digit) {
      found.add(at + ".finger", finger->dump() + " is not index, middle, ring or pinky");
      continue;
    }
    if ((contacts & thumbContactBit(*digit)) != 0) {
      found.add(at + ".finger", "the thumb already touches the " + std::string(digitName(*digit)) +
                                    " (each finger once)");
      continue;
    }
    if (ok) contacts |= thumbContactBit(*digit);
  }
  return contacts;
}

Json thumbContactsToJson(ThumbContacts contacts) {
  Json list = Json::array();
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    if ((contacts & thumbContactBit(d)) == 0) continue;
    Json entry = Json::object();
    entry["thumb"] = "tip";
    entry["finger"] = digitName(d);
    entry["at"] = "tip";
    list.push_back(std::move(entry));
  }
  return list;
}

}  // namespace signwright
