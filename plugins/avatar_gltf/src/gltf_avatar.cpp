#include "signwright/avatar_gltf/gltf_avatar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "avatar_face.hpp"
#include "gltf_scene.hpp"
#include "humanoid_map.hpp"
#include "retarget.hpp"
#include "signwright/kernel/plugin/mesh_cache.hpp"
#include "signwright/kernel/plugin/plugin_interface.hpp"
#include "simplify.hpp"

namespace signwright::avatar {
namespace {

constexpr float kPi = 3.14159265358979323846f;

glm::vec3 position(const glm::mat4& m) {
  return glm::vec3(m[3]);
}

// The turn that stands the avatar up (+Y) and faces it forward (+Z, its left toward +X), in
// quarter turns, from its hips, head and shoulders at rest.
glm::quat uprightFacing(const std::vector<glm::mat4>& world, const HumanoidMap& map) {
  auto at = [&](CanonicalJoint j) {
    return position(world[static_cast<std::size_t>(map.joint[index(j)])]);
  };
  auto snap = [](glm::vec3 v) {
    const glm::vec3 a = glm::abs(v);
    if (a.x >= a.y && a.x >= a.z) return glm::vec3(v.x > 0 ? 1 : -1, 0, 0);
    if (a.y >= a.z) return glm::vec3(0, v.y > 0 ? 1 : -1, 0);
    return glm::vec3(0, 0, v.z > 0 ? 1 : -1);
  };
  const glm::vec3 up = snap(at(CanonicalJoint::head) - at(CanonicalJoint::torso));
  glm::vec3 left = at(CanonicalJoint::lShoulder) - at(CanonicalJoint::rShoulder);
  left = snap(left - glm::dot(left, up) * up);
  if (glm::abs(glm::dot(left, up)) > 0.5f) return glm::quat(1, 0, 0, 0);
  const glm::vec3 forward = glm::cross(left, up);  // +X left, +Y up: forward is +Z
  // The rotation taking (left, up, forward) onto (+X, +Y, +Z).
  const glm::mat3 from(left, up, forward);
  return glm::normalize(glm::quat_cast(glm::transpose(from)));
}

std::string formatName(BoneMapSource source) {
  switch (source) {
    case BoneMapSource::Vrm0:
      return "VRM 0.x";
    case BoneMapSource::Vrm1:
      return "VRM 1.0";
    case BoneMapSource::Names:
      return "glTF";
  }
  return "glTF";
}

std::string metaName(const nlohmann::json& doc) {
  if (!doc.contains("extensions") || !doc["extensions"].is_object()) return "";
  const nlohmann::json& e = doc["extensions"];
  for (auto [extension, key] : {std::pair{"VRMC_vrm", "name"}, std::pair{"VRM", "title"}}) {
    if (e.contains(extension) && e[extension].is_object() && e[extension].contains("meta") &&
        e[extension]["meta"].is_object() && e[extension]["meta"].contains(key) &&
        e[extension]["meta"][key].is_string()) {
      return e[extension]["meta"][key].get<std::string>();
    }
  }
  return "";
}

// The joints that stand for canonical joints take the canonical names, so that whatever looks for
// a joint by its canonical name (posture fk, exporters) finds it; a file's own joint already named
// so but standing for nothing is renamed "<name>#<joint>".
void nameCanonicalJoints(plugin::BodySkeleton& skeleton, const HumanoidMap& map) {
  const auto names = canonicalSkeleton().names();
  std::vector<bool> canonical(skeleton.joints.size(), false);
  for (std::size_t c = 0; c < kCanonicalJointCount; ++c) {
    if (map.joint[c] >= 0) canonical[static_cast<std::size_t>(map.joint[c])] = true;
  }
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    std::string& name = skeleton.joints[j].name;
    if (!canonical[j] && std::find(names.begin(), names.end(), name) != names.end()) {
      name += "#" + std::to_string(j);
    }
  }
  for (std::size_t c = 0; c < kCanonicalJointCount; ++c) {
    if (map.joint[c] >= 0) skeleton.joints[static_cast<std::size_t>(map.joint[c])].name = names[c];
  }
}

// A file without palm joints gets one per hand (no mesh follows it), where the retargeting puts
// the palm centre: rPalmCenter and lPalmCenter are then the palms for every avatar.
void addPalmCentres(plugin::BodySkeleton& skeleton, HumanoidMap& map, const Retarget& retarget) {
  for (Side side : {Side::Right, Side::Left}) {
    const CanonicalJoint palm = sideJoint(side, SideJoint::PalmCenter);
    if (map.joint[index(palm)] >= 0) continue;
    const int hand = map.joint[index(sideJoint(side, SideJoint::Wrist))];
    const std::vector<glm::mat4> world = restWorld(skeleton);
    const float scale = glm::length(glm::vec3(world[static_cast<std::size_t>(hand)][0]));
    plugin::BodyJoint joint;
    joint.name = std::string(canonicalSkeleton().names()[index(palm)]);
    joint.parent = hand;
    joint.rest.translation = retarget.palmLocal(side) / (scale > 0.0f ? scale : 1.0f);
    joint.inverseBind =
        glm::inverse(world[static_cast<std::size_t>(hand)] * plugin::jointMatrix(joint.rest));
    map.joint[index(palm)] = static_cast<int>(skeleton.joints.size());
    skeleton.joints.push_back(std::move(joint));
  }
}

}  // namespace

