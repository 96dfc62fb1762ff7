// The zoo's renderer: draws, on the CPU, a dot of 3x3 pixels at each joint of the posed body model
// over the background colour, seen through the scene's camera. It has no GL code, so it draws
// offscreen only; draw() into a GL framebuffer says so.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "signwright/kernel/plugin/export.hpp"

namespace {

using signwright::Error;
using signwright::Result;
using signwright::Status;
using namespace signwright::plugin;

std::uint8_t toByte(float channel) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(channel, 0.0f, 1.0f) * 255.0f));
}

class DotsRenderer final : public Renderer {
 public:
  explicit DotsRenderer(int dotSize) : dotSize_(dotSize) {}

 private:
  std::vector<RenderStyle> doStyles() const noexcept override {
    return {{"dots", "Dots", "a dot at every joint"}, {"inverse", "Inverse dots", "white dots"}};
  }

  Status doDraw(const Scene&, const RenderTarget&) noexcept override {
    return Error{"the zoo renderer has no OpenGL code: it draws offscreen only (drawImage)"};
  }

  Result<Image> doDrawImage(const Scene& scene, int width, int height) noexcept override {
    return guarded("drawImage", [&]() -> Result<Image> {
      auto skeleton = scene.bodyModel->skeleton();
      if (!skeleton.ok()) return skeleton.error();
      std::vector<JointTransform> local(scene.bodyModel->jointCount());
      if (Status posed = scene.bodyModel->pose(*scene.posture, local); !posed) return posed.error();

      const Camera& camera = scene.camera;
      const float aspect = static_cast<float>(width) / static_cast<float>(height);
      const glm::mat4 view = glm::lookAt(camera.position, camera.target, camera.up);
      const glm::mat4 projection =
          camera.orthographic
              ? glm::ortho(-camera.orthographicHeight * aspect / 2,
                           camera.orthographicHeight * aspect / 2, -camera.orthographicHeight / 2,
                           camera.orthographicHeight / 2, camera.nearPlane, camera.farPlane)
              : glm::perspective(glm::radians(camera.verticalFieldOfView), aspect, camera.nearPlane,
                                 camera.farPlane);

      Image image;
      image.width = width;
      image.height = height;
      image.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
      const glm::vec4 background = scene.backgroundColour;
      for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
        image.rgba[p] = toByte(background.x);
        image.rgba[p + 1] = toByte(background.y);
        image.rgba[p + 2] = toByte(background.z);
        image.rgba[p + 3] = toByte(background.w);
      }
      const std::uint8_t dot = scene.style == "inverse" ? 255 : 0;

      std::vector<glm::mat4> world(local.size());
      for (std::size_t j = 0; j < local.size(); ++j) {
        const JointTransform& t = local[j];
        const glm::mat4 matrix = glm::translate(glm::mat4(1.0f), t.translation) *
                                 glm::mat4_cast(t.rotation) * glm::scale(glm::mat4(1.0f), t.scale);
        const int parent = skeleton->joints[j].parent;
        world[j] = parent < 0 ? matrix : world[static_cast<std::size_t>(parent)] * matrix;
        const glm::vec4 clip = projection * view * world[j][3];
        if (clip.w <= 0.0f) continue;
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        // Rows run from the top of the image.
        const int cx =
            static_cast<int>(std::floor((ndc.x * 0.5f + 0.5f) * static_cast<float>(width)));
        const int cy =
            static_cast<int>(std::floor((0.5f - ndc.y * 0.5f) * static_cast<float>(height)));
        const int half = dotSize_ / 2;
        for (int y = cy - half; y <= cy + half; ++y) {
          for (int x = cx - half; x <= cx + half; ++x) {
            if (x < 0 || y < 0 || x >= width || y >= height) continue;
            const std::size_t p = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                   static_cast<std::size_t>(x)) *
                                  4;
            image.rgba[p] = image.rgba[p + 1] = image.rgba[p + 2] = dot;
            image.rgba[p + 3] = 255;
          }
        }
      }
      return image;
    });
  }

  void doReleaseGraphicsResources() noexcept override {}

  int dotSize_;
};

Result<std::unique_ptr<DotsRenderer>> createDotsRenderer(const PluginContext& context) {
  const int dotSize = context.configuration.at("dotSize").get<int>();
  if (dotSize < 1 || dotSize % 2 == 0) {
    return Error{"configuration.dotSize: " + std::to_string(dotSize) +
                 " is not an odd number of pixels"};
  }
  return std::make_unique<DotsRenderer>(dotSize);
}

}  // namespace

SIGNWRIGHT_PLUGIN_RENDERER(createDotsRenderer)
