#include "humanoid_map.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

namespace signwright::avatar {
namespace {

using J = CanonicalJoint;

// The bones of a side: the right and left canonical joints and the VRM 1.0 and Mixamo names
// without their side ("leftUpperArm", "mixamorig:LeftArm").
struct SideBone {
  CanonicalJoint right, left;
  const char* vrm;
  const char* mixamo;
};

constexpr CanonicalJoint r(SideJoint joint) {
  return sideJoint(Side::Right, joint);
}
constexpr CanonicalJoint l(SideJoint joint) {
  return sideJoint(Side::Left, joint);
}

#define SW_SIDE_BONE(joint, vrm, mixamo) \
  { r(SideJoint::joint), l(SideJoint::joint), vrm, mixamo }
constexpr SideBone kSideBones[] = {
    {J::rHip, J::lHip, "UpperLeg", "UpLeg"},
    {J::rKnee, J::lKnee, "LowerLeg", "Leg"},
    {J::rAnkle, J::lAnkle, "Foot", "Foot"},
    {J::rToes, J::lToes, "Toes", "ToeBase"},
    {J::rEye, J::lEye, "Eye", "Eye"},
    SW_SIDE_BONE(Collar, "Shoulder", "Shoulder"),
    SW_SIDE_BONE(Shoulder, "UpperArm", "Arm"),
    SW_SIDE_BONE(Elbow, "LowerArm", "ForeArm"),
    SW_SIDE_BONE(Wrist, "Hand", "Hand"),
    SW_SIDE_BONE(ThumbCMC, "ThumbMetacarpal", "HandThumb1"),
    SW_SIDE_BONE(ThumbMCP, "ThumbProximal", "HandThumb2"),
    SW_SIDE_BONE(ThumbIP, "ThumbDistal", "HandThumb3"),
    SW_SIDE_BONE(ThumbTip, "", "HandThumb4"),
    SW_SIDE_BONE(IndexMCP, "IndexProximal", "HandIndex1"),
    SW_SIDE_BONE(IndexPIP, "IndexIntermediate", "HandIndex2"),
    SW_SIDE_BONE(IndexDIP, "IndexDistal", "HandIndex3"),
    SW_SIDE_BONE(IndexTip, "", "HandIndex4"),
    SW_SIDE_BONE(MiddleMCP, "MiddleProximal", "HandMiddle1"),
    SW_SIDE_BONE(MiddlePIP, "MiddleIntermediate", "HandMiddle2"),
    SW_SIDE_BONE(MiddleDIP, "MiddleDistal", "HandMiddle3"),
    SW_SIDE_BONE(MiddleTip, "", "HandMiddle4"),
    SW_SIDE_BONE(RingMCP, "RingProximal", "HandRing1"),
    SW_SIDE_BONE(RingPIP, "RingIntermediate", "HandRing2"),
    SW_SIDE_BONE(RingDIP, "RingDistal", "HandRing3"),
    SW_SIDE_BONE(RingTip, "", "HandRing4"),
    SW_SIDE_BONE(PinkyMCP, "LittleProximal", "HandPinky1"),
    SW_SIDE_BONE(PinkyPIP, "LittleIntermediate", "HandPinky2"),
    SW_SIDE_BONE(PinkyDIP, "LittleDistal", "HandPinky3"),
    SW_SIDE_BONE(PinkyTip, "", "HandPinky4"),
};
#undef SW_SIDE_BONE

// A name -> canonical joint table: the middle bones, then each side bone as "<side><name>".
std::map<std::string, CanonicalJoint> boneTable(
    std::initializer_list<std::pair<const std::string, CanonicalJoint>> middle,
    const char* SideBone::*name, const char* left, const char* right) {
  std::map<std::string, CanonicalJoint> table(middle);
  for (const SideBone& bone : kSideBones) {
    if (*(bone.*name) == '\0') continue;
    table[std::string(left) + (bone.*name)] = bone.left;
    table[std::string(right) + (bone.*name)] = bone.right;
  }
  return table;
}

// The canonical joint a VRM 1.0 humanoid bone name stands for (VRM 0.x names are translated
// first: its thumb's Proximal, Intermediate, Distal are 1.0's Metacarpal, Proximal, Distal).
std::optional<CanonicalJoint> vrmBone(const std::string& bone) {
  static const auto bones =
      boneTable({{"hips", J::torso}, {"neck", J::neck}, {"head", J::head}, {"jaw", J::jaw}},
                &SideBone::vrm, "left", "right");
  const auto found = bones.find(bone);
  if (found == bones.end()) return std::nullopt;
  return found->second;
}

std::string vrm0ToVrm1(std::string bone) {
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    if (bone == s + "ThumbProximal") return s + "ThumbMetacarpal";
    if (bone == s + "ThumbIntermediate") return s + "ThumbProximal";
  }
  return bone;
}

// Mixamo's names (Ready Player Me uses them without the "mixamorig:" prefix).
std::optional<CanonicalJoint> mixamoBone(const std::string& name) {
  static const auto bones = boneTable({{"Hips", J::torso}, {"Neck", J::neck}, {"Head", J::head}},
                                      &SideBone::mixamo, "Left", "Right");
  const auto colon = name.rfind(':');
  const auto found = bones.find(colon == std::string::npos ? name : name.substr(colon + 1));
  if (found == bones.end()) return std::nullopt;
  return found->second;
}

std::optional<CanonicalJoint> signwrightBone(const std::string& name) {
  const auto names = canonicalSkeleton().names();
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end()) return std::nullopt;
  const auto joint = static_cast<CanonicalJoint>(found - names.begin());
  if (joint == J::pelvis) return std::nullopt;  // the torso (the root) already stands for the hips
  return joint;
}

