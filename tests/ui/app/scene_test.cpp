// Scenes and frames (ui/app/render_session.hpp) without a GL context: the room goes where the body
// is, colours become linear, contact sheets are laid out, and frame times cover the timeline.
#include <gtest/gtest.h>

#include "signwright/app/render_session.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::app {
namespace {

TEST(ComposeScene, TheRoomFollowsTheBodyWithTheFloorUnderItsFeet) {
  Posture posture = Posture::neutral();
  fillComputedFields(posture);
  const plugin::Scene still = composeScene(nullptr, posture, plugin::Camera{}, SceneLook{});
  Posture moved = posture;
  moved.setCenter(posture.center() + glm::vec3(0.5f, 0.2f, -0.3f));
  fillComputedFields(moved);
  SceneLook look;
  look.style = "outline";
  look.room = false;
  look.levelOfDetail = 1;
  const plugin::Scene scene = composeScene(nullptr, moved, plugin::Camera{}, look);
  EXPECT_EQ(scene.posture, &moved);
  EXPECT_EQ(scene.style, "outline");
  EXPECT_FALSE(scene.environment.visible);
  EXPECT_EQ(scene.levelOfDetail, 1u);
  const glm::vec3 shift = scene.environment.maximum - still.environment.maximum;
  EXPECT_NEAR(shift.x, 0.5f, 1e-6f);
  EXPECT_NEAR(shift.y, 0.2f, 1e-6f);
  EXPECT_NEAR(shift.z, -0.3f, 1e-6f);
  EXPECT_NEAR(scene.environment.minimum.y, canonicalLandmarks().groundY + moved.center().y, 1e-6f);
}

TEST(SrgbToLinear, MatchesTheStandardCurve) {
  EXPECT_FLOAT_EQ(srgbToLinear(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgbToLinear(1.0f), 1.0f);
  EXPECT_NEAR(srgbToLinear(0.5f), 0.21404f, 1e-5f);
  EXPECT_NEAR(srgbToLinear(0.04f), 0.04f / 12.92f, 1e-7f);
}

TEST(ContactSheet, HasAboutOneAndAHalfTimesAsManyColumnsAsRows) {
  ContactSheetLayout layout;
  auto size = contactSheetSize(60, layout);
  ASSERT_TRUE(size) << size.error().message;
  EXPECT_EQ(layout.columns, 10u);  // ceil(sqrt(60 * 1.4)) = 10, so 6 rows
  EXPECT_EQ(size->first, 10 * (200 + 6) + 6);
  ContactSheetLayout few;
  few.columns = 8;
  auto small = contactSheetSize(3, few);
  ASSERT_TRUE(small);
  EXPECT_EQ(few.columns, 3u) << "no more columns than shapes";
  ContactSheetLayout huge;
  huge.cellWidth = huge.cellHeight = 4000;
  EXPECT_FALSE(contactSheetSize(60, huge));
  EXPECT_FALSE(contactSheetSize(0, few));
}

TEST(FrameTimes, StartAtTheStartAndStopAtOrBeforeTheEnd) {
  const auto times = frameTimes(0.5, 1.5, 4.0);
  ASSERT_EQ(times.size(), 5u);
  EXPECT_DOUBLE_EQ(times.front(), 0.5);
  EXPECT_DOUBLE_EQ(times.back(), 1.5);
  EXPECT_EQ(frameTimes(0.0, 0.99, 2.0).size(), 2u);
  EXPECT_EQ(frameTimes(1.0, 1.0, 30.0).size(), 1u);
}

}  // namespace
}  // namespace signwright::app
