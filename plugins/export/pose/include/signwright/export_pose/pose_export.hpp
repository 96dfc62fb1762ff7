#pragma once
// pose-format files (version 0.2, the format of sign.mt and of the `pose-format` Python and
// JavaScript libraries) with MediaPipe Holistic's landmarks: POSE_LANDMARKS (33), FACE_LANDMARKS
// (468), LEFT_HAND_LANDMARKS and RIGHT_HAND_LANDMARKS (21 each) in image pixels, and
// POSE_WORLD_LANDMARKS (33) in metres, every point "XYZC". README.md beside this folder says where
// every landmark comes from.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/kernel/plugin/renderer.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::exporting::pose {

inline constexpr float kPoseFormatVersion = 0.2f;

// One component of a pose-format header: named points, limbs (pairs of point indices) and
// colours (RGB, 0..255 mostly, as the files carry them).
struct PoseComponent {
  std::string name;
  std::string format;  // the point's values, "XYZC": the last letter is the confidence
  std::vector<std::string> points;
  std::vector<std::array<std::uint16_t, 2>> limbs;
  std::vector<std::array<std::uint16_t, 3>> colours;
};

// The header of a pose-format file.
struct PoseHeader {
  float version = kPoseFormatVersion;
  std::uint16_t width = 0;
  std::uint16_t height = 0;
  std::uint16_t depth = 0;
  std::vector<PoseComponent> components;
};

// The components MediaPipe Holistic's pose-format files hold, in their order: POSE_LANDMARKS,
// FACE_LANDMARKS, LEFT_HAND_LANDMARKS, RIGHT_HAND_LANDMARKS, POSE_WORLD_LANDMARKS.
const std::vector<PoseComponent>& holisticComponents();
inline constexpr std::size_t kPosePoints = 33;
inline constexpr std::size_t kFacePoints = 468;
inline constexpr std::size_t kHandPoints = 21;
inline constexpr std::size_t kHolisticPoints = 2 * kPosePoints + kFacePoints + 2 * kHandPoints;

// A pose-format file of one person: `data` holds frames x points x dims floats (dims: the point
// format's letters but the last), `confidence` frames x points.
std::string encodePoseFile(const PoseHeader& header, float fps, std::uint32_t frames,
                           std::span<const float> data, std::span<const float> confidence);

// A camera seen as an image: world points to pixels of a width x height image (x right, y down,
// from the top left corner) and the camera's own axes.
class ImageProjection {
 public:
  ImageProjection(const plugin::Camera& camera, int width, int height);
  // The camera's axes in the world: right, down (in the image) and forward (the viewing direction).
  glm::vec3 right() const { return right_; }
  glm::vec3 down() const { return down_; }
  glm::vec3 forward() const { return forward_; }
  // Distance in front of the camera along its forward axis.
  float depth(glm::vec3 world) const;
  // Whether the point lies in front of the near plane (only those can be projected).
  bool visible(glm::vec3 world) const;
  glm::vec2 pixel(glm::vec3 world) const;  // for a visible point
  // Pixels per metre at `depth` (perspective) or everywhere (orthographic).
  float pixelsPerMetre(float depth) const;

 private:
  glm::vec3 position_, right_, down_, forward_;
  bool orthographic_ = false;
  float focalPixels_ = 1.0f;  // perspective: pixels per unit of (offset / depth)
  float scale_ = 1.0f;        // orthographic: pixels per metre
  float near_ = 0.0f;
  glm::vec2 centre_{0.0f};
};

// Where the landmarks of one frame are in the world (metres), and which could be placed.
struct HolisticFrame {
  std::array<glm::vec3, kPosePoints> pose{};
  std::array<bool, kPosePoints> posePlaced{};
  std::vector<glm::vec3> face;  // kFacePoints, empty when the body model has no face
  std::array<glm::vec3, kHandPoints> leftHand{};
  std::array<glm::vec3, kHandPoints> rightHand{};
  glm::vec3 hipsCentre{0.0f};  // the midpoint of the hip joints, the world landmarks' origin
};

// MediaPipe's canonical face model placed on a body model's head (once), then the landmarks of
// every posture: body and hands from the kernel's forward kinematics, the face from the avatar's
// head surface skinned with the posture's morph weights.
class HolisticLandmarker {
 public:
  static Result<HolisticLandmarker> of(const plugin::BodyModel& model);
  ~HolisticLandmarker();
  HolisticLandmarker(HolisticLandmarker&&) noexcept;
  HolisticLandmarker& operator=(HolisticLandmarker&&) noexcept;

  bool hasFace() const;
  // The landmarks of a posture; `posture` need not have its computed fields filled.
  Status place(const Posture& posture, HolisticFrame& frame);

 private:
  HolisticLandmarker();
  struct State;
  std::unique_ptr<State> state_;
};

// MediaPipe's canonical face model: its 468 vertices (metres, +x the face's left, +y up, +z out of
// the face) and its tesselation (data/mediapipe_face.json).
struct MediapipeFaceModel {
  std::vector<glm::vec3> vertices;
  std::vector<std::array<std::uint16_t, 2>> tesselation;
};
const MediapipeFaceModel& mediapipeFaceModel();

// The exporter (kind "pose").
std::unique_ptr<plugin::Exporter> makePoseExporter();

}  // namespace signwright::exporting::pose