// Common rig names (Blender's Rigify and metarig, Unreal's mannequin, many others): lower case,
// letters and digits only, the side a separate token ("upper_arm.L", "hand_l", "LeftHand").
std::optional<CanonicalJoint> commonBone(const std::string& name) {
  std::string lower;
  for (char c : name.substr(name.rfind(':') == std::string::npos ? 0 : name.rfind(':') + 1)) {
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  // Tokens split at anything that is not a letter or digit.
  std::vector<std::string> tokens;
  std::string token;
  for (char c : lower) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      token += c;
    } else if (!token.empty()) {
      tokens.push_back(token);
      token.clear();
    }
  }
  if (!token.empty()) tokens.push_back(token);
  std::optional<Side> side;
  std::string base;
  for (const std::string& t : tokens) {
    if (t == "l" || t == "left") {
      side = Side::Left;
    } else if (t == "r" || t == "right") {
      side = Side::Right;
    } else {
      base += t;
    }
  }
  for (const char* prefix : {"left", "right"}) {
    if (!side && base.rfind(prefix, 0) == 0) {
      side = std::string(prefix) == "left" ? Side::Left : Side::Right;
      base = base.substr(std::string(prefix).size());
    }
  }
  if (base.rfind("def", 0) == 0 || base.rfind("org", 0) == 0) base = base.substr(3);
  static const std::map<std::string, CanonicalJoint> middle = {{"hips", J::torso},
                                                               {"pelvis", J::torso},
                                                               {"neck", J::neck},
                                                               {"head", J::head},
                                                               {"jaw", J::jaw}};
  if (!side) {
    const auto found = middle.find(base);
    if (found == middle.end()) return std::nullopt;
    return found->second;
  }
  static const std::map<std::string, SideJoint> arm = {
      {"clavicle", SideJoint::Collar},   {"shoulder", SideJoint::Collar},
      {"upperarm", SideJoint::Shoulder}, {"forearm", SideJoint::Elbow},
      {"lowerarm", SideJoint::Elbow},    {"hand", SideJoint::Wrist},
      {"wrist", SideJoint::Wrist}};
  if (const auto found = arm.find(base); found != arm.end()) return sideJoint(*side, found->second);
  static const std::map<std::string, int> legs = {
      {"thigh", 0}, {"upperleg", 0}, {"upleg", 0}, {"shin", 1}, {"calf", 1}, {"lowerleg", 1},
      {"foot", 2},  {"toe", 3},      {"toes", 3},  {"ball", 3}, {"eye", 4}};
  if (const auto found = legs.find(base); found != legs.end()) {
    const bool l = *side == Side::Left;
    const J joints[5][2] = {{J::rHip, J::lHip},
                            {J::rKnee, J::lKnee},
                            {J::rAnkle, J::lAnkle},
                            {J::rToes, J::lToes},
                            {J::rEye, J::lEye}};
    return joints[found->second][l ? 1 : 0];
  }
  // Fingers: a finger word and its segment 1..3 ("thumb01", "findex1", "index_02").
  static const std::vector<std::pair<std::string, int>> fingers = {
      {"thumb", 0}, {"index", 1}, {"middle", 2}, {"ring", 3}, {"pinky", 4}, {"little", 4}};
  for (const auto& [word, digit] : fingers) {
    auto at = base.find(word);
    if (at == std::string::npos || at > 1) continue;  // "f_index" of Rigify
    const std::string rest = base.substr(at + word.size());
    if (rest.empty() || !std::all_of(rest.begin(), rest.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c));
        }))
      continue;
    const int segment = std::stoi(rest);
    if (segment < 1 || segment > 3) return std::nullopt;
    const SideJoint first =
        digit == 0
            ? SideJoint::ThumbCMC
            : static_cast<SideJoint>(static_cast<int>(SideJoint::IndexMCP) + 4 * (digit - 1));
    return sideJoint(*side, static_cast<SideJoint>(static_cast<int>(first) + segment - 1));
  }
  return std::nullopt;
}

