#pragma once
// The renderer interface: draws a scene (a body model in a posture, the environment box, the
// background colour, a camera) in one of the renderer's styles, into the OpenGL context that is
// current on the calling thread, or offscreen into an image. The kernel includes no GL header:
// framebuffers are plain object names.
//
// GL objects a renderer makes belong to the context that was current when it made them; the host
// calls releaseGraphicsResources() with that context current before destroying it. A renderer makes
// no GL call in its factory, so creating one needs no context.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/plugin/plugin_interface.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

#define SIGNWRIGHT_RENDERER_INTERFACE_ID "org.signwright.Renderer/3"

namespace signwright::plugin {

struct RenderStyle {
  std::string id;  // stable: "lifelike", "outline", "wireframe"
  std::string name;
  std::string description;
};

struct Camera {
  glm::vec3 position{0.0f, 0.3f, 2.5f};  // world, metres
  glm::vec3 target{0.0f, 0.3f, 0.0f};    // the point looked at; differs from position
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // not parallel to target - position
  bool orthographic = false;
  float verticalFieldOfView = 30.0f;  // degrees, (0, 180), perspective cameras
  float orthographicHeight = 2.0f;    // metres seen vertically, > 0, orthographic cameras
  float nearPlane = 0.05f;            // metres, > 0
  float farPlane = 50.0f;             // metres, > nearPlane
};

// The room around the signer (floor and walls) that makes depth readable.
struct EnvironmentBox {
  bool visible = true;
  glm::vec3 minimum{-1.5f, -1.0f, -1.5f};  // world, metres; below maximum on every axis
  glm::vec3 maximum{1.5f, 1.5f, 1.5f};
  glm::vec4 colour{0.85f, 0.85f, 0.85f, 1.0f};  // linear RGBA, each in [0, 1]
};

// Scene::levelOfDetail for "as fine as this view needs": the renderer takes the coarsest level
// that looks the same at the size the body is drawn (chooseLevelOfDetail below).
inline constexpr std::size_t kAutomaticLevelOfDetail = static_cast<std::size_t>(-1);

struct Scene {
  const BodyModel* bodyModel = nullptr;  // not owned; required; used only during the call
  const Posture* posture = nullptr;      // not owned; required
  // < bodyModel->levelOfDetailCount(), or kAutomaticLevelOfDetail.
  std::size_t levelOfDetail = kAutomaticLevelOfDetail;
  EnvironmentBox environment;
  glm::vec4 backgroundColour{1.0f, 1.0f, 1.0f, 1.0f};  // linear RGBA, each in [0, 1]
  Camera camera;      // several views (front, side) are several draws into several viewports
  std::string style;  // a RenderStyle id; empty for the renderer's first style
};

// Where draw() renders: a viewport of a framebuffer of the current context.
struct RenderTarget {
  std::uint32_t framebuffer = 0;  // GL framebuffer object name; 0 for the context's default one
  int x = 0;                      // viewport origin, pixels from the lower left corner, >= 0
  int y = 0;
  int width = 0;  // pixels, in [1, kMaxImageSize]
  int height = 0;
  // The caller's promise that the framebuffer's pixels in this rectangle are still the ones this
  // renderer drew at the last draw into this target (the same framebuffer, place and size):
  // nothing else drew there since. A renderer may then redraw only what changed (a clip's frames
  // from one camera). False is always safe.
  bool keepsLastDraw = false;
};

inline constexpr int kMaxImageSize = 16384;

// Pixels read back from an offscreen draw.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, rows from the top, sRGB 8 bit
};

class Renderer : public PluginInterface {
 public:
  static constexpr std::string_view kInterfaceId = SIGNWRIGHT_RENDERER_INTERFACE_ID;
  static constexpr PluginKind kKind = PluginKind::Renderer;

