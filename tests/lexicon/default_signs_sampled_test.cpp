// Every sign of the default lexicon sampled at 21 times, as `signwright sign sample` and render
// sample it, looked at as a signer would: the arms move as a person's do.
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "default_lexicon_suite.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/gesture_sampler.hpp"
#include "signwright/kernel/sign_document.hpp"

namespace signwright::lexicon::test {
namespace {

class DefaultSignsSampled : public DefaultLexiconSuite {};

constexpr int kSamples = 21;

// One sampled posture: the sign, the time, the joints' positions in the body frame.
struct Sample {
  std::string gloss;
  double time = 0.0;
  std::array<glm::vec3, kCanonicalJointCount> joints{};
  glm::vec3 joint(Side side, SideJoint joint) const {
    return joints[index(sideJoint(side, joint))];
  }
};

// Calls `check` for every default sign at 21 evenly spaced times, first and last included.
void forEachSample(Lexicon& lexicon, const LexiconContent& content,
                   const std::function<void(const Sample&)>& check) {
  auto resolver = lexicon.resolver();
  for (const SignEntry& sign : content.signs) {
    SignJsonOptions options;
    options.requireFormat = false;
    auto document = signFromJson(sign.document, options);
    ASSERT_TRUE(document) << sign.gloss << ": " << document.error().message;
    auto timeline = flattenSign(*document, resolver.get());
    ASSERT_TRUE(timeline) << sign.gloss << ": " << timeline.error().message;
    auto track = GestureTrack::build(timeline->toGesture());
    ASSERT_TRUE(track) << sign.gloss << ": " << track.error().message;
    for (int i = 0; i < kSamples; ++i) {
      Sample sample;
      sample.gloss = sign.gloss + " (" + sign.language + ")";
      sample.time = track->startTime() +
                    (track->endTime() - track->startTime()) * i / static_cast<double>(kSamples - 1);
      Posture posture = sampleGesture(*track, sample.time);
      // The body frame: the body's own place and turn left out.
      posture.setCenter(glm::vec3(0.0f));
      posture.setOrientation(glm::vec3(0.0f));
      std::array<glm::mat4, kCanonicalJointCount> world{};
      fillComputedFields(posture, world);
      for (std::size_t j = 0; j < kCanonicalJointCount; ++j)
        sample.joints[j] = glm::vec3(world[j][3]);
      check(sample);
    }
  }
}

// A hand below the top of the head never needs an elbow above its shoulder: signers keep the
// elbow down and forward (the swivel of the arm IK) even for a hand at the forehead.
TEST_F(DefaultSignsSampled, NoElbowAboveItsShoulderWhileTheHandIsBelowTheHeadTop) {
  const float headTop = canonicalLandmarks().headTopY;
  int checked = 0;
  forEachSample(*lexicon_, *content_, [&](const Sample& sample) {
    for (const Side side : {Side::Right, Side::Left}) {
      const glm::vec3 hand = sample.joint(side, SideJoint::PalmCenter);
      if (hand.y >= headTop) continue;
      ++checked;
      const float shoulder = sample.joint(side, SideJoint::Shoulder).y;
      const float elbow = sample.joint(side, SideJoint::Elbow).y;
      EXPECT_LE(elbow, shoulder) << sample.gloss << " at " << sample.time << " s, "
                                 << (side == Side::Right ? "right" : "left") << " elbow "
                                 << (elbow - shoulder) * 100.0f << " cm above the shoulder";
    }
  });
  EXPECT_GT(checked, 85 * kSamples);
}

// The hand's joints: the wrist and every joint after it in the side's list (thumb and fingers).
std::vector<SideJoint> handJoints() {
  std::vector<SideJoint> joints;
  for (std::size_t j = index(SideJoint::Wrist); j < kSideJointCount; ++j) {
    if (j != index(SideJoint::PalmCenter)) joints.push_back(static_cast<SideJoint>(j));
  }
  return joints;
}

// The hands never pass through each other: touching fingers keep their centres about 1.5 cm
// apart, so two joints of different hands closer than 1 cm are inside each other.
TEST_F(DefaultSignsSampled, NoJointOfOneHandWithinACentimetreOfTheOther) {
  const std::vector<SideJoint> joints = handJoints();
  ASSERT_EQ(joints.size(), 21u);
  float closest = 1.0f;
  std::string where;
  forEachSample(*lexicon_, *content_, [&](const Sample& sample) {
    for (const SideJoint r : joints) {
      for (const SideJoint l : joints) {
        const float d = glm::distance(sample.joint(Side::Right, r), sample.joint(Side::Left, l));
        EXPECT_GE(d, 0.01f) << sample.gloss << " at " << sample.time << " s: right joint "
                            << static_cast<int>(r) << " and left joint " << static_cast<int>(l)
                            << " " << d * 100.0f << " cm apart";
        if (d < closest) {
          closest = d;
          where = sample.gloss + " at " + std::to_string(sample.time) + " s";
        }
      }
    }
  });
  // Some sign brings the hands into contact (FAMILY's thumbs, LEARN's fingers on the palm).
  EXPECT_LT(closest, 0.03f) << where;
}

}  // namespace
}  // namespace signwright::lexicon::test
