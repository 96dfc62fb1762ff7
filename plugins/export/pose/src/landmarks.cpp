// Where MediaPipe Holistic's landmarks are on a Signwright body (README.md, "Landmarks").
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <nlohmann/json.hpp>

#include "signwright/export/export_common.hpp"
#include "signwright/export_pose/pose_export.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::exporting::pose {

std::string_view embeddedMediapipeFace();

namespace {

using J = CanonicalJoint;

// The face model's landmarks the pose landmarks take (MediaPipe's face mesh numbering).
constexpr std::size_t kNoseTip = 1;
constexpr std::size_t kRightEyeOuter = 33, kRightEyeInner = 133, kRightEyeUpper = 159,
                      kRightEyeLower = 145;
constexpr std::size_t kLeftEyeOuter = 263, kLeftEyeInner = 362, kLeftEyeUpper = 386,
                      kLeftEyeLower = 374;
constexpr std::size_t kRightCheekSide = 234, kLeftCheekSide = 454;  // beside the ears
constexpr std::size_t kMouthRight = 61, kMouthLeft = 291;

// MediaPipe Hands' 21 points as canonical joints of one side.
constexpr std::array<SideJoint, kHandPoints> kHandJoints = {
    SideJoint::Wrist,     SideJoint::ThumbCMC,  SideJoint::ThumbMCP,  SideJoint::ThumbIP,
    SideJoint::ThumbTip,  SideJoint::IndexMCP,  SideJoint::IndexPIP,  SideJoint::IndexDIP,
    SideJoint::IndexTip,  SideJoint::MiddleMCP, SideJoint::MiddlePIP, SideJoint::MiddleDIP,
    SideJoint::MiddleTip, SideJoint::RingMCP,   SideJoint::RingPIP,   SideJoint::RingDIP,
    SideJoint::RingTip,   SideJoint::PinkyMCP,  SideJoint::PinkyPIP,  SideJoint::PinkyDIP,
    SideJoint::PinkyTip};

glm::vec3 position(const glm::mat4& m) {
  return glm::vec3(m[3]);
}

glm::vec3 transformPoint(const glm::mat4& m, glm::vec3 p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

// A face landmark bound to one vertex of the avatar's head.
struct FacePoint {
  glm::vec3 bind{0.0f};  // model space, bind pose
  std::array<std::uint16_t, plugin::kMaxJointInfluences> joints{};
  glm::vec4 weights{0.0f};
};

struct MorphDelta {
  std::uint32_t point = 0;
  glm::vec3 delta{0.0f};
};

// A morph target of the level the face is taken from: its weight's index in morphWeights() and
// the face points it moves.
struct FaceMorph {
  std::size_t weight = 0;
  std::vector<MorphDelta> deltas;
};

// The head's bind frame: origin at the head joint, axes the joint's (x the signer's left, y up,
// z forward for a canonical skeleton).
struct Frame {
  glm::vec3 origin{0.0f}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  glm::vec3 local(glm::vec3 p) const {
    const glm::vec3 d = p - origin;
    return {glm::dot(d, x), glm::dot(d, y), glm::dot(d, z)};
  }
};

Frame bindFrame(const plugin::BodyJoint& joint) {
  const glm::mat4 bind = glm::inverse(joint.inverseBind);
  return {.origin = position(bind),
          .x = glm::normalize(glm::vec3(bind[0])),
          .y = glm::normalize(glm::vec3(bind[1])),
          .z = glm::normalize(glm::vec3(bind[2]))};
}

int dominantJoint(const plugin::SkinnedMesh& mesh, std::size_t v) {
  const glm::vec4& w = mesh.weights[v];
  int best = 0;
  for (int k = 1; k < 4; ++k) {
    if (w[k] > w[best]) best = k;
  }
  return mesh.joints[v][static_cast<std::size_t>(best)];
}

struct HeadVertex {
  std::uint32_t mesh = 0, vertex = 0;
  glm::vec3 local{0.0f};  // in the head's bind frame
};

// The head's vertices binned by their (x, y) in the head frame, to find the frontmost vertex
// under a point seen from the front.
class FrontGrid {
 public:
  FrontGrid(std::vector<HeadVertex> vertices, float cell)
      : vertices_(std::move(vertices)), cell_(cell) {
    for (std::uint32_t i = 0; i < vertices_.size(); ++i)
      bins_[key(vertices_[i].local)].push_back(i);
  }

  // The frontmost (largest z) vertex within `radius` of the line through `p` along z, or the
  // vertex nearest `p` when none is.
  const HeadVertex& under(glm::vec3 p, float radius) const {
    const int reach = static_cast<int>(std::ceil(radius / cell_));
    const auto [cx, cy] = cellOf(p);
    std::uint32_t best = std::numeric_limits<std::uint32_t>::max();
    float bestZ = -std::numeric_limits<float>::infinity();
    for (int dx = -reach; dx <= reach; ++dx) {
      for (int dy = -reach; dy <= reach; ++dy) {
        const auto found = bins_.find(pack(cx + dx, cy + dy));
        if (found == bins_.end()) continue;
        for (std::uint32_t i : found->second) {
          const glm::vec3& q = vertices_[i].local;
          const float ex = q.x - p.x, ey = q.y - p.y;
          if (ex * ex + ey * ey <= radius * radius && q.z > bestZ) {
            bestZ = q.z;
            best = i;
          }
        }
      }
    }
    if (best != std::numeric_limits<std::uint32_t>::max()) return vertices_[best];
    float nearest = std::numeric_limits<float>::infinity();
    for (std::uint32_t i = 0; i < vertices_.size(); ++i) {
      const glm::vec3 d = vertices_[i].local - p;
      if (glm::dot(d, d) < nearest) {
        nearest = glm::dot(d, d);
        best = i;
      }
    }
    return vertices_[best];
  }

 private:
  std::pair<int, int> cellOf(glm::vec3 p) const {
    return {static_cast<int>(std::floor(p.x / cell_)), static_cast<int>(std::floor(p.y / cell_))};
  }
  static std::int64_t pack(int x, int y) {
    return (static_cast<std::int64_t>(x) << 32) ^ static_cast<std::uint32_t>(y);
  }
  std::int64_t key(glm::vec3 p) const {
    const auto [x, y] = cellOf(p);
    return pack(x, y);
  }

  std::vector<HeadVertex> vertices_;
  float cell_;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> bins_;
};

}  // namespace

const MediapipeFaceModel& mediapipeFaceModel() {
  static const MediapipeFaceModel model = [] {
    const auto document = nlohmann::json::parse(embeddedMediapipeFace());
    MediapipeFaceModel m;
    for (const auto& v : document.at("vertices")) {
      // centimetres in the file
      m.vertices.emplace_back(v.at(0).get<float>() / 100.0f, v.at(1).get<float>() / 100.0f,
                              v.at(2).get<float>() / 100.0f);
    }
    for (const auto& e : document.at("tesselation")) {
      m.tesselation.push_back({e.at(0).get<std::uint16_t>(), e.at(1).get<std::uint16_t>()});
    }
    return m;
  }();
  return model;
}

struct HolisticLandmarker::State {
  const plugin::BodyModel* model = nullptr;
  PosedSkeleton skeleton;
  std::vector<glm::mat4> skin;    // per avatar joint: world * inverseBind
  std::vector<FacePoint> face;    // kFacePoints, or empty
  std::vector<FaceMorph> morphs;  // the morph targets that move face points
  std::vector<float> morphWeights;
  std::array<glm::mat4, kCanonicalJointCount> fk{};
  // The foot (canonical proportions, body frame): the heel behind and below the ankle, the tip of
  // the foot ahead of the toes joint.
  glm::vec3 heelOffset{0.0f};
  glm::vec3 footTipOffset{0.0f};
};

HolisticLandmarker::HolisticLandmarker() : state_(std::make_unique<State>()) {}
HolisticLandmarker::~HolisticLandmarker() = default;
HolisticLandmarker::HolisticLandmarker(HolisticLandmarker&&) noexcept = default;
HolisticLandmarker& HolisticLandmarker::operator=(HolisticLandmarker&&) noexcept = default;

bool HolisticLandmarker::hasFace() const {
  return !state_->face.empty();
}

namespace {

// MediaPipe's face model on the avatar's head: scaled so that its eyes are as far apart as the
// avatar's eyeballs and centred on them, seen from the front of the head's bind frame; each
// landmark then takes the frontmost head vertex within 2.5 mm of its line of sight (the nearest
// head vertex when none is there). Returns false when the avatar has no head to put it on.
bool fitFace(const plugin::BodyModel& model, const PosedSkeleton& skeleton,
             std::vector<FacePoint>& face, std::vector<FaceMorph>& morphs) {
  const int head = skeleton.find("head");
  const int rEye = skeleton.find("rEye");
  const int lEye = skeleton.find("lEye");
  if (head < 0 || rEye < 0 || lEye < 0 || model.levelOfDetailCount() == 0) return false;
  auto level = model.levelOfDetail(0);
  if (!level.ok()) return false;
  const auto& joints = skeleton.skeleton().joints;
  const Frame frame = bindFrame(joints[static_cast<std::size_t>(head)]);

  std::vector<HeadVertex> vertices;
  for (std::uint32_t m = 0; m < level->meshes.size(); ++m) {
    const plugin::SkinnedMesh& mesh = level->meshes[m];
    for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) {
      if (dominantJoint(mesh, v) == head)
        vertices.push_back({.mesh = m, .vertex = v, .local = frame.local(mesh.positions[v])});
    }
  }
  if (vertices.size() < kFacePoints) return false;

