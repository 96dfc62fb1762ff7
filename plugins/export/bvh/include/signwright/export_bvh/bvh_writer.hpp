#pragma once
// The BVH writer of sw_export_bvh (plugins/export/bvh/README.md): the canonical body as a BVH
// hierarchy, and each posture as one line of channel values, the joints' rotations decomposed
// into Euler angles in the order the file declares.

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/kernel/skeleton.hpp"

namespace signwright::exporting::bvh {

// One joint of the canonical body as data/bvh_joints.json describes it.
struct JointEntry {
  std::string canonical;
  std::string mixamo;    // without the prefix; empty: Mixamo has no such joint
  bool endSite = false;  // written as an End Site (a leaf that BVH leaves unnamed)
};

// data/bvh_joints.json read and checked against the canonical body: one entry per canonical
// joint, in its order; Mixamo names unique; End Sites only at leaves.
struct JointMap {
  std::string mixamoPrefix;
  std::vector<JointEntry> joints;
};
Result<JointMap> parseJointMap(std::string_view text);
std::string_view bundledJointMapJson();  // embedded at build time

enum class BoneNames { Canonical, Mixamo };

struct BvhOptions {
  BoneNames boneNames = BoneNames::Canonical;
  double unitsPerMetre = 100.0;  // centimetres; 1 for metres
  // The rotation channels' order: R = R(order[0]) * R(order[1]) * R(order[2]), about the joint's
  // own axes (intrinsic), as BVH readers apply the channels in the order they are declared.
  std::array<Axis, 3> rotationOrder{Axis::Z, Axis::X, Axis::Y};
};

// "ZXY" and the like: three different letters of X, Y, Z.
Result<std::array<Axis, 3>> parseRotationOrder(std::string_view text);

// The Euler angles (degrees) of `rotation` = R(order[0], a) * R(order[1], b) * R(order[2], c).
// Of the two solutions, and of their turns by whole multiples of 360 degrees, the one nearest
// `previous` (the same joint's angles one frame earlier) is chosen, so the curves stay continuous.
// At gimbal lock (b = +-90 degrees) only a +- c is determined; a keeps its previous value.
glm::dvec3 eulerAngles(const glm::dmat3& rotation, const std::array<Axis, 3>& order,
                       const glm::dvec3& previous);

// The canonical body as a BVH skeleton: built once per export, then one frame per posture.
class BvhSkeleton {
 public:
  static Result<BvhSkeleton> make(const JointMap& map, const BvhOptions& options);

  // HIERARCHY ... up to and without MOTION.
  const std::string& hierarchy() const { return hierarchy_; }
  // The number of values on each frame's line.
  std::size_t channelCount() const { return 3 + 3 * channelJoints_.size(); }
  // Appends the posture's line (ending in '\n'): the root's position, then every joint's rotation
  // channels in hierarchy order. Keeps each joint's angles for the next frame's continuity.
  Status appendFrame(const Posture& posture, std::string& out);

 private:
  BvhOptions options_;
  std::string hierarchy_;
  std::vector<int> channelJoints_;      // canonical joints with channels, in hierarchy order
  std::vector<glm::mat4> world_;        // this frame's forward kinematics
  std::vector<glm::dmat3> restWorld_;   // each canonical joint's world rotation at zero pose
  std::vector<glm::dmat3> frameWorld_;  // this frame's BVH joint frames (world rotations)
  std::vector<glm::dvec3> previous_;    // each joint's angles of the previous frame
};

// Writes the whole file (HIERARCHY, MOTION, one line per posture) to `path`, reporting each frame
// to the monitor and failing with "cancelled" once it is cancelled.
Status writeBvhFile(const JointMap& map, const std::vector<Posture>& postures, double fps,
                    const BvhOptions& options, const std::filesystem::path& path,
                    plugin::ExportMonitor& monitor);

}  // namespace signwright::exporting::bvh
