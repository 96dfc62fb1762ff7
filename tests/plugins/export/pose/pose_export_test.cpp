// The pose-format exporter (plugins/export/pose) as the host uses it: loaded through the plugin
// registry from the build's plugin folder with the generated avatar, its files read back by the
// npm pose-format reader (read_pose.mjs, run with node), every landmark compared with the
// kernel's forward kinematics and an independent camera projection (the renderer's lookAt and
// perspective or orthographic matrices).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "signwright/export_pose/pose_export.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"

namespace signwright::exporting::pose {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using J = CanonicalJoint;

constexpr const char* kExporterId = "org.signwright.export.pose";
constexpr const char* kAvatarId = "org.signwright.avatar.generated";
constexpr const char* kStickFigureId = "org.signwright.zoo.stick-figure";
constexpr int kWidth = 800;
constexpr int kHeight = 600;
constexpr float kMillimetre = 0.001f;
constexpr float kPixelTolerance = 0.05f;

std::unique_ptr<plugin::PluginRegistry> registryOver(const std::string& folder) {
  plugin::SearchPathInputs inputs;
  inputs.options = {folder};
  inputs.includeInstallPrefix = false;
  auto registry = std::make_unique<plugin::PluginRegistry>(plugin::pluginSearchPath(inputs));
  registry->discover();
  registry->loadAll();
  return registry;
}

// The build's plugins, once for the program: the generated avatar's meshes take a moment to make.
struct BuildPlugins {
  std::unique_ptr<plugin::PluginRegistry> registry = registryOver(SIGNWRIGHT_PLUGIN_DIR);
  plugin::PluginPtr<plugin::BodyModel> avatar;
  plugin::PluginPtr<plugin::Exporter> exporter;
};

BuildPlugins& buildPlugins() {
  static BuildPlugins plugins = [] {
    BuildPlugins p;
    const nlohmann::ordered_json cache = {
        {"cacheDirectory", std::string(SIGNWRIGHT_BINARY_DIR) + "/tests/avatar-cache"}};
    auto avatar = p.registry->create<plugin::BodyModel>(kAvatarId, cache);
    if (!avatar.ok()) {
      ADD_FAILURE() << avatar.error().message;
    } else {
      p.avatar = std::move(avatar).value();
    }
    auto exporter = p.registry->create<plugin::Exporter>(kExporterId);
    if (!exporter.ok()) {
      ADD_FAILURE() << exporter.error().message;
    } else {
      p.exporter = std::move(exporter).value();
    }
    return p;
  }();
  if (!plugins.avatar || !plugins.exporter) std::abort();
  return plugins;
}

// ---- Clips --------------------------------------------------------------------------------------

plugin::Camera frontCamera() {
  return plugin::Camera{};
}

plugin::Camera obliqueCamera() {
  plugin::Camera c;
  c.position = {1.2f, 0.7f, 2.0f};
  c.target = {0.0f, 0.25f, 0.0f};
  c.verticalFieldOfView = 40.0f;
  return c;
}

plugin::Camera sideOrthographicCamera() {
  plugin::Camera c;
  c.position = {2.5f, 0.3f, 0.4f};
  c.target = {0.0f, 0.3f, 0.1f};
  c.orthographic = true;
  c.orthographicHeight = 2.2f;
  return c;
}

Posture filled(Posture posture) {
  fillComputedFields(posture);
  return posture;
}

// Three different postures: neutral; the right arm raised and bent with a curled hand, the head
// nodding, the left arm swung forward; the body moved and turned, the head turned, the left arm
// raised with a spread hand and a smile.
std::vector<Posture> variedPostures() {
  Posture neutral = Posture::neutral();
  Posture reaching = Posture::neutral();
  reaching[Dof::rShoulder_raiseA] = 80.0f;
  reaching[Dof::rForearm_bendA] = 60.0f;
  reaching[Dof::rForearm_rotateA] = 30.0f;
  reaching[Dof::rHand_wristFE] = 20.0f;
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    reaching.finger(Side::Right, d, FingerDof::McpFE) = 50.0f;
    reaching.finger(Side::Right, d, FingerDof::PipFE) = 70.0f;
  }
  reaching.thumb(Side::Right, ThumbDof::CmcAA) = 30.0f;
  reaching[Dof::head_nodA] = 15.0f;
  reaching[Dof::lShoulder_swingA] = 40.0f;
  Posture turned = Posture::neutral();
  turned.setCenter({0.3f, 0.05f, -0.2f});
  turned.setOrientation({0.0f, 30.0f, 5.0f});
  turned[Dof::head_turnA] = 20.0f;
  turned[Dof::lShoulder_raiseA] = 100.0f;
  turned[Dof::lForearm_bendA] = 45.0f;
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    turned.finger(Side::Left, d, FingerDof::McpAA) = d == Digit::Index ? -10.0f : 10.0f;
  }
  turned[Field::head_facialID] = 4;  // happiness
  turned[Dof::head_facialDegree] = 1.0f;
  return {filled(neutral), filled(reaching), filled(turned)};
}

