// Faces of avatars from files: the project's VRM 1.0 test avatar (the generated avatar written by
// the glTF exporter, its head's facial morph targets with VRM preset expressions and a bone
// lookAt) and variants of it rewritten here (ARKit-named blend shapes, VRM 0.x blend shape groups,
// other lookAt range maps, an expression lookAt, broken expressions). A facial posture must move
// the same head vertices the generated avatar moves, and the eyes must turn as the lookAt says.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "signwright/avatar_gltf/gltf_avatar.hpp"
#include "signwright/kernel/plugin/body_model.hpp"
#include "test_avatars.hpp"

namespace signwright {
namespace {

namespace fs = std::filesystem;
using avatar::GltfAvatar;
using plugin::BodyModel;
using json = nlohmann::json;

const test::TestAvatars& files() {
  return test::testAvatars(SIGNWRIGHT_PLUGIN_DIR);
}

BodyModel& generated() {
  return *test::exportPlugins(SIGNWRIGHT_PLUGIN_DIR).avatar;
}

// A binary glTF's JSON and binary chunks.
struct Glb {
  json document;
  std::string binary;
};

std::uint32_t word(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;
}

Glb readGlb(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  Glb glb;
  if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0) return glb;
  const std::uint32_t jsonLength = word(bytes, 12);
  glb.document = json::parse(bytes.substr(20, jsonLength));
  const std::size_t binAt = 20 + jsonLength;
  if (bytes.size() >= binAt + 8) glb.binary = bytes.substr(binAt + 8, word(bytes, binAt));
  return glb;
}

void writeGlb(const fs::path& file, const Glb& glb) {
  std::string text = glb.document.dump();
  while (text.size() % 4) text += ' ';
  std::string binary = glb.binary;
  while (binary.size() % 4) binary += '\0';
  auto put = [](std::string& out, std::uint32_t value) {
    out.append(reinterpret_cast<const char*>(&value), 4);
  };
  std::string out = "glTF";
  put(out, 2);
  put(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + binary.size()));
  put(out, static_cast<std::uint32_t>(text.size()));
  out += "JSON" + text;
  put(out, static_cast<std::uint32_t>(binary.size()));
  out += std::string("BIN\0", 4) + binary;
  std::ofstream(file, std::ios::binary) << out;
}

// The test VRM rewritten by `change`, as `name` beside it.
fs::path rewritten(const std::string& name, const std::function<void(json&)>& change) {
  Glb glb = readGlb(files().vrm);
  change(glb.document);
  const fs::path file = files().dir / name;
  writeGlb(file, glb);
  return file;
}

std::unique_ptr<GltfAvatar> load(const fs::path& file) {
  auto made = GltfAvatar::create({file.string()});
  EXPECT_TRUE(made.ok()) << (made.ok() ? "" : made.error().message);
  return made.ok() ? std::move(made).value() : nullptr;
}

std::map<std::string, float> weightsByName(const BodyModel& model, const Posture& posture) {
  const std::vector<std::string> names = model.morphTargetNames();
  std::vector<float> weights(names.size());
  EXPECT_TRUE(model.morphWeights(posture, weights).ok());
  std::map<std::string, float> out;
  for (std::size_t i = 0; i < names.size(); ++i) out[names[i]] = weights[i];
  return out;
}

// How far each vertex of the mesh holding `target` moves for the posture's morph weights.
std::vector<glm::vec3> faceDisplacement(const BodyModel& model, std::size_t level,
                                        const std::string& target, const Posture& posture) {
  auto detail = model.levelOfDetail(level);
  EXPECT_TRUE(detail.ok());
  if (!detail.ok()) return {};
  std::size_t mesh = detail->meshes.size();
  for (const plugin::MorphTarget& t : detail->morphTargets) {
    if (t.name == target) mesh = t.mesh;
  }
  EXPECT_LT(mesh, detail->meshes.size()) << "no morph target " << target;
  if (mesh >= detail->meshes.size()) return {};
  const std::map<std::string, float> weights = weightsByName(model, posture);
  std::vector<glm::vec3> moved(detail->meshes[mesh].positions.size(), glm::vec3(0.0f));
  for (const plugin::MorphTarget& t : detail->morphTargets) {
    if (t.mesh != mesh) continue;
    const float w = weights.at(t.name);
    for (std::size_t v = 0; v < t.vertices.size(); ++v)
      moved[t.vertices[v]] += w * t.positionDeltas[v];
  }
  return moved;
}

