// Avatars from files (plugins/avatar_gltf): the generated avatar's finest level (argument 0, about
// 96,000 triangles) and its light level (1, about 20,000) written by the glTF exporter as VRM 1.0
// files, then read back as avatars (the file
// parsed, the humanoid found, the meshes in the rest pose, the retargeting prepared, the level of
// detail copied out, as a renderer asks for it), and a life-like 640x480 frame of it signing on
// headless llvmpipe (posing with the retargeting and its arm IK, skinning, drawing, glFinish).
//
// The frame takes each mesh from the level of detail the renderer's automatic choice gives it
// (the coarser levels are the avatar file's simplified ones); `drawn` counts its triangles.
//
// Budgets (issue 24): loading a 50,000-triangle VRM <= 300 ms; the frame <= 16 ms.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "bench_framebuffer.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "signwright/avatar_gltf/gltf_avatar.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/renderer_gl/camera_presets.hpp"
#include "signwright/renderer_gl/gl_renderer.hpp"
#include "signwright/renderer_gl/headless_context.hpp"
#include "test_avatars.hpp"

namespace {

using namespace signwright;

[[noreturn]] void fail(const std::string& why) {
  std::fprintf(stderr, "bench_avatar_file: %s\n", why.c_str());
  std::exit(1);
}

struct Fixture {
  std::filesystem::path dir;
  std::filesystem::path files[2];  // the fine and the light level
  std::unique_ptr<render::HeadlessGlContext> context;
  std::unique_ptr<avatar::GltfAvatar> avatars[2];
  render::GlRenderer renderer;

  Fixture() {
    dir = test::makeTempDir("signwright-bench-avatar");
    auto& plugins = test::exportPlugins(SIGNWRIGHT_PLUGIN_DIR);
    for (int level = 0; level < 2; ++level) {
      files[level] = dir / (level == 0 ? "fine.vrm" : "light.vrm");
      if (Status written =
              test::exportAvatar(plugins, "vrm", files[level], {{"levelOfDetail", level}});
          !written) {
        fail(written.error().message);
      }
    }
    // The context after the plugins (whose renderer makes and leaves a context of its own).
    auto made = render::HeadlessGlContext::create();
    if (!made.ok()) fail(made.error().message);
    context = std::move(made).value();
    for (int level = 0; level < 2; ++level) {
      auto loaded = avatar::GltfAvatar::create({files[level].string()});
      if (!loaded.ok()) fail(loaded.error().message);
      avatars[level] = std::move(loaded).value();
      std::fprintf(stderr, "bench_avatar_file: %s\n",
                   avatars[level]->variants()[0].description.c_str());
    }
    std::fprintf(stderr, "bench_avatar_file: %s\n", context->description().c_str());
  }
  ~Fixture() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

std::size_t triangles(const plugin::LevelOfDetail& level) {
  std::size_t count = 0;
  for (const plugin::SkinnedMesh& mesh : level.meshes) count += mesh.indices.size() / 3;
  return count;
}

// The triangles the automatic level of detail draws in a viewport `height` pixels tall: each
// mesh from the level plugin::chooseMeshLevels gives it.
std::size_t drawnTriangles(const plugin::Scene& scene, int height) {
  plugin::LevelOfDetailSpacings measured;
  const plugin::BodyModel& model = *scene.bodyModel;
  const float pixelsPerMetre = plugin::pixelsPerMetre(scene.camera, height);
  const std::size_t body = plugin::chooseLevelOfDetail(*measured.of(model), pixelsPerMetre);
  const auto chosen = plugin::chooseMeshLevels(*measured.deviationsOf(model), body, pixelsPerMetre);
  std::size_t count = 0;
  for (std::size_t m = 0; m < chosen.size(); ++m)
    count += model.levelOfDetail(chosen[m])->meshes[m].indices.size() / 3;
  return chosen.empty() ? triangles(*model.levelOfDetail(body)) : count;
}

void BM_LoadVrm(benchmark::State& state) {
  Fixture& f = fixture();
  std::size_t count = 0;
  for (auto _ : state) {
    auto loaded = avatar::GltfAvatar::create({f.files[state.range(0)].string()});
    if (!loaded.ok()) {
      state.SkipWithError(loaded.error().message.c_str());
      return;
    }
    auto level = (*loaded)->levelOfDetail(0);
    count = level.ok() ? triangles(*level) : 0;
    benchmark::DoNotOptimize(count);
  }
  state.counters["triangles"] = static_cast<double>(count);
}
// The coarser levels of detail, made by simplification when a renderer first asks for them (the
// first frame of a file avatar): loading, then every level fetched.
void BM_LoadVrmWithItsLevelsOfDetail(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    auto loaded = avatar::GltfAvatar::create({f.files[state.range(0)].string()});
    if (!loaded.ok()) {
      state.SkipWithError(loaded.error().message.c_str());
      return;
    }
    for (std::size_t l = 0; l < (*loaded)->levelOfDetailCount(); ++l) {
      auto level = (*loaded)->levelOfDetail(l);
      benchmark::DoNotOptimize(level);
    }
  }
}
BENCHMARK(BM_LoadVrmWithItsLevelsOfDetail)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK(BM_LoadVrm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

using bench::Framebuffer;

void BM_LifelikeFrame640x480OfTheVrm(benchmark::State& state) {
  Fixture& f = fixture();
  Framebuffer target(640, 480);
  Posture posture = Posture::neutral();  // the right hand up before the chest, fingers bent
  posture[Dof::rShoulder_swingA] = 45.0f;
  posture[Dof::rShoulder_raiseA] = 20.0f;
  posture[Dof::rForearm_bendA] = 100.0f;
  posture[Dof::rForearm_rotateA] = 60.0f;
  posture[Dof::rHand_index_pipFE] = 70.0f;
  posture[Dof::rHand_middle_mcpFE] = 60.0f;
  posture[Dof::lForearm_bendA] = 40.0f;
  fillComputedFields(posture);
  plugin::Scene scene;
  scene.bodyModel = f.avatars[state.range(0)].get();
  scene.posture = &posture;
  scene.levelOfDetail = plugin::kAutomaticLevelOfDetail;  // as `render` draws it
  scene.style = render::kLifelikeStyle;
  scene.camera = render::presetCamera(render::CameraPreset::Front, posture);
  scene.environment.minimum.y = canonicalLandmarks().groundY;
  const plugin::RenderTarget viewport{target.framebuffer, 0, 0, 640, 480};
  if (Status drawn = f.renderer.draw(scene, viewport); !drawn) {
    state.SkipWithError(drawn.error().message.c_str());
    return;
  }
  glFinish();
  for (auto _ : state) {
    const Status drawn = f.renderer.draw(scene, viewport);
    benchmark::DoNotOptimize(drawn);
    glFinish();
  }
  auto level = scene.bodyModel->levelOfDetail(0);
  state.counters["triangles"] = level.ok() ? static_cast<double>(triangles(*level)) : 0.0;
  state.counters["drawn"] = static_cast<double>(drawnTriangles(scene, 480));
}
BENCHMARK(BM_LifelikeFrame640x480OfTheVrm)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