plugin::ExportClip clipOf(std::vector<Posture> postures, std::vector<plugin::Camera> cameras,
                          const plugin::BodyModel& body) {
  plugin::ExportClip clip;
  clip.title = "poses";
  clip.fps = 25.0;
  clip.postures = std::move(postures);
  clip.cameras = std::move(cameras);
  clip.bodyModel = &body;
  clip.width = kWidth;
  clip.height = kHeight;
  return clip;
}

plugin::ExportClip variedClip(const plugin::BodyModel& body) {
  return clipOf(variedPostures(), {frontCamera(), obliqueCamera(), sideOrthographicCamera()}, body);
}

// ---- Reading back -------------------------------------------------------------------------------

// A folder of its own for each test, removed afterwards.
class Scratch {
 public:
  Scratch() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / (std::string("signwright-pose-") + test->name() + "-" +
                                           std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  ~Scratch() { fs::remove_all(folder_); }
  fs::path operator/(const std::string& name) const { return folder_ / name; }

 private:
  fs::path folder_;
};

// What the npm pose-format reader read from `file`, as read_pose.mjs prints it.
Json readWithPoseFormat(const fs::path& file) {
  const std::string command = "'" SIGNWRIGHT_NODE "' '" SIGNWRIGHT_POSE_READER_SCRIPT "' '" +
                              std::string(SIGNWRIGHT_TEST_READERS_DIR) + "' '" + file.string() +
                              "' 2>&1";
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    std::array<char, 65536> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
      out.append(buffer.data(), n);
    const int status = pclose(pipe);
    if (status != 0) {
      ADD_FAILURE() << "the pose-format reader failed on " << file << ":\n" << out;
      return Json();
    }
  }
  auto read = Json::parse(out, nullptr, false);
  if (read.is_discarded()) ADD_FAILURE() << "the reader printed no JSON:\n" << out;
  return read;
}

bool haveReader() {
  return std::string(SIGNWRIGHT_NODE).size() > 0 &&
         fs::exists(fs::path(SIGNWRIGHT_TEST_READERS_DIR) / "pose-format");
}

#define REQUIRE_READER()                                            \
  if (!haveReader())                                                \
  GTEST_SKIP() << "node or the npm test readers are missing (npm, " \
                  "target signwright_test_readers)"

// Writes `clip` with the exporter and reads it back.
Json exportAndRead(const plugin::ExportClip& clip, const fs::path& file) {
  const Status written =
      buildPlugins().exporter->writeMotion(clip, "pose", file, plugin::silentExportMonitor());
  if (!written.ok()) {
    ADD_FAILURE() << written.error().message;
    return Json();
  }
  return readWithPoseFormat(file);
}

// The varied clip with the generated avatar, written and read back once for the program.
struct WrittenClip {
  plugin::ExportClip clip;
  Json read;
};

const WrittenClip& variedExport() {
  static const WrittenClip written = [] {
    Scratch scratch;
    WrittenClip w{variedClip(*buildPlugins().avatar), Json()};
    w.read = exportAndRead(w.clip, scratch / "varied.pose");
    return w;
  }();
  return written;
}

// ---- What the landmarks should be ---------------------------------------------------------------

// The renderer's view of a camera, computed here from the matrices it draws with.
struct ExpectedView {
  glm::mat4 view{1.0f}, projection{1.0f};
  int width = 0, height = 0;
  bool orthographic = false;