// Every joint's model-space matrix at rest (no posture) or posed.
std::vector<glm::mat4> worldOf(const BodyModel& model, const Posture* posture) {
  auto skeleton = model.skeleton();
  EXPECT_TRUE(skeleton.ok());
  if (!skeleton.ok()) return {};
  std::vector<int> parents;
  std::vector<plugin::JointTransform> local;
  for (const auto& joint : skeleton->joints) {
    parents.push_back(joint.parent);
    local.push_back(joint.rest);
  }
  if (posture) {
    EXPECT_TRUE(model.pose(*posture, local).ok());
  }
  std::vector<glm::mat4> world(local.size());
  plugin::worldMatrices(parents, local, world);
  return world;
}

Posture facial(std::int64_t facialId, float degree, std::int64_t rightEye, std::int64_t leftEye,
               std::int64_t mouth) {
  Posture p = Posture::neutral();
  p[Field::head_facialID] = facialId;
  p[Dof::head_facialDegree] = degree;
  p[Field::head_rEyeID] = rightEye;
  p[Field::head_lEyeID] = leftEye;
  p[Field::head_mouthID] = mouth;
  return p;
}

// Happiness, anger part way, a closed left eye, a yes/no brow, a wh-question face, a half-open
// "o", puffed cheeks with the mouth half open, a wide-open mouth with stretched lips.
std::vector<Posture> facialPostures() {
  return {facial(4, 1.0f, 0, 0, 0), facial(1, 0.7f, 0, 0, 0),  facial(0, 0, 0, 3, 0),
          facial(0, 0, 10, 10, 0),  facial(0, 0, 22, 22, 0),   facial(0, 0, 0, 0, 11),
          facial(0, 0, 0, 0, 110),  facial(6, 0.5f, 1, 0, 22), facial(5, 1.0f, 3, 13, 3)};
}

class AvatarFace : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(test::exportPlugins(SIGNWRIGHT_PLUGIN_DIR).avatar) << "no generated avatar";
    ASSERT_TRUE(fs::exists(files().vrm)) << "the VRM test avatar was not exported";
  }
};

TEST_F(AvatarFace, TheTestVrmCarriesPresetExpressionsAndABoneLookAt) {
  const json doc = readGlb(files().vrm).document;
  const json& vrm = doc["extensions"]["VRMC_vrm"];
  for (const char* preset : {"happy", "angry", "sad", "surprised", "blink", "blinkLeft",
                             "blinkRight", "aa", "ih", "ou", "ee", "oh"}) {
    EXPECT_TRUE(vrm["expressions"]["preset"].contains(preset)) << preset;
  }
  // blinkLeft closes the avatar's own left eye: the generated avatar's eyeClosedLeft, fully.
  const json& bind = vrm["expressions"]["preset"]["blinkLeft"]["morphTargetBinds"];
  ASSERT_EQ(bind.size(), 1u);
  const json& mesh = doc["meshes"][doc["nodes"][bind[0]["node"].get<int>()]["mesh"].get<int>()];
  EXPECT_EQ(mesh["extras"]["targetNames"][bind[0]["index"].get<int>()], "eyeClosedLeft");
  EXPECT_FLOAT_EQ(bind[0]["weight"].get<float>(), 1.0f);
  EXPECT_EQ(vrm["lookAt"]["type"], "bone");
  EXPECT_FLOAT_EQ(vrm["lookAt"]["rangeMapHorizontalOuter"]["inputMaxValue"].get<float>(), 40.0f);

  auto avatar = load(files().vrm);
  ASSERT_TRUE(avatar);
  EXPECT_EQ(avatar->lookAtType(), "bone");
  EXPECT_TRUE(avatar->facialFeaturesLacking().empty());
  EXPECT_EQ(avatar->facialFeatureSource("happiness"), "vrm1");
  EXPECT_EQ(avatar->facialFeatureSource("lidClosedLeft"), "vrm1");
  EXPECT_EQ(avatar->facialFeatureSource("mouthOpen"), "vrm1");
  // No VRM preset raises one brow: the morph target of that name does.
  EXPECT_EQ(avatar->facialFeatureSource("browRaisedLeft"), "generated");
}

