// The BVH exporter (plugins/export/bvh), loaded through the real PluginRegistry from the build's
// plugin folder with the generated avatar as the clip's body model, its files read back by the
// tests' own reader (bvh_reader.hpp): every canonical joint where the kernel's forward kinematics
// puts it, at every frame, within 1 mm.
#include <gtest/gtest.h>

#include <unistd.h>
#include <array>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bvh_reader.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/gesture_sampler.hpp"
#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"

namespace signwright::test {
namespace {

using nlohmann::ordered_json;
using plugin::BodyModel;
using plugin::Exporter;
using plugin::ExportMonitor;

constexpr const char* kBvhExporter = "org.signwright.export.bvh";
constexpr const char* kAvatar = "org.signwright.avatar.generated";
constexpr double kMillimetre = 0.001;

// The registry on the build's plugin folder, the exporter and a body model, once per program.
struct Plugins {
  std::unique_ptr<plugin::PluginRegistry> registry;
  std::shared_ptr<Exporter> exporter;
  plugin::PluginPtr<BodyModel> body;
  std::string problem;
};

Plugins& plugins() {
  static Plugins loaded = [] {
    Plugins p;
    plugin::SearchPathInputs inputs;
    inputs.options = {SIGNWRIGHT_PLUGIN_DIR};
    inputs.includeInstallPrefix = false;
    p.registry = std::make_unique<plugin::PluginRegistry>(plugin::pluginSearchPath(inputs));
    p.registry->discover();
    p.registry->loadAll();
    auto exporter = p.registry->instance<Exporter>(kBvhExporter);
    if (!exporter.ok()) {
      p.problem = exporter.error().message;
      return p;
    }
    p.exporter = std::move(exporter).value();
    // The BVH holds the canonical skeleton; the avatar is what a real export's clip carries.
    auto body = p.registry->create<BodyModel>(kAvatar, ordered_json{{"cacheDirectory", "none"}});
    if (!body.ok()) {
      p.problem = body.error().message;
      return p;
    }
    p.body = std::move(body).value();
    return p;
  }();
  return loaded;
}

class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("signwright-bvh-test-" + std::to_string(::getpid()) + "-" + std::to_string(next_++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  static inline int next_ = 0;
  std::filesystem::path path_;
};

struct Exported {
  Status status;
  bool written = false;  // the file exists after the call
  std::string text;
  BvhFile file;
  std::string readError;
};

Exported exportBvh(const std::vector<Posture>& postures, double fps,
                   const ordered_json& options = ordered_json::object(),
                   ExportMonitor& monitor = plugin::silentExportMonitor()) {
  Exported out;
  Plugins& p = plugins();
  if (!p.problem.empty()) {
    out.status = Error{p.problem};
    return out;
  }
  const auto kinds = p.exporter->kinds();
  auto kind = plugin::findExportKind(kinds, "bvh");
  auto completed = plugin::completeExportOptions(*kind, options);
  if (!completed.ok()) {
    out.status = completed.error();
    return out;
  }
  plugin::ExportClip clip;
  clip.title = "test";
  clip.fps = fps;
  clip.postures = postures;
  clip.bodyModel = p.body.get();
  clip.cameras.assign(postures.size(), plugin::Camera{});
  clip.options = *completed;
  TempDir dir;
  const auto path = dir.path() / "motion.bvh";
  out.status = p.exporter->writeMotion(clip, "bvh", path, monitor);
  out.written = std::filesystem::exists(path);
  if (!out.status.ok()) return out;
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  out.text = buffer.str();
  out.file = readBvh(out.text, out.readError);
  return out;
}

// Every joint of the canonical body at `posture`, by the kernel (what `posture fk` prints).
std::array<glm::vec3, kCanonicalJointCount> kernelPositions(Posture posture) {
  std::array<glm::mat4, kCanonicalJointCount> world;
  fillComputedFields(posture, world);
  std::array<glm::vec3, kCanonicalJointCount> positions;
  for (std::size_t j = 0; j < kCanonicalJointCount; ++j) positions[j] = glm::vec3(world[j][3]);
  return positions;
}

bool isTip(std::string_view name) {
  return name.size() > 3 && name.substr(name.size() - 3) == "Tip";
}

// The node of the file standing for canonical joint j when the file has canonical names: the
// joint itself, or for a finger or thumb tip its parent's End Site.
int canonicalNode(const BvhFile& file, std::size_t j) {
  const Skeleton& skeleton = canonicalSkeleton();
  const std::string name = skeleton.names()[j];
  if (!isTip(name)) return file.find(name);
  const auto parent = static_cast<std::size_t>(skeleton.parents()[j]);
  return file.find(skeleton.names()[parent] + "/End Site");
}

// The largest distance (metres) between a canonical joint in the file and in the kernel's FK over
// all frames; every joint must be in the file.
double largestError(const BvhFile& file, const std::vector<Posture>& postures,
                    double unitsPerMetre = 100.0) {
  double largest = 0.0;
  for (std::size_t f = 0; f < postures.size(); ++f) {
    const auto read = bvhPositions(file, f);
    const auto expected = kernelPositions(postures[f]);
    for (std::size_t j = 0; j < kCanonicalJointCount; ++j) {
      const int node = canonicalNode(file, j);
      if (node < 0) {
        ADD_FAILURE() << "joint " << canonicalSkeleton().names()[j] << " is not in the file";
        return 1e9;
      }
      const double error = glm::length(read[static_cast<std::size_t>(node)] / unitsPerMetre -
                                       glm::dvec3(expected[j]));
      largest = std::max(largest, error);
    }
  }
  return largest;
}

// A gesture of four keyframes that moves the body centre and turns the body, raises and bends
// both arms, turns the forearms, bends the wrists, the fingers and the thumbs and turns the head
// and the eyes, sampled at `fps` through the hand constraints.
std::vector<Posture> signingClip(double fps) {
  Gesture gesture;
  Posture start = Posture::neutral();
  Posture reach = start;
  reach.setCenter({0.10f, 0.02f, -0.05f});
  reach.setOrientation({10.0f, 30.0f, -5.0f});
  reach[Dof::rShoulder_raiseA] = 40;
  reach[Dof::rShoulder_swingA] = 60;
  reach[Dof::rShoulder_rotateA] = 20;
  reach[Dof::rForearm_bendA] = 90;
  reach[Dof::rForearm_rotateA] = 45;
  reach[Dof::rHand_wristFE] = 20;
  reach[Dof::rHand_wristAA] = 10;
  reach[Dof::lShoulder_raiseA] = 20;
  reach[Dof::lShoulder_swingA] = 30;
  reach[Dof::lForearm_bendA] = 110;
  reach[Dof::lForearm_rotateA] = -30;
  reach[Dof::head_nodA] = 10;
  reach[Dof::head_turnA] = 20;
  reach[Dof::head_gazeTurnA] = -15;
  reach[Dof::head_gazeRaiseA] = 10;
  for (Digit digit : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    reach.finger(Side::Right, digit, FingerDof::McpFE) = 60;
    reach.finger(Side::Right, digit, FingerDof::PipFE) = 70;
    reach.finger(Side::Right, digit, FingerDof::DipFE) = 30;
  }
  reach.thumb(Side::Right, ThumbDof::CmcAA) = 30;
  reach.thumb(Side::Right, ThumbDof::CmcFE) = 15;
  Posture turn = reach;
  turn.setCenter({-0.05f, -0.03f, 0.20f});
  turn.setOrientation({-20.0f, 150.0f, 15.0f});
  turn[Dof::rShoulder_raiseA] = 95;
  turn[Dof::rShoulder_swingA] = 120;
  turn[Dof::rForearm_bendA] = 40;
  turn[Dof::rHand_wristFE] = -40;
  turn[Dof::lShoulder_swingA] = 85;
  turn[Dof::lShoulder_rotateA] = -40;
  turn[Dof::lHand_wristAA] = -20;
  for (Digit digit : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    turn.finger(Side::Left, digit, FingerDof::McpFE) = 80;
    turn.finger(Side::Left, digit, FingerDof::PipFE) = 90;
    turn.finger(Side::Right, digit, FingerDof::McpFE) = 0;
    turn.finger(Side::Right, digit, FingerDof::McpAA) = 10;
  }
  turn.thumb(Side::Left, ThumbDof::CmcAA) = 40;
  turn.thumb(Side::Left, ThumbDof::McpFE) = 40;
  turn.thumb(Side::Left, ThumbDof::IpFE) = 60;
  Posture back = start;
  back.setOrientation({0.0f, -60.0f, 0.0f});
  back[Dof::rForearm_bendA] = 130;
  back[Dof::lForearm_bendA] = 130;
  gesture.keyframes = {{0.0, start}, {0.5, reach}, {1.1, turn}, {1.6, back}};
  auto track = GestureTrack::build(gesture);
  EXPECT_TRUE(track.ok());
  std::vector<Posture> postures;
  for (std::size_t f = 0; static_cast<double>(f) / fps <= track->endTime() + 1e-9; ++f) {
    Posture posture = sampleGesture(*track, static_cast<double>(f) / fps);
    fillComputedFields(posture);
    postures.push_back(posture);
  }
  return postures;
}

std::size_t lineCount(std::string_view text, std::string_view start) {
  std::size_t count = 0;
  std::istringstream lines{std::string(text)};
  for (std::string line; std::getline(lines, line);) {
    const auto first = line.find_first_not_of('\t');
    if (first != std::string::npos && line.compare(first, start.size(), start) == 0) ++count;
  }
  return count;
}

TEST(BvhExport, ThePluginOffersItsKindWithTheOptions) {
  ASSERT_EQ(plugins().problem, "");
  const auto kinds = plugins().exporter->kinds();
  ASSERT_EQ(kinds.size(), 1u);
  const plugin::ExportKind& kind = kinds.front();
  EXPECT_EQ(kind.file.id, "bvh");
  EXPECT_EQ(kind.file.extensions, std::vector<std::string>{".bvh"});
  EXPECT_EQ(kind.input, plugin::ExportInput::Motion);
  EXPECT_EQ(kind.destination, plugin::ExportDestination::File);
  ASSERT_EQ(kind.options.size(), 3u);
  EXPECT_EQ(kind.options[0].name, "boneNames");
  EXPECT_EQ(kind.options[0].value, "canonical");
  EXPECT_EQ(kind.options[1].name, "units");
  EXPECT_EQ(kind.options[1].value, "centimetres");
  EXPECT_EQ(kind.options[2].name, "rotationOrder");
  EXPECT_EQ(kind.options[2].value, "ZXY");
  auto refused = plugin::completeExportOptions(kind, ordered_json{{"boneNames", "vicon"}});
  EXPECT_FALSE(refused.ok());
}

TEST(BvhExport, EveryCanonicalJointOfAGestureIsWhereTheKernelPutsItAtEveryFrame) {
  const auto postures = signingClip(30.0);
  ASSERT_GT(postures.size(), 40u);
  const Exported out = exportBvh(postures, 30.0);
  ASSERT_TRUE(out.status.ok()) << out.status.error().message;
  ASSERT_EQ(out.readError, "");
  const double error = largestError(out.file, postures);
  EXPECT_LT(error, kMillimetre);
  // What the file's precision gives: far better than the budget.
  EXPECT_LT(error, 0.05 * kMillimetre);
  RecordProperty("largest_error_micrometres", std::to_string(error * 1e6));
}

TEST(BvhExport, TheHierarchyHasEveryCanonicalJointTheTipsAsEndSitesAndNoTwistJoints) {
  const Exported out = exportBvh({Posture::neutral()}, 30.0);
  ASSERT_TRUE(out.status.ok()) << out.status.error().message;
  ASSERT_EQ(out.readError, "");
  const Skeleton& skeleton = canonicalSkeleton();
  std::size_t joints = 0, endSites = 0;
  for (const BvhNode& node : out.file.nodes) (node.endSite ? endSites : joints) += 1;
  // 65 canonical joints: 10 tips are End Sites; the other 55 are joints, and the 7 leaves among
  // them (eyes, jaw, palm centres, toes) end in End Sites of their own.
  EXPECT_EQ(joints, skeleton.jointCount() - 10);
  EXPECT_EQ(endSites, 10u + 7u);
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j)
    EXPECT_GE(canonicalNode(out.file, j), 0) << skeleton.names()[j];
  EXPECT_EQ(out.file.nodes.front().name, "torso");
  EXPECT_EQ(out.file.find("rForearmTwist"), -1);
  EXPECT_EQ(out.file.find("lForearmTwist"), -1);
  EXPECT_EQ(out.file.find("rIndexTip"), -1);  // unnamed: an End Site
  EXPECT_EQ(out.file.nodes[static_cast<std::size_t>(out.file.find("rWrist"))].parent,
            out.file.find("rElbow"));
  // The root: six channels, positions first; every other joint three rotations.
  EXPECT_EQ(out.file.nodes.front().channels,
            (std::vector<std::string>{"Xposition", "Yposition", "Zposition", "Zrotation",
                                      "Xrotation", "Yrotation"}));
  for (std::size_t n = 1; n < out.file.nodes.size(); ++n) {
    if (out.file.nodes[n].endSite) continue;
    EXPECT_EQ(out.file.nodes[n].channels,
              (std::vector<std::string>{"Zrotation", "Xrotation", "Yrotation"}))
        << out.file.nodes[n].name;
  }
}

TEST(BvhExport, TheZeroPoseHasNoRotationAndTheOffsetsAreTheRestSkeletonInCentimetres) {
  const Exported out = exportBvh({Posture::neutral()}, 30.0);
  ASSERT_TRUE(out.status.ok()) << out.status.error().message;
  ASSERT_EQ(out.readError, "");
  // BVH has no rest rotation: the zero pose (the thumbs' rest rotation included) is all zeros.
  for (std::size_t c = 3; c < out.file.channelCount; ++c)
    EXPECT_EQ(out.file.frames[0][c], 0.0) << "channel " << c;
  const auto rest = kernelPositions(Posture::neutral());
  const Skeleton& skeleton = canonicalSkeleton();
  const auto parents = skeleton.parents();
  const float upperArm = canonicalLandmarks().upperArmLength;
  const BvhNode& elbow = out.file.nodes[static_cast<std::size_t>(out.file.find("rElbow"))];
  EXPECT_NEAR(elbow.offset.x, 0.0, 1e-4);
  EXPECT_NEAR(elbow.offset.y, -upperArm * 100.0, 1e-3);
  for (std::size_t j = 1; j < skeleton.jointCount(); ++j) {
    const int node = canonicalNode(out.file, j);
    ASSERT_GE(node, 0);
    const glm::dvec3 expected =
        glm::dvec3(rest[j] - rest[static_cast<std::size_t>(parents[j])]) * 100.0;
    const glm::dvec3 offset = out.file.nodes[static_cast<std::size_t>(node)].offset;
    EXPECT_LT(glm::length(offset - expected), 1e-3) << skeleton.names()[j];
  }
}

TEST(BvhExport, FramesAndFrameTimeFollowTheClip) {
  for (double fps : {30.0, 24.0, 29.97, 60.0}) {
    const auto postures = signingClip(fps);
    const Exported out = exportBvh(postures, fps);
    ASSERT_TRUE(out.status.ok()) << out.status.error().message;
    ASSERT_EQ(out.readError, "") << fps;
    EXPECT_EQ(out.file.frameCount, postures.size());
    EXPECT_EQ(out.file.frames.size(), postures.size());
    EXPECT_NEAR(out.file.frameTime, 1.0 / fps, 1e-10) << fps;
    EXPECT_NE(out.text.find("Frames: " + std::to_string(postures.size()) + "\n"),
              std::string::npos);
    // One line per frame after "Frame Time:", each with every channel.
    const std::string motion = out.text.substr(out.text.find("Frame Time:"));
    std::istringstream lines(motion);
    std::string line;
    std::getline(lines, line);
    std::size_t frames = 0;
    while (std::getline(lines, line)) {
      std::istringstream values(line);
      std::size_t count = 0;
      for (double v; values >> v;) ++count;
      EXPECT_EQ(count, out.file.channelCount);
      ++frames;
    }
    EXPECT_EQ(frames, postures.size());
  }
}

TEST(BvhExport, EveryRotationOrderIsDeclaredAndReadBackInThatOrder) {
  const auto postures = signingClip(30.0);
  for (std::string order : {"ZXY", "XYZ", "XZY", "YXZ", "YZX", "ZYX"}) {
    const Exported out = exportBvh(postures, 30.0, ordered_json{{"rotationOrder", order}});
    ASSERT_TRUE(out.status.ok()) << out.status.error().message;
    ASSERT_EQ(out.readError, "");
    const std::string channels =
        std::string(1, order[0]) + "rotation " + order[1] + "rotation " + order[2] + "rotation";
    EXPECT_EQ(lineCount(out.text, "CHANNELS 3 " + channels), canonicalSkeleton().jointCount() - 11)
        << order;
    EXPECT_EQ(lineCount(out.text, "CHANNELS 6 Xposition Yposition Zposition " + channels), 1u);
    EXPECT_LT(largestError(out.file, postures), kMillimetre) << order;
    // Read in another order, the same numbers put the joints elsewhere: the order matters.
    BvhFile misread = out.file;
    for (BvhNode& node : misread.nodes) {
      if (node.channels.size() >= 3)
        std::swap(node.channels[node.channels.size() - 3], node.channels[node.channels.size() - 1]);
    }
    EXPECT_GT(largestError(misread, postures), 10.0 * kMillimetre) << order;
  }
}

TEST(BvhExport, AtGimbalLockThePositionsHoldAndTheCurvesStayContinuous) {
  // The right arm swings forward through 90 degrees (the middle channel of ZXY at -90) and the
  // body leans back through 90 degrees, on the frames' exact values and around them.
  std::vector<Posture> postures;
  for (int step = 0; step <= 40; ++step) {
    Posture posture = Posture::neutral();
    posture[Dof::rShoulder_swingA] = 70.0f + static_cast<float>(step);
    posture[Dof::rShoulder_raiseA] = step < 20 ? 0.0f : 0.5f * static_cast<float>(step - 20);
    posture[Dof::rForearm_bendA] = 30.0f;
    posture.setOrientation({70.0f + static_cast<float>(step), 10.0f, 0.0f});
    fillComputedFields(posture);
    postures.push_back(posture);
  }
  const Exported out = exportBvh(postures, 30.0);
  ASSERT_TRUE(out.status.ok()) << out.status.error().message;
  ASSERT_EQ(out.readError, "");
  EXPECT_LT(largestError(out.file, postures), kMillimetre);
  // Leaving the lock, the first and third angles move fast however they are chosen (one frame
  // after the lock, 0.5 degrees of raise against 1 degree of swing past it turn them by 26.6
  // degrees), but they never flip to the other solution (180 degrees away) nor wrap by 360; away
  // from the lock they change as slowly as the motion.
  bool locked = false;
  for (const char* joint : {"torso", "rShoulder"}) {
    const BvhNode& node = out.file.nodes[static_cast<std::size_t>(out.file.find(joint))];
    const std::size_t first = node.firstChannel + node.channels.size() - 3;
    auto nearLock = [&](std::size_t f) {
      return std::abs(std::abs(out.file.frames[f][first + 1]) - 90.0) < 10.0;
    };
    for (std::size_t f = 0; f < out.file.frames.size(); ++f) {
      if (std::abs(std::abs(out.file.frames[f][first + 1]) - 90.0) < 1e-3) locked = true;
    }
    for (std::size_t f = 1; f < out.file.frames.size(); ++f) {
      const double limit = nearLock(f) || nearLock(f - 1) ? 45.0 : 10.0;
      for (std::size_t c = first; c < first + 3; ++c) {
        EXPECT_LT(std::abs(out.file.frames[f][c] - out.file.frames[f - 1][c]), limit)
            << joint << " frame " << f << " channel " << c - first;
      }
    }
  }
  EXPECT_TRUE(locked) << "the clip passes through gimbal lock";
}

TEST(BvhExport, MixamoNamesAreWrittenAndTheJointsStayWhereTheyWere) {
  const auto postures = signingClip(30.0);
  const Exported canonical = exportBvh(postures, 30.0);
  const Exported mixamo = exportBvh(postures, 30.0, ordered_json{{"boneNames", "mixamo"}});
  ASSERT_TRUE(mixamo.status.ok()) << mixamo.status.error().message;
  ASSERT_EQ(mixamo.readError, "");
  ASSERT_EQ(mixamo.file.nodes.size(), canonical.file.nodes.size());
  // The same motion, node for node.
  EXPECT_EQ(mixamo.file.frames, canonical.file.frames);
  auto mixamoNameOf = [&](const std::string& canonicalName) {
    const int node = canonical.file.find(canonicalName);
    return node < 0 ? std::string("(absent)")
                    : mixamo.file.nodes[static_cast<std::size_t>(node)].name;
  };
  EXPECT_EQ(mixamo.file.nodes.front().name, "mixamorig:Hips");
  EXPECT_EQ(mixamoNameOf("neck"), "mixamorig:Neck");
  EXPECT_EQ(mixamoNameOf("head"), "mixamorig:Head");
  EXPECT_EQ(mixamoNameOf("lEye"), "mixamorig:LeftEye");
  EXPECT_EQ(mixamoNameOf("rCollar"), "mixamorig:RightShoulder");
  EXPECT_EQ(mixamoNameOf("rShoulder"), "mixamorig:RightArm");
  EXPECT_EQ(mixamoNameOf("rElbow"), "mixamorig:RightForeArm");
  EXPECT_EQ(mixamoNameOf("rWrist"), "mixamorig:RightHand");
  EXPECT_EQ(mixamoNameOf("lThumbCMC"), "mixamorig:LeftHandThumb1");
  EXPECT_EQ(mixamoNameOf("lThumbIP"), "mixamorig:LeftHandThumb3");
  EXPECT_EQ(mixamoNameOf("rIndexMCP"), "mixamorig:RightHandIndex1");
  EXPECT_EQ(mixamoNameOf("lPinkyDIP"), "mixamorig:LeftHandPinky3");
  EXPECT_EQ(mixamoNameOf("rHip"), "mixamorig:RightUpLeg");
  EXPECT_EQ(mixamoNameOf("lKnee"), "mixamorig:LeftLeg");
  EXPECT_EQ(mixamoNameOf("rAnkle"), "mixamorig:RightFoot");
  EXPECT_EQ(mixamoNameOf("lToes"), "mixamorig:LeftToeBase");
  // No Mixamo counterpart: the canonical name stays.
  EXPECT_EQ(mixamoNameOf("pelvis"), "pelvis");
  EXPECT_EQ(mixamoNameOf("jaw"), "jaw");
  EXPECT_EQ(mixamoNameOf("rPalmCenter"), "rPalmCenter");
  // Every name as the reviewed map says (data/bvh_joints.json, the file the plugin embeds).
  std::ifstream in(std::filesystem::path(SIGNWRIGHT_SOURCE_DIR) /
                   "plugins/export/bvh/data/bvh_joints.json");
  const auto map = nlohmann::json::parse(in);
  std::size_t named = 0;
  for (const auto& entry : map["joints"]) {
    const std::string name = entry["canonical"].get<std::string>();
    if (entry.value("endSite", false)) continue;
    const std::string expected =
        entry["mixamo"].is_null()
            ? name
            : map["mixamoPrefix"].get<std::string>() + entry["mixamo"].get<std::string>();
    EXPECT_EQ(mixamoNameOf(name), expected);
    ++named;
  }
  EXPECT_EQ(named, canonicalSkeleton().jointCount() - 10);
  // And the joints where the kernel puts them, read by node order.
  BvhFile renamed = mixamo.file;
  for (std::size_t n = 0; n < renamed.nodes.size(); ++n)
    renamed.nodes[n].name = canonical.file.nodes[n].name;
  EXPECT_LT(largestError(renamed, postures), kMillimetre);
}

TEST(BvhExport, MetresAreAHundredthOfTheCentimetres) {
  const auto postures = signingClip(30.0);
  const Exported centimetres = exportBvh(postures, 30.0);
  const Exported metres = exportBvh(postures, 30.0, ordered_json{{"units", "metres"}});
  ASSERT_TRUE(metres.status.ok()) << metres.status.error().message;
  ASSERT_EQ(metres.readError, "");
  EXPECT_LT(largestError(metres.file, postures, 1.0), kMillimetre);
  const BvhNode& elbow = metres.file.nodes[static_cast<std::size_t>(metres.file.find("rElbow"))];
  const BvhNode& elbowCm =
      centimetres.file.nodes[static_cast<std::size_t>(centimetres.file.find("rElbow"))];
  EXPECT_NEAR(elbow.offset.y * 100.0, elbowCm.offset.y, 1e-3);
  EXPECT_NEAR(metres.file.frames[10][0] * 100.0, centimetres.file.frames[10][0], 1e-3);
}

// Cancels once `after` frames were reported; counts the reports.
class CancellingMonitor : public ExportMonitor {
 public:
  explicit CancellingMonitor(std::size_t after) : after_(after) {}
  void progress(std::size_t done, std::size_t total) noexcept override {
    if (done != last_ + 1) ordered_ = false;
    last_ = done;
    total_ = total;
  }
  bool cancelled() const noexcept override { return last_ >= after_; }
  std::size_t last_ = 0, total_ = 0;
  bool ordered_ = true;