  ExpectedView(const plugin::Camera& c, int w, int h)
      : width(w), height(h), orthographic(c.orthographic) {
    view = glm::lookAt(c.position, c.target, c.up);
    const float aspect = static_cast<float>(w) / static_cast<float>(h);
    if (c.orthographic) {
      const float half = 0.5f * c.orthographicHeight;
      projection = glm::ortho(-half * aspect, half * aspect, -half, half, c.nearPlane, c.farPlane);
    } else {
      projection =
          glm::perspective(glm::radians(c.verticalFieldOfView), aspect, c.nearPlane, c.farPlane);
    }
  }
  // Pixels from the top left corner, y down.
  glm::vec2 pixel(glm::vec3 world) const {
    const glm::vec4 clip = projection * view * glm::vec4(world, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {0.5f * (ndc.x + 1.0f) * static_cast<float>(width),
            0.5f * (1.0f - ndc.y) * static_cast<float>(height)};
  }
  // Pixels per metre across the view at `depth` (perspective) or anywhere (orthographic).
  float pixelsPerMetre(float depth) const {
    const float scale = 0.5f * static_cast<float>(height) * projection[1][1];
    return orthographic ? scale : scale / depth;
  }
  // The camera's distance to the point along its viewing direction.
  float depth(glm::vec3 world) const { return -(view * glm::vec4(world, 1.0f)).z; }
  // MediaPipe's world landmark axes: x right and y down in the image, z away from the camera.
  glm::vec3 cameraAxes(glm::vec3 offset) const {
    const glm::vec3 eye = glm::mat3(view) * offset;
    return {eye.x, -eye.y, -eye.z};
  }
};

std::array<glm::mat4, kCanonicalJointCount> forwardKinematics(Posture posture) {
  std::array<glm::mat4, kCanonicalJointCount> world{};
  fillComputedFields(posture, world);
  return world;
}

glm::vec3 at(const std::array<glm::mat4, kCanonicalJointCount>& world, J joint) {
  return glm::vec3(world[index(joint)][3]);
}

// The pose landmarks that are joints of the canonical body, by MediaPipe's index. PINKY, INDEX
// and THUMB are the hand points MediaPipe Pose marks: the pinky and index knuckles (MCP) and the
// thumb's second knuckle (IP).
const std::vector<std::pair<std::size_t, J>> kPoseJoints = {
    {11, J::lShoulder}, {12, J::rShoulder}, {13, J::lElbow},    {14, J::rElbow},
    {15, J::lWrist},    {16, J::rWrist},    {17, J::lPinkyMCP}, {18, J::rPinkyMCP},
    {19, J::lIndexMCP}, {20, J::rIndexMCP}, {21, J::lThumbIP},  {22, J::rThumbIP},
    {23, J::lHip},      {24, J::rHip},      {25, J::lKnee},     {26, J::rKnee},
    {27, J::lAnkle},    {28, J::rAnkle}};

// MediaPipe Hands' order, each with the joint it is.
const std::vector<std::pair<std::string, SideJoint>> kHandOrder = {
    {"WRIST", SideJoint::Wrist},
    {"THUMB_CMC", SideJoint::ThumbCMC},
    {"THUMB_MCP", SideJoint::ThumbMCP},
    {"THUMB_IP", SideJoint::ThumbIP},
    {"THUMB_TIP", SideJoint::ThumbTip},
    {"INDEX_FINGER_MCP", SideJoint::IndexMCP},
    {"INDEX_FINGER_PIP", SideJoint::IndexPIP},
    {"INDEX_FINGER_DIP", SideJoint::IndexDIP},
    {"INDEX_FINGER_TIP", SideJoint::IndexTip},
    {"MIDDLE_FINGER_MCP", SideJoint::MiddleMCP},
    {"MIDDLE_FINGER_PIP", SideJoint::MiddlePIP},
    {"MIDDLE_FINGER_DIP", SideJoint::MiddleDIP},
    {"MIDDLE_FINGER_TIP", SideJoint::MiddleTip},
    {"RING_FINGER_MCP", SideJoint::RingMCP},
    {"RING_FINGER_PIP", SideJoint::RingPIP},
    {"RING_FINGER_DIP", SideJoint::RingDIP},
    {"RING_FINGER_TIP", SideJoint::RingTip},
    {"PINKY_MCP", SideJoint::PinkyMCP},
    {"PINKY_PIP", SideJoint::PinkyPIP},
    {"PINKY_DIP", SideJoint::PinkyDIP},
    {"PINKY_TIP", SideJoint::PinkyTip}};

const std::vector<std::string> kPoseNames = {
    "NOSE",        "LEFT_EYE_INNER",  "LEFT_EYE",        "LEFT_EYE_OUTER", "RIGHT_EYE_INNER",
    "RIGHT_EYE",   "RIGHT_EYE_OUTER", "LEFT_EAR",        "RIGHT_EAR",      "MOUTH_LEFT",
    "MOUTH_RIGHT", "LEFT_SHOULDER",   "RIGHT_SHOULDER",  "LEFT_ELBOW",     "RIGHT_ELBOW",
    "LEFT_WRIST",  "RIGHT_WRIST",     "LEFT_PINKY",      "RIGHT_PINKY",    "LEFT_INDEX",
    "RIGHT_INDEX", "LEFT_THUMB",      "RIGHT_THUMB",     "LEFT_HIP",       "RIGHT_HIP",
    "LEFT_KNEE",   "RIGHT_KNEE",      "LEFT_ANKLE",      "RIGHT_ANKLE",    "LEFT_HEEL",
    "RIGHT_HEEL",  "LEFT_FOOT_INDEX", "RIGHT_FOOT_INDEX"};

// A point as the reader gives it: X, Y, Z, C.
struct ReadPoint {
  glm::vec3 p{0.0f};
  float c = 0.0f;
};

ReadPoint point(const Json& read, std::size_t frame, const std::string& component, std::size_t i) {
  const Json& v = read.at("body").at("data").at(frame).at(component).at(i);
  return {{v.at(0).get<float>(), v.at(1).get<float>(), v.at(2).get<float>()}, v.at(3).get<float>()};
}

void expectPixel(const ReadPoint& got, glm::vec2 want, const std::string& what) {
  EXPECT_EQ(got.c, 1.0f) << what;
  EXPECT_NEAR(got.p.x, want.x, kPixelTolerance) << what;
  EXPECT_NEAR(got.p.y, want.y, kPixelTolerance) << what;
}

void expectMetres(const ReadPoint& got, glm::vec3 want, const std::string& what) {
  EXPECT_EQ(got.c, 1.0f) << what;
  EXPECT_LE(glm::length(got.p - want), kMillimetre)
      << what << ": (" << got.p.x << ", " << got.p.y << ", " << got.p.z << ") for (" << want.x
      << ", " << want.y << ", " << want.z << ")";
}

// ---- Tests --------------------------------------------------------------------------------------

TEST(PoseExporter, IsAnExporterPluginOfOneMotionKind) {
  auto& plugins = buildPlugins();
  const auto info = plugins.registry->find(kExporterId);
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->state, plugin::PluginState::Loaded);
  const auto kinds = plugins.exporter->kinds();
  ASSERT_EQ(kinds.size(), 1u);
  EXPECT_EQ(kinds[0].file.id, "pose");
  EXPECT_EQ(kinds[0].file.extensions, std::vector<std::string>{".pose"});
  EXPECT_EQ(kinds[0].input, plugin::ExportInput::Motion);
  EXPECT_EQ(kinds[0].destination, plugin::ExportDestination::File);
  EXPECT_TRUE(kinds[0].options.empty());
  EXPECT_TRUE(plugin::validateExportKinds(kinds).ok());
}

