// RenderSession::renderNext, the frames of a clip drawn one ahead of the one given back: with the
// OpenGL renderer (draws into framebuffers; llvmpipe rasterizes one frame while the next is
// posed) and with the zoo's dots renderer (offscreen only), every frame is the image render()
// draws of it, in order, none lost at the end.
#include <gtest/gtest.h>

#include "export_fixture.hpp"
#include "signwright/app/render_session.hpp"

namespace signwright::app::test_export {
namespace {

// The right elbow bending a little more each frame.
std::vector<Posture> bending(std::size_t count) {
  std::vector<Posture> frames;
  for (std::size_t f = 0; f < count; ++f) {
    Posture posture = Posture::neutral();
    posture[Dof::rForearm_bendA] = 20.0f + 15.0f * static_cast<float>(f);
    frames.push_back(posture);
  }
  return frames;
}

// Each frame drawn by render(), then the same frames by renderNext() and finishFrames().
void expectSameFrames(RenderSession& session, bool oneBehind, int width, int height) {
  const std::vector<Posture> frames = bending(4);
  SceneLook look;
  look.style = session.styles().front().id;
  std::vector<RgbaImage> expected;
  for (const Posture& posture : frames) {
    auto image = session.render(posture, look, render::CameraPreset::Front, width, height);
    ASSERT_TRUE(image) << image.error().message;
    expected.push_back(std::move(image).value());
  }
  ASSERT_NE(expected.front().rgba, expected.back().rgba);  // the frames differ
  std::vector<RgbaImage> got;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    auto image = session.renderNext(frames[f], look, render::CameraPreset::Front, width, height);
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_EQ(image->has_value(), !oneBehind || f > 0) << "frame " << f;
    if (*image) got.push_back(std::move(**image));
  }
  auto last = session.finishFrames();
  ASSERT_TRUE(last) << last.error().message;
  EXPECT_EQ(last->has_value(), oneBehind);
  if (*last) got.push_back(std::move(**last));
  auto none = session.finishFrames();  // nothing is left
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->has_value());
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t f = 0; f < got.size(); ++f) {
    EXPECT_EQ(got[f].width, width);
    EXPECT_EQ(got[f].height, height);
    EXPECT_TRUE(got[f].rgba == expected[f].rgba) << "frame " << f;
  }
}

TEST(RenderFrames, TheOpenGlRendererGivesEachFrameOneBehindAsRenderDrawsIt) {
  auto session =
      RenderSession::open(registryIn(SIGNWRIGHT_PLUGIN_DIR), "org.signwright.avatar.generated",
                          "org.signwright.renderer.gl");
  ASSERT_TRUE(session) << session.error().message;
  expectSameFrames(**session, true, 160, 120);
  // Another clip of another size, after the first.
  expectSameFrames(**session, true, 96, 128);
}

TEST(RenderFrames, AnOffscreenOnlyRendererGivesEachFrameAtOnce) {
  auto session = RenderSession::open(zooRegistry(), kStickFigure, kDots);
  ASSERT_TRUE(session) << session.error().message;
  expectSameFrames(**session, false, 64, 48);
}

TEST(RenderFrames, ASizeOutOfRangeIsRefused) {
  auto session = RenderSession::open(zooRegistry(), kStickFigure, kDots);
  ASSERT_TRUE(session) << session.error().message;
  auto refused =
      (*session)->renderNext(Posture::neutral(), SceneLook{}, render::CameraPreset::Front, 0, 48);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("image size"), std::string::npos);
}

}  // namespace
}  // namespace signwright::app::test_export
