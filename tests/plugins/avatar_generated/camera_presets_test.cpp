// Named cameras: front, side and three-quarter views of the signing space that follow the body,
// and hand close-ups that follow the hand.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "avatar_test_support.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/renderer_gl/camera_presets.hpp"

namespace signwright {
namespace {

using render::CameraPreset;

TEST(CameraPresets, NamesRoundTripAndUnknownNamesAreRefused) {
  for (CameraPreset preset : render::kCameraPresets) {
    EXPECT_EQ(render::parseCameraPreset(render::cameraPresetName(preset)), preset);
  }
  EXPECT_FALSE(render::parseCameraPreset("top"));
  EXPECT_EQ(render::cameraPresetList(), "front, side, threeQuarter, rightHand, leftHand");
}

TEST(CameraPresets, FrontSideAndThreeQuarterLookAtTheSignerFromWhereTheySay) {
  const Posture posture = Posture::neutral();
  const plugin::Camera front = render::presetCamera(CameraPreset::Front, posture);
  const plugin::Camera side = render::presetCamera(CameraPreset::Side, posture);
  const plugin::Camera three = render::presetCamera(CameraPreset::ThreeQuarter, posture);
  const glm::vec3 f = glm::normalize(front.position - front.target);
  const glm::vec3 s = glm::normalize(side.position - side.target);
  const glm::vec3 t = glm::normalize(three.position - three.target);
  EXPECT_GT(f.z, 0.99f);   // in front (+Z: where the signer faces)
  EXPECT_LT(s.x, -0.99f);  // from the signer's right (-X)
  EXPECT_GT(t.z, 0.7f);    // in front and to the right
  EXPECT_LT(t.x, -0.4f);
  // The signing space: between the hips and the top of the head.
  EXPECT_GT(front.target.y, 0.1f);
  EXPECT_LT(front.target.y, 0.6f);
}

TEST(CameraPresets, FollowTheBodyWhenItMovesAndTurns) {
  Posture posture = Posture::neutral();
  posture.setCenter({1.0f, 0.0f, -2.0f});
  posture.setOrientation({0.0f, 90.0f, 0.0f});  // facing +X
  const plugin::Camera front = render::presetCamera(CameraPreset::Front, posture);
  const glm::vec3 view = glm::normalize(front.position - front.target);
  EXPECT_GT(view.x, 0.99f);
  EXPECT_NEAR(front.target.x, 1.0f + 0.10f, 0.02f);
  EXPECT_NEAR(front.target.z, -2.0f, 0.02f);
}

TEST(CameraPresets, HandCamerasLookAtTheirHandFromClose) {
  const Posture posture = test::armAt({-0.25f, 0.40f, 0.25f}, {0, 0, 1}, {0, 1, 0}, Side::Right);
  Posture computed = posture;
  fillComputedFields(computed);
  const glm::vec3 right = computed.computed.palmCenter[0];
  const glm::vec3 left = computed.computed.palmCenter[1];
  const plugin::Camera r = render::presetCamera(CameraPreset::RightHand, posture);
  const plugin::Camera l = render::presetCamera(CameraPreset::LeftHand, posture);
  EXPECT_LT(glm::length(r.target - right), 0.06f);
  EXPECT_LT(glm::length(l.target - left), 0.06f);
  EXPECT_LT(glm::length(r.position - r.target), 1.0f);
  EXPECT_GT((r.position - r.target).z, 0.0f);  // from the front, never through the body
}

}  // namespace
}  // namespace signwright