  const auto eyeAt = [&](int joint) {
    return frame.local(position(glm::inverse(joints[static_cast<std::size_t>(joint)].inverseBind)));
  };
  const glm::vec3 avatarRight = eyeAt(rEye), avatarLeft = eyeAt(lEye);
  const MediapipeFaceModel& mp = mediapipeFaceModel();
  const glm::vec3 modelRight = 0.5f * (mp.vertices[kRightEyeOuter] + mp.vertices[kRightEyeInner]);
  const glm::vec3 modelLeft = 0.5f * (mp.vertices[kLeftEyeOuter] + mp.vertices[kLeftEyeInner]);
  const float scale = glm::length(avatarLeft - avatarRight) / glm::length(modelLeft - modelRight);
  const glm::vec3 avatarMid = 0.5f * (avatarRight + avatarLeft);
  const glm::vec3 modelMid = 0.5f * (modelRight + modelLeft);

  const FrontGrid grid(std::move(vertices), 0.002f);
  face.assign(kFacePoints, FacePoint{});
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> pointsOf;  // (mesh, vertex)
  for (std::uint32_t i = 0; i < kFacePoints; ++i) {
    const glm::vec3 placed = avatarMid + scale * (mp.vertices[i] - modelMid);
    const HeadVertex& hit = grid.under(placed, 0.0025f);
    const plugin::SkinnedMesh& mesh = level->meshes[hit.mesh];
    face[i] = {.bind = mesh.positions[hit.vertex],
               .joints = mesh.joints[hit.vertex],
               .weights = mesh.weights[hit.vertex]};
    pointsOf[(static_cast<std::uint64_t>(hit.mesh) << 32) | hit.vertex].push_back(i);
  }
  const std::vector<std::string> names = model.morphTargetNames();
  morphs.clear();
  for (const plugin::MorphTarget& target : level->morphTargets) {
    const auto named = std::find(names.begin(), names.end(), target.name);
    if (named == names.end()) continue;
    FaceMorph& morph = morphs.emplace_back();
    morph.weight = static_cast<std::size_t>(named - names.begin());
    for (std::size_t k = 0; k < target.vertices.size(); ++k) {
      const auto found =
          pointsOf.find((static_cast<std::uint64_t>(target.mesh) << 32) | target.vertices[k]);
      if (found == pointsOf.end()) continue;
      for (std::uint32_t point : found->second)
        morph.deltas.push_back({.point = point, .delta = target.positionDeltas[k]});
    }
  }
  return true;
}

}  // namespace

