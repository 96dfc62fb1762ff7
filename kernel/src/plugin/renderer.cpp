#include "signwright/kernel/plugin/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "plugin_checks.hpp"

namespace signwright::plugin {
namespace {

bool isColour(glm::vec4 c) {
  return isFinite(c) && c.x >= 0 && c.x <= 1 && c.y >= 0 && c.y <= 1 && c.z >= 0 && c.z <= 1 &&
         c.w >= 0 && c.w <= 1;
}

Status checkSize(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSize || height > kMaxImageSize) {
    return Error{"size " + std::to_string(width) + "x" + std::to_string(height) +
                 " is outside 1x1 .. " + std::to_string(kMaxImageSize) + "x" +
                 std::to_string(kMaxImageSize)};
  }
  return {};
}

}  // namespace

Status validateScene(const Scene& scene, std::span<const RenderStyle> styles) {
  Problems problems;
  if (scene.bodyModel == nullptr) problems.add("scene.bodyModel: missing");
  if (scene.posture == nullptr) {
    problems.add("scene.posture: missing");
  } else if (Status finite = checkFinite(*scene.posture); !finite) {
    problems.add("scene." + finite.error().message);
  }
  if (scene.bodyModel != nullptr && scene.levelOfDetail != kAutomaticLevelOfDetail) {
    const std::size_t levels = scene.bodyModel->levelOfDetailCount();
    if (scene.levelOfDetail >= levels) {
      problems.add("scene.levelOfDetail: " + std::to_string(scene.levelOfDetail) +
                   " does not exist (the body model has " + std::to_string(levels) + ")");
    }
  }
  if (!scene.style.empty()) {
    bool known = false;
    std::vector<std::string> ids;
    for (const RenderStyle& style : styles) {
      known = known || style.id == scene.style;
      ids.push_back(style.id);
    }
    if (!known) {
      problems.add("scene.style: '" + scene.style + "' is not one of " + joinQuoted(ids));
    }
  }
  const Camera& camera = scene.camera;
  if (!isFinite(camera.position) || !isFinite(camera.target) || !isFinite(camera.up)) {
    problems.add("scene.camera: not finite");
  } else {
    const glm::vec3 view = camera.target - camera.position;
    if (glm::length(view) < 1e-6f) {
      problems.add("scene.camera: target equals position");
    } else if (glm::length(glm::cross(view, camera.up)) < 1e-6f * glm::length(view)) {
      problems.add("scene.camera.up: parallel to the view direction");
    }
  }
  if (!(camera.nearPlane > 0.0f && camera.farPlane > camera.nearPlane)) {
    problems.add("scene.camera: needs 0 < nearPlane < farPlane");
  }
  if (camera.orthographic
          ? !(camera.orthographicHeight > 0.0f)
          : !(camera.verticalFieldOfView > 0.0f && camera.verticalFieldOfView < 180.0f)) {
    problems.add(camera.orthographic
                     ? "scene.camera.orthographicHeight: must be > 0"
                     : "scene.camera.verticalFieldOfView: must be in (0, 180) degrees");
  }
  const EnvironmentBox& box = scene.environment;
  if (!isFinite(box.minimum) || !isFinite(box.maximum) || !(box.minimum.x < box.maximum.x) ||
      !(box.minimum.y < box.maximum.y) || !(box.minimum.z < box.maximum.z)) {
    problems.add("scene.environment: minimum must be below maximum on every axis");
  }
  if (!isColour(box.colour))
    problems.add("scene.environment.colour: each channel must be in [0, 1]");
  if (!isColour(scene.backgroundColour)) {
    problems.add("scene.backgroundColour: each channel must be in [0, 1]");
  }
  return problems.status();
}

std::vector<RenderStyle> Renderer::styles() const noexcept {
  return doStyles();
}

float pixelsPerMetre(const Camera& camera, int viewportHeight) {
  const float pixels = static_cast<float>(std::max(viewportHeight, 1));
  if (camera.orthographic) return pixels / std::max(camera.orthographicHeight, 1e-6f);
  const float distance = std::max(glm::length(camera.target - camera.position), camera.nearPlane);
  const float halfAngle = 0.5f * camera.verticalFieldOfView * 3.14159265f / 180.0f;
  return pixels / (2.0f * distance * std::tan(halfAngle));
}

std::size_t chooseLevelOfDetail(std::span<const float> spacings, float pixelsPerMetre,
                                float maxPixels) {
  std::size_t chosen = 0;
  for (std::size_t level = 0; level < spacings.size(); ++level) {
    if (spacings[level] * pixelsPerMetre <= maxPixels) chosen = level;
  }
  return chosen;
}

float levelOfDetailSpacing(const LevelOfDetail& level) {
  std::vector<float> lengths;
  for (const SkinnedMesh& mesh : level.meshes) {
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = mesh.indices[i + static_cast<std::size_t>(e)];
        const std::uint32_t b = mesh.indices[i + static_cast<std::size_t>((e + 1) % 3)];
        if (a < mesh.positions.size() && b < mesh.positions.size()) {
          lengths.push_back(glm::length(mesh.positions[a] - mesh.positions[b]));
        }
      }
    }
  }
  if (lengths.empty()) return 0.0f;
  auto middle = lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2);
  std::nth_element(lengths.begin(), middle, lengths.end());
  return *middle;
}