TEST(PoseExporter, TheReaderReadsTheHolisticHeaderAndTheClipsFrames) {
  REQUIRE_READER();
  const auto& [clip, read] = variedExport();
  ASSERT_TRUE(read.is_object());
  const Json& header = read.at("header");
  EXPECT_NEAR(header.at("version").get<double>(), 0.2, 1e-6);
  EXPECT_EQ(header.at("width"), kWidth);
  EXPECT_EQ(header.at("height"), kHeight);
  EXPECT_EQ(header.at("depth"), 0);
  const std::vector<std::pair<std::string, std::size_t>> components = {
      {"POSE_LANDMARKS", 33},
      {"FACE_LANDMARKS", 468},
      {"LEFT_HAND_LANDMARKS", 21},
      {"RIGHT_HAND_LANDMARKS", 21},
      {"POSE_WORLD_LANDMARKS", 33}};
  ASSERT_EQ(header.at("components").size(), components.size());
  for (std::size_t c = 0; c < components.size(); ++c) {
    const Json& component = header.at("components").at(c);
    EXPECT_EQ(component.at("name"), components[c].first);
    EXPECT_EQ(component.at("format"), "XYZC");
    EXPECT_EQ(component.at("points").size(), components[c].second) << components[c].first;
    for (const Json& limb : component.at("limbs")) {
      EXPECT_LT(limb.at(0).get<std::size_t>(), components[c].second);
      EXPECT_LT(limb.at(1).get<std::size_t>(), components[c].second);
    }
    for (const Json& colour : component.at("colors")) {
      for (const Json& channel : colour) EXPECT_LE(channel.get<int>(), 255);
    }
  }
  EXPECT_EQ(header.at("components").at(0).at("points").get<std::vector<std::string>>(), kPoseNames);
  EXPECT_EQ(header.at("components").at(4).at("points").get<std::vector<std::string>>(), kPoseNames);
  EXPECT_EQ(header.at("components").at(1).at("points").at(467), "467");
  EXPECT_GT(header.at("components").at(1).at("limbs").size(), 2000u);  // the face tesselation
  for (int hand : {2, 3}) {
    const Json& names = header.at("components").at(hand).at("points");
    for (std::size_t i = 0; i < kHandOrder.size(); ++i) EXPECT_EQ(names.at(i), kHandOrder[i].first);
    EXPECT_EQ(header.at("components").at(hand).at("colors").size(), 21u);
  }
  const Json& body = read.at("body");
  EXPECT_EQ(body.at("fps").get<double>(), 25.0);
  EXPECT_EQ(body.at("frames"), 3);
  EXPECT_EQ(body.at("people"), 1);
  ASSERT_EQ(body.at("data").size(), 3u);
}