TEST_F(AvatarFace, AFacialPostureMovesTheVerticesTheGeneratedAvatarMoves) {
  auto avatar = load(files().vrm);
  ASSERT_TRUE(avatar);
  for (const Posture& posture : facialPostures()) {
    SCOPED_TRACE("facialID " + std::to_string(posture[Field::head_facialID]) + " eyes " +
                 std::to_string(posture[Field::head_rEyeID]) + "/" +
                 std::to_string(posture[Field::head_lEyeID]) + " mouth " +
                 std::to_string(posture[Field::head_mouthID]));
    const std::map<std::string, float> expected = weightsByName(generated(), posture);
    const std::map<std::string, float> got = weightsByName(*avatar, posture);
    ASSERT_EQ(got.size(), expected.size());
    float moving = 0.0f;
    for (const auto& [name, weight] : expected) {
      EXPECT_NEAR(got.at(name), weight, 1e-4f) << name;
      moving += weight;
    }
    EXPECT_GT(moving, 0.0f);
    // The head's vertices move as on the exported level (1) of the generated avatar.
    const std::vector<glm::vec3> want = faceDisplacement(generated(), 1, "eyeClosedLeft", posture);
    const std::vector<glm::vec3> have = faceDisplacement(*avatar, 0, "eyeClosedLeft", posture);
    ASSERT_EQ(have.size(), want.size());
    float worst = 0.0f, largest = 0.0f;
    for (std::size_t v = 0; v < want.size(); ++v) {
      worst = std::max(worst, glm::length(have[v] - want[v]));
      largest = std::max(largest, glm::length(want[v]));
    }
    EXPECT_GT(largest, 1e-3f);
    EXPECT_LT(worst, 1e-5f);
  }
}

TEST_F(AvatarFace, AClosedLeftEyeMovesOnlyTheLeftLids) {
  auto avatar = load(files().vrm);
  ASSERT_TRUE(avatar);
  auto detail = avatar->levelOfDetail(0);
  ASSERT_TRUE(detail.ok());
  const std::vector<glm::vec3> moved =
      faceDisplacement(*avatar, 0, "eyeClosedLeft", facial(0, 0, 0, 3, 0));
  std::size_t mesh = 0;
  for (const auto& t : detail->morphTargets) {
    if (t.name == "eyeClosedLeft") mesh = t.mesh;
  }
  const std::vector<glm::mat4> world = worldOf(*avatar, nullptr);
  const glm::vec3 leftEye(
      world[static_cast<std::size_t>(avatar->jointFor(CanonicalJoint::lEye))][3]);
  std::size_t count = 0;
  for (std::size_t v = 0; v < moved.size(); ++v) {
    if (glm::length(moved[v]) < 1e-4f) continue;
    ++count;
    const glm::vec3 p = detail->meshes[mesh].positions[v];
    EXPECT_GT(p.x, 0.0f) << "vertex " << v << " is not on the signer's left";
    EXPECT_LT(glm::length(p - leftEye), 0.035f) << "vertex " << v << " is not at the left eye";
  }
  EXPECT_GT(count, 10u);
}