 private:
  std::size_t after_;
};

TEST(BvhExport, ProgressIsReportedPerFrameAndACancelledExportFails) {
  const auto postures = signingClip(30.0);
  CancellingMonitor whole(postures.size() + 1);
  const Exported done = exportBvh(postures, 30.0, ordered_json::object(), whole);
  ASSERT_TRUE(done.status.ok()) << done.status.error().message;
  EXPECT_EQ(whole.last_, postures.size());
  EXPECT_EQ(whole.total_, postures.size());
  EXPECT_TRUE(whole.ordered_);

  CancellingMonitor early(5);
  const Exported cancelled = exportBvh(postures, 30.0, ordered_json::object(), early);
  ASSERT_FALSE(cancelled.status.ok());
  EXPECT_NE(cancelled.status.error().message.find("cancelled"), std::string::npos)
      << cancelled.status.error().message;
  EXPECT_EQ(early.last_, 5u);
  EXPECT_FALSE(cancelled.written) << "a cancelled export writes nothing";
}

// A clip the host would send, for the checks below.
plugin::ExportClip validClip() {
  plugin::ExportClip clip;
  clip.title = "checks";
  clip.fps = 30.0;
  Posture posture = Posture::neutral();
  fillComputedFields(posture);
  clip.postures = {posture, posture};
  clip.bodyModel = plugins().body.get();
  clip.cameras.assign(clip.postures.size(), plugin::Camera{});
  const auto kinds = plugins().exporter->kinds();
  clip.options = *plugin::completeExportOptions(kinds.front(), ordered_json::object());
  return clip;
}

TEST(BvhExport, OptionsAndTheKindAreCheckedBeforeAnythingIsWritten) {
  ASSERT_EQ(plugins().problem, "");
  TempDir dir;
  const auto path = dir.path() / "refused.bvh";
  struct Case {
    const char* what;
    std::function<void(plugin::ExportClip&)> spoil;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"a bone name it does not know", [](auto& c) { c.options["boneNames"] = "vicon"; },
       "boneNames"},
      {"a unit that is not a string", [](auto& c) { c.options["units"] = 100; }, "units"},
      {"a rotation order it does not offer", [](auto& c) { c.options["rotationOrder"] = "XXY"; },
       "rotationOrder"},
      {"an option it does not take", [](auto& c) { c.options["scale"] = 2; }, "scale"},
      {"an option missing", [](auto& c) { c.options.erase("units"); }, "options"},
      {"no body model", [](auto& c) { c.bodyModel = nullptr; }, "bodyModel"},
      {"no frames",
       [](auto& c) {
         c.postures.clear();
         c.cameras.clear();
       },
       "postures"},
      {"a frame rate out of range", [](auto& c) { c.fps = 0.0; }, "fps"},
  };
  for (const Case& test : cases) {
    plugin::ExportClip clip = validClip();
    test.spoil(clip);
    const Status status =
        plugins().exporter->writeMotion(clip, "bvh", path, plugin::silentExportMonitor());
    ASSERT_FALSE(status.ok()) << test.what;
    EXPECT_NE(status.error().message.find(test.message), std::string::npos)
        << test.what << ": " << status.error().message;
    EXPECT_FALSE(std::filesystem::exists(path)) << test.what;
  }
  const Status otherKind =
      plugins().exporter->writeMotion(validClip(), "gltf", path, plugin::silentExportMonitor());
  ASSERT_FALSE(otherKind.ok());
  EXPECT_NE(otherKind.error().message.find("bvh"), std::string::npos)
      << "names the kinds it has: " << otherKind.error().message;
  EXPECT_FALSE(std::filesystem::exists(path));
  // The same clip unspoilt is written.
  ASSERT_TRUE(plugins()
                  .exporter->writeMotion(validClip(), "bvh", path, plugin::silentExportMonitor())
                  .ok());
  EXPECT_TRUE(std::filesystem::exists(path));
}

TEST(BvhExport, AFolderThatCannotBeWrittenFailsNamingThePath) {
  ASSERT_EQ(plugins().problem, "");
  TempDir dir;
  const auto path = dir.path() / "missing" / "motion.bvh";
  const Status status =
      plugins().exporter->writeMotion(validClip(), "bvh", path, plugin::silentExportMonitor());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find(path.string()), std::string::npos)
      << status.error().message;
}

}  // namespace
}  // namespace signwright::test
