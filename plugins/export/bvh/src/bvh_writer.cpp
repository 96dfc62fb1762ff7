#include "signwright/export_bvh/bvh_writer.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <set>

#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "signwright/export/export_common.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::exporting::bvh {
namespace {

constexpr std::string_view kJointMapFormat = "signwright.bvhjoints/1";
constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr int kAngleDecimals = 4;  // degrees: 1e-4 degree moves a 1 m lever by 2 micrometres
// Below this |cos b| the first and third axes are taken as aligned (gimbal lock): holding the
// first angle then moves a 1 m lever by at most a few micrometres.
constexpr double kLocked = 1e-6;

// Decimals of a length: micrometres in centimetres or metres.
int lengthDecimals(double unitsPerMetre) {
  return unitsPerMetre >= 100.0 ? 4 : 6;
}

// Row `row`, column `col` of a column-major glm matrix.
double at(const glm::dmat3& m, int row, int col) {
  return m[col][row];
}

glm::dmat3 axisRotation(Axis axis, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  const int i = static_cast<int>(axis), j = (i + 1) % 3, k = (i + 2) % 3;
  glm::dmat3 m(1.0);
  m[j][j] = c;
  m[k][k] = c;
  m[j][k] = s;  // column j, row k
  m[k][j] = -s;
  return m;
}

double unwrapNear(double degrees, double previous) {
  return degrees + 360.0 * std::round((previous - degrees) / 360.0);
}

double distance(const glm::dvec3& a, const glm::dvec3& b) {
  return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z);
}

void appendNumber(std::string& out, double value, int decimals) {
  // Whatever rounds to zero is written as zero, not "-0.0000".
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
  char buffer[64];
  const auto written =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  out.append(buffer, written.ptr);
}

std::string_view channelName(Axis axis) {
  switch (axis) {
    case Axis::X:
      return "Xrotation";
    case Axis::Y:
      return "Yrotation";
    default:
      return "Zrotation";
  }
}

Error mapError(const std::string& what) {
  return Error{"bvh_joints.json: " + what};
}

}  // namespace

Result<JointMap> parseJointMap(std::string_view text) {
  const auto document = nlohmann::json::parse(text, nullptr, false);
  if (document.is_discarded() || !document.is_object()) return mapError("not a JSON object");
  for (const auto& [key, value] : document.items()) {
    if (key != "format" && key != "description" && key != "mixamoPrefix" && key != "sources" &&
        key != "joints")
      return mapError(key + ": unknown field");
  }
  if (!document.contains("format") || !document["format"].is_string() ||
      document["format"].get<std::string>() != kJointMapFormat)
    return mapError("format: expected \"" + std::string(kJointMapFormat) + "\"");
  if (!document.contains("mixamoPrefix") || !document["mixamoPrefix"].is_string())
    return mapError("mixamoPrefix: expected a string");
  if (!document.contains("joints") || !document["joints"].is_array())
    return mapError("joints: expected an array");

  const Skeleton& skeleton = canonicalSkeleton();
  const auto names = skeleton.names();
  const auto parents = skeleton.parents();
  const auto& joints = document["joints"];
  if (joints.size() != skeleton.jointCount())
    return mapError("joints: " + std::to_string(joints.size()) + " entries for the " +
                    std::to_string(skeleton.jointCount()) + " joints of the canonical body");
  std::vector<int> childCount(skeleton.jointCount(), 0);
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    if (parents[j] >= 0) ++childCount[static_cast<std::size_t>(parents[j])];
  }

  JointMap map;
  map.mixamoPrefix = document["mixamoPrefix"].get<std::string>();
  std::set<std::string, std::less<>> mixamoNames;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto& entry = joints[j];
    const std::string where = "joints[" + std::to_string(j) + "]";
    if (!entry.is_object()) return mapError(where + ": expected an object");
    for (const auto& [key, value] : entry.items()) {
      if (key != "canonical" && key != "mixamo" && key != "endSite" && key != "note")
        return mapError(where + "." + key + ": unknown field");
    }
    JointEntry joint;
    if (!entry.contains("canonical") || !entry["canonical"].is_string() ||
        entry["canonical"].get<std::string>() != names[j])
      return mapError(where + ".canonical: expected \"" + names[j] +
                      "\" (the canonical body's joints, in its order)");
    joint.canonical = names[j];
    if (!entry.contains("mixamo") || !(entry["mixamo"].is_string() || entry["mixamo"].is_null()))
      return mapError(where + ".mixamo: expected a name or null");
    if (entry["mixamo"].is_string()) {
      joint.mixamo = entry["mixamo"].get<std::string>();
      if (joint.mixamo.empty() || !mixamoNames.insert(joint.mixamo).second)
        return mapError(where + ".mixamo: empty or used twice");
    }
    if (entry.contains("endSite")) {
      if (!entry["endSite"].is_boolean()) return mapError(where + ".endSite: expected a boolean");
      joint.endSite = entry["endSite"].get<bool>();
    }
    if (joint.endSite) {
      // BVH ends a chain with an End Site: a leaf, its parent's only child.
      const int parent = parents[j];
      if (childCount[j] != 0 || parent < 0 || childCount[static_cast<std::size_t>(parent)] != 1)
        return mapError(where + ".endSite: " + joint.canonical +
                        " is not a leaf that is its parent's only child");
    }
    map.joints.push_back(std::move(joint));
  }
  // A canonical name must not stand for another joint's Mixamo name.
  for (const JointEntry& joint : map.joints) {
    if (joint.mixamo.empty() && mixamoNames.count(joint.canonical) != 0)
      return mapError(joint.canonical + ": the canonical name is also a Mixamo name");
  }
  return map;
}