std::vector<std::size_t> chooseMeshLevels(std::span<const std::vector<float>> deviations,
                                          std::size_t level, float pixelsPerMetre,
                                          float maxPixels) {
  if (deviations.empty()) return {};
  std::vector<std::size_t> chosen(deviations.front().size(), level);
  for (std::size_t m = 0; m < chosen.size(); ++m) {
    for (std::size_t coarser = level + 1; coarser < deviations.size(); ++coarser) {
      const float deviation = m < deviations[coarser].size() ? deviations[coarser][m] : 0.0f;
      if (deviation > 0.0f && deviation * pixelsPerMetre <= maxPixels) chosen[m] = coarser;
    }
  }
  return chosen;
}

Result<const LevelOfDetailSpacings::Measured*> LevelOfDetailSpacings::measure(
    const BodyModel& model) {
  const std::string variant = model.selectedVariant();
  auto known = std::find_if(measured_.begin(), measured_.end(), [&](const Measured& m) {
    return m.model == &model && m.variant == variant;
  });
  if (known != measured_.end()) return &*known;
  Measured made{&model, variant, {}, {}};
  bool sameMeshes = true;
  std::vector<std::string> names;
  for (std::size_t level = 0; level < model.levelOfDetailCount(); ++level) {
    auto lod = model.levelOfDetail(level);
    if (!lod.ok()) return lod.error();
    made.perLevel.push_back(levelOfDetailSpacing(*lod));
    std::vector<std::string> these;
    std::vector<float> deviations;
    for (const SkinnedMesh& mesh : lod->meshes) {
      these.push_back(mesh.name);
      deviations.push_back(mesh.deviation);
    }
    if (level == 0) names = these;
    sameMeshes = sameMeshes && these == names;
    made.deviations.push_back(std::move(deviations));
  }
  if (!sameMeshes) made.deviations.clear();
  measured_.push_back(std::move(made));
  return &measured_.back();
}

Result<std::span<const float>> LevelOfDetailSpacings::of(const BodyModel& model) {
  auto measured = measure(model);
  if (!measured.ok()) return measured.error();
  return std::span<const float>((*measured)->perLevel);
}

Result<std::span<const std::vector<float>>> LevelOfDetailSpacings::deviationsOf(
    const BodyModel& model) {
  auto measured = measure(model);
  if (!measured.ok()) return measured.error();
  return std::span<const std::vector<float>>((*measured)->deviations);
}

namespace {

Status checkTarget(const RenderTarget& target) {
  if (Status size = checkSize(target.width, target.height); !size) {
    return Error{"target: " + size.error().message};
  }
  if (target.x < 0 || target.y < 0) {
    return Error{"target: the viewport origin must not be negative"};
  }
  return {};
}

}  // namespace

Status Renderer::draw(const Scene& scene, const RenderTarget& target) noexcept {
  if (Status valid = validateScene(scene, doStyles()); !valid) return valid;
  if (Status usable = checkTarget(target); !usable) return usable;
  return doDraw(scene, target);
}

Status Renderer::drawMany(std::span<const Scene> scenes,
                          std::span<const RenderTarget> targets) noexcept {
  if (scenes.size() != targets.size()) {
    return Error{std::to_string(scenes.size()) + " scenes for " + std::to_string(targets.size()) +
                 " targets: give one target per scene"};
  }
  if (scenes.empty()) return {};
  const std::vector<RenderStyle> styles = doStyles();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string where = "scenes[" + std::to_string(i) + "]: ";
    if (Status valid = validateScene(scenes[i], styles); !valid) {
      return Error{where + valid.error().message};
    }
    if (Status usable = checkTarget(targets[i]); !usable) {
      return Error{where + usable.error().message};
    }
  }
  return doDrawMany(scenes, targets);
}

Status Renderer::doDrawMany(std::span<const Scene> scenes,
                            std::span<const RenderTarget> targets) noexcept {
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (Status drawn = doDraw(scenes[i], targets[i]); !drawn) {
      return Error{"scenes[" + std::to_string(i) + "]: " + drawn.error().message};
    }
  }
  return {};
}

Result<Image> Renderer::drawImage(const Scene& scene, int width, int height) noexcept {
  if (Status valid = validateScene(scene, doStyles()); !valid) return valid.error();
  if (Status size = checkSize(width, height); !size) return size.error();
  auto image = doDrawImage(scene, width, height);
  if (!image.ok()) return image;
  const std::size_t expected =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
  if (image->width != width || image->height != height || image->rgba.size() != expected) {
    return Error{"the renderer answered a " + std::to_string(image->width) + "x" +
                 std::to_string(image->height) + " image of " + std::to_string(image->rgba.size()) +
                 " bytes for " + std::to_string(width) + "x" + std::to_string(height)};
  }
  return image;
}

void Renderer::releaseGraphicsResources() noexcept {
  doReleaseGraphicsResources();
}

}  // namespace signwright::plugin