Result<HolisticLandmarker> HolisticLandmarker::of(const plugin::BodyModel& model) {
  auto skeleton = PosedSkeleton::of(model);
  if (!skeleton.ok()) return skeleton.error();
  HolisticLandmarker landmarker;
  State& s = *landmarker.state_;
  s.model = &model;
  s.skeleton = std::move(skeleton).value();
  s.skin.resize(s.skeleton.skeleton().joints.size());
  if (!fitFace(model, s.skeleton, s.face, s.morphs)) {
    s.face.clear();
    s.morphs.clear();
  }
  s.morphWeights.resize(model.morphTargetNames().size());
  // The canonical foot: footLength from the heel to the tip of the longest toe; the ankle a fifth
  // of it ahead of the heel (a design estimate), the toes joint 0.45 of it ahead of the ankle and
  // 1 cm above the floor (canonical_body.cpp).
  const CanonicalBodyProportions& body = canonicalBodyProportions();
  const float h = CanonicalBodyOptions{}.height;
  const float foot = body.footLength * h;
  s.heelOffset = {0.0f, -(body.ankleHeight * h - 0.010f), -0.20f * foot};
  s.footTipOffset = {0.0f, 0.0f, (1.0f - 0.20f - 0.45f) * foot};
  return landmarker;
}

