#pragma once
// The OpenGL 3.3 core renderer (signwright::plugin::Renderer). It draws into whatever context is
// current on the calling thread: a Qt OpenGL widget's in the editor, a HeadlessGlContext on the
// command line and in tests. Functions come from libepoxy, which resolves them for EGL and GLX
// contexts alike, so both take the same code path.
//
// Styles:
//   lifelike   lit, smooth surfaces with per-material highlights, 4x multisampled;
//   outline    flat two-tone fills with lines along the meshes' contours (contours.hpp) and the
//              box's edges, rendered at twice the size and averaged down (fast and readable at
//              thumbnail size);
//   wireframe  the triangles' edges over hidden surfaces, multisampled.
// Each draws the environment box (floor with a grid and a soft shadow, walls) and the background
// colour where the box is not.
//
// GL objects belong to the context that was current when they were made; the renderer keeps one
// set per context (told apart by the current EGL or GLX context) and frees the current context's
// set in releaseGraphicsResources(). Skinning runs on the CPU (PosedBody): on Mesa's llvmpipe a
// dual-quaternion vertex shader costs more than the whole CPU skin.

#include <memory>

#include "signwright/kernel/plugin/renderer.hpp"

namespace signwright::render {

struct GlRendererOptions {
  int samples = 4;       // multisampling of lifelike and wireframe (clamped to GL_MAX_SAMPLES)
  int outlineScale = 1;  // supersampling factor of the outline style, 1..4 (its lines and
                         // tone borders are anti-aliased by themselves)
  // The outline's fills leave out triangles that cover no pixel centre of their single-sampled
  // framebuffer (most of a thumbnail's): the image is the same. false draws every triangle that
  // faces the camera (for checking that).
  bool cullSamplelessTriangles = true;
};

class GlRenderer final : public plugin::Renderer {
 public:
  explicit GlRenderer(GlRendererOptions options = {});
  ~GlRenderer() override;

  struct Impl;

 private:
  std::vector<plugin::RenderStyle> doStyles() const noexcept override;
  Status doDraw(const plugin::Scene& scene, const plugin::RenderTarget& target) noexcept override;
  Status doDrawMany(std::span<const plugin::Scene> scenes,
                    std::span<const plugin::RenderTarget> targets) noexcept override;
  Result<plugin::Image> doDrawImage(const plugin::Scene& scene, int width,
                                    int height) noexcept override;
  void doReleaseGraphicsResources() noexcept override;

  std::unique_ptr<Impl> impl_;
};

// The style ids, in styles() order.
inline constexpr const char* kLifelikeStyle = "lifelike";
inline constexpr const char* kOutlineStyle = "outline";
inline constexpr const char* kWireframeStyle = "wireframe";

}  // namespace signwright::render