TEST(PoseExporter, WorldLandmarksAreTheForwardKinematicsJointsFromTheHipsOnTheCameraAxes) {
  REQUIRE_READER();
  const auto& [clip, read] = variedExport();
  ASSERT_TRUE(read.is_object());
  for (std::size_t f = 0; f < clip.postures.size(); ++f) {
    const auto world = forwardKinematics(clip.postures[f]);
    const ExpectedView view(clip.cameras[f], kWidth, kHeight);
    const glm::vec3 hips = 0.5f * (at(world, J::lHip) + at(world, J::rHip));
    for (const auto& [i, joint] : kPoseJoints) {
      expectMetres(point(read, f, "POSE_WORLD_LANDMARKS", i),
                   view.cameraAxes(at(world, joint) - hips),
                   "frame " + std::to_string(f) + " " + kPoseNames[i]);
    }
    // The hips' centre is the origin.
    const glm::vec3 left = point(read, f, "POSE_WORLD_LANDMARKS", 23).p;
    const glm::vec3 right = point(read, f, "POSE_WORLD_LANDMARKS", 24).p;
    EXPECT_LE(glm::length(0.5f * (left + right)), kMillimetre);
  }
}

TEST(PoseExporter, ImageLandmarksAreTheCameraProjectionOfTheJoints) {
  REQUIRE_READER();
  const auto& [clip, read] = variedExport();
  ASSERT_TRUE(read.is_object());
  for (std::size_t f = 0; f < clip.postures.size(); ++f) {
    const auto world = forwardKinematics(clip.postures[f]);
    const ExpectedView view(clip.cameras[f], kWidth, kHeight);
    const std::string frame = "frame " + std::to_string(f) + " ";
    for (const auto& [i, joint] : kPoseJoints) {
      expectPixel(point(read, f, "POSE_LANDMARKS", i), view.pixel(at(world, joint)),
                  frame + kPoseNames[i]);
    }
    for (const auto& [component, side] : {std::pair{"LEFT_HAND_LANDMARKS", Side::Left},
                                          std::pair{"RIGHT_HAND_LANDMARKS", Side::Right}}) {
      const glm::vec3 wrist = at(world, sideJoint(side, SideJoint::Wrist));
      for (std::size_t i = 0; i < kHandOrder.size(); ++i) {
        const glm::vec3 joint = at(world, sideJoint(side, kHandOrder[i].second));
        const ReadPoint got = point(read, f, component, i);
        const std::string what = frame + component + " " + kHandOrder[i].first;
        expectPixel(got, view.pixel(joint), what);
        // Z: MediaPipe's depth relative to the wrist, larger away from the camera, in the scale
        // of x normalised by the width.
        const float deeper = view.depth(joint) - view.depth(wrist);
        const float z = deeper * view.pixelsPerMetre(view.depth(wrist)) / kWidth;
        EXPECT_NEAR(got.p.z, z, 1e-5f + 1e-4f * std::abs(z)) << what;
        if (i == 0) {
          EXPECT_EQ(got.p.z, 0.0f) << what;
        }
      }
    }
  }
}

TEST(PoseExporter, LeftIsTheSignersLeft) {
  REQUIRE_READER();
  Scratch scratch;
  // Seen from the front, the signer's left is on the image's right; the left arm alone raised.
  Posture raised = Posture::neutral();
  raised[Dof::lShoulder_raiseA] = 90.0f;
  const auto clip = clipOf({filled(raised)}, {frontCamera()}, *buildPlugins().avatar);
  const Json read = exportAndRead(clip, scratch / "left.pose");
  ASSERT_TRUE(read.is_object());
  const float middle = 0.5f * kWidth;
  for (const auto& [left, right] : std::vector<std::pair<std::size_t, std::size_t>>{{1, 4},
                                                                                    {2, 5},
                                                                                    {3, 6},
                                                                                    {7, 8},
                                                                                    {9, 10},
                                                                                    {11, 12},
                                                                                    {13, 14},
                                                                                    {15, 16},
                                                                                    {17, 18},
                                                                                    {19, 20},
                                                                                    {21, 22},
                                                                                    {23, 24},
                                                                                    {25, 26},
                                                                                    {27, 28},
                                                                                    {29, 30},
                                                                                    {31, 32}}) {
    EXPECT_GT(point(read, 0, "POSE_LANDMARKS", left).p.x, middle) << kPoseNames[left];
    EXPECT_LT(point(read, 0, "POSE_LANDMARKS", right).p.x, middle) << kPoseNames[right];
  }
  // The raised hand is LEFT_HAND_LANDMARKS: level with the shoulder, far from the body's middle.
  const ReadPoint leftWrist = point(read, 0, "LEFT_HAND_LANDMARKS", 0);
  const ReadPoint rightWrist = point(read, 0, "RIGHT_HAND_LANDMARKS", 0);
  const ReadPoint leftShoulder = point(read, 0, "POSE_LANDMARKS", 11);
  EXPECT_NEAR(leftWrist.p.y, leftShoulder.p.y, 20.0f);
  EXPECT_GT(rightWrist.p.y, leftShoulder.p.y + 100.0f);
  EXPECT_GT(leftWrist.p.x, point(read, 0, "POSE_LANDMARKS", 13).p.x);
  // The world landmarks say the same: +x is the image's right.
  EXPECT_GT(point(read, 0, "POSE_WORLD_LANDMARKS", 15).p.x, 0.5f);
}

