#include <array>
#include <cmath>
#include <variant>

#include <glm/geometric.hpp>

#include "signwright/notation/signwriting/hand_shapes.hpp"
#include "signwright/notation/signwriting/iswa2010.hpp"
#include "signwright/notation/signwriting/motion.hpp"

namespace signwright::signwriting {
namespace {

// The phonological description this file reads into and writes from (the bridge).
using namespace notation;

constexpr float kStep = 0.78539816f;  // 45 degrees
constexpr SymbolKey kHead{0x2ff, 0, 0};
constexpr SymbolKey kTouch{0x205, 0, 0};
constexpr Coordinate kHeadAt{482, 483};
constexpr int kHeadHalf = 18;  // the head circle is about 36 units wide
constexpr int kHandHalf = 12;  // hand symbols are about 24 units wide

// Where a hand's centre is drawn relative to the head's centre, per location (SignWriting units,
// +x to the right of the page, the signer's right in the expressive viewpoint; +y down).
struct LocationOffset {
  BodyLocation location;
  int dx, dy;
};
constexpr std::array<LocationOffset, 13> kOffsets{{
    {BodyLocation::HeadTop, 0, -30},
    {BodyLocation::Forehead, 0, -14},
    {BodyLocation::Eyes, 6, -6},
    {BodyLocation::Nose, 0, 0},
    {BodyLocation::Ear, 26, 0},
    {BodyLocation::Cheek, 20, 6},
    {BodyLocation::Mouth, 0, 10},
    {BodyLocation::Chin, 0, 20},
    {BodyLocation::Neck, 0, 31},
    {BodyLocation::Shoulder, 32, 42},
    {BodyLocation::Chest, 4, 52},
    {BodyLocation::Stomach, 4, 70},
    {BodyLocation::BelowStomach, 4, 86},
}};

bool isHand(SymbolKey key) {
  return categoryOf(key) == SymbolCategory::Hand;
}
bool isHead(SymbolKey key) {
  return categoryOf(key) == SymbolCategory::Head;
}
// Contact symbols: touch (205 single, 206 multiple, 207 between), grasp (208 .. 20a), strike
// (20b .. 20d), brush (20e .. 210) and rub (211 .. 213). Each is seeded as the hand touching its
// location; what kind of contact it is, and a repeated one, goes into the note.
bool isContact(SymbolKey key) {
  return key.base >= 0x205 && key.base <= 0x213;
}
std::string_view contactKind(SymbolKey key) {
  static constexpr std::array<std::string_view, 5> kKinds{"touch", "grasp", "strike", "brush",
                                                          "rub"};
  return kKinds[static_cast<std::size_t>(key.base - 0x205) / 3];
}
bool isRepeatedContact(SymbolKey key) {
  return (key.base - 0x205) % 3 == 1;  // "multiple"
}
// Straight arrows (ISWA 2010, as the Unicode Sutton SignWriting block names the bases): in the
// wall plane single (22a small .. 22d largest), double (22f) and triple (234); in the floor plane
// single (265 .. 268), double (26a) and triple (26f). Their rotation gives the direction.
bool isWallArrow(SymbolKey key) {
  return (key.base >= 0x22a && key.base <= 0x22d) || key.base == 0x22f || key.base == 0x234;
}
bool isFloorArrow(SymbolKey key) {
  return (key.base >= 0x265 && key.base <= 0x268) || key.base == 0x26a || key.base == 0x26f;
}
// The length of a straight or diagonal arrow by its size: small, medium, large, largest (metres;
// Signwright's reading of the sizes, which SignWriting gives relative to each other only). The
// double and triple arrows are as long as the small one, which the seed took for every arrow
// before.
float arrowLength(SymbolKey key) {
  static constexpr std::array<float, 4> kLengths{0.15f, 0.20f, 0.25f, 0.30f};
  for (const int first : {0x22a, 0x255, 0x259, 0x265}) {
    const int size = key.base - first;
    if (size >= 0 && size < 4) return kLengths[static_cast<std::size_t>(size)];
  }
  return kLengths[0];
}
// Wrist movements, seeded as the wrist turning to and fro with the hand in place: wrist flexes in
// the wall plane (22e, 230, 232, 235, 237) and the floor plane (269, 26b, 26d, 270, 272),
// rotations in the wall plane (2a2 .. 2a4) and the floor plane (2df .. 2e1), and shaking (2a5,
// 2e2, 251, 287; twice).
bool isWristMovement(SymbolKey key) {
  switch (key.base) {
    case 0x22e:
    case 0x230:
    case 0x232:
    case 0x235:
    case 0x237:
    case 0x269:
    case 0x26b:
    case 0x26d:
    case 0x270:
    case 0x272:
    case 0x2a2:
    case 0x2a3:
    case 0x2a4:
    case 0x2df:
    case 0x2e0:
    case 0x2e1:
      return true;
    default:
      return false;
  }
}
bool isShaking(SymbolKey key) {
  return key.base == 0x2a5 || key.base == 0x2e2 || key.base == 0x251 || key.base == 0x287;
}
// Wrist circles: small circles in the wall plane (2ed, 2ee) and the floor plane (2ef, 2f0).
bool isWallWristCircle(SymbolKey key) {
  return key.base == 0x2ed || key.base == 0x2ee;
}
bool isFloorWristCircle(SymbolKey key) {
  return key.base == 0x2ef || key.base == 0x2f0;
}
// Diagonal arrows: the wall-plane direction of their rotation, and away from the signer (255 ..
// 258) or toward the signer (259 .. 25c) at the same time.
int diagonalDepth(SymbolKey key) {
  if (key.base >= 0x255 && key.base <= 0x258) return 1;
  if (key.base >= 0x259 && key.base <= 0x25c) return -1;
  return 0;
}
// Circles: arm circles in the wall plane (2e3 .. 2e6, turning about the forward axis) and in the
// floor plane (2e7 .. 2ec, "hitting wall", turning about the vertical axis).
bool isWallCircle(SymbolKey key) {
  return key.base >= 0x2e3 && key.base <= 0x2e6;
}
bool isFloorCircle(SymbolKey key) {
  return key.base >= 0x2e7 && key.base <= 0x2ec;
}
constexpr std::uint16_t kWallArrow = 0x22a;
constexpr std::uint16_t kFloorArrow = 0x265;
constexpr std::uint16_t kWallCircle = 0x2e3;
constexpr std::uint16_t kFloorCircle = 0x2e7;

// Direction of rotation r (0-7, counterclockwise as the signer sees it) in a plane: wall plane
// from up, floor plane from away. +x is the signer's left.
glm::vec3 turned(int rotation, bool floor, bool leftHand) {
  const float angle = static_cast<float>(rotation) * kStep * (leftHand ? -1.0f : 1.0f);
  if (floor) return {std::sin(angle), 0.0f, std::cos(angle)};
  return {std::sin(angle), std::cos(angle), 0.0f};
}

int nearestRotation(glm::vec3 v, bool floor, bool leftHand) {
  int best = 0;
  float bestDot = -2.0f;
  for (int r = 0; r < 8; ++r) {
    const float d = glm::dot(turned(r, floor, leftHand), v);
    if (d > bestDot) {
      bestDot = d;
      best = r;
    }
  }
  return best;
}

}  // namespace

void handOrientation(SymbolKey key, glm::vec3& palmNormal, glm::vec3& fingerDirection) {
  const bool leftHand = key.rotation >= 8;
  const bool floor = key.fill >= 3;
  const int facing = key.fill % 3;  // 0 palm toward the signer / up, 1 side on, 2 away / down
  // A right hand at rotation 0: fingers up (wall plane) or away from the signer (floor plane);
  // the palm toward the signer or up, away or down, or side on facing the midline (+x).
  glm::vec3 finger = floor ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  glm::vec3 palm(1, 0, 0);
  if (facing == 0) palm = floor ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, -1);
  if (facing == 2) palm = floor ? glm::vec3(0, -1, 0) : glm::vec3(0, 0, 1);
  // The symbol is that hand turned counterclockwise as the signer sees it (about the forward axis
  // in the wall plane, about the vertical one seen from above in the floor plane), palm and
  // fingers together; a left hand (rotations 8-f) is the right hand's mirror image.
  const float angle = static_cast<float>(key.rotation % 8) * kStep;
  const float c = std::cos(angle), s = std::sin(angle);
  auto turn = [&](glm::vec3 v) {
    if (floor) return glm::vec3(c * v.x + s * v.z, v.y, -s * v.x + c * v.z);
    return glm::vec3(c * v.x + s * v.y, -s * v.x + c * v.y, v.z);
  };
  finger = turn(finger);
  palm = turn(palm);
  if (leftHand) {
    finger.x = -finger.x;
    palm.x = -palm.x;
  }
  fingerDirection = finger;
  palmNormal = palm;
}