// The direction an eye bone looks, in degrees (turn + toward the signer's left, raise + up).
std::pair<float, float> eyeDirection(const BodyModel& model, int eye, const Posture& posture) {
  const std::vector<glm::mat4> restWorld = worldOf(model, nullptr);
  const std::vector<glm::mat4> world = worldOf(model, &posture);
  const auto e = static_cast<std::size_t>(eye);
  auto rotation = [](const glm::mat4& m) {
    return glm::quat_cast(glm::mat3(glm::normalize(glm::vec3(m[0])),
                                    glm::normalize(glm::vec3(m[1])),
                                    glm::normalize(glm::vec3(m[2]))));
  };
  const glm::vec3 d =
      rotation(world[e]) * glm::inverse(rotation(restWorld[e])) * glm::vec3(0, 0, 1);
  return {glm::degrees(std::atan2(d.x, d.z)),
          glm::degrees(std::atan2(d.y, std::sqrt(d.x * d.x + d.z * d.z)))};
}

Posture gaze(float turn, float raise) {
  Posture p = Posture::neutral();
  p[Dof::head_gazeTurnA] = turn;
  p[Dof::head_gazeRaiseA] = raise;
  return p;
}

TEST_F(AvatarFace, TheEyeBonesTurnAsTheLookAtRangeMapsSay) {
  auto same = load(files().vrm);
  ASSERT_TRUE(same);
  const int right = same->jointFor(CanonicalJoint::rEye),
            left = same->jointFor(CanonicalJoint::lEye);
  ASSERT_GE(right, 0);
  ASSERT_GE(left, 0);
  // The exported range maps turn the eyes as far as the gaze asks.
  for (int eye : {right, left}) {
    const auto [turn, raise] = eyeDirection(*same, eye, gaze(20.0f, 10.0f));
    EXPECT_NEAR(turn, 20.0f, 0.05f);
    EXPECT_NEAR(raise, 10.0f, 0.05f);
  }
  const fs::path file = rewritten("narrow-look.vrm", [](json& doc) {
    json& lookAt = doc["extensions"]["VRMC_vrm"]["lookAt"];
    lookAt["rangeMapHorizontalInner"] = {{"inputMaxValue", 40}, {"outputScale", 20}};
    lookAt["rangeMapHorizontalOuter"] = {{"inputMaxValue", 40}, {"outputScale", 10}};
    lookAt["rangeMapVerticalUp"] = {{"inputMaxValue", 30}, {"outputScale", 15}};
    lookAt["rangeMapVerticalDown"] = {{"inputMaxValue", 35}, {"outputScale", 7}};
  });
  auto narrow = load(file);
  ASSERT_TRUE(narrow);
  // Toward the signer's left: outward for the left eye (10/40 of the way), inward for the right.
  EXPECT_NEAR(eyeDirection(*narrow, left, gaze(20.0f, 0.0f)).first, 5.0f, 0.05f);
  EXPECT_NEAR(eyeDirection(*narrow, right, gaze(20.0f, 0.0f)).first, 10.0f, 0.05f);
  EXPECT_NEAR(eyeDirection(*narrow, left, gaze(-20.0f, 0.0f)).first, -10.0f, 0.05f);
  EXPECT_NEAR(eyeDirection(*narrow, right, gaze(-20.0f, 0.0f)).first, -5.0f, 0.05f);
  // Beyond the input range the output stays at its scale.
  EXPECT_NEAR(eyeDirection(*narrow, left, gaze(0.0f, 35.0f)).second, 15.0f, 0.05f);
  EXPECT_NEAR(eyeDirection(*narrow, left, gaze(0.0f, -35.0f)).second, -7.0f, 0.05f);
  // The eyes turn with the head: a head turned 30 degrees and eyes ahead look 30 degrees round.
  Posture turned = gaze(0.0f, 0.0f);
  turned[Dof::head_turnA] = 30.0f;
  const float headTurn = eyeDirection(*narrow, left, turned).first;
  EXPECT_GT(std::abs(headTurn), 20.0f);
  turned[Dof::head_gazeTurnA] = 40.0f;
  EXPECT_NEAR(eyeDirection(*narrow, left, turned).first - headTurn, 10.0f, 0.5f);
}