TEST(PoseExporter, TheFaceMeshSitsOnTheAvatarsHeadAndGivesTheFacePoseLandmarks) {
  REQUIRE_READER();
  const auto& [clip, read] = variedExport();
  ASSERT_TRUE(read.is_object());
  for (std::size_t f = 0; f < clip.postures.size(); ++f) {
    const std::string frame = "frame " + std::to_string(f) + " ";
    for (std::size_t i = 0; i < kFacePoints; ++i) {
      ASSERT_EQ(point(read, f, "FACE_LANDMARKS", i).c, 1.0f) << frame << "face " << i;
    }
    // The pose's face points are face mesh points (MediaPipe's numbering): nose tip 1, eye
    // corners 133/33 (right) and 362/263 (left), mouth corners 61 (right) and 291 (left).
    for (const auto& [pose, face] : std::vector<std::pair<std::size_t, std::size_t>>{
             {0, 1}, {1, 362}, {3, 263}, {4, 133}, {6, 33}, {9, 291}, {10, 61}}) {
      const ReadPoint p = point(read, f, "POSE_LANDMARKS", pose);
      const ReadPoint q = point(read, f, "FACE_LANDMARKS", face);
      EXPECT_EQ(p.c, 1.0f);
      EXPECT_NEAR(p.p.x, q.p.x, 1e-3f) << frame << kPoseNames[pose];
      EXPECT_NEAR(p.p.y, q.p.y, 1e-3f) << frame << kPoseNames[pose];
    }
  }
  // In the world: every face point on the head, the eyes beside the eyeballs, the nose in front.
  auto landmarker = HolisticLandmarker::of(*buildPlugins().avatar);
  ASSERT_TRUE(landmarker.ok()) << landmarker.error().message;
  ASSERT_TRUE(landmarker->hasFace());
  for (std::size_t f = 0; f < clip.postures.size(); ++f) {
    HolisticFrame frame;
    ASSERT_TRUE(landmarker->place(clip.postures[f], frame).ok());
    ASSERT_EQ(frame.face.size(), kFacePoints);
    const auto world = forwardKinematics(clip.postures[f]);
    const glm::vec3 head = at(world, J::head);
    for (const glm::vec3& p : frame.face) EXPECT_LT(glm::distance(p, head), 0.16f);
    EXPECT_LT(glm::distance(frame.pose[2], at(world, J::lEye)), 0.025f);
    EXPECT_LT(glm::distance(frame.pose[5], at(world, J::rEye)), 0.025f);
    const glm::vec3 forward = glm::normalize(glm::vec3(world[index(J::head)][2]));
    const glm::vec3 eyes = 0.5f * (at(world, J::lEye) + at(world, J::rEye));
    EXPECT_GT(glm::dot(frame.pose[0] - eyes, forward), 0.005f) << "the nose is ahead of the eyes";
    // The landmarks in the file are the same points (pixels through the frame's camera).
    const ExpectedView view(clip.cameras[f], kWidth, kHeight);
    for (std::size_t i = 0; i < kFacePoints; i += 37) {
      expectPixel(point(read, f, "FACE_LANDMARKS", i), view.pixel(frame.face[i]),
                  "face " + std::to_string(i));
    }
  }
}

TEST(PoseExporter, TheFaceFollowsTheExpression) {
  // A smile widens the mouth: the mouth corners (face 61, 291) move apart.
  auto landmarker = HolisticLandmarker::of(*buildPlugins().avatar);
  ASSERT_TRUE(landmarker.ok()) << landmarker.error().message;
  Posture smiling = Posture::neutral();
  smiling[Field::head_facialID] = 4;
  smiling[Dof::head_facialDegree] = 1.0f;
  HolisticFrame neutral, smile;
  ASSERT_TRUE(landmarker->place(filled(Posture::neutral()), neutral).ok());
  ASSERT_TRUE(landmarker->place(filled(smiling), smile).ok());
  const float before = glm::distance(neutral.face[61], neutral.face[291]);
  const float after = glm::distance(smile.face[61], smile.face[291]);
  EXPECT_GT(after, before + 0.002f) << before << " -> " << after;
}