Status HolisticLandmarker::place(const Posture& posture, HolisticFrame& out) {
  State& s = *state_;
  // The world matrices fillComputedFields gives, without filling the computed fields again.
  ForwardKinematicsJob job;
  job.skeleton = &canonicalSkeleton();
  job.dofs = posture.dofs;
  job.world = s.fk;
  if (!job.Run()) return Error{"forward kinematics refused the posture"};
  const auto at = [&](J joint) { return position(s.fk[index(joint)]); };
  const auto side = [&](Side which, SideJoint joint) { return at(sideJoint(which, joint)); };

  for (std::size_t i = 0; i < kHandPoints; ++i) {
    out.leftHand[i] = side(Side::Left, kHandJoints[i]);
    out.rightHand[i] = side(Side::Right, kHandJoints[i]);
  }

  // The face: each point's head vertex with the posture's morph targets, skinned.
  out.face.clear();
  if (!s.face.empty()) {
    if (Status posed = s.skeleton.pose(posture); !posed.ok()) return posed;
    const auto world = s.skeleton.world();
    const auto& joints = s.skeleton.skeleton().joints;
    for (std::size_t j = 0; j < joints.size(); ++j) s.skin[j] = world[j] * joints[j].inverseBind;
    if (!s.morphWeights.empty()) {
      if (Status weighed = s.model->morphWeights(posture, s.morphWeights); !weighed.ok())
        return weighed;
    }
    std::array<glm::vec3, kFacePoints> local{};
    for (std::size_t i = 0; i < kFacePoints; ++i) local[i] = s.face[i].bind;
    for (const FaceMorph& morph : s.morphs) {
      const float w = s.morphWeights[morph.weight];
      if (w == 0.0f) continue;
      for (const MorphDelta& d : morph.deltas) local[d.point] += w * d.delta;
    }
    out.face.resize(kFacePoints);
    for (std::size_t i = 0; i < kFacePoints; ++i) {
      const FacePoint& p = s.face[i];
      glm::vec3 skinned(0.0f);
      for (std::size_t k = 0; k < plugin::kMaxJointInfluences; ++k) {
        if (p.weights[static_cast<int>(k)] == 0.0f) continue;
        skinned += p.weights[static_cast<int>(k)] * transformPoint(s.skin[p.joints[k]], local[i]);
      }
      out.face[i] = skinned;
    }
  }

  // The body.
  auto& pose = out.pose;
  out.posePlaced.fill(true);
  const bool face = !out.face.empty();
  const auto facePoint = [&](std::size_t i) { return face ? out.face[i] : glm::vec3(0.0f); };
  pose[0] = facePoint(kNoseTip);
  pose[1] = facePoint(kLeftEyeInner);
  pose[2] = 0.5f * (facePoint(kLeftEyeUpper) + facePoint(kLeftEyeLower));
  pose[3] = facePoint(kLeftEyeOuter);
  pose[4] = facePoint(kRightEyeInner);
  pose[5] = 0.5f * (facePoint(kRightEyeUpper) + facePoint(kRightEyeLower));
  pose[6] = facePoint(kRightEyeOuter);
  pose[7] = facePoint(kLeftCheekSide);
  pose[8] = facePoint(kRightCheekSide);
  pose[9] = facePoint(kMouthLeft);
  pose[10] = facePoint(kMouthRight);
  for (std::size_t i = 0; i <= 10; ++i) out.posePlaced[i] = face;
  pose[11] = at(J::lShoulder);
  pose[12] = at(J::rShoulder);
  pose[13] = at(J::lElbow);
  pose[14] = at(J::rElbow);
  pose[15] = at(J::lWrist);
  pose[16] = at(J::rWrist);
  pose[17] = at(J::lPinkyMCP);
  pose[18] = at(J::rPinkyMCP);
  pose[19] = at(J::lIndexMCP);
  pose[20] = at(J::rIndexMCP);
  pose[21] = at(J::lThumbIP);
  pose[22] = at(J::rThumbIP);
  pose[23] = at(J::lHip);
  pose[24] = at(J::rHip);
  pose[25] = at(J::lKnee);
  pose[26] = at(J::rKnee);
  pose[27] = at(J::lAnkle);
  pose[28] = at(J::rAnkle);
  pose[29] = transformPoint(s.fk[index(J::lAnkle)], s.heelOffset);
  pose[30] = transformPoint(s.fk[index(J::rAnkle)], s.heelOffset);
  pose[31] = transformPoint(s.fk[index(J::lToes)], s.footTipOffset);
  pose[32] = transformPoint(s.fk[index(J::rToes)], s.footTipOffset);
  out.hipsCentre = 0.5f * (pose[23] + pose[24]);
  return {};
}