Result<std::array<Axis, 3>> parseRotationOrder(std::string_view text) {
  std::array<Axis, 3> order{};
  bool seen[3] = {false, false, false};
  if (text.size() != 3) return Error{"rotation order '" + std::string(text) + "': not 3 axes"};
  for (std::size_t i = 0; i < 3; ++i) {
    const int axis = text[i] - 'X';
    if (axis < 0 || axis > 2 || seen[axis])
      return Error{"rotation order '" + std::string(text) + "': not X, Y and Z once each"};
    seen[axis] = true;
    order[i] = static_cast<Axis>(axis);
  }
  return order;
}

glm::dvec3 eulerAngles(const glm::dmat3& rotation, const std::array<Axis, 3>& order,
                       const glm::dvec3& previous) {
  // R = R_i(a) R_j(b) R_k(c), e = +1 for the cyclic orders (XYZ, YZX, ZXY) and -1 for the others.
  // a turns R[j][k] to zero: tan a = -e R[j][k] / R[k][k]. Then N = R_i(a)^T R = R_j(b) R_k(c)
  // exactly, whose column k is R_j(b) e_k (sin b = e N[i][k], cos b = N[k][k]) and whose row j
  // is that of R_k(c) (sin c = e N[j][i], cos c = N[j][j]). Taking b and c from N rather than
  // from R keeps the three consistent near gimbal lock, where a and c are ill-conditioned.
  const int i = static_cast<int>(order[0]);
  const int j = static_cast<int>(order[1]);
  const int k = static_cast<int>(order[2]);
  const double e = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;
  // |cos b|: the length of (R[j][k], R[k][k]), the column k outside row i.
  const double cosB = std::hypot(at(rotation, j, k), at(rotation, k, k));
  // At gimbal lock (b = +-90 degrees) only a +- c is determined: a keeps its previous value.
  const double a = cosB < kLocked ? previous.x / kDegrees
                                  : std::atan2(-e * at(rotation, j, k), at(rotation, k, k));
  const glm::dmat3 n = glm::transpose(axisRotation(order[0], a)) * rotation;
  const double b = std::atan2(e * at(n, i, k), at(n, k, k));
  const double c = std::atan2(e * at(n, j, i), at(n, j, j));
  // The other solution: (a + 180, 180 - b, c + 180).
  const glm::dvec3 first{a * kDegrees, b * kDegrees, c * kDegrees};
  const glm::dvec3 second{first.x + 180.0, 180.0 - first.y, first.z + 180.0};
  auto near = [&](const glm::dvec3& angles) {
    return glm::dvec3{unwrapNear(angles.x, previous.x), unwrapNear(angles.y, previous.y),
                      unwrapNear(angles.z, previous.z)};
  };
  const glm::dvec3 one = near(first), other = near(second);
  return distance(other, previous) < distance(one, previous) ? other : one;
}