struct GltfAvatar::State {
  GltfScene scene;
  HumanoidMap map;
  std::vector<std::string> missing;
  std::unique_ptr<Retarget> retarget;
  plugin::CharacterVariant variant;
  // The coarser levels of detail, simplified from the file's meshes when first asked for, or read
  // from the mesh cache folder (none: no cache) where an earlier run left them.
  std::mutex coarserMutex;
  std::vector<plugin::LevelOfDetail> coarser;
  std::optional<std::filesystem::path> cacheDirectory;

  std::vector<plugin::LevelOfDetail> cachedOrSimplified(const plugin::LevelOfDetail& fine) const {
    if (!cacheDirectory) return simplifiedLevels(fine, kSimplifyTolerances);
    static const std::string simplifier =
        plugin::libraryIdentity(reinterpret_cast<const void*>(&GltfAvatar::create));
    plugin::MeshCacheKey key;
    key.add("avatar-gltf levels").add(fine).add(simplifier);
    for (float tolerance : kSimplifyTolerances) key.add(std::to_string(tolerance));
    const std::filesystem::path file =
        plugin::meshCacheFile(*cacheDirectory, variant.id, key.value());
    if (auto cached = plugin::readMeshCache(file, key.value());
        cached && cached->size() == std::size(kSimplifyTolerances)) {
      return std::move(*cached);
    }
    std::vector<plugin::LevelOfDetail> made = simplifiedLevels(fine, kSimplifyTolerances);
    plugin::writeMeshCache(file, key.value(), made);  // an unwritable cache only costs time
    return made;
  }
  AvatarFace face;
  glm::quat headRest{1, 0, 0, 0};
  std::array<glm::quat, 2> eyeRest{};  // world rotations at rest: [0] right eye, [1] left eye
};