int nodeJoint(const GltfScene& scene, const nlohmann::json& node) {
  if (!node.is_number_integer()) return -1;
  const auto n = node.get<long long>();
  if (n < 0 || static_cast<std::size_t>(n) >= scene.jointOfNode.size()) return -1;
  return scene.jointOfNode[static_cast<std::size_t>(n)];
}

}  // namespace

Result<HumanoidMap> findHumanoid(const GltfScene& scene) {
  HumanoidMap map;
  map.joint.fill(-1);
  const nlohmann::json& doc = scene.document;
  const nlohmann::json* extensions =
      doc.contains("extensions") && doc["extensions"].is_object() ? &doc["extensions"] : nullptr;
  auto assign = [&](std::optional<CanonicalJoint> canonical, int joint) {
    if (!canonical || joint < 0) return;
    int& slot = map.joint[index(*canonical)];
    if (slot >= 0) return;
    if (std::find(map.joint.begin(), map.joint.end(), joint) != map.joint.end()) return;
    slot = joint;
  };
  if (extensions && extensions->contains("VRMC_vrm")) {
    map.source = BoneMapSource::Vrm1;
    const nlohmann::json& vrm = (*extensions)["VRMC_vrm"];
    const nlohmann::json* bones =
        vrm.is_object() && vrm.contains("humanoid") && vrm["humanoid"].is_object() &&
                vrm["humanoid"].contains("humanBones") && vrm["humanoid"]["humanBones"].is_object()
            ? &vrm["humanoid"]["humanBones"]
            : nullptr;
    if (!bones) return Error{"its VRMC_vrm extension has no humanoid.humanBones"};
    for (const auto& [bone, value] : bones->items()) {
      if (!value.is_object() || !value.contains("node")) continue;
      const int joint = nodeJoint(scene, value["node"]);
      if (joint < 0)
        return Error{"VRM humanoid bone '" + bone + "' names a node that is not in the scene"};
      assign(vrmBone(bone), joint);
    }
  } else if (extensions && extensions->contains("VRM")) {
    map.source = BoneMapSource::Vrm0;
    const nlohmann::json& vrm = (*extensions)["VRM"];
    const nlohmann::json* bones =
        vrm.is_object() && vrm.contains("humanoid") && vrm["humanoid"].is_object() &&
                vrm["humanoid"].contains("humanBones") && vrm["humanoid"]["humanBones"].is_array()
            ? &vrm["humanoid"]["humanBones"]
            : nullptr;
    if (!bones) return Error{"its VRM extension has no humanoid.humanBones"};
    for (const auto& value : *bones) {
      if (!value.is_object() || !value.contains("bone") || !value["bone"].is_string() ||
          !value.contains("node"))
        continue;
      const std::string bone = value["bone"].get<std::string>();
      const int joint = nodeJoint(scene, value["node"]);
      if (joint < 0)
        return Error{"VRM humanoid bone '" + bone + "' names a node that is not in the scene"};
      assign(vrmBone(vrm0ToVrm1(bone)), joint);
    }
  } else {
    const auto& joints = scene.skeleton.joints;
    for (auto* matcher : {&mixamoBone, &signwrightBone, &commonBone}) {
      for (std::size_t j = 0; j < joints.size(); ++j)
        assign(matcher(joints[j].name), static_cast<int>(j));
    }
  }
  // The hierarchy: a finger's last joint with a single child takes it as the tip.
  for (Side side : {Side::Right, Side::Left}) {
    const std::pair<SideJoint, SideJoint> lasts[5] = {{SideJoint::ThumbIP, SideJoint::ThumbTip},
                                                      {SideJoint::IndexDIP, SideJoint::IndexTip},
                                                      {SideJoint::MiddleDIP, SideJoint::MiddleTip},
                                                      {SideJoint::RingDIP, SideJoint::RingTip},
                                                      {SideJoint::PinkyDIP, SideJoint::PinkyTip}};
    for (const auto& [last, tip] : lasts) {
      const int joint = map.joint[index(sideJoint(side, last))];
      if (joint < 0 || map.joint[index(sideJoint(side, tip))] >= 0) continue;
      int child = -1, children = 0;
      for (std::size_t k = 0; k < scene.skeleton.joints.size(); ++k) {
        if (scene.skeleton.joints[k].parent == joint) {
          child = static_cast<int>(k);
          ++children;
        }
      }
      if (children == 1) assign(sideJoint(side, tip), child);
    }
  }
  std::vector<std::string> lacking;
  const std::pair<CanonicalJoint, const char*> required[] = {
      {J::torso, "hips"},           {J::head, "head"},        {J::lShoulder, "left upper arm"},
      {J::lElbow, "left forearm"},  {J::lWrist, "left hand"}, {J::rShoulder, "right upper arm"},
      {J::rElbow, "right forearm"}, {J::rWrist, "right hand"}};
  for (const auto& [joint, name] : required) {
    if (map.joint[index(joint)] < 0) lacking.push_back(name);
  }
  if (!lacking.empty()) {
    std::string list;
    for (const std::string& l : lacking) list += (list.empty() ? "" : ", ") + l;
    const char* looked =
        map.source == BoneMapSource::Names
            ? " (looked for Mixamo, Ready Player Me, Signwright and common rig bone names)"
            : " (in its VRM humanoid bone map)";
    return Error{"not a humanoid: no bone for the " + list + looked};
  }
  return map;
}

