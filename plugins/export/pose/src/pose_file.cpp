// The pose-format v0.2 layout (little-endian): header (version float32; width, height, depth and
// the number of components uint16; per component its name and point format as uint16-length
// strings, the numbers of points, limbs and colours uint16, the point names, the limbs as two
// uint16, the colours as three uint16), then the body (fps float32, frames uint32, people uint16,
// frames x people x points x dims float32 values, frames x people x points float32 confidences).
#include <algorithm>
#include <bit>
#include <cstring>

#include "signwright/export_pose/pose_export.hpp"

namespace signwright::exporting::pose {
namespace {

static_assert(std::endian::native == std::endian::little, "pose files are written little-endian");

// MediaPipe Pose's landmarks, in its order (mediapipe/python/solutions/pose.py, PoseLandmark).
const std::vector<std::string> kPoseNames = {
    "NOSE",        "LEFT_EYE_INNER",  "LEFT_EYE",        "LEFT_EYE_OUTER", "RIGHT_EYE_INNER",
    "RIGHT_EYE",   "RIGHT_EYE_OUTER", "LEFT_EAR",        "RIGHT_EAR",      "MOUTH_LEFT",
    "MOUTH_RIGHT", "LEFT_SHOULDER",   "RIGHT_SHOULDER",  "LEFT_ELBOW",     "RIGHT_ELBOW",
    "LEFT_WRIST",  "RIGHT_WRIST",     "LEFT_PINKY",      "RIGHT_PINKY",    "LEFT_INDEX",
    "RIGHT_INDEX", "LEFT_THUMB",      "RIGHT_THUMB",     "LEFT_HIP",       "RIGHT_HIP",
    "LEFT_KNEE",   "RIGHT_KNEE",      "LEFT_ANKLE",      "RIGHT_ANKLE",    "LEFT_HEEL",
    "RIGHT_HEEL",  "LEFT_FOOT_INDEX", "RIGHT_FOOT_INDEX"};

// MediaPipe Pose's connections (pose_connections.py, POSE_CONNECTIONS), sorted.
const std::vector<std::array<std::uint16_t, 2>> kPoseLimbs = {
    {0, 1},   {0, 4},   {1, 2},   {2, 3},   {3, 7},   {4, 5},   {5, 6},   {6, 8},   {9, 10},
    {11, 12}, {11, 13}, {11, 23}, {12, 14}, {12, 24}, {13, 15}, {14, 16}, {15, 17}, {15, 19},
    {15, 21}, {16, 18}, {16, 20}, {16, 22}, {17, 19}, {18, 20}, {23, 24}, {23, 25}, {24, 26},
    {25, 27}, {26, 28}, {27, 29}, {27, 31}, {28, 30}, {28, 32}, {29, 31}, {30, 32}};

// MediaPipe Hands' landmarks (HandLandmark) and connections (hands_connections.py,
// HAND_CONNECTIONS), sorted.
const std::vector<std::string> kHandNames = {"WRIST",
                                             "THUMB_CMC",
                                             "THUMB_MCP",
                                             "THUMB_IP",
                                             "THUMB_TIP",
                                             "INDEX_FINGER_MCP",
                                             "INDEX_FINGER_PIP",
                                             "INDEX_FINGER_DIP",
                                             "INDEX_FINGER_TIP",
                                             "MIDDLE_FINGER_MCP",
                                             "MIDDLE_FINGER_PIP",
                                             "MIDDLE_FINGER_DIP",
                                             "MIDDLE_FINGER_TIP",
                                             "RING_FINGER_MCP",
                                             "RING_FINGER_PIP",
                                             "RING_FINGER_DIP",
                                             "RING_FINGER_TIP",
                                             "PINKY_MCP",
                                             "PINKY_PIP",
                                             "PINKY_DIP",
                                             "PINKY_TIP"};
const std::vector<std::array<std::uint16_t, 2>> kHandLimbs = {
    {0, 1},   {0, 5},   {0, 17},  {1, 2},   {2, 3},   {3, 4},   {5, 6},
    {5, 9},   {6, 7},   {7, 8},   {9, 10},  {9, 13},  {10, 11}, {11, 12},
    {13, 14}, {13, 17}, {14, 15}, {15, 16}, {17, 18}, {18, 19}, {19, 20}};

// The hands' colours, one per point as pose-format's holistic files have them: the wrist light
// grey, then per finger one hue (thumb red, index blue, middle green, ring cyan, pinky orange)
// lighter toward the tip. Drawing programs only read them.
const std::vector<std::array<std::uint16_t, 3>> kHandColours = {
    {232, 232, 232},                                                     // wrist
    {192, 0, 0},     {224, 32, 32},  {240, 80, 80},   {255, 128, 128},   // thumb
    {0, 0, 192},     {32, 32, 224},  {80, 80, 240},   {128, 128, 255},   // index
    {0, 192, 0},     {32, 224, 32},  {80, 240, 80},   {128, 255, 128},   // middle
    {0, 192, 192},   {32, 224, 224}, {80, 240, 240},  {128, 255, 255},   // ring
    {255, 128, 0},   {255, 153, 51}, {255, 178, 102}, {255, 204, 153}};  // pinky

PoseComponent body(std::string name) {
  return {.name = std::move(name),
          .format = "XYZC",
          .points = kPoseNames,
          .limbs = kPoseLimbs,
          .colours = {{255, 0, 0}}};
}

PoseComponent hand(std::string name) {
  return {.name = std::move(name),
          .format = "XYZC",
          .points = kHandNames,
          .limbs = kHandLimbs,
          .colours = kHandColours};
}

PoseComponent face() {
  PoseComponent c{.name = "FACE_LANDMARKS",
                  .format = "XYZC",
                  .points = {},
                  .limbs = mediapipeFaceModel().tesselation,
                  .colours = {{128, 0, 0}}};
  c.points.reserve(kFacePoints);
  for (std::size_t i = 0; i < kFacePoints; ++i) c.points.push_back(std::to_string(i));
  return c;
}

class Bytes {
 public:
  explicit Bytes(std::string& out) : out_(out) {}
  template <typename T>
  void put(T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    out_.append(raw, sizeof(T));
  }
  void text(std::string_view s) {
    put(static_cast<std::uint16_t>(s.size()));
    out_.append(s);
  }
  void floats(std::span<const float> values) {
    out_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
  }

