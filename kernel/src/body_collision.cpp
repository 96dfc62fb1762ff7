#include "signwright/kernel/body_collision.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "signwright/kernel/arm_ik.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright {
namespace {

// Radii in metres (design estimates, to be reviewed): a finger is about 1.5 cm across at its
// middle phalanx, so touching fingers keep their centres 1.5 cm apart; the thumb's metacarpal and
// the palm are thicker; the forearm is taken at its middle. The head is two spheres in the head's
// frame (cranium and face), the torso a capsule from the waist to below the neck; both sit about
// a centimetre inside the canonical body's surface (the eyes at z = 0.079 m, the chest front at
// 0.1225 m), so a hand placed on the face or the chest moves at most about that centimetre.
constexpr float kFingerRadius = 0.0075f;
constexpr float kThumbBaseRadius = 0.009f;
constexpr float kPalmRadius = 0.011f;
constexpr float kForearmRadius = 0.025f;
// The forearm's capsule stops short of the wrist, where the palm's capsules take over (the
// wrist is flatter than the forearm: palms pressed together keep the wrists 3 to 4 cm apart).
constexpr float kForearmReach = 0.8f;
constexpr float kCraniumRadius = 0.085f;
constexpr glm::vec3 kCraniumCentre{0.0f, 0.09f, -0.005f};  // head frame, from the atlas
constexpr float kFaceRadius = 0.055f;
constexpr glm::vec3 kFaceCentre{0.0f, 0.03f, 0.03f};  // head frame
constexpr float kTorsoRadius = 0.105f;
constexpr glm::vec3 kTorsoBottom{0.0f, -0.03f, -0.01f};  // body frame
constexpr glm::vec3 kTorsoTop{0.0f, 0.33f, -0.01f};
// A move goes this much past the surface, so the next check does not find the same overlap again
// from the IK's rounding.
constexpr float kSlack = 0.0002f;

struct Capsule {
  glm::vec3 a{0.0f}, b{0.0f};
  float radius = 0.0f;
  const char* name = "";
};

struct Contact {
  float depth = 0.0f;  // how far the first capsule is inside the second (< 0: apart)
  const char* first = "";
  const char* second = "";
};

// Closest points of segments p1q1 and p2q2 (Ericson, Real-Time Collision Detection, 5.1.9).
void closestPoints(glm::vec3 p1, glm::vec3 q1, glm::vec3 p2, glm::vec3 q2, glm::vec3& c1,
                   glm::vec3& c2) {
  const glm::vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const float a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  constexpr float kEpsilon = 1e-12f;
  float s = 0.0f, t = 0.0f;
  if (a <= kEpsilon && e <= kEpsilon) {
    s = t = 0.0f;
  } else if (a <= kEpsilon) {
    t = std::clamp(f / e, 0.0f, 1.0f);
  } else {
    const float c = glm::dot(d1, r);
    if (e <= kEpsilon) {
      s = std::clamp(-c / a, 0.0f, 1.0f);
    } else {
      const float b = glm::dot(d1, d2);
      const float denominator = a * e - b * b;
      s = denominator > kEpsilon ? std::clamp((b * f - c * e) / denominator, 0.0f, 1.0f) : 0.0f;
      t = (b * s + f) / e;
      if (t < 0.0f) {
        t = 0.0f;
        s = std::clamp(-c / a, 0.0f, 1.0f);
      } else if (t > 1.0f) {
        t = 1.0f;
        s = std::clamp((b - c) / a, 0.0f, 1.0f);
      }
    }
  }
  c1 = p1 + d1 * s;
  c2 = p2 + d2 * t;
}

// How far capsule `x` is inside capsule `y`.
Contact overlap(const Capsule& x, const Capsule& y) {
  glm::vec3 cx, cy;
  closestPoints(x.a, x.b, y.a, y.b, cx, cy);
  return {x.radius + y.radius - glm::distance(cx, cy), x.name, y.name};
}

inline constexpr std::size_t kHandCapsules = 19;

struct BodyCapsules {
  std::array<std::array<Capsule, kHandCapsules>, 2> hands;  // [sideIndex]
  std::array<Capsule, 2> handBounds;  // a sphere around each hand's capsules (a == b)
  std::array<Capsule, 2> forearms;
  std::array<Capsule, 2> head;  // cranium and face (spheres: a == b)
  Capsule torso;
  std::array<glm::vec3, 2> palmCentre{};
  std::array<glm::vec3, 2> palmNormal{};
  std::array<glm::vec3, 2> fingerDirection{};
};

struct HandSegment {
  SideJoint from, to;
  float radius;
  const char* right;
  const char* left;
};

constexpr std::array<HandSegment, kHandCapsules> kHandSegments{{
    {SideJoint::Wrist, SideJoint::IndexMCP, kPalmRadius, "right palm", "left palm"},
    {SideJoint::Wrist, SideJoint::MiddleMCP, kPalmRadius, "right palm", "left palm"},
    {SideJoint::Wrist, SideJoint::RingMCP, kPalmRadius, "right palm", "left palm"},
    {SideJoint::Wrist, SideJoint::PinkyMCP, kPalmRadius, "right palm", "left palm"},
    {SideJoint::ThumbCMC, SideJoint::ThumbMCP, kThumbBaseRadius, "right thumb metacarpal",
     "left thumb metacarpal"},
    {SideJoint::ThumbMCP, SideJoint::ThumbIP, kFingerRadius, "right thumb", "left thumb"},
    {SideJoint::ThumbIP, SideJoint::ThumbTip, kFingerRadius, "right thumb tip", "left thumb tip"},
    {SideJoint::IndexMCP, SideJoint::IndexPIP, kFingerRadius, "right index", "left index"},
    {SideJoint::IndexPIP, SideJoint::IndexDIP, kFingerRadius, "right index", "left index"},
    {SideJoint::IndexDIP, SideJoint::IndexTip, kFingerRadius, "right index tip", "left index tip"},
    {SideJoint::MiddleMCP, SideJoint::MiddlePIP, kFingerRadius, "right middle finger",
     "left middle finger"},
    {SideJoint::MiddlePIP, SideJoint::MiddleDIP, kFingerRadius, "right middle finger",
     "left middle finger"},
    {SideJoint::MiddleDIP, SideJoint::MiddleTip, kFingerRadius, "right middle fingertip",
     "left middle fingertip"},
    {SideJoint::RingMCP, SideJoint::RingPIP, kFingerRadius, "right ring finger",
     "left ring finger"},
    {SideJoint::RingPIP, SideJoint::RingDIP, kFingerRadius, "right ring finger",
     "left ring finger"},
    {SideJoint::RingDIP, SideJoint::RingTip, kFingerRadius, "right ring fingertip",
     "left ring fingertip"},
    {SideJoint::PinkyMCP, SideJoint::PinkyPIP, kFingerRadius, "right pinky", "left pinky"},
    {SideJoint::PinkyPIP, SideJoint::PinkyDIP, kFingerRadius, "right pinky", "left pinky"},
    {SideJoint::PinkyDIP, SideJoint::PinkyTip, kFingerRadius, "right pinky tip", "left pinky tip"},
}};

// The capsules of `posture` in the body frame (its place and turn in the world left out).
BodyCapsules capsules(const Posture& posture) {
  Posture body = posture;
  body.setCenter(glm::vec3(0.0f));
  body.setOrientation(glm::vec3(0.0f));
  std::array<glm::mat4, kCanonicalJointCount> world{};
  fillComputedFields(body, world);
  auto at = [&](Side side, SideJoint joint) {
    return glm::vec3(world[index(sideJoint(side, joint))][3]);
  };
  BodyCapsules c;
  for (const Side side : {Side::Right, Side::Left}) {
    const std::size_t s = sideIndex(side);
    for (std::size_t i = 0; i < kHandCapsules; ++i) {
      const HandSegment& segment = kHandSegments[i];
      c.hands[s][i] = {at(side, segment.from), at(side, segment.to), segment.radius,
                       side == Side::Right ? segment.right : segment.left};
    }
    glm::vec3 low(1e9f), high(-1e9f);
    for (const Capsule& part : c.hands[s]) {
      low = glm::min(low, glm::min(part.a, part.b));
      high = glm::max(high, glm::max(part.a, part.b));
    }
    const glm::vec3 middle = 0.5f * (low + high);
    float radius = 0.0f;
    for (const Capsule& part : c.hands[s]) {
      radius =
          std::max(radius, std::max(glm::distance(part.a, middle), glm::distance(part.b, middle)) +
                               part.radius);
    }
    c.handBounds[s] = {middle, middle, radius, ""};
    const glm::vec3 elbow = at(side, SideJoint::Elbow);
    c.forearms[s] = {elbow, elbow + kForearmReach * (at(side, SideJoint::Wrist) - elbow),
                     kForearmRadius, side == Side::Right ? "right forearm" : "left forearm"};
    c.palmCentre[s] = body.computed.palmCenter[s];
    c.palmNormal[s] = body.computed.palmOrientation[s];
    c.fingerDirection[s] = body.computed.palmDirection[s];
  }
  const glm::mat4& head = world[index(CanonicalJoint::head)];
  const glm::vec3 cranium(head * glm::vec4(kCraniumCentre, 1.0f));
  const glm::vec3 face(head * glm::vec4(kFaceCentre, 1.0f));
  c.head = {Capsule{cranium, cranium, kCraniumRadius, "head"},
            Capsule{face, face, kFaceRadius, "face"}};
  c.torso = {kTorsoBottom, kTorsoTop, kTorsoRadius, "torso"};
  return c;
}

// What a hand may pass into: the other hand, the other forearm, the head, the torso.
enum class Obstacle { OtherHand, OtherForearm, Head, Torso };

struct Collision {
  Contact contact;
  Side side = Side::Right;  // the hand that moves (both, half each, for the other hand)
  Obstacle obstacle = Obstacle::OtherHand;
};

// The capsules of an obstacle of the hand on `side`.
std::span<const Capsule> obstacleCapsules(const BodyCapsules& c, Side side, Obstacle obstacle) {
  const std::size_t other = 1 - sideIndex(side);
  switch (obstacle) {
    case Obstacle::OtherHand:
      return c.hands[other];
    case Obstacle::OtherForearm:
      return {&c.forearms[other], 1};
    case Obstacle::Head:
      return c.head;
    case Obstacle::Torso:
      break;
  }
  return {&c.torso, 1};
}

// The deepest overlap of the hand on `side`, shifted by `shift`, with an obstacle.
Contact handOverlap(const BodyCapsules& c, Side side, Obstacle obstacle, glm::vec3 shift) {
  Contact worst;
  worst.depth = -1.0f;
  for (Capsule part : c.hands[sideIndex(side)]) {
    part.a += shift;
    part.b += shift;
    for (const Capsule& other : obstacleCapsules(c, side, obstacle)) {
      const Contact contact = overlap(part, other);
      if (contact.depth > worst.depth) worst = contact;
    }
  }
  return worst;
}

// The deepest overlap of a hand with anything it must not pass into.
Collision deepest(const BodyCapsules& c) {
  Collision worst;
  for (const Side side : {Side::Right, Side::Left}) {
    for (const Obstacle obstacle :
         {Obstacle::OtherHand, Obstacle::OtherForearm, Obstacle::Head, Obstacle::Torso}) {
      if (side == Side::Left && obstacle == Obstacle::OtherHand) continue;  // counted once
      // Nothing to look at when the obstacle does not reach the sphere around the hand.
      bool near = false;
      for (const Capsule& other : obstacleCapsules(c, side, obstacle))
        near = near || overlap(c.handBounds[sideIndex(side)], other).depth > 0.0f;
      if (!near) continue;
      const Contact contact = handOverlap(c, side, obstacle, glm::vec3(0.0f));
      if (contact.depth > worst.contact.depth) worst = {contact, side, obstacle};
    }
  }
  return worst;
}

glm::vec3 closestOnSegment(glm::vec3 a, glm::vec3 b, glm::vec3 p) {
  const glm::vec3 d = b - a;
  const float length2 = glm::dot(d, d);
  const float t = length2 > 1e-12f ? std::clamp(glm::dot(p - a, d) / length2, 0.0f, 1.0f) : 0.0f;
  return a + t * d;
}

// The way the hand leaves the obstacle: away from it through the palm centre (the hands apart
// along the line between their palm centres), so a hand that is already deep inside goes back
// the way it came instead of on through.
glm::vec3 wayOut(const BodyCapsules& c, const Collision& collision) {
  const std::size_t s = sideIndex(collision.side);
  const glm::vec3 palm = c.palmCentre[s];
  glm::vec3 from(0.0f);
  glm::vec3 fallback(0.0f, 0.0f, 1.0f);  // forward, out of the body
  switch (collision.obstacle) {
    case Obstacle::OtherHand:
      from = c.palmCentre[1 - s];
      fallback = glm::vec3(-1.0f, 0.0f, 0.0f);  // the right hand to the signer's right
      break;
    case Obstacle::OtherForearm:
      from = closestOnSegment(c.forearms[1 - s].a, c.forearms[1 - s].b, palm);
      break;
    case Obstacle::Head: {
      const Capsule& sphere = collision.contact.second == c.head[0].name ? c.head[0] : c.head[1];
      from = sphere.a;
      break;
    }
    case Obstacle::Torso:
      from = closestOnSegment(c.torso.a, c.torso.b, palm);
      break;
  }
  const glm::vec3 away = palm - from;
  return glm::length(away) > 1e-4f ? glm::normalize(away) : fallback;
}

// How far the hand must go along `direction` to leave the obstacle just to contact (the hand
// taken as rigid: the arm IK keeps its orientation). Bisection on [0, kFarthest].
float distanceOut(const BodyCapsules& c, const Collision& collision, glm::vec3 direction) {
  constexpr float kFarthest = 0.4f;
  float inside = 0.0f, outside = kFarthest;
  if (handOverlap(c, collision.side, collision.obstacle, direction * outside).depth > 0.0f)
    return kFarthest;
  for (int step = 0; step < 24; ++step) {
    const float middle = 0.5f * (inside + outside);
    (handOverlap(c, collision.side, collision.obstacle, direction * middle).depth > 0.0f
         ? inside
         : outside) = middle;
  }
  return outside;
}

// Moves one hand's palm centre by `offset` with its orientation and swivel kept (the nearest
// swivel that keeps the joints in range when that one does not); false when the arm cannot
// follow.
bool moveHand(Posture& posture, const BodyCapsules& c, Side side, glm::vec3 offset) {
  const std::size_t s = sideIndex(side);
  Posture moved = posture;
  ArmIkResult result;
  ArmIkJob job;
  job.side = side;
  job.palmTarget = c.palmCentre[s] + offset;
  job.palmNormal = c.palmNormal[s];
  job.fingerDirection = c.fingerDirection[s];
  job.swivel = elbowSwivel(posture, side);
  job.posture = &moved;
  job.result = &result;
  // A joint the solve had to hold at its limit is fine while the hand still lands where it
  // should, turned as it was.
  constexpr float kPalmError = 0.002f;       // metres
  constexpr float kOrientationError = 5.0f;  // degrees
  if (!job.Run() || result.palmError > kPalmError || result.orientationError > kOrientationError)
    return false;
  posture = moved;
  return true;
}

void record(std::vector<CollisionMove>& moves, Side side, const char* part, const char* obstacle,
            float depth, glm::vec3 offset) {
  for (CollisionMove& move : moves) {
    if (move.side == side && move.obstacle == obstacle) {
      move.offset += offset;
      move.depth = std::max(move.depth, depth);
      return;
    }
  }
  moves.push_back({side, part, obstacle, depth, offset});
}

}  // namespace