// ---- The camera ---------------------------------------------------------------------------------

ImageProjection::ImageProjection(const plugin::Camera& camera, int width, int height)
    : position_(camera.position),
      orthographic_(camera.orthographic),
      near_(camera.nearPlane),
      centre_(0.5f * static_cast<float>(width), 0.5f * static_cast<float>(height)) {
  forward_ = glm::normalize(camera.target - camera.position);
  right_ = glm::normalize(glm::cross(forward_, camera.up));
  down_ = -glm::cross(right_, forward_);
  const float h = static_cast<float>(height);
  if (orthographic_) {
    scale_ = h / camera.orthographicHeight;
  } else {
    focalPixels_ = 0.5f * h / std::tan(0.5f * glm::radians(camera.verticalFieldOfView));
  }
}

float ImageProjection::depth(glm::vec3 world) const {
  return glm::dot(world - position_, forward_);
}

bool ImageProjection::visible(glm::vec3 world) const {
  return depth(world) > near_;
}

glm::vec2 ImageProjection::pixel(glm::vec3 world) const {
  const glm::vec3 d = world - position_;
  const glm::vec2 offset(glm::dot(d, right_), glm::dot(d, down_));
  if (orthographic_) return centre_ + scale_ * offset;
  return centre_ + (focalPixels_ / glm::dot(d, forward_)) * offset;
}

float ImageProjection::pixelsPerMetre(float depth) const {
  return orthographic_ ? scale_ : focalPixels_ / depth;
}

}  // namespace signwright::exporting::pose