 private:
  std::string& out_;
};

}  // namespace

const std::vector<PoseComponent>& holisticComponents() {
  static const std::vector<PoseComponent> components = {
      body("POSE_LANDMARKS"), face(), hand("LEFT_HAND_LANDMARKS"), hand("RIGHT_HAND_LANDMARKS"),
      body("POSE_WORLD_LANDMARKS")};
  return components;
}

std::string encodePoseFile(const PoseHeader& header, float fps, std::uint32_t frames,
                           std::span<const float> data, std::span<const float> confidence) {
  std::string out;
  out.reserve(4096 + data.size_bytes() + confidence.size_bytes());
  Bytes bytes(out);
  bytes.put(header.version);
  bytes.put(header.width);
  bytes.put(header.height);
  bytes.put(header.depth);
  bytes.put(static_cast<std::uint16_t>(header.components.size()));
  for (const PoseComponent& c : header.components) {
    bytes.text(c.name);
    bytes.text(c.format);
    bytes.put(static_cast<std::uint16_t>(c.points.size()));
    bytes.put(static_cast<std::uint16_t>(c.limbs.size()));
    bytes.put(static_cast<std::uint16_t>(c.colours.size()));
    for (const std::string& point : c.points) bytes.text(point);
    for (const auto& limb : c.limbs) {
      bytes.put(limb[0]);
      bytes.put(limb[1]);
    }
    for (const auto& colour : c.colours) {
      for (std::uint16_t channel : colour) bytes.put(channel);
    }
  }
  bytes.put(fps);
  bytes.put(frames);
  bytes.put(static_cast<std::uint16_t>(1));  // people
  bytes.floats(data);
  bytes.floats(confidence);
  return out;
}

}  // namespace signwright::exporting::pose
