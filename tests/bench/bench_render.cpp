// The renderer on headless llvmpipe (EGL surfaceless): a life-like 640x480 frame of the generated
// avatar signing, and a sign picker's refresh: 48 outline thumbnails of 128x128 drawn with one
// drawMany() into one atlas framebuffer. Both take the automatic level of detail, as the editor
// does (the counter "level" says which: 1 light for the frame, 2 thumbnail for the thumbnails).
// Both include posing and skinning on the CPU and end with glFinish (the GL work done, as before a
// swap); no pixels are read back.
//
// Budgets (issue 7, this 2-core machine): frame <= 16 ms; 48 thumbnails <= 40 ms together.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "bench_framebuffer.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "signwright/avatar_generated/generated_avatar.hpp"
#include "signwright/kernel/arm_ik.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/renderer_gl/camera_presets.hpp"
#include "signwright/renderer_gl/gl_renderer.hpp"
#include "signwright/renderer_gl/headless_context.hpp"

namespace {

using namespace signwright;

struct Fixture {
  std::unique_ptr<render::HeadlessGlContext> context;
  std::unique_ptr<avatar::GeneratedAvatar> avatar;
  render::GlRenderer renderer;

  Fixture() {
    auto made = render::HeadlessGlContext::create();
    if (!made.ok()) {
      std::fprintf(stderr, "bench_render: %s\n", made.error().message.c_str());
      std::exit(1);
    }
    context = std::move(made).value();
    auto body = avatar::GeneratedAvatar::create({});
    if (!body.ok()) {
      std::fprintf(stderr, "bench_render: %s\n", body.error().message.c_str());
      std::exit(1);
    }
    avatar = std::move(body).value();
    std::fprintf(stderr, "bench_render: %s\n", context->description().c_str());
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// A signing posture: the right hand before the chest in a hand shape, the left lower.
Posture signingPosture(int variant) {
  Posture posture = Posture::neutral();
  const float t = static_cast<float>(variant % 8) / 8.0f;
  ArmIkJob job;
  job.side = Side::Right;
  job.palmTarget = {-0.12f - 0.1f * t, 0.25f + 0.25f * t, 0.28f};
  job.palmNormal = glm::vec3(0.0f, 0.0f, 1.0f);
  job.fingerDirection = glm::vec3(0.0f, 1.0f, 0.0f);
  job.posture = &posture;
  job.Run();
  job.side = Side::Left;
  job.palmTarget = {0.15f, 0.15f, 0.25f};
  job.palmNormal = glm::vec3(-1.0f, 0.0f, 0.0f);
  job.fingerDirection = glm::vec3(0.0f, 0.0f, 1.0f);
  job.Run();
  // A different hand shape for each variant: fingers folded one by one.
  for (int digit = 1; digit <= 4; ++digit) {
    const bool folded = ((variant >> (digit - 1)) & 1) != 0;
    posture.finger(Side::Right, static_cast<Digit>(digit), FingerDof::McpFE) =
        folded ? 80.0f : 0.0f;
    posture.finger(Side::Right, static_cast<Digit>(digit), FingerDof::PipFE) =
        folded ? 95.0f : 0.0f;
    posture.finger(Side::Right, static_cast<Digit>(digit), FingerDof::DipFE) =
        folded ? 60.0f : 0.0f;
  }
  posture.thumb(Side::Right, ThumbDof::CmcAA) = (variant & 16) ? 35.0f : 5.0f;
  posture[Field::head_mouthID] = variant % 3;
  fillComputedFields(posture);
  return posture;
}

using bench::Framebuffer;

plugin::Scene sceneFor(const Posture& posture, std::size_t level, const char* style,
                       render::CameraPreset camera) {
  plugin::Scene scene;
  scene.bodyModel = fixture().avatar.get();
  scene.posture = &posture;
  scene.levelOfDetail = level;
  scene.style = style;
  scene.camera = render::presetCamera(camera, posture);
  scene.environment.minimum.y = canonicalLandmarks().groundY;
  return scene;
}

// The level of detail an automatic scene gets in a framebuffer `height` pixels tall (reported so
// that the figures say which mesh was drawn).
double automaticLevel(const plugin::Scene& scene, int height) {
  std::vector<float> spacings;
  for (std::size_t l = 0; l < scene.bodyModel->levelOfDetailCount(); ++l) {
    spacings.push_back(plugin::levelOfDetailSpacing(*scene.bodyModel->levelOfDetail(l)));
  }
  return static_cast<double>(
      plugin::chooseLevelOfDetail(spacings, plugin::pixelsPerMetre(scene.camera, height)));
}

void BM_LifelikeFrame640x480(benchmark::State& state) {
  Fixture& f = fixture();
  Framebuffer target(640, 480);
  const Posture posture = signingPosture(5);
  const plugin::Scene scene = sceneFor(posture, plugin::kAutomaticLevelOfDetail,
                                       render::kLifelikeStyle, render::CameraPreset::Front);
  const plugin::RenderTarget viewport{target.framebuffer, 0, 0, 640, 480};
  if (!f.renderer.draw(scene, viewport).ok()) state.SkipWithError("draw failed");
  glFinish();
  for (auto _ : state) {
    const Status drawn = f.renderer.draw(scene, viewport);
    benchmark::DoNotOptimize(drawn);
    glFinish();
  }
  state.counters["level"] = automaticLevel(scene, 480);
}
BENCHMARK(BM_LifelikeFrame640x480)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_OutlineThumbnails48x128(benchmark::State& state) {
  Fixture& f = fixture();
  constexpr int kColumns = 8, kRows = 6, kSize = 128;
  Framebuffer atlas(kColumns * kSize, kRows * kSize);
  std::vector<Posture> postures;
  for (int i = 0; i < kColumns * kRows; ++i) postures.push_back(signingPosture(i));
  std::vector<plugin::Scene> scenes;
  for (const Posture& posture : postures) {
    scenes.push_back(sceneFor(posture, plugin::kAutomaticLevelOfDetail, render::kOutlineStyle,
                              render::CameraPreset::Front));
  }
  std::vector<plugin::RenderTarget> cells;
  for (int i = 0; i < kColumns * kRows; ++i) {
    cells.push_back(
        {atlas.framebuffer, (i % kColumns) * kSize, (i / kColumns) * kSize, kSize, kSize});
  }
  // One drawMany() call, as the editor's sign picker makes.
  auto drawAll = [&] {
    const bool drawn = f.renderer.drawMany(scenes, cells).ok();
    glFinish();
    return drawn;
  };
  if (!drawAll()) state.SkipWithError("draw failed");
  for (auto _ : state) drawAll();
  state.counters["level"] = automaticLevel(scenes.front(), kSize);
}
BENCHMARK(BM_OutlineThumbnails48x128)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// For reference: the same life-like frame read back into memory (what `signwright render` does).
void BM_LifelikeImage640x480WithReadback(benchmark::State& state) {
  Fixture& f = fixture();
  const Posture posture = signingPosture(5);
  const plugin::Scene scene = sceneFor(posture, plugin::kAutomaticLevelOfDetail,
                                       render::kLifelikeStyle, render::CameraPreset::Front);
  for (auto _ : state) {
    auto image = f.renderer.drawImage(scene, 640, 480);
    benchmark::DoNotOptimize(image);
  }
}
BENCHMARK(BM_LifelikeImage640x480WithReadback)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