Result<BvhSkeleton> BvhSkeleton::make(const JointMap& map, const BvhOptions& options) {
  const Skeleton& skeleton = canonicalSkeleton();
  const std::size_t count = skeleton.jointCount();
  if (map.joints.size() != count) return Error{"the joint map does not fit the canonical body"};
  BvhSkeleton bvh;
  bvh.options_ = options;
  bvh.frameWorld_.assign(count, glm::dmat3(1.0));
  bvh.previous_.assign(count, glm::dvec3(0.0));

  // The zero pose: BVH has no rest rotations, so each joint's BVH frame is its canonical frame
  // turned back by its rest rotation in the world (the thumbs'), and the offsets are the zero
  // pose's joint positions relative to the parent's, in the world's axes.
  const std::vector<float> zero(kDofCount, 0.0f);
  std::vector<glm::mat4> world(count);
  ForwardKinematicsJob job;
  job.skeleton = &skeleton;
  job.dofs = zero;
  job.world = world;
  job.applyRootTransform = false;
  if (!job.Run()) return Error{"forward kinematics failed on the zero pose"};
  bvh.restWorld_.resize(count);
  for (std::size_t j = 0; j < count; ++j) bvh.restWorld_[j] = glm::dmat3(glm::mat3(world[j]));

  const auto parents = skeleton.parents();
  const auto names = skeleton.names();
  std::vector<std::vector<std::size_t>> children(count);
  for (std::size_t j = 0; j < count; ++j) {
    if (parents[j] >= 0) children[static_cast<std::size_t>(parents[j])].push_back(j);
  }
  const int decimals = lengthDecimals(options.unitsPerMetre);
  std::string rotations;
  for (Axis axis : options.rotationOrder) {
    rotations += ' ';
    rotations += channelName(axis);
  }

  std::string& out = bvh.hierarchy_;
  out = "HIERARCHY\n";
  // The zero pose's position of joint j relative to its parent, in the world's axes.
  auto restOffset = [&](std::size_t j) {
    if (parents[j] < 0) return glm::dvec3(0.0);
    return glm::dvec3(glm::vec3(world[j][3]) -
                      glm::vec3(world[static_cast<std::size_t>(parents[j])][3]));
  };
  auto offset = [&](const glm::dvec3& value, const std::string& indent) {
    out += indent + "OFFSET ";
    for (int a = 0; a < 3; ++a) {
      if (a > 0) out += ' ';
      appendNumber(out, value[a] * options.unitsPerMetre, decimals);
    }
    out += '\n';
  };
  auto endSite = [&](const glm::dvec3& value, const std::string& indent) {
    out += indent + "End Site\n" + indent + "{\n";
    offset(value, indent + "\t");
    out += indent + "}\n";
  };
  auto name = [&](std::size_t j) {
    const JointEntry& entry = map.joints[j];
    if (options.boneNames == BoneNames::Mixamo && !entry.mixamo.empty())
      return map.mixamoPrefix + entry.mixamo;
    return std::string(names[j]);
  };
  auto writeJoint = [&](auto& self, std::size_t j, const std::string& indent) -> void {
    const bool root = parents[j] < 0;
    out += indent + (root ? "ROOT " : "JOINT ") + name(j) + "\n" + indent + "{\n";
    const std::string inner = indent + "\t";
    offset(restOffset(j), inner);
    out += inner + (root ? "CHANNELS 6 Xposition Yposition Zposition" : "CHANNELS 3") + rotations +
           "\n";
    bvh.channelJoints_.push_back(static_cast<int>(j));
    for (std::size_t child : children[j]) {
      if (map.joints[child].endSite) {
        endSite(restOffset(child), inner);
      } else {
        self(self, child, inner);
      }
    }
    if (children[j].empty()) {
      // A leaf that is a joint of its own (an eye, the jaw, the palm centre, the toes) still ends
      // in an End Site, at the joint itself, as Mixamo's files end their eyes.
      endSite(glm::dvec3(0.0), inner);
    }
    out += indent + "}\n";
  };
  for (std::size_t j = 0; j < count; ++j) {
    if (parents[j] < 0) writeJoint(writeJoint, j, "");
  }
  if (bvh.channelJoints_.empty() || parents[static_cast<std::size_t>(bvh.channelJoints_[0])] >= 0)
    return Error{"the canonical body has no root"};
  bvh.world_.resize(count);
  return bvh;
}

