#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>

#include "signwright/notation/hamnosys/motion.hpp"
#include "signwright/notation/hamnosys/sigml.hpp"

namespace signwright::hamnosys {
namespace {

// The phonological description this file reads into and writes from (the bridge).
using namespace notation;

struct LocationSymbol {
  const char* name;
  BodyLocation location;
  bool canonical;  // the symbol a transcription writes for the location
};
constexpr std::array<LocationSymbol, 22> kLocationSymbols{{
    {"hamneutralspace", BodyLocation::Neutral, true},
    {"hamheadtop", BodyLocation::HeadTop, true},
    {"hamhead", BodyLocation::Forehead, false},
    {"hamforehead", BodyLocation::Forehead, true},
    {"hameyebrows", BodyLocation::Forehead, false},
    {"hameyes", BodyLocation::Eyes, true},
    {"hamnose", BodyLocation::Nose, true},
    {"hamnostrils", BodyLocation::Nose, false},
    {"hamear", BodyLocation::Ear, true},
    {"hamearlobe", BodyLocation::Ear, false},
    {"hamcheek", BodyLocation::Cheek, true},
    {"hamlips", BodyLocation::Mouth, true},
    {"hamtongue", BodyLocation::Mouth, false},
    {"hamteeth", BodyLocation::Mouth, false},
    {"hamchin", BodyLocation::Chin, true},
    {"hamunderchin", BodyLocation::Chin, false},
    {"hamneck", BodyLocation::Neck, true},
    {"hamshouldertop", BodyLocation::Shoulder, true},
    {"hamshoulders", BodyLocation::Shoulder, false},
    {"hamchest", BodyLocation::Chest, true},
    {"hamstomach", BodyLocation::Stomach, true},
    {"hambelowstomach", BodyLocation::BelowStomach, true},
}};

char32_t codeOf(const char* name) {
  const SymbolInfo* info = symbolByName(name);
  return info ? info->code : 0;
}

// The direction letters at the end of a symbol name ("hamextfingeruo" -> "uo").
std::string_view directionSuffix(char32_t code, std::string_view prefix) {
  const SymbolInfo* info = symbolByCode(code);
  if (!info || info->name.substr(0, prefix.size()) != prefix) return {};
  return info->name.substr(prefix.size());
}

// The palm's direction for a palm symbol given the finger direction.
glm::vec3 palmVector(std::string_view letters, glm::vec3 finger) {
  glm::vec3 nominal = notation::directionVector(letters).value_or(glm::vec3(0, -1, 0));
  if (std::abs(glm::dot(nominal, finger)) > 0.9f) {
    nominal = glm::normalize(glm::vec3(nominal.x, 0.0f, nominal.y));  // up -> out, down -> in
    if (std::abs(glm::dot(nominal, finger)) > 0.9f) nominal = glm::vec3(1, 0, 0);
  }
  const glm::vec3 p = nominal - finger * glm::dot(nominal, finger);
  return glm::length(p) < 1e-3f ? glm::vec3(1, 0, 0) : glm::normalize(p);
}

constexpr std::array<const char*, 18> kDirections{"u", "ur", "r",  "dr", "d",  "dl",
                                                  "l", "ul", "ol", "o",  "or", "il",
                                                  "i", "ir", "ui", "di", "do", "uo"};
constexpr std::array<const char*, 8> kPalmDirections{"u", "ur", "r", "dr", "d", "dl", "l", "ul"};

const char* nearestDirection(glm::vec3 v) {
  const char* best = "u";
  float bestDot = -2.0f;
  for (const char* name : kDirections) {
    const float d = glm::dot(*notation::directionVector(name), v);
    if (d > bestDot) {
      bestDot = d;
      best = name;
    }
  }
  return best;
}

// The shape's symbols as written: base, thumb, bending, details.
std::vector<char32_t> shapeCodes(const HandShape& shape) {
  std::vector<char32_t> codes{shape.base};
  if (shape.thumb) codes.push_back(shape.thumb);
  if (shape.bending) codes.push_back(shape.bending);
  codes.insert(codes.end(), shape.details.begin(), shape.details.end());
  return codes;
}

// The basic shape nearest to each (its fingers closest in the HamNoSys chart), for a lexicon
// without a configuration of the shape itself: the open C as the C of all fingers, the spread two
// fingers as the two fingers, and so on; the flat hand last.
constexpr std::array<std::pair<char32_t, char32_t>, 11> kNearerBase{{
    {0xE00B, 0xE00A},  // hamceeopen -> hamceeall
    {0xE00A, 0xE009},  // hamceeall -> hamceeonetwo
    {0xE009, 0xE006},  // hamceeonetwo -> hampinchonetwo
    {0xE008, 0xE006},  // hampinchonetwoopen -> hampinchonetwo
    {0xE006, 0xE007},  // hampinchonetwo -> hampinchall
    {0xE007, 0xE000},  // hampinchall -> hamfist
    {0xE004, 0xE003},  // hamfingertwothreespread -> hamfingertwothree
    {0xE003, 0xE002},  // hamfingertwothree -> hamfingertwo
    {0xE002, 0xE000},  // hamfingertwo -> hamfist
    {0xE005, 0xE001},  // hamfingertwothreefourfive -> hamflathand
    {0xE000, 0xE001},  // hamfist -> hamflathand
}};

// The first configuration of the lexicon whose code starts with `base`, or null.
const lexicon::HandConfigurationEntry* entryWithBase(char32_t base,
                                                     const notation::HandShapeCatalog& catalog,
                                                     std::string& code) {
  for (const auto& entry : catalog.entries()) {
    code = notation::HandShapeCatalog::codeOf(entry, "hamnosys");
    std::vector<Token> tokens;
    if (code.empty() || tokenize(code, tokens) || tokens.empty()) continue;
    if (tokens.front().code == base) return &entry;
  }
  return nullptr;
}

// The hand shape's code; when the lexicon has no configuration with exactly these symbols, the
// first with the same base symbol, else with the nearest base that it has (noted).
std::string shapeCode(const HandShape& shape, const notation::HandShapeCatalog& catalog,
                      std::vector<std::string>& notes) {
  const std::string exact = formatCodes(shapeCodes(shape), Encoding::Unicode);
  if (catalog.byCode("hamnosys", exact)) return exact;
  char32_t base = shape.base;
  for (std::size_t tries = 0; tries <= kNearerBase.size(); ++tries) {
    std::string code;
    if (const auto* entry = entryWithBase(base, catalog, code)) {
      notes.push_back("hand shape " + formatCodes(shapeCodes(shape), Encoding::Names) +
                      " seeded as '" + entry->name + "'");
      return code;
    }
    const auto nearer = std::find_if(kNearerBase.begin(), kNearerBase.end(),
                                     [&](const auto& pair) { return pair.first == base; });
    if (nearer == kNearerBase.end()) break;
    base = nearer->second;
  }
  return exact;  // seedSign reports the unknown code
}

HandDescription readHand(const HandShapeValue& shape, const Orientation& orientation,
                         const std::optional<Location>& location,
                         const notation::HandShapeCatalog& catalog,
                         std::vector<std::string>& notes) {
  HandDescription hand;
  hand.handShapeCode = shapeCode(shape.shape, catalog, notes);
  const auto finger =
      notation::directionVector(directionSuffix(orientation.extendedFinger, "hamextfinger"));
  hand.fingerDirection = finger;
  if (finger) hand.palmNormal = palmVector(directionSuffix(orientation.palm, "hampalm"), *finger);
  if (location) {
    for (char32_t place : location->places) {
      if (auto found = locationOfSymbol(place)) {
        hand.location = *found;
        break;
      }
      notes.push_back("location " + nameOf(place) + " seeded as neutral space");
    }
    const char32_t c = location->contact;
    hand.contact =
        c == codeOf("hamtouch") || c == codeOf("haminterlock") || c == codeOf("hambrushing");
  }
  return hand;
}

void readActions(const std::vector<Action>& actions, SignDescription& description) {
  for (const Action& action : actions) {
    Movement movement;
    switch (action.kind) {
      case ActionKind::Straight:
        if (auto d =
                notation::directionVector(directionSuffix(action.symbols.front(), "hammove"))) {
          movement.direction = *d;
          description.movements.push_back(movement);
        }
        break;
      case ActionKind::Circular:
        movement.kind = MovementKind::Circular;
        if (auto d =
                notation::directionVector(directionSuffix(action.symbols.front(), "hamcircle"))) {
          movement.direction = *d;
        }
        description.movements.push_back(movement);
        break;
      case ActionKind::Wrist:
        movement.kind = MovementKind::Wrist;
        description.movements.push_back(movement);
        break;
      case ActionKind::Target:
        if (action.target && action.target->dominant.contact) {
          movement.kind = MovementKind::Contact;
          description.movements.push_back(movement);
        }
        break;
      case ActionKind::Replace:
        // A new orientation is where the dominant hand turns to; a new hand shape is not seeded.
        if (action.orientation) {
          const Orientation& to = action.orientation->dominant;
          const auto finger =
              notation::directionVector(directionSuffix(to.extendedFinger, "hamextfinger"));
          const glm::vec3 fromFinger =
              description.dominant.fingerDirection.value_or(glm::vec3(0, 1, 0));
          if (finger) description.dominant.endFingerDirection = finger;
          if (to.palm) {
            description.dominant.endPalmNormal =
                palmVector(directionSuffix(to.palm, "hampalm"), finger.value_or(fromFinger));
          }
        }
        if (action.handShape) description.notes.push_back("the change of hand shape is not seeded");
        break;
      case ActionKind::Repetition:
        if (!description.movements.empty()) description.movements.back().repetitions = 2;
        break;
      case ActionKind::Sequence:
      case ActionKind::Fusion:
      case ActionKind::Simultaneous:
        readActions(action.children, description);
        break;
      default:
        description.notes.push_back(std::string(actionKindName(action.kind)) + " is not seeded");
        break;
    }
  }
}

}  // namespace

std::optional<BodyLocation> locationOfSymbol(char32_t code) {
  for (const LocationSymbol& symbol : kLocationSymbols) {
    if (codeOf(symbol.name) == code) return symbol.location;
  }
  return std::nullopt;
}

char32_t symbolOfLocation(BodyLocation location) {
  for (const LocationSymbol& symbol : kLocationSymbols) {
    if (symbol.canonical && symbol.location == location) return codeOf(symbol.name);
  }
  return codeOf("hamneutralspace");
}

Result<SignDescription> describe(std::string_view text, const notation::HandShapeCatalog& catalog) {
  std::vector<Token> tokens;
  std::size_t size = text.size();
  std::vector<std::string> notes;
  std::vector<NonManualFeature> nonManual;
  if (looksLikeXml(text)) {
    SigmlDocument document;
    if (auto error = parseSigml(text, document)) {
      return Error{"offset " + std::to_string(error->offset) + ": " + error->reason};
    }
    const SigmlSign& first = document.signs.front();
    tokens = first.manual;
    // What the description cannot hold is said: gestural SiGML left out of HamNoSys, and the
    // non-manual part (the SiGML text keeps it).
    notes.insert(notes.end(), first.notes.begin(), first.notes.end());
    // The elements the bridge's non-manual table lists (hnm_eyebrows tag="RB", ...; gestural
    // tiers arrive as them) fill the non-manual part; the others are named.
    std::string unread;
    for (const XmlElement& element : first.nonManual) {
      const std::string* tag = nullptr;
      for (const auto& [name, value] : element.attributes) {
        if (name == "tag") tag = &value;
      }
      const std::string_view feature =
          tag && element.children.empty() ? nonManualOfSigml(element.name, *tag) : "";
      if (!feature.empty()) {
        nonManual.push_back({std::string(feature), element.name + " tag=" + *tag});
        continue;
      }
      unread += " " + element.name;
      for (const auto& [name, value] : element.attributes) unread += " " + name + "=" + value;
      if (!element.children.empty()) unread += " (...)";
      unread += ";";
    }
    if (!unread.empty()) {
      unread.pop_back();
      notes.push_back("the non-manual part is not seeded:" + unread);
    }
    // A document of several signs (a compound, a phrase) seeds its first.
    if (document.signs.size() > 1) {
      notes.push_back("only the first of " + std::to_string(document.signs.size()) +
                      " signs is seeded");
    }
  } else if (auto error = tokenize(text, tokens)) {
    return Error{"offset " + std::to_string(error->offset) + ": " + error->reason};
  }
  ManualSign sign;
  if (auto error = parseTokens(tokens, size, sign)) {
    return Error{"offset " + std::to_string(error->offset) + ": " + error->reason};
  }
  SignDescription description;
  description.system = "hamnosys";
  description.text = std::string(text);
  description.notes = std::move(notes);
  description.nonManual = std::move(nonManual);
  std::optional<Location> dominantLocation;
  if (sign.location) dominantLocation = sign.location->dominant;
  description.dominant = readHand(sign.handShape.dominant, sign.orientation.dominant,
                                  dominantLocation, catalog, description.notes);
  const bool twoHanded = sign.handShape.nonDominant || sign.orientation.nonDominant ||
                         (sign.location && sign.location->nonDominant);
  if (sign.symmetry == code::kSymmPar || sign.symmetry == code::kSymmLr) {
    description.symmetric = !twoHanded;
  }
  if (!sign.parts.empty()) {
    description.notes.push_back("only the first of " + std::to_string(sign.parts.size() + 1) +
                                " parts of the compound is seeded");
  }
  if (twoHanded) {
    std::optional<Location> otherLocation = dominantLocation;
    if (sign.location && sign.location->nonDominant) otherLocation = sign.location->nonDominant;
    // hamnondominant for the second hand's shape: it keeps the dominant hand's.
    std::optional<HandShapeValue> otherShape = sign.handShape.nonDominant;
    if (otherShape && otherShape->shape.base == code::kNonDominant) otherShape.reset();
    description.nonDominant =
        readHand(otherShape.value_or(sign.handShape.dominant),
                 sign.orientation.nonDominant.value_or(sign.orientation.dominant), otherLocation,
                 catalog, description.notes);
  }
  readActions(sign.actions, description);
  return description;
}

Result<std::string> write(const SignDescription& description, Encoding encoding) {
  std::vector<Token> shape;
  if (auto error = tokenize(description.dominant.handShapeCode, shape)) {
    return Error{"hand shape code '" + description.dominant.handShapeCode + "': " + error->reason};
  }
  if (shape.empty())
    return Error{
        "no hand shape to write: the lexicon has no hand configuration with a hamnosys code"};
  std::vector<char32_t> codes;
  if (description.symmetric) codes.push_back(code::kSymmLr);
  for (const Token& t : shape) codes.push_back(t.code);
  const glm::vec3 finger =
      glm::normalize(description.dominant.fingerDirection.value_or(glm::vec3(0, 1, 0)));
  const char* fingerName = nearestDirection(finger);
  codes.push_back(codeOf((std::string("hamextfinger") + fingerName).c_str()));
  const glm::vec3 wantedPalm = description.dominant.palmNormal.value_or(glm::vec3(1, 0, 0));
  const glm::vec3 fingerNominal = *notation::directionVector(fingerName);
  const char* palmName = "d";
  float bestDot = -2.0f;
  for (const char* name : kPalmDirections) {
    const float d = glm::dot(palmVector(name, fingerNominal), wantedPalm);
    if (d > bestDot) {
      bestDot = d;
      palmName = name;
    }
  }
  codes.push_back(codeOf((std::string("hampalm") + palmName).c_str()));
  if (description.dominant.location != BodyLocation::Neutral || description.dominant.contact) {
    codes.push_back(symbolOfLocation(description.dominant.location));
    if (description.dominant.contact) codes.push_back(codeOf("hamtouch"));
  }
  for (const Movement& movement : description.movements) {
    switch (movement.kind) {
      case MovementKind::Straight:
        codes.push_back(
            codeOf((std::string("hammove") + nearestDirection(movement.direction)).c_str()));
        break;
      case MovementKind::Circular:
        codes.push_back(
            codeOf((std::string("hamcircle") + nearestDirection(movement.direction)).c_str()));
        break;
      case MovementKind::Wrist:
        codes.push_back(codeOf("hamtwisting"));
        break;
      case MovementKind::Contact:
        codes.push_back(codeOf("hamtouch"));
        break;
    }
    if (movement.repetitions > 1) codes.push_back(codeOf("hamrepeatfromstart"));
  }
  return formatCodes(codes, encoding);
}

}  // namespace signwright::hamnosys