SymbolKey handSymbol(SymbolKey shape, glm::vec3 palmNormal, glm::vec3 fingerDirection, Side side) {
  const bool leftHand = side == Side::Left;
  SymbolKey best = shape;
  float bestScore = -10.0f;
  for (std::uint8_t fill = 0; fill < 6; ++fill) {
    const bool floor = fill >= 3;
    const int rotation = nearestRotation(fingerDirection, floor, leftHand);
    const SymbolKey key{shape.base, fill, static_cast<std::uint8_t>(rotation + (leftHand ? 8 : 0))};
    if (!isIswa2010(key)) continue;
    glm::vec3 palm, finger;
    handOrientation(key, palm, finger);
    const float score = glm::dot(palm, palmNormal) + glm::dot(finger, fingerDirection);
    if (score > bestScore) {
      bestScore = score;
      best = key;
    }
  }
  return best;
}

Result<SignDescription> describe(std::string_view text, const notation::HandShapeCatalog& catalog) {
  SignDescription description;
  description.system = "signwriting";
  description.text = std::string(text);
  Sign sign;
  if (auto error = parseSign(text, sign)) {
    // A sign text (a compound or a phrase, signs separated by spaces) seeds its first sign.
    SignText signText;
    std::vector<const Sign*> signs;
    if (!parseText(text, signText)) {
      for (const TextItem& item : signText.items) {
        if (const Sign* s = std::get_if<Sign>(&item)) signs.push_back(s);
      }
    }
    if (signs.empty()) {
      return Error{"offset " + std::to_string(error->offset) + ": " + error->reason};
    }
    sign = *signs.front();
    if (signs.size() > 1) {
      description.notes.push_back("only the first of " + std::to_string(signs.size()) +
                                  " signs is seeded");
    }
  }
  const SpatialSymbol* right = nullptr;
  const SpatialSymbol* rightAgain = nullptr;  // the dominant hand drawn again: where it turns to
  const SpatialSymbol* left = nullptr;
  const SpatialSymbol* head = nullptr;
  for (const SpatialSymbol& symbol : sign.symbols) {
    if (isHand(symbol.key)) {
      if (symbol.key.rotation < 8 && right && !rightAgain) rightAgain = &symbol;
      if (symbol.key.rotation < 8 && !right) right = &symbol;
      if (symbol.key.rotation >= 8 && !left) left = &symbol;
    } else if (isHead(symbol.key) && !head) {
      head = &symbol;
    }
  }
  // A sign with a left hand only (as a left-handed signer writes a one-handed sign) is seeded as
  // its mirror image, on the right hand: the hand's orientation and place are mirrored.
  if (!right && left) {
    std::swap(right, left);
    description.notes.push_back(
        "written with the left hand only: seeded as its mirror image on the right hand");
  }
  if (!right) return Error{"the sign has no hand symbol"};
  auto readHand = [&](const SpatialSymbol& symbol, Side side) {
    HandDescription hand;
    const std::string key = keyText(symbol.key);
    const auto* entry = catalog.byCode("signwriting", key);
    hand.handShapeCode = entry ? notation::HandShapeCatalog::codeOf(*entry, "signwriting") : key;
    if (!entry) {
      if (const IswaHandShape* shape = iswaHandShape(symbol.key.base)) {
        lexicon::HandConfigurationEntry own;
        own.name = key.substr(0, 4) + " " + shape->name;
        own.angles = shape->angles;
        own.contacts = shape->contacts;
        own.notations.push_back({"signwriting", key});
        hand.ownShape = std::move(own);
      }
    }
    // A left hand read for the right hand (a sign written with the left hand only) is mirrored:
    // rotations 8-f are the left hand's mirror images of 0-7.
    const bool mirrored = side == Side::Right && symbol.key.rotation >= 8;
    SymbolKey oriented = symbol.key;
    if (mirrored) oriented.rotation = static_cast<std::uint8_t>(oriented.rotation - 8);
    glm::vec3 palm, finger;
    handOrientation(oriented, palm, finger);
    hand.palmNormal = palm;
    hand.fingerDirection = finger;
    if (head) {
      const int dx = (symbol.coord.x + kHandHalf) - (head->coord.x + kHeadHalf);
      const int dy = (symbol.coord.y + kHandHalf) - (head->coord.y + kHeadHalf);
      const int mirroredDx = side == Side::Left || mirrored ? -dx : dx;
      int bestDistance = 1 << 30;
      for (const LocationOffset& o : kOffsets) {
        const int d = (o.dx - mirroredDx) * (o.dx - mirroredDx) + (o.dy - dy) * (o.dy - dy);
        if (d < bestDistance) {
          bestDistance = d;
          hand.location = o.location;
        }
      }
    }
    return hand;
  };
  description.dominant = readHand(*right, Side::Right);
  if (left) description.nonDominant = readHand(*left, Side::Left);
  if (rightAgain) {
    glm::vec3 palm, finger;
    handOrientation(rightAgain->key, palm, finger);
    description.dominant.endPalmNormal = palm;
    description.dominant.endFingerDirection = finger;
    if (rightAgain->key.base != right->key.base) {
      description.notes.push_back("the change of hand shape to " + keyText(rightAgain->key) +
                                  " is not seeded");
    }
  }
  std::string unreadMovements, unreadFaces;
  auto unread = [](std::string& list, SymbolKey key) {
    list += (list.empty() ? "" : ", ") + keyText(key);
  };
  for (const SpatialSymbol& symbol : sign.symbols) {
    const SymbolKey key = symbol.key;
    if (isContact(key)) {
      description.dominant.contact = description.dominant.location != BodyLocation::Neutral;
      if (contactKind(key) != "touch" || isRepeatedContact(key)) {
        description.notes.push_back(
            "contact " + keyText(key) + " (" + std::string(contactKind(key)) +
            (isRepeatedContact(key) ? ", repeated" : "") + ") is seeded as one touch");
      }
    } else if (isWallArrow(key) || isFloorArrow(key)) {
      Movement movement;
      movement.direction = turned(key.rotation % 8, isFloorArrow(key), key.rotation >= 8);
      movement.size = arrowLength(key);
      description.movements.push_back(movement);
    } else if (const int depth = diagonalDepth(key)) {
      Movement movement;
      const glm::vec3 wall = turned(key.rotation % 8, false, key.rotation >= 8);
      movement.direction = glm::normalize(wall + glm::vec3(0.0f, 0.0f, static_cast<float>(depth)));
      movement.size = arrowLength(key);
      description.movements.push_back(movement);
    } else if (isWallCircle(key) || isFloorCircle(key) || isWallWristCircle(key) ||
               isFloorWristCircle(key)) {
      Movement movement;
      movement.kind = MovementKind::Circular;
      const bool wall = isWallCircle(key) || isWallWristCircle(key);
      movement.direction = wall ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
      if (isWallWristCircle(key) || isFloorWristCircle(key)) movement.size = 0.05f;
      description.movements.push_back(movement);
    } else if (isWristMovement(key) || isShaking(key)) {
      Movement movement;
      movement.kind = MovementKind::Wrist;
      movement.repetitions = isShaking(key) ? 2 : 1;
      description.movements.push_back(movement);
    } else if (categoryOf(key) == SymbolCategory::Movement) {
      unread(unreadMovements, key);
    } else if (categoryOf(key) == SymbolCategory::Head && key.base != kHead.base) {
      // Head and face symbols the bridge's non-manual table lists fill the non-manual part.
      const std::string_view feature = nonManualOfSignWriting(key.base);
      if (feature.empty()) {
        unread(unreadFaces, key);
      } else {
        description.nonManual.push_back({std::string(feature), keyText(key)});
      }
    }
  }
  if (!unreadMovements.empty()) {
    description.notes.push_back("movement symbols not seeded: " + unreadMovements);
  }
  if (!unreadFaces.empty()) {
    description.notes.push_back("head and face symbols not seeded: " + unreadFaces);
  }
  return description;
}