Status BvhSkeleton::appendFrame(const Posture& posture, std::string& out) {
  ForwardKinematicsJob job;
  job.skeleton = &canonicalSkeleton();
  job.dofs = posture.dofs;
  job.world = world_;
  job.applyRootTransform = true;
  if (!job.Run()) return Error{"forward kinematics failed on the posture"};
  const auto parents = canonicalSkeleton().parents();

  const auto root = static_cast<std::size_t>(channelJoints_.front());
  for (int a = 0; a < 3; ++a) {
    appendNumber(out, static_cast<double>(world_[root][3][a]) * options_.unitsPerMetre,
                 lengthDecimals(options_.unitsPerMetre));
    out += ' ';
  }
  for (int joint : channelJoints_) {
    const auto j = static_cast<std::size_t>(joint);
    const glm::dmat3 frame = glm::dmat3(glm::mat3(world_[j])) * glm::transpose(restWorld_[j]);
    frameWorld_[j] = frame;
    const int parent = parents[j];
    const glm::dmat3 local =
        parent < 0 ? frame : glm::transpose(frameWorld_[static_cast<std::size_t>(parent)]) * frame;
    const glm::dvec3 angles = eulerAngles(local, options_.rotationOrder, previous_[j]);
    previous_[j] = angles;
    for (int a = 0; a < 3; ++a) {
      appendNumber(out, angles[a], kAngleDecimals);
      out += ' ';
    }
  }
  out.back() = '\n';
  return {};
}

Status writeBvhFile(const JointMap& map, const std::vector<Posture>& postures, double fps,
                    const BvhOptions& options, const std::filesystem::path& path,
                    plugin::ExportMonitor& monitor) {
  auto skeleton = BvhSkeleton::make(map, options);
  if (!skeleton.ok()) return skeleton.error();
  std::string text = skeleton->hierarchy();
  text += "MOTION\nFrames: " + std::to_string(postures.size()) + "\nFrame Time: ";
  char buffer[64];
  const auto written =
      std::to_chars(buffer, buffer + sizeof buffer, 1.0 / fps, std::chars_format::general, 10);
  text.append(buffer, written.ptr);
  text += '\n';
  text.reserve(text.size() + postures.size() * skeleton->channelCount() * 9);
  for (std::size_t f = 0; f < postures.size(); ++f) {
    if (monitor.cancelled()) return Error{"cancelled"};
    if (Status appended = skeleton->appendFrame(postures[f], text); !appended.ok())
      return Error{"frame " + std::to_string(f) + ": " + appended.error().message};
    monitor.progress(f + 1, postures.size());
  }
  if (monitor.cancelled()) return Error{"cancelled"};
  return writeWholeFile(path, text);
}

}  // namespace signwright::exporting::bvh