TEST_F(AvatarFace, AnExpressionLookAtWeighsTheLookExpressionsAndKeepsTheEyeBonesStill) {
  const fs::path file = rewritten("expression-look.vrm", [](json& doc) {
    json& vrm = doc["extensions"]["VRMC_vrm"];
    const json blink = vrm["expressions"]["preset"]["blinkLeft"]["morphTargetBinds"][0];
    json bind = blink;
    bind["weight"] = 1.0;
    vrm["expressions"]["preset"]["lookLeft"] = {{"morphTargetBinds", json::array({bind})}};
    vrm["lookAt"] = {{"type", "expression"},
                     {"rangeMapHorizontalOuter", {{"inputMaxValue", 40}, {"outputScale", 1}}},
                     {"rangeMapHorizontalInner", {{"inputMaxValue", 40}, {"outputScale", 0.5}}}};
  });
  auto avatar = load(file);
  ASSERT_TRUE(avatar);
  EXPECT_EQ(avatar->lookAtType(), "expression");
  EXPECT_NEAR(weightsByName(*avatar, gaze(20.0f, 0.0f)).at("eyeClosedLeft"), 0.5f, 1e-5f);
  EXPECT_NEAR(weightsByName(*avatar, gaze(-20.0f, 0.0f)).at("eyeClosedLeft"), 0.0f, 1e-5f);
  const int left = avatar->jointFor(CanonicalJoint::lEye);
  EXPECT_NEAR(eyeDirection(*avatar, left, gaze(20.0f, 10.0f)).first, 0.0f, 0.05f);
  EXPECT_NEAR(eyeDirection(*avatar, left, gaze(20.0f, 10.0f)).second, 0.0f, 0.05f);
}

TEST_F(AvatarFace, ArkitNamedBlendShapesShowTheFeaturesWithoutVrmExpressions) {
  const fs::path file = rewritten("arkit.glb", [](json& doc) {
    doc["extensions"].erase("VRMC_vrm");
    doc.erase("extensionsUsed");
    const std::map<std::string, std::string> arkit = {{"eyeClosedLeft", "eyeBlinkLeft"},
                                                      {"mouthOpen", "blendShape1.JawOpen"},
                                                      {"cheeksPuffed", "cheekPuff"}};
    for (json& mesh : doc["meshes"]) {
      if (!mesh.contains("extras")) continue;
      for (json& name : mesh["extras"]["targetNames"]) {
        if (arkit.count(name.get<std::string>())) name = arkit.at(name.get<std::string>());
      }
    }
  });
  auto avatar = load(file);
  ASSERT_TRUE(avatar);
  EXPECT_EQ(avatar->lookAtType(), "");
  EXPECT_EQ(avatar->facialFeatureSource("lidClosedLeft"), "arkit");
  EXPECT_EQ(avatar->facialFeatureSource("mouthOpen"), "arkit");
  EXPECT_EQ(avatar->facialFeatureSource("cheeksPuffed"), "arkit");
  EXPECT_EQ(avatar->facialFeatureSource("happiness"), "generated");
  const auto weights = weightsByName(*avatar, facial(0, 0, 0, 3, 110));
  EXPECT_FLOAT_EQ(weights.at("eyeBlinkLeft"), 1.0f);
  EXPECT_FLOAT_EQ(weights.at("blendShape1.JawOpen"), 0.5f);
  EXPECT_FLOAT_EQ(weights.at("cheekPuff"), 1.0f);
  // Without a lookAt the eye bones follow the canonical eyes.
  EXPECT_NEAR(
      eyeDirection(*avatar, avatar->jointFor(CanonicalJoint::lEye), gaze(-15.0f, 0.0f)).first,
      -15.0f, 0.05f);
}

// Whether the body model shows each facial choice, by part and value.
std::map<std::pair<plugin::FacialPart, int>, bool> shownChoices(const BodyModel& model) {
  auto choices = model.facialChoices();
  EXPECT_TRUE(choices.ok()) << (choices.ok() ? "" : choices.error().message);
  std::map<std::pair<plugin::FacialPart, int>, bool> out;
  if (choices.ok()) {
    for (const plugin::FacialChoice& choice : *choices)
      out[{choice.part, choice.value}] = choice.shown;
  }
  return out;
}