Result<std::unique_ptr<GltfAvatar>> GltfAvatar::create(const GltfAvatarOptions& options) {
  return plugin::guarded("avatar file", [&]() -> Result<std::unique_ptr<GltfAvatar>> {
    if (options.file.empty()) return Error{"no avatar file given (the configuration's 'file')"};
    const std::filesystem::path file(options.file);
    auto fail = [&](const std::string& why) { return Error{file.string() + ": " + why}; };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return fail("no such file");
    auto scene = readGltfScene(file);
    if (!scene.ok()) return fail(scene.error().message);
    auto state = std::make_unique<State>();
    state->scene = std::move(scene).value();
    GltfScene& s = state->scene;
    if (s.meshes.empty()) return fail("it has no triangle mesh to draw");
    if (s.skeleton.joints.size() > std::numeric_limits<std::uint16_t>::max())
      return fail("it has more nodes than a body model's joints take");
    auto map = findHumanoid(s);
    if (!map.ok()) return fail(map.error().message);
    state->map = std::move(map).value();

    // Placed in the body frame: upright, facing +Z, the hips above the origin, the feet on the
    // floor.
    std::vector<glm::mat4> world = restWorld(s.skeleton);
    const glm::quat turn = uprightFacing(world, state->map);
    float lowest = std::numeric_limits<float>::max();
    for (const plugin::SkinnedMesh& mesh : s.meshes) {
      for (const glm::vec3& p : mesh.positions) lowest = std::min(lowest, (turn * p).y);
    }
    const glm::vec3 hips =
        turn *
        position(world[static_cast<std::size_t>(state->map.joint[index(CanonicalJoint::torso)])]);
    const glm::vec3 shift(-hips.x, canonicalLandmarks().groundY - lowest, -hips.z);
    for (plugin::BodyJoint& joint : s.skeleton.joints) {
      if (joint.parent >= 0) continue;
      joint.rest.translation = turn * joint.rest.translation + shift;
      joint.rest.rotation = glm::normalize(turn * joint.rest.rotation);
    }
    for (plugin::SkinnedMesh& mesh : s.meshes) {
      for (glm::vec3& p : mesh.positions) p = turn * p + shift;
      for (glm::vec3& n : mesh.normals) n = turn * n;
    }
    for (plugin::MorphTarget& target : s.morphTargets) {
      for (glm::vec3& d : target.positionDeltas) d = turn * d;
    }
    world = restWorld(s.skeleton);
    for (std::size_t j = 0; j < world.size(); ++j)
      s.skeleton.joints[j].inverseBind = glm::inverse(world[j]);
    if (Status valid = plugin::validateSkeleton(s.skeleton); !valid.ok())
      return fail(valid.error().message);

    if (options.cacheDirectory.empty()) {
      state->cacheDirectory = plugin::defaultMeshCacheDirectory("avatar-gltf");
    } else if (options.cacheDirectory != "none") {
      state->cacheDirectory = std::filesystem::path(options.cacheDirectory);
    }
    state->missing = lackingParts(state->map);
    nameCanonicalJoints(s.skeleton, state->map);
    addPalmCentres(s.skeleton, state->map, Retarget(s.skeleton, state->map));
    state->retarget = std::make_unique<Retarget>(s.skeleton, state->map);
    auto face = AvatarFace::read(s.document, s.morphNames, defaultFaceMap());
    if (!face.ok()) return fail(face.error().message);
    state->face = std::move(face).value();
    world = restWorld(s.skeleton);
    auto restRotation = [&](CanonicalJoint j) {
      const int joint = state->map.joint[index(j)];
      return joint < 0 ? glm::quat(1, 0, 0, 0) : rotationOf(world[static_cast<std::size_t>(joint)]);
    };
    state->headRest = restRotation(CanonicalJoint::head);
    state->eyeRest = {restRotation(CanonicalJoint::rEye), restRotation(CanonicalJoint::lEye)};
    const std::string stem = file.stem().string();
    state->variant.id = stem.empty() ? "avatar" : stem;
    const std::string meta = metaName(s.document);
    state->variant.name = meta.empty() ? state->variant.id : meta;
    std::string description = formatName(state->map.source) + " humanoid from " +
                              file.filename().string() + ", " + std::to_string(s.triangles) +
                              " triangles, " + std::to_string(s.skeleton.joints.size()) + " joints";
    if (!state->missing.empty()) {
      description += "; lacks: ";
      for (std::size_t m = 0; m < state->missing.size(); ++m)
        description += (m ? ", " : "") + state->missing[m];
    }
    state->variant.description = std::move(description);
    return std::unique_ptr<GltfAvatar>(new GltfAvatar(std::move(state)));
  });
}

