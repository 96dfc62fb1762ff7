#include "signwright/kernel/body_collision.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "signwright/kernel/arm_ik.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/gesture_sampler.hpp"

namespace signwright {
namespace {

// Puts a palm centre at `target` (body frame) with the palm facing `normal`, fingers forward
// unless told.
void reach(Posture& posture, Side side, glm::vec3 target, glm::vec3 normal,
           glm::vec3 fingers = {0.0f, 0.0f, 1.0f}) {
  ArmIkJob job;
  job.side = side;
  job.palmTarget = target;
  job.palmNormal = normal;
  job.fingerDirection = fingers;
  job.posture = &posture;
  ASSERT_TRUE(job.Run());
}

glm::vec3 palm(Posture posture, Side side) {
  fillComputedFields(posture);
  return posture.computed.palmCenter[sideIndex(side)];
}

// Both palms in one place in front of the chest, facing each other: the hands are inside each
// other.
Posture palmsTogether(float gap) {
  Posture posture = Posture::neutral();
  reach(posture, Side::Right, {-gap / 2, 0.2f, 0.3f}, {1.0f, 0.0f, 0.0f});
  reach(posture, Side::Left, {gap / 2, 0.2f, 0.3f}, {-1.0f, 0.0f, 0.0f});
  return posture;
}

TEST(KeepApart, LeavesAPostureWhoseHandsTouchNothingAlone) {
  Posture posture = Posture::neutral();
  EXPECT_EQ(deepestOverlap(posture), 0.0f);
  const Posture before = posture;
  EXPECT_TRUE(keepApart(posture).empty());
  EXPECT_TRUE(posture.sameValues(before));
  // Palms 10 cm apart do not touch either.
  Posture apart = palmsTogether(0.10f);
  EXPECT_EQ(deepestOverlap(apart), 0.0f);
  EXPECT_TRUE(keepApart(apart).empty());
}

TEST(KeepApart, MovesBothHandsOutOfEachOtherJustToContact) {
  // Palm centres 1 cm apart, where touching palms keep about 2.2 cm.
  Posture posture = palmsTogether(0.01f);
  const float depth = deepestOverlap(posture);
  ASSERT_GT(depth, 0.01f);
  const glm::vec3 right = palm(posture, Side::Right);
  const glm::vec3 left = palm(posture, Side::Left);
  const std::vector<CollisionMove> moves = keepApart(posture);
  EXPECT_LE(deepestOverlap(posture), KeepApartOptions{}.tolerance + 1e-4f);
  // Each hand went half the way, in opposite directions: the right toward the signer's right.
  ASSERT_GE(moves.size(), 2u);
  glm::vec3 rightOffset(0.0f), leftOffset(0.0f);
  for (const CollisionMove& move : moves) {
    const bool isRight = move.side == Side::Right;
    (isRight ? rightOffset : leftOffset) += move.offset;
    EXPECT_EQ(move.part.rfind(isRight ? "right " : "left ", 0), 0u) << move.part;
    EXPECT_EQ(move.obstacle.rfind(isRight ? "left " : "right ", 0), 0u) << move.obstacle;
    EXPECT_GT(move.depth, 0.0f);
  }
  EXPECT_LT(rightOffset.x, 0.0f);
  EXPECT_GT(leftOffset.x, 0.0f);
  EXPECT_NEAR(glm::length(rightOffset), glm::length(leftOffset), 1e-3f);
  const glm::vec3 movedRight = palm(posture, Side::Right) - right;
  const glm::vec3 movedLeft = palm(posture, Side::Left) - left;
  EXPECT_NEAR(glm::distance(movedRight, rightOffset), 0.0f, 0.002f);
  EXPECT_NEAR(glm::distance(movedLeft, leftOffset), 0.0f, 0.002f);
  // Contact stays contact: they went just out of each other (at least the depth they were in;
  // the thumbs, which stand out of the palm, decide how far), so they touch: 3 mm closer and they
  // are inside each other again.
  const float travelled = glm::length(rightOffset) + glm::length(leftOffset);
  EXPECT_GE(travelled, depth - 1e-4f);
  EXPECT_LE(travelled, 0.1f);
  Posture closer = posture;
  const glm::vec3 inward(0.003f, 0.0f, 0.0f);
  reach(closer, Side::Right, palm(posture, Side::Right) + inward, {1.0f, 0.0f, 0.0f});
  EXPECT_GT(deepestOverlap(closer), 0.001f) << "3 mm closer the hands are inside each other";
}

TEST(KeepApart, MovesAHandOutOfTheHead) {
  Posture posture = Posture::neutral();
  // The palm on the mouth, fingers up: the palm centre lies inside the face.
  reach(posture, Side::Right, {-0.01f, 0.62f, 0.07f}, {0.0f, 0.0f, -1.0f}, {0.0f, 1.0f, 0.0f});
  ASSERT_NEAR(palm(posture, Side::Right).z, 0.07f, 0.005f);
  ASSERT_GT(deepestOverlap(posture), 0.01f);
  const std::vector<CollisionMove> moves = keepApart(posture);
  ASSERT_FALSE(moves.empty());
  EXPECT_EQ(moves[0].side, Side::Right);
  EXPECT_TRUE(moves[0].obstacle == "head" || moves[0].obstacle == "face") << moves[0].obstacle;
  EXPECT_LE(deepestOverlap(posture), KeepApartOptions{}.tolerance + 1e-4f);
  EXPECT_GT(palm(posture, Side::Right).z, 0.08f) << "out in front of the face";
}

// The sampler keeps the hands apart in every in-between and says so; switched off, the hands of
// the same gesture pass through each other.
TEST(KeepApart, TheSamplerKeepsInBetweensApartAndRecordsTheMoves) {
  Gesture gesture;
  gesture.keyframes = {{0.0, palmsTogether(0.20f)}, {1.0, palmsTogether(-0.20f)}};
  auto track = GestureTrack::build(gesture);
  ASSERT_TRUE(track) << track.error().message;
  std::vector<CollisionMove> moves;
  const Posture kept = sampleGesture(*track, 0.5, &moves);
  EXPECT_FALSE(moves.empty());
  EXPECT_LE(deepestOverlap(kept), KeepApartOptions{}.tolerance + 1e-4f);
  Posture through = Posture::neutral();
  GestureSampleJob job{&*track, 0.5, &through};
  job.keepHandsApart = false;
  ASSERT_TRUE(job.Run());
  EXPECT_GT(deepestOverlap(through), 0.01f);
  // Where nothing overlaps the record is empty.
  sampleGesture(*track, 0.0, &moves);
  EXPECT_TRUE(moves.empty());
}

}  // namespace
}  // namespace signwright
