#include "character_pool.hpp"

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "signwright/kernel/json_reader.hpp"

namespace signwright::avatar {
namespace {

constexpr std::string_view kFormat = "signwright.avatar-characters/1";

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

struct Reader {
  JsonProblems problems;
  // Member `key` of `object` at `path`, reporting it missing ("a number is required" and the like
  // name what it should have been).
  const nlohmann::json* member(const nlohmann::json& object, const std::string& key,
                               const std::string& path, std::string_view what) {
    const auto it = object.is_object() ? object.find(key) : object.end();
    if (!object.is_object() || it == object.end()) {
      problems.add(jsonMemberPath(path, key), std::string(what) + " is required");
      return nullptr;
    }
    return &*it;
  }
  float number(const nlohmann::json& object, const std::string& key, const std::string& path,
               float minimum, float maximum) {
    const nlohmann::json* value = member(object, key, path, "a number");
    if (value == nullptr) return minimum;
    const auto number =
        readJsonNumber(*value, jsonMemberPath(path, key), problems, minimum, maximum);
    return number ? static_cast<float>(*number) : minimum;
  }
  std::string text(const nlohmann::json& object, const std::string& key, const std::string& path) {
    const nlohmann::json* value = member(object, key, path, "a non-empty string");
    if (value == nullptr) return {};
    if (!value->is_string() || value->get<std::string>().empty()) {
      problems.expected(jsonMemberPath(path, key), "a non-empty string", *value);
      return {};
    }
    return value->get<std::string>();
  }
  glm::vec3 colour(const nlohmann::json& object, const std::string& key, const std::string& path) {
    const std::string hex = text(object, key, path);
    if (hex.empty()) return glm::vec3(0.5f);
    bool ok = false;
    const glm::vec3 c = srgbHexToLinear(hex, ok);
    if (!ok) problems.add(jsonMemberPath(path, key), "'" + hex + "' is not a colour #rrggbb");
    return c;
  }
};

BodyShape readBody(Reader& r, const nlohmann::json& body, const std::string& path) {
  BodyShape s;
  s.chestHalfWidth = r.number(body, "chestHalfWidth", path, 0.08f, 0.25f);
  s.chestHalfDepth = r.number(body, "chestHalfDepth", path, 0.06f, 0.18f);
  s.waistHalfWidth = r.number(body, "waistHalfWidth", path, 0.08f, 0.25f);
  s.hipHalfWidth = r.number(body, "hipHalfWidth", path, 0.10f, 0.28f);
  s.breastRadius = r.number(body, "breastRadius", path, 0.0f, 0.09f);
  s.shoulderRadius = r.number(body, "shoulderRadius", path, 0.03f, 0.08f);
  s.upperArmRadius = r.number(body, "upperArmRadius", path, 0.03f, 0.07f);
  s.forearmRadius = r.number(body, "forearmRadius", path, 0.028f, 0.06f);
  s.neckRadius = r.number(body, "neckRadius", path, 0.035f, 0.07f);
  s.jawHalfWidth = r.number(body, "jawHalfWidth", path, 0.035f, 0.065f);
  s.browRidge = r.number(body, "browRidge", path, 0.004f, 0.016f);
  s.lipFullness = r.number(body, "lipFullness", path, 0.6f, 1.5f);
  s.fingerRadiusScale = r.number(body, "fingerRadiusScale", path, 0.75f, 1.2f);
  s.palmThicknessScale = r.number(body, "palmThicknessScale", path, 0.75f, 1.2f);
  const std::string hair = r.text(body, "hair", path);
  if (hair == "short") {
    s.hair = HairStyle::Short;
  } else if (hair == "bob") {
    s.hair = HairStyle::Bob;
  } else if (!hair.empty()) {
    r.problems.add(path + ".hair", "'" + hair + "' is not one of 'short', 'bob'");
  }
  return s;
}

}  // namespace

glm::vec3 srgbHexToLinear(std::string_view hex, bool& ok) {
  ok = false;
  if (hex.size() != 7 || hex[0] != '#') return glm::vec3(0.5f);
  glm::vec3 c;
  for (int i = 0; i < 3; ++i) {
    const int hi = hexDigit(hex[static_cast<std::size_t>(1 + 2 * i)]);
    const int lo = hexDigit(hex[static_cast<std::size_t>(2 + 2 * i)]);
    if (hi < 0 || lo < 0) return glm::vec3(0.5f);
    c[i] = srgbToLinear(static_cast<float>(hi * 16 + lo) / 255.0f);
  }
  ok = true;
  return c;
}

Result<std::vector<Character>> parseCharacterPool(std::string_view text) {
  const nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
  if (document.is_discarded() || !document.is_object()) {
    return Error{"characters: not a JSON object"};
  }
  if (!document.contains("format") || document["format"] != kFormat) {
    return Error{"characters.format: expected '" + std::string(kFormat) + "'"};
  }
  Reader r;
  std::map<std::string, glm::vec3> tones;
  if (!document.contains("skinTones") || !document["skinTones"].is_array()) {
    r.problems.add("skinTones", "an array is required");
  } else {
    for (std::size_t i = 0; i < document["skinTones"].size(); ++i) {
      const auto& tone = document["skinTones"][i];
      const std::string path = "skinTones[" + std::to_string(i) + "]";
      const std::string id = r.text(tone, "id", path);
      tones[id] = r.colour(tone, "srgb", path);
    }
  }
  std::map<std::string, BodyShape> bodies;
  if (!document.contains("bodies") || !document["bodies"].is_object()) {
    r.problems.add("bodies", "an object is required");
  } else {
    for (const auto& [name, body] : document["bodies"].items()) {
      bodies[name] = readBody(r, body, "bodies." + name);
    }
  }
  std::vector<Character> characters;
  if (!document.contains("characters") || !document["characters"].is_array() ||
      document["characters"].empty()) {
    r.problems.add("characters", "a non-empty array is required");
  } else {
    for (std::size_t i = 0; i < document["characters"].size(); ++i) {
      const auto& entry = document["characters"][i];
      const std::string path = "characters[" + std::to_string(i) + "]";
      Character c;
      c.id = r.text(entry, "id", path);
      c.name = r.text(entry, "name", path);
      c.body = r.text(entry, "body", path);
      c.skinTone = r.text(entry, "skinTone", path);
      if (auto body = bodies.find(c.body); body != bodies.end()) {
        c.shape = body->second;
      } else if (!c.body.empty()) {
        r.problems.add(path + ".body", "'" + c.body + "' is not one of the bodies");
      }
      if (auto tone = tones.find(c.skinTone); tone != tones.end()) {
        c.palette.skin = tone->second;
      } else if (!c.skinTone.empty()) {
        r.problems.add(path + ".skinTone", "'" + c.skinTone + "' is not one of the skin tones");
      }
      c.palette.hair = r.colour(entry, "hair", path);
      c.palette.eyes = r.colour(entry, "eyes", path);
      c.palette.shirt = r.colour(entry, "shirt", path);
      c.palette.trousers = r.colour(entry, "trousers", path);
      c.palette.shoes = r.colour(entry, "shoes", path);
      c.description = "A generated " + c.body + " signer with " + c.skinTone +
                      " skin (the same skeleton and proportions as the canonical body)";
      for (const Character& other : characters) {
        if (other.id == c.id) r.problems.add(path + ".id", "'" + c.id + "' is used twice");
      }
      characters.push_back(std::move(c));
    }
  }
  if (!r.problems.empty()) return Error{r.problems.text()};
  return characters;
}

}  // namespace signwright::avatar