GltfAvatar::GltfAvatar(std::unique_ptr<State> state) : state_(std::move(state)) {}
GltfAvatar::~GltfAvatar() = default;

BoneMapSource GltfAvatar::boneMapSource() const {
  return state_->map.source;
}

int GltfAvatar::jointFor(CanonicalJoint canonical) const {
  return state_->map.joint[index(canonical)];
}

const std::vector<std::string>& GltfAvatar::missingParts() const {
  return state_->missing;
}

const std::vector<std::string>& GltfAvatar::facialFeaturesLacking() const {
  return state_->face.lacking();
}

std::string GltfAvatar::facialFeatureSource(std::string_view channel) const {
  return state_->face.channelSource(channel);
}

std::vector<std::string> GltfAvatar::expressionNames() const {
  return state_->face.expressionNames();
}

std::string GltfAvatar::lookAtType() const {
  switch (state_->face.lookAt().kind) {
    case LookAtKind::Bone:
      return "bone";
    case LookAtKind::Expression:
      return "expression";
    case LookAtKind::None:
      break;
  }
  return "";
}

float GltfAvatar::armScale(Side side) const {
  return state_->retarget->armScale(side);
}

glm::vec3 GltfAvatar::palmCentre(Side side, std::span<const glm::mat4> world) const {
  return state_->retarget->palmCentre(side, world);
}

std::vector<plugin::CharacterVariant> GltfAvatar::doVariants() const noexcept {
  return {state_->variant};
}

std::string GltfAvatar::doSelectedVariant() const noexcept {
  return state_->variant.id;
}

Status GltfAvatar::doSelectVariant(std::string_view id) noexcept {
  if (id == state_->variant.id) return {};
  return Error{"variant '" + std::string(id) + "' is not this avatar file's ('" +
               state_->variant.id + "')"};
}

Result<plugin::BodySkeleton> GltfAvatar::doSkeleton() const noexcept {
  return plugin::guarded("skeleton",
                         [&]() -> Result<plugin::BodySkeleton> { return state_->scene.skeleton; });
}

std::size_t GltfAvatar::doJointCount() const noexcept {
  return state_->scene.skeleton.joints.size();
}

Status GltfAvatar::doPose(const Posture& posture,
                          std::span<plugin::JointTransform> local) const noexcept {
  return plugin::guarded("pose", [&]() -> Status {
    const AvatarFace& face = state_->face;
    if (face.lookAt().kind == LookAtKind::None) {
      // Without a lookAt the eye bones follow the canonical eyes.
      state_->retarget->pose(posture, local);
      return {};
    }
    Posture ahead = posture;
    ahead[Dof::head_gazeTurnA] = 0.0f;
    ahead[Dof::head_gazeRaiseA] = 0.0f;
    state_->retarget->pose(ahead, local);
    if (face.lookAt().kind == LookAtKind::Bone) aimEyes(posture, local);
    return {};
  });
}

std::size_t GltfAvatar::doLevelOfDetailCount() const noexcept {
  return 1 + std::size(kSimplifyTolerances);
}

Result<plugin::LevelOfDetail> GltfAvatar::doLevelOfDetail(std::size_t level) const noexcept {
  return plugin::guarded("level of detail", [&]() -> Result<plugin::LevelOfDetail> {
    plugin::LevelOfDetail fine;
    fine.meshes = state_->scene.meshes;
    fine.morphTargets = state_->scene.morphTargets;
    if (level == 0) return fine;
    if (level >= doLevelOfDetailCount())
      return Error{"level of detail " + std::to_string(level) + " of " +
                   std::to_string(doLevelOfDetailCount())};
    std::lock_guard lock(state_->coarserMutex);
    if (state_->coarser.empty()) state_->coarser = state_->cachedOrSimplified(fine);
    return state_->coarser[level - 1];
  });
}