  // The styles this renderer draws; at least one.
  std::vector<RenderStyle> styles() const noexcept;
  // Draws into `target` of the current context. Checks the scene (required pointers, level of
  // detail, style, camera, box, colours) and the target first.
  Status draw(const Scene& scene, const RenderTarget& target) noexcept;
  // Draws scenes[i] into targets[i] for every i, as that many draw() calls in order would, so
  // that a renderer can share work between them (a sign picker's thumbnails: one pass for all
  // their surfaces, then one for all their lines). Checks every scene and target first and
  // draws nothing when one is bad (the message names its index).
  Status drawMany(std::span<const Scene> scenes, std::span<const RenderTarget> targets) noexcept;
  // Draws offscreen at width x height and reads the pixels back (a GL renderer needs a current
  // context; a surfaceless one will do).
  Result<Image> drawImage(const Scene& scene, int width, int height) noexcept;
  // Frees the GL objects made in the current context.
  void releaseGraphicsResources() noexcept;

 private:
  virtual std::vector<RenderStyle> doStyles() const noexcept = 0;
  virtual Status doDraw(const Scene& scene, const RenderTarget& target) noexcept = 0;
  // Called with checked scenes and targets of the same, non-zero count. By default, doDraw()
  // each in turn, stopping at the first failure.
  virtual Status doDrawMany(std::span<const Scene> scenes,
                            std::span<const RenderTarget> targets) noexcept;
  virtual Result<Image> doDrawImage(const Scene& scene, int width, int height) noexcept = 0;
  virtual void doReleaseGraphicsResources() noexcept = 0;
};

// How many pixels a metre at the camera's target covers in a viewport `viewportHeight` pixels
// tall (perspective: at the target's distance; orthographic: everywhere).
float pixelsPerMetre(const Camera& camera, int viewportHeight);

// Automatic level of detail. `spacings` holds each level's typical distance between neighbouring
// vertices in metres (finest level first, coarser after); the answer is the coarsest level whose
// spacing covers at most `maxPixels` pixels at `pixelsPerMetre`, or 0 when none is that fine.
// With smooth normals, edges of three and a half pixels show no facets on a silhouette or in the
// shading (compared by eye on the generated avatar's levels at 480 to 520 pixels tall and at
// 128x128); a finer mesh only costs time.
inline constexpr float kLevelOfDetailPixels = 3.5f;
std::size_t chooseLevelOfDetail(std::span<const float> spacings, float pixelsPerMetre,
                                float maxPixels = kLevelOfDetailPixels);

// The typical spacing of a level: the median length of its triangles' edges, metres.
float levelOfDetailSpacing(const LevelOfDetail& level);

// Each mesh's level under the automatic choice: `level` (the body's, from chooseLevelOfDetail),
// or the coarsest level after it whose mesh states a deviation (SkinnedMesh::deviation, indexed
// [level][mesh]) of at most `maxPixels` at `pixelsPerMetre`. A whole-body view needs the body's
// and the face's triangles where the hands' are below a pixel: at 640x480 (416 px/m) the
// generated avatar's hands draw from its thumbnail level (adult-female-medium: 2.0 mm from the
// finest surface, 0.85 px), the rest from the light one; a third fewer triangles to draw.
inline constexpr float kDeviationPixels = 1.0f;
std::vector<std::size_t> chooseMeshLevels(std::span<const std::vector<float>> deviations,
                                          std::size_t level, float pixelsPerMetre,
                                          float maxPixels = kDeviationPixels);

// Each level's spacing per body model and variant, measured once (measuring fetches every level,
// which may generate it), for chooseLevelOfDetail.
class LevelOfDetailSpacings {
 public:
  // The spacings of `model`'s levels (finest first) for its selected variant; valid until the
  // next call.
  Result<std::span<const float>> of(const BodyModel& model);
  // The deviations of `model`'s meshes, [level][mesh], for chooseMeshLevels; none (an empty
  // span) when its levels do not have the same meshes. Valid until the next call.
  Result<std::span<const std::vector<float>>> deviationsOf(const BodyModel& model);

 private:
  struct Measured {
    const BodyModel* model = nullptr;
    std::string variant;
    std::vector<float> perLevel;
    std::vector<std::vector<float>> deviations;
  };
  Result<const Measured*> measure(const BodyModel& model);
  std::vector<Measured> measured_;
};

// The checks draw() and drawImage() apply to a scene, given the renderer's styles.
Status validateScene(const Scene& scene, std::span<const RenderStyle> styles);

}  // namespace signwright::plugin