Result<std::string> write(const SignDescription& description, Encoding encoding) {
  const auto shape = parseKey(description.dominant.handShapeCode);
  if (!shape) {
    return Error{"hand shape '" + description.dominant.handShapeCode +
                 "' is not an ISWA 2010 symbol key"};
  }
  Sign sign;
  sign.hasPrefix = true;
  const glm::vec3 palm = description.dominant.palmNormal.value_or(glm::vec3(0, 0, -1));
  const glm::vec3 finger = description.dominant.fingerDirection.value_or(glm::vec3(0, 1, 0));
  const SymbolKey hand = handSymbol(*shape, palm, finger, Side::Right);
  Coordinate handAt{500, 500};
  const bool located = description.dominant.location != BodyLocation::Neutral;
  if (located) {
    for (const LocationOffset& o : kOffsets) {
      if (o.location != description.dominant.location) continue;
      handAt = {static_cast<std::int16_t>(kHeadAt.x + kHeadHalf + o.dx - kHandHalf),
                static_cast<std::int16_t>(kHeadAt.y + kHeadHalf + o.dy - kHandHalf)};
    }
    sign.symbols.push_back({kHead, kHeadAt});
  }
  sign.sequence.push_back(hand);
  sign.symbols.push_back({hand, handAt});
  if (description.dominant.contact) {
    sign.sequence.push_back(kTouch);
    sign.symbols.push_back({kTouch,
                            {static_cast<std::int16_t>(handAt.x + 2 * kHandHalf),
                             static_cast<std::int16_t>(handAt.y)}});
  }
  int arrowY = handAt.y + 2 * kHandHalf + 4;
  for (const Movement& movement : description.movements) {
    if (movement.kind == MovementKind::Circular) {
      // The plane the circle turns in: the floor plane for a vertical axis, else the wall plane.
      const bool floor = std::abs(movement.direction.y) > std::abs(movement.direction.z);
      const SymbolKey circle{floor ? kFloorCircle : kWallCircle, 0, 0};
      sign.sequence.push_back(circle);
      sign.symbols.push_back(
          {circle, {handAt.x, static_cast<std::int16_t>(std::min(arrowY, 720))}});
      arrowY += 20;
      continue;
    }
    if (movement.kind != MovementKind::Straight) continue;
    const bool floor = std::abs(movement.direction.z) > std::abs(movement.direction.y) &&
                       std::abs(movement.direction.z) > std::abs(movement.direction.x);
    const int rotation = nearestRotation(movement.direction, floor, false);
    const SymbolKey arrow{floor ? kFloorArrow : kWallArrow, 0, static_cast<std::uint8_t>(rotation)};
    if (!isIswa2010(arrow)) continue;
    sign.sequence.push_back(arrow);
    sign.symbols.push_back({arrow, {handAt.x, static_cast<std::int16_t>(std::min(arrowY, 720))}});
    arrowY += 20;
  }
  int maxX = 0, maxY = 0;
  for (const SpatialSymbol& s : sign.symbols) {
    maxX = std::max(maxX, s.coord.x + 2 * kHandHalf);
    maxY = std::max(maxY, s.coord.y + 2 * kHandHalf);
  }
  sign.max = {static_cast<std::int16_t>(std::min(maxX, 749)),
              static_cast<std::int16_t>(std::min(maxY, 749))};
  return formatSign(sign, encoding);
}

}  // namespace signwright::signwriting