std::vector<CollisionMove> keepApart(Posture& posture, const KeepApartOptions& options) {
  std::vector<CollisionMove> moves;
  for (int move = 0; move < options.maxMoves; ++move) {
    const BodyCapsules c = capsules(posture);
    const Collision worst = deepest(c);
    const Contact& contact = worst.contact;
    if (contact.depth <= options.tolerance) break;
    const glm::vec3 direction = wayOut(c, worst);
    const glm::vec3 offset = direction * (distanceOut(c, worst, direction) + kSlack);
    if (worst.obstacle == Obstacle::OtherHand) {
      // The right hand goes half the way along `direction`, the left half the other way; when
      // one arm cannot follow (a joint at its limit), the other hand goes the whole way.
      bool moved = false;
      for (const float rightShare : {0.5f, 1.0f, 0.0f}) {
        const glm::vec3 right = rightShare * offset;
        const glm::vec3 left = (rightShare - 1.0f) * offset;
        Posture trial = posture;
        if ((rightShare > 0.0f && !moveHand(trial, c, Side::Right, right)) ||
            (rightShare < 1.0f && !moveHand(trial, c, Side::Left, left))) {
          continue;
        }
        posture = trial;
        if (rightShare > 0.0f)
          record(moves, Side::Right, contact.first, contact.second, contact.depth, right);
        if (rightShare < 1.0f)
          record(moves, Side::Left, contact.second, contact.first, contact.depth, left);
        moved = true;
        break;
      }
      if (!moved) break;
    } else {
      if (!moveHand(posture, c, worst.side, offset)) break;
      record(moves, worst.side, contact.first, contact.second, contact.depth, offset);
    }
  }
  posture.computed.valid = false;
  return moves;
}

float deepestOverlap(const Posture& posture) {
  return std::max(0.0f, deepest(capsules(posture)).contact.depth);
}

}  // namespace signwright