std::vector<std::string> lackingParts(const HumanoidMap& map) {
  std::vector<std::string> out;
  auto has = [&](CanonicalJoint j) { return map.joint[index(j)] >= 0; };
  const std::pair<CanonicalJoint, const char*> single[] = {{J::neck, "neck"}, {J::jaw, "jaw"}};
  for (const auto& [joint, name] : single) {
    if (!has(joint)) out.push_back(name);
  }
  for (Side side : {Side::Left, Side::Right}) {
    const std::string s = side == Side::Left ? "left " : "right ";
    const bool l = side == Side::Left;
    if (!has(l ? J::lEye : J::rEye)) out.push_back(s + "eye");
    if (!has(sideJoint(side, SideJoint::Collar))) out.push_back(s + "shoulder");
    const std::pair<CanonicalJoint, const char*> leg[] = {{l ? J::lHip : J::rHip, "upper leg"},
                                                          {l ? J::lKnee : J::rKnee, "lower leg"},
                                                          {l ? J::lAnkle : J::rAnkle, "foot"},
                                                          {l ? J::lToes : J::rToes, "toes"}};
    for (const auto& [joint, name] : leg) {
      if (!has(joint)) out.push_back(s + name);
    }
    constexpr const char* kNames[5] = {"thumb", "index finger", "middle finger", "ring finger",
                                       "little finger"};
    constexpr const char* kSegments[3] = {"first", "second", "third"};
    std::vector<std::string> fingers;
    int absent = 0;
    for (int f = 0; f < 5; ++f) {
      const SideJoint first =
          f == 0 ? SideJoint::ThumbCMC
                 : static_cast<SideJoint>(static_cast<int>(SideJoint::IndexMCP) + 4 * (f - 1));
      int missing = 0;
      std::string which;
      for (int k = 0; k < 3; ++k) {
        if (!has(sideJoint(side, static_cast<SideJoint>(static_cast<int>(first) + k)))) {
          ++missing;
          which += std::string(which.empty() ? "" : ", ") + kSegments[k];
        }
      }
      if (missing == 3) {
        ++absent;
        fingers.push_back(s + kNames[f]);
      } else if (missing > 0) {
        fingers.push_back(s + kNames[f] + " (" + which + " joint)");
      }
    }
    if (absent == 5) {
      out.push_back(s + "hand's fingers");
    } else {
      out.insert(out.end(), fingers.begin(), fingers.end());
    }
  }
  return out;
}

}  // namespace signwright::avatar