std::vector<std::string> GltfAvatar::doMorphTargetNames() const noexcept {
  return state_->scene.morphNames;
}

// A bone lookAt: each eye bone turns from its rest, in the head's frame, by the angles the
// file's range maps make of the posture's gaze (about the head's up axis, then its left-right
// axis).
void GltfAvatar::aimEyes(const Posture& posture, std::span<plugin::JointTransform> local) const {
  const int head = state_->map.joint[index(CanonicalJoint::head)];
  std::vector<glm::mat4> world(local.size());
  state_->retarget->world(local, world);
  const glm::quat headTurn =
      rotationOf(world[static_cast<std::size_t>(head)]) * glm::inverse(state_->headRest);
  const auto angles = state_->face.eyeAngles(posture);
  const CanonicalJoint eyes[2] = {CanonicalJoint::rEye, CanonicalJoint::lEye};
  for (std::size_t e = 0; e < 2; ++e) {
    const int joint = state_->map.joint[index(eyes[e])];
    if (joint < 0) continue;
    const auto j = static_cast<std::size_t>(joint);
    const glm::quat gaze = glm::angleAxis(glm::radians(angles[e].first), glm::vec3(0, 1, 0)) *
                           glm::angleAxis(glm::radians(-angles[e].second), glm::vec3(1, 0, 0));
    const int parent = state_->scene.skeleton.joints[j].parent;
    const glm::quat parentRotation =
        parent < 0 ? glm::quat(1, 0, 0, 0) : rotationOf(world[static_cast<std::size_t>(parent)]);
    local[j].rotation =
        glm::normalize(glm::inverse(parentRotation) * headTurn * gaze * state_->eyeRest[e]);
  }
}

// The facial features through the file's expressions and morph targets (avatar_face.hpp).
Status GltfAvatar::doMorphWeights(const Posture& posture, std::span<float> weights) const noexcept {
  return plugin::guarded("morph weights", [&]() -> Status {
    state_->face.morphWeights(posture, weights);
    return {};
  });
}

// The kernel's choices, named as it names them; a value is shown when the file shows the
// channels it asks for (both eyes' for a brow or a lid).
Result<std::vector<plugin::FacialChoice>> GltfAvatar::doFacialChoices() const noexcept {
  return plugin::guarded("facial choices", [&]() -> Result<std::vector<plugin::FacialChoice>> {
    std::vector<plugin::FacialChoice> choices = plugin::canonicalFacialChoices();
    const std::span<const std::string_view> channels = faceChannelNames();
    auto has = [&](std::string_view channel) {
      return !state_->face.channelSource(channel).empty();
    };
    auto sided = [&](std::string_view stem) {
      return has(std::string(stem) + "Right") && has(std::string(stem) + "Left");
    };
    for (plugin::FacialChoice& choice : choices) {
      if (choice.value == 0) continue;
      const auto v = static_cast<std::size_t>(choice.value);
      switch (choice.part) {
        case plugin::FacialPart::Expression:
          choice.shown = has(channels[v - 1]);
          break;
        case plugin::FacialPart::Brow:
          choice.shown = sided(v == 1 ? "browRaised" : "browFurrowed");
          break;
        case plugin::FacialPart::Lid:
          choice.shown = sided(v == 1 ? "lidWide" : v == 2 ? "lidSquint" : "lidClosed");
          break;
        case plugin::FacialPart::Lips:
          choice.shown = has(v == 1 ? "lipsRounded" : v == 2 ? "lipsStretched" : "lipsPressed");
          break;
        case plugin::FacialPart::Opening:
          choice.shown = has("mouthOpen");
          break;
        case plugin::FacialPart::Cheeks:
          choice.shown = has("cheeksPuffed");
          break;
      }
    }
    return choices;
  });
}

}  // namespace signwright::avatar