TEST(PoseExporter, TheFeetStandOnTheFloor) {
  // Heels and foot tips are not joints: they are placed from the canonical foot's proportions.
  auto landmarker = HolisticLandmarker::of(*buildPlugins().avatar);
  ASSERT_TRUE(landmarker.ok()) << landmarker.error().message;
  const Posture neutral = filled(Posture::neutral());
  HolisticFrame frame;
  ASSERT_TRUE(landmarker->place(neutral, frame).ok());
  const auto world = forwardKinematics(neutral);
  const CanonicalBodyProportions& body = canonicalBodyProportions();
  const float height = CanonicalBodyOptions{}.height;
  const float floor =
      -body.bodyCentreHeight * height;  // the body frame's origin is the body centre
  for (const auto& [heel, tip, ankle, toes] :
       {std::tuple{29, 31, J::lAnkle, J::lToes}, std::tuple{30, 32, J::rAnkle, J::rToes}}) {
    const glm::vec3 h = frame.pose[static_cast<std::size_t>(heel)];
    const glm::vec3 t = frame.pose[static_cast<std::size_t>(tip)];
    EXPECT_NEAR(h.y, floor, 0.02f) << kPoseNames[static_cast<std::size_t>(heel)];
    EXPECT_NEAR(t.y, floor, 0.02f) << kPoseNames[static_cast<std::size_t>(tip)];
    EXPECT_LT(h.z, at(world, ankle).z);
    EXPECT_GT(t.z, at(world, toes).z);
    EXPECT_NEAR(glm::distance(h, t), body.footLength * height, 0.01f);
  }
}

TEST(PoseExporter, AnAvatarWithoutAHeadHasNoFaceLandmarks) {
  REQUIRE_READER();
  // The zoo's stick figure (a trunk and a right arm) has no head to put the face mesh on: the
  // face and the pose's face points have confidence 0 and position 0; the body's joints are the
  // kernel's and are all there.
  auto zoo = registryOver(SIGNWRIGHT_PLUGIN_ZOO_DIR);
  auto stick = zoo->create<plugin::BodyModel>(kStickFigureId);
  ASSERT_TRUE(stick.ok()) << stick.error().message;
  Scratch scratch;
  const auto clip = variedClip(**stick);
  const Json read = exportAndRead(clip, scratch / "stick.pose");
  ASSERT_TRUE(read.is_object());
  for (std::size_t f = 0; f < clip.postures.size(); ++f) {
    for (std::size_t i = 0; i < kFacePoints; ++i) {
      const ReadPoint p = point(read, f, "FACE_LANDMARKS", i);
      ASSERT_EQ(p.c, 0.0f) << i;
      ASSERT_EQ(p.p, glm::vec3(0.0f)) << i;
    }
    for (std::size_t i = 0; i < kPosePoints; ++i) {
      const float expected = i <= 10 ? 0.0f : 1.0f;
      EXPECT_EQ(point(read, f, "POSE_LANDMARKS", i).c, expected) << kPoseNames[i];
      EXPECT_EQ(point(read, f, "POSE_WORLD_LANDMARKS", i).c, expected) << kPoseNames[i];
    }
    const auto world = forwardKinematics(clip.postures[f]);
    const ExpectedView view(clip.cameras[f], kWidth, kHeight);
    expectPixel(point(read, f, "RIGHT_HAND_LANDMARKS", 8), view.pixel(at(world, J::rIndexTip)),
                "right index tip");
  }
}

TEST(PoseExporter, PointsBehindTheCameraHaveNoImagePosition) {
  REQUIRE_READER();
  // A camera in the chest looking ahead: the right arm reaches forward in front of it, the left
  // hangs behind it. Their image points say so; the world landmarks are all there.
  plugin::Camera chest;
  chest.position = {0.0f, 0.3f, 0.2f};
  chest.target = {0.0f, 0.3f, 2.0f};
  Posture reaching = Posture::neutral();
  reaching[Dof::rShoulder_swingA] = 90.0f;
  Scratch scratch;
  const auto clip = clipOf({filled(reaching)}, {chest}, *buildPlugins().avatar);
  const Json read = exportAndRead(clip, scratch / "behind.pose");
  ASSERT_TRUE(read.is_object());
  const auto world = forwardKinematics(clip.postures[0]);
  const ExpectedView view(chest, kWidth, kHeight);
  for (std::size_t i = 0; i < kHandPoints; ++i) {
    const ReadPoint left = point(read, 0, "LEFT_HAND_LANDMARKS", i);
    EXPECT_EQ(left.c, 0.0f);
    EXPECT_EQ(left.p, glm::vec3(0.0f));
    expectPixel(point(read, 0, "RIGHT_HAND_LANDMARKS", i),
                view.pixel(at(world, sideJoint(Side::Right, kHandOrder[i].second))),
                kHandOrder[i].first);
  }
  EXPECT_EQ(point(read, 0, "POSE_LANDMARKS", 15).c, 0.0f);  // LEFT_WRIST
  EXPECT_EQ(point(read, 0, "POSE_LANDMARKS", 16).c, 1.0f);  // RIGHT_WRIST
  for (std::size_t i = 0; i < kPosePoints; ++i) {
    EXPECT_EQ(point(read, 0, "POSE_WORLD_LANDMARKS", i).c, 1.0f) << kPoseNames[i];
  }
}