TEST_F(AvatarFace, TheFacialChoicesSayWhatTheFileCanShow) {
  auto vrm = load(files().vrm);
  ASSERT_TRUE(vrm);
  for (const auto& [choice, shown] : shownChoices(*vrm)) EXPECT_TRUE(shown);
  for (const auto& [choice, shown] : shownChoices(generated())) EXPECT_TRUE(shown);
  const fs::path file = rewritten("fewer-shapes.glb", [](json& doc) {
    doc["extensions"].erase("VRMC_vrm");
    doc.erase("extensionsUsed");
    for (json& mesh : doc["meshes"]) {
      if (!mesh.contains("extras")) continue;
      for (json& name : mesh["extras"]["targetNames"]) {
        if (name == "cheeksPuffed" || name == "lipsPressed" || name == "eyeSquintLeft" ||
            name == "fear")
          name = "unknown" + name.get<std::string>();
      }
    }
  });
  auto fewer = load(file);
  ASSERT_TRUE(fewer);
  const auto shown = shownChoices(*fewer);
  using plugin::FacialPart;
  EXPECT_FALSE(shown.at({FacialPart::Cheeks, 1}));
  EXPECT_FALSE(shown.at({FacialPart::Lips, 3}));
  EXPECT_FALSE(shown.at({FacialPart::Lid, 2}));  // one eye cannot squint
  EXPECT_FALSE(shown.at({FacialPart::Expression, 3}));
  EXPECT_TRUE(shown.at({FacialPart::Lid, 3}));
  EXPECT_TRUE(shown.at({FacialPart::Lips, 1}));
  EXPECT_TRUE(shown.at({FacialPart::Expression, 4}));
  EXPECT_TRUE(shown.at({FacialPart::Cheeks, 0}));
  const std::vector<std::string> lacking = {"fear", "lidSquintLeft", "lipsPressed", "cheeksPuffed"};
  EXPECT_EQ(fewer->facialFeaturesLacking(), lacking);
}

TEST_F(AvatarFace, Vrm0BlendShapeGroupsAreReadByTheirPresetsAndPercentWeights) {
  const fs::path file = rewritten("vrm0-face.vrm", [](json& doc) {
    const json vrm1 = doc["extensions"]["VRMC_vrm"];
    json bones = json::array();
    for (const auto& [bone, node] : vrm1["humanoid"]["humanBones"].items())
      bones.push_back({{"bone", bone}, {"node", node["node"]}});
    // The 1.0 binds name nodes; 0.x binds name meshes and weigh in percent.
    auto groupOf = [&](const char* preset, const char* from) {
      json binds = json::array();
      for (const json& b : vrm1["expressions"]["preset"][from]["morphTargetBinds"]) {
        binds.push_back({{"mesh", doc["nodes"][b["node"].get<int>()]["mesh"]},
                         {"index", b["index"]},
                         {"weight", 100.0 * b["weight"].get<double>()}});
      }
      return json{
          {"name", std::string(preset) + "Group"}, {"presetName", preset}, {"binds", binds}};
    };
    doc["extensions"].erase("VRMC_vrm");
    doc["extensionsUsed"] = json::array({"VRM"});
    doc["extensions"]["VRM"] = {
        {"specVersion", "0.0"},
        {"humanoid", {{"humanBones", bones}}},
        {"blendShapeMaster",
         {{"blendShapeGroups",
           json::array(
               {groupOf("joy", "happy"), groupOf("blink_l", "blinkLeft"), groupOf("a", "aa")})}}},
        {"firstPerson",
         {{"lookAtTypeName", "Bone"},
          {"lookAtHorizontalOuter",
           {{"curve", {0, 0, 0, 1, 1, 1, 1, 0}}, {"xRange", 40}, {"yRange", 20}}}}}};
  });
  auto avatar = load(file);
  ASSERT_TRUE(avatar);
  EXPECT_EQ(avatar->boneMapSource(), avatar::BoneMapSource::Vrm0);
  EXPECT_EQ(avatar->facialFeatureSource("happiness"), "vrm1");
  EXPECT_EQ(avatar->facialFeatureSource("lidClosedLeft"), "vrm1");
  EXPECT_EQ(avatar->facialFeatureSource("lidClosedRight"), "generated");
  for (const Posture& posture : {facial(4, 0.8f, 0, 3, 20), facial(0, 0, 3, 0, 10)}) {
    const auto expected = weightsByName(generated(), posture);
    for (const auto& [name, weight] : weightsByName(*avatar, posture))
      EXPECT_NEAR(weight, expected.at(name), 1e-4f) << name;
  }
  EXPECT_NEAR(
      eyeDirection(*avatar, avatar->jointFor(CanonicalJoint::lEye), gaze(20.0f, 0.0f)).first, 10.0f,
      0.05f);
}

