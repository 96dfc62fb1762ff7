// Location classes: boundaries from the canonical body and classification (the queries with
// counts on both backends are location_backends.cpp).
#include <gtest/gtest.h>

#include <set>

#include "lexicon_test_support.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::lexicon::test {
namespace {

TEST(LocationBoundaries, ComeFromTheCanonicalBody) {
  const CanonicalLandmarks l = canonicalLandmarks();
  const LocationBoundaries& b = canonicalBoundaries();
  EXPECT_FLOAT_EQ(b.handLowMid, l.navelY);
  EXPECT_FLOAT_EQ(b.handMidHigh, l.shoulderY);
  EXPECT_FLOAT_EQ(b.chestFrontZ, l.chestFrontZ);
  EXPECT_FLOAT_EQ(b.depthCloseMid, 0.5f * l.handLength);
  EXPECT_FLOAT_EQ(b.depthMidFar, l.forearmLength + 0.5f * l.handLength);
  EXPECT_FLOAT_EQ(b.acrossCloseMiddle, 0.5f * l.shoulderHalfWidth);
  EXPECT_FLOAT_EQ(b.elbowLowMid, l.shoulderY - 2.0f / 3.0f * l.upperArmLength);
  EXPECT_FLOAT_EQ(b.elbowMidHigh, l.shoulderY - 1.0f / 3.0f * l.upperArmLength);
  // A taller body has proportionally higher boundaries.
  const LocationBoundaries tall =
      LocationBoundaries::fromLandmarks(canonicalLandmarks({.height = 2.0f}));
  EXPECT_NEAR(tall.handMidHigh / b.handMidHigh, 2.0 / 1.75, 1e-5);
}

TEST(LocationKey, NumbersEveryOneOf6561CombinationsOnce) {
  std::set<int> keys;
  for (int key = 0; key < kLocationCombinationCount; ++key) {
    const LocationClasses classes = locationFromKey(key);
    EXPECT_EQ(locationKey(classes), key);
    keys.insert(key);
  }
  EXPECT_EQ(keys.size(), 6561u);
}

PostureComputed computedAt(glm::vec3 rightPalm, glm::vec3 rightElbow, glm::vec3 leftPalm,
                           glm::vec3 leftElbow) {
  PostureComputed computed;
  computed.palmCenter = {rightPalm, leftPalm};
  computed.elbowCenter = {rightElbow, leftElbow};
  computed.valid = true;
  return computed;
}

TEST(LocationClassification, ValuesOnABoundaryBelongToTheClassAbove) {
  const LocationBoundaries& b = canonicalBoundaries();
  const glm::vec3 elbow(0.0f, b.elbowLowMid, 0.0f);
  const glm::vec3 palm(-b.acrossCloseMiddle, b.handMidHigh, b.chestFrontZ + b.depthMidFar);
  const LocationClasses classes = classifyLocations(computedAt(palm, elbow, palm, elbow));
  const SideLocation& right = classes.side(Side::Right);
  EXPECT_EQ(right.hand.height, HeightClass::High);
  EXPECT_EQ(right.hand.depth, DepthClass::Far);
  EXPECT_EQ(right.hand.across, AcrossClass::Middle) << "on the own-side boundary: farther across";
  EXPECT_EQ(right.elbowHeight, HeightClass::Mid);
  // The same palm is on the far side for the left hand: across is mirrored.
  EXPECT_EQ(classes.side(Side::Left).hand.across, AcrossClass::Far);
  const glm::vec3 below(-0.3f, b.handLowMid - 0.001f, b.chestFrontZ + b.depthCloseMid - 0.001f);
  const SideLocation low =
      classifyLocations(computedAt(below, glm::vec3(0, b.elbowLowMid - 0.001f, 0), below, elbow))
          .side(Side::Right);
  EXPECT_EQ(low.hand.height, HeightClass::Low);
  EXPECT_EQ(low.hand.depth, DepthClass::Close);
  EXPECT_EQ(low.hand.across, AcrossClass::Close);
  EXPECT_EQ(low.elbowHeight, HeightClass::Low);
}

TEST(LocationClassification, NeutralAndReachingPostures) {
  Posture neutral = Posture::neutral();
  fillComputedFields(neutral);
  const LocationClasses rest = classifyLocations(neutral.computed);
  for (Side side : {Side::Right, Side::Left}) {
    EXPECT_EQ(rest.side(side).hand,
              (HandLocation{AcrossClass::Close, DepthClass::Close, HeightClass::Low}));
    EXPECT_EQ(rest.side(side).elbowHeight, HeightClass::Low);
  }
  // The right arm reaching forward a little above shoulder height: far, high, elbow high.
  Posture reach = Posture::neutral();
  reach[Dof::rShoulder_swingA] = 100.0f;
  fillComputedFields(reach);
  const SideLocation forward = classifyLocations(reach.computed).side(Side::Right);
  EXPECT_EQ(forward.hand.depth, DepthClass::Far);
  EXPECT_EQ(forward.hand.height, HeightClass::High);
  EXPECT_EQ(forward.elbowHeight, HeightClass::High);
  // The right hand across the chest toward the left shoulder: far across.
  Posture cross = Posture::neutral();
  cross[Dof::rShoulder_raiseA] = -20.0f;
  cross[Dof::rShoulder_swingA] = 40.0f;
  cross[Dof::rShoulder_rotateA] = 50.0f;
  cross[Dof::rForearm_bendA] = 90.0f;
  fillComputedFields(cross);
  ASSERT_GT(cross.computed.palmCenter[0].x, canonicalBoundaries().acrossCloseMiddle);
  EXPECT_EQ(classifyLocations(cross.computed).side(Side::Right).hand.across, AcrossClass::Far);
}

TEST(LocationQueryText, ParsesClassesAndAll) {
  SideLocationQuery query;
  ASSERT_TRUE(parseHandQuery("all,far,low", query));
  EXPECT_FALSE(query.across);
  EXPECT_EQ(query.depth, DepthClass::Far);
  EXPECT_EQ(query.height, HeightClass::Low);
  ASSERT_TRUE(parseHandQuery("Middle,ALL,high", query));
  EXPECT_EQ(query.across, AcrossClass::Middle);
  ASSERT_TRUE(parseElbowQuery("mid", query));
  EXPECT_EQ(query.elbowHeight, HeightClass::Mid);
  ASSERT_TRUE(parseElbowQuery("all", query));
  EXPECT_FALSE(query.elbowHeight);

  const Status short_ = parseHandQuery("far,low", query);
  ASSERT_FALSE(short_);
  EXPECT_NE(short_.error().message.find("expected ACROSS,DEPTH,HEIGHT"), std::string::npos);
  const Status words = parseHandQuery("left,deep,low", query);
  ASSERT_FALSE(words);
  EXPECT_EQ(words.error().message,
            "across 'left': expected close, middle, far or all\ndepth 'deep': expected far, mid, "
            "close or all");
  EXPECT_FALSE(parseElbowQuery("top", query));
}

// Random arm postures: both shoulders and elbows over their useful ranges.
// Location queries on both backends: location_backends.cpp.

}  // namespace
}  // namespace signwright::lexicon::test