TEST(PoseExporter, RefusesWhatItCannotWrite) {
  auto& plugins = buildPlugins();
  Scratch scratch;
  const fs::path file = scratch / "refused.pose";
  const auto expectRefused = [&](const plugin::ExportClip& clip, std::string_view kind,
                                 const fs::path& path, const std::string& mentions) {
    const Status written =
        plugins.exporter->writeMotion(clip, kind, path, plugin::silentExportMonitor());
    ASSERT_FALSE(written.ok()) << mentions;
    EXPECT_NE(written.error().message.find(mentions), std::string::npos) << written.error().message;
    EXPECT_FALSE(fs::exists(path)) << mentions;
  };
  const auto clip = variedClip(*plugins.avatar);
  expectRefused(clip, "bvh", file, "'pose'");
  auto withOption = clip;
  withOption.options = {{"people", 2}};
  expectRefused(withOption, "pose", file, "option people: pose takes no options");
  auto noBody = clip;
  noBody.bodyModel = nullptr;
  expectRefused(noBody, "pose", file, "bodyModel");
  auto fewCameras = clip;
  fewCameras.cameras.pop_back();
  expectRefused(fewCameras, "pose", file, "cameras: 2 for 3 postures");
  expectRefused(clip, "pose", scratch / "missing" / "x.pose", "missing");

  const auto kinds = plugins.exporter->kinds();
  auto completed = plugin::completeExportOptions(kinds[0], nlohmann::ordered_json::object());
  ASSERT_TRUE(completed.ok());
  EXPECT_TRUE(completed->empty());
  EXPECT_FALSE(plugin::completeExportOptions(kinds[0], {{"fps", 30}}).ok());
}

// Counts progress and cancels once `cancelAt` frames are done (0: never).
class CountingMonitor final : public plugin::ExportMonitor {
 public:
  explicit CountingMonitor(std::size_t cancelAt = 0) : cancelAt_(cancelAt) {}
  void progress(std::size_t done, std::size_t total) noexcept override {
    if (done <= last_ || total != expectedTotal) monotonic = false;
    last_ = done;
    ++calls;
  }
  bool cancelled() const noexcept override { return cancelAt_ > 0 && last_ >= cancelAt_; }
  std::size_t expectedTotal = 0;
  std::size_t calls = 0;
  bool monotonic = true;
  std::size_t last() const { return last_; }

 private:
  std::size_t cancelAt_ = 0;
  std::size_t last_ = 0;
};

std::vector<Posture> sweep(std::size_t frames) {
  std::vector<Posture> postures;
  for (std::size_t f = 0; f < frames; ++f) {
    Posture p = Posture::neutral();
    p[Dof::rShoulder_raiseA] = static_cast<float>(f);
    postures.push_back(filled(p));
  }
  return postures;
}

TEST(PoseExporter, ReportsProgressPerFrameAndStopsWhenCancelled) {
  auto& plugins = buildPlugins();
  Scratch scratch;
  const auto clip =
      clipOf(sweep(40), std::vector<plugin::Camera>(40, frontCamera()), *plugins.avatar);
  CountingMonitor counting;
  counting.expectedTotal = 40;
  ASSERT_TRUE(plugins.exporter->writeMotion(clip, "pose", scratch / "all.pose", counting).ok());
  EXPECT_EQ(counting.calls, 40u);
  EXPECT_EQ(counting.last(), 40u);
  EXPECT_TRUE(counting.monotonic);

  CountingMonitor cancelling(10);
  cancelling.expectedTotal = 40;
  const Status cancelled =
      plugins.exporter->writeMotion(clip, "pose", scratch / "cancelled.pose", cancelling);
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.error().message, "cancelled");
  EXPECT_EQ(cancelling.last(), 10u);
  EXPECT_FALSE(fs::exists(scratch / "cancelled.pose"));
}

TEST(PoseExporter, ALongClipKeepsEveryFrame) {
  REQUIRE_READER();
  // 300 frames (10 s at 30 fps): the file holds each, the last one the last posture.
  auto& plugins = buildPlugins();
  Scratch scratch;
  auto clip =
      clipOf(sweep(300), std::vector<plugin::Camera>(300, obliqueCamera()), *plugins.avatar);
  clip.fps = 30.0;
  const Json read = exportAndRead(clip, scratch / "long.pose");
  ASSERT_TRUE(read.is_object());
  EXPECT_EQ(read.at("body").at("frames"), 300);
  EXPECT_EQ(read.at("body").at("fps").get<double>(), 30.0);
  ASSERT_EQ(read.at("body").at("data").size(), 300u);
  const ExpectedView view(obliqueCamera(), kWidth, kHeight);
  for (std::size_t f : {0, 151, 299}) {
    const auto world = forwardKinematics(clip.postures[f]);
    expectPixel(point(read, f, "RIGHT_HAND_LANDMARKS", 12), view.pixel(at(world, J::rMiddleTip)),
                "frame " + std::to_string(f));
  }
}

}  // namespace
}  // namespace signwright::exporting::pose
