#pragma once
// The canonical reference body: an anthropometrically proportioned skeleton scaled by body height,
// on which every posture is defined, and from which palm and elbow centres and location classes are
// computed. Avatars (body model plugins) map postures from this body onto their own skeletons.
//
// Segment lengths are fractions of body height H from Drillis & Contini (1966), "Body segment
// parameters", New York University, Technical Report 1166.03 (as tabulated in Winter, Biomechanics
// and Motor Control of Human Movement, fig. 4.1), and fractions of hand length from Buchholz,
// Armstrong & Goldstein (1992), "Anthropometric data for describing the kinematics of the human
// hand", Ergonomics 35(3):261-273. The numbers live in kernel/data/canonical_body.json, each group
// with its source, embedded at build time and read once.

#include <array>
#include <string_view>

#include "signwright/kernel/dof.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/kernel/skeleton.hpp"

namespace signwright {

// Joints of the canonical body in depth-first order. Each joint carries the body part below it
// (rElbow carries the forearm); "Tip" and "PalmCenter" are end sites without a part.
// clang-format off
#define SW_CANONICAL_SIDE_JOINTS(s) \
  SW_JOINT(s##Collar) \
  SW_JOINT(s##Shoulder) \
  SW_JOINT(s##Elbow) \
  SW_JOINT(s##Wrist) \
  SW_JOINT(s##PalmCenter) \
  SW_JOINT(s##ThumbCMC) \
  SW_JOINT(s##ThumbMCP) \
  SW_JOINT(s##ThumbIP) \
  SW_JOINT(s##ThumbTip) \
  SW_JOINT(s##IndexMCP) \
  SW_JOINT(s##IndexPIP) \
  SW_JOINT(s##IndexDIP) \
  SW_JOINT(s##IndexTip) \
  SW_JOINT(s##MiddleMCP) \
  SW_JOINT(s##MiddlePIP) \
  SW_JOINT(s##MiddleDIP) \
  SW_JOINT(s##MiddleTip) \
  SW_JOINT(s##RingMCP) \
  SW_JOINT(s##RingPIP) \
  SW_JOINT(s##RingDIP) \
  SW_JOINT(s##RingTip) \
  SW_JOINT(s##PinkyMCP) \
  SW_JOINT(s##PinkyPIP) \
  SW_JOINT(s##PinkyDIP) \
  SW_JOINT(s##PinkyTip)

#define SW_CANONICAL_JOINTS \
  SW_JOINT(torso) \
  SW_JOINT(pelvis) \
  SW_JOINT(rHip) \
  SW_JOINT(rKnee) \
  SW_JOINT(rAnkle) \
  SW_JOINT(rToes) \
  SW_JOINT(lHip) \
  SW_JOINT(lKnee) \
  SW_JOINT(lAnkle) \
  SW_JOINT(lToes) \
  SW_JOINT(neck) \
  SW_JOINT(head) \
  SW_JOINT(rEye) \
  SW_JOINT(lEye) \
  SW_JOINT(jaw) \
  SW_CANONICAL_SIDE_JOINTS(r) \
  SW_CANONICAL_SIDE_JOINTS(l)
// clang-format on

// Index of a joint of the canonical body (an index, not a state).
enum class CanonicalJoint : std::uint8_t {
#define SW_JOINT(name) name,
  SW_CANONICAL_JOINTS
#undef SW_JOINT
};

inline constexpr std::size_t kCanonicalJointCount = 0
#define SW_JOINT(name) +1
    SW_CANONICAL_JOINTS
#undef SW_JOINT
    ;

constexpr std::size_t index(CanonicalJoint joint) {
  return static_cast<std::size_t>(joint);
}

// Side-relative joints: the same joint of the right or the left side.
enum class SideJoint : std::uint8_t {
#define SW_JOINT(name) name,
  SW_CANONICAL_SIDE_JOINTS()
#undef SW_JOINT
};
inline constexpr std::size_t kSideJointCount = 25;
constexpr std::size_t index(SideJoint joint) {
  return static_cast<std::size_t>(joint);
}
constexpr CanonicalJoint sideJoint(Side side, SideJoint joint) {
  return static_cast<CanonicalJoint>(
      (side == Side::Right ? index(CanonicalJoint::rCollar) : index(CanonicalJoint::lCollar)) +
      static_cast<std::size_t>(joint));
}
static_assert(index(CanonicalJoint::lCollar) - index(CanonicalJoint::rCollar) == kSideJointCount);
static_assert(sideJoint(Side::Left, SideJoint::PinkyTip) == CanonicalJoint::lPinkyTip);

// The proportions the canonical body is built from (kernel/data/canonical_body.json): heights
// above the floor and lengths as fractions of the standing height H, hand parts as fractions of
// the hand length.
struct CanonicalBodyProportions {
  // Drillis & Contini (1966): heights above the floor and lengths. The body centre is near the
  // standing centre of mass (the body frame's origin), the hip is the greater trochanter, the
  // shoulder the acromion; the shoulder width is biacromial.
  float bodyCentreHeight = 0, hipHeight = 0, kneeHeight = 0, ankleHeight = 0, footLength = 0;
  float shoulderHeight = 0, chinHeight = 0, eyeHeight = 0, navelHeight = 0;
  float upperArmLength = 0, forearmLength = 0, handLength = 0, shoulderWidth = 0;
  // Design estimates (no tabulated source): the shoulder joint centre medial of the acromion
  // (glenohumeralInset) and the height of the head's nod/tilt/turn pivot (atlasHeight) among them.
  float hipJointHalfSpacing = 0, glenohumeralInset = 0, atlasHeight = 0;
  float eyeForward = 0, eyeHalfSpacing = 0, chestFront = 0;
  // Fractions of hand length (Buchholz, Armstrong & Goldstein 1992): metacarpal, proximal and
  // distal for the thumb; proximal, middle and distal for the fingers (index to pinky).
  std::array<float, 3> thumbSegments{};
  std::array<std::array<float, 3>, 4> fingerSegments{};
  // Joint centres in the right wrist's frame, fractions of hand length: x palmar, y along the
  // hand (negative toward the fingers), z toward the thumb.
  std::array<std::array<float, 3>, 4> mcpPositions{};  // index to pinky
  std::array<float, 3> thumbCmcPosition{};
  std::array<float, 3> palmCenterPosition{};
};

// Reads a signwright.canonicalbody/1 document; every problem is reported with its JSON path.
Result<CanonicalBodyProportions> parseCanonicalBodyProportions(std::string_view text);
std::string_view bundledCanonicalBodyJson();
// The bundled proportions, read once.
const CanonicalBodyProportions& canonicalBodyProportions();

struct CanonicalBodyOptions {
  float height = 1.75f;  // metres, standing height; every segment scales with it
};

// The default reference body (1.75 m): built once, shared, never changes.
const Skeleton& canonicalSkeleton();

// Builds the canonical body at another height (for example to match a user's own body).
RawSkeleton canonicalRawSkeleton(const CanonicalBodyOptions& options = {});

// Landmarks of the canonical body in the body frame, metres, for location classes and docs.
struct CanonicalLandmarks {
  float height = 0.0f;
  float groundY = 0.0f;    // floor level (feet) relative to the body centre
  float shoulderY = 0.0f;  // shoulder (glenohumeral) joint height
  float shoulderHalfWidth = 0.0f;
  float chestFrontZ = 0.0f;  // front surface of the chest
  float chinY = 0.0f;
  float eyeY = 0.0f;
  float headTopY = 0.0f;
  float navelY = 0.0f;
  float hipY = 0.0f;
  float upperArmLength = 0.0f;
  float forearmLength = 0.0f;
  float handLength = 0.0f;
};
CanonicalLandmarks canonicalLandmarks(const CanonicalBodyOptions& options = {});

}  // namespace signwright