TEST_F(AvatarFace, OverridesAndBinaryExpressionsFollowVrm) {
  const fs::path file = rewritten("overrides.vrm", [](json& doc) {
    json& presets = doc["extensions"]["VRMC_vrm"]["expressions"]["preset"];
    presets["happy"]["overrideBlink"] = "block";
    presets["sad"]["overrideBlink"] = "blend";
    presets["angry"]["isBinary"] = true;
  });
  auto avatar = load(file);
  ASSERT_TRUE(avatar);
  EXPECT_FLOAT_EQ(weightsByName(*avatar, facial(4, 0.3f, 0, 3, 0)).at("eyeClosedLeft"), 0.0f);
  EXPECT_NEAR(weightsByName(*avatar, facial(5, 0.25f, 0, 3, 0)).at("eyeClosedLeft"), 0.75f, 1e-5f);
  EXPECT_FLOAT_EQ(weightsByName(*avatar, facial(0, 0, 0, 3, 0)).at("eyeClosedLeft"), 1.0f);
  const float full = weightsByName(generated(), facial(1, 1.0f, 0, 0, 0)).at("anger");
  EXPECT_NEAR(weightsByName(*avatar, facial(1, 0.6f, 0, 0, 0)).at("anger"), full, 1e-5f);
  EXPECT_FLOAT_EQ(weightsByName(*avatar, facial(1, 0.4f, 0, 0, 0)).at("anger"), 0.0f);
}

TEST_F(AvatarFace, BrokenExpressionsAreRefusedWithTheReason) {
  auto refusal = [](const fs::path& file) {
    auto made = GltfAvatar::create({file.string()});
    EXPECT_FALSE(made.ok()) << file;
    return made.ok() ? std::string() : made.error().message;
  };
  const fs::path index = rewritten("bad-index.vrm", [](json& doc) {
    doc["extensions"]["VRMC_vrm"]["expressions"]["preset"]["happy"]["morphTargetBinds"][0]
       ["index"] = 999;
  });
  EXPECT_NE(refusal(index).find(
                "bad-index.vrm: VRMC_vrm.expressions.preset.happy.morphTargetBinds[0].index: not "
                "a morph target of mesh"),
            std::string::npos)
      << refusal(index);
  const fs::path node = rewritten("bad-node.vrm", [](json& doc) {
    doc["extensions"]["VRMC_vrm"]["expressions"]["preset"]["aa"]["morphTargetBinds"][0]["node"] = 0;
  });
  EXPECT_NE(refusal(node).find("morphTargetBinds[0].node: node 0 has no mesh"), std::string::npos)
      << refusal(node);
  const fs::path look = rewritten(
      "bad-look.vrm", [](json& doc) { doc["extensions"]["VRMC_vrm"]["lookAt"]["type"] = "laser"; });
  EXPECT_NE(refusal(look).find("VRMC_vrm.lookAt.type: 'bone' or 'expression' is required"),
            std::string::npos)
      << refusal(look);
}

}  // namespace
}  // namespace signwright
