// The BVH writer's parts on their own (signwright_export_bvh): the Euler decomposition in every
// channel order, through gimbal lock, and the joint map's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "signwright/export_bvh/bvh_writer.hpp"
#include "signwright/kernel/canonical_body.hpp"

namespace signwright::test {
namespace {

namespace bvh = exporting::bvh;

constexpr double kRadians = std::numbers::pi / 180.0;

glm::dmat3 about(Axis axis, double degrees) {
  glm::dvec3 unit(0.0);
  unit[static_cast<int>(axis)] = 1.0;
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), degrees * kRadians, unit));
}

// R = R(order[0], a) R(order[1], b) R(order[2], c), as a BVH reader composes the channels.
glm::dmat3 compose(const std::array<Axis, 3>& order, const glm::dvec3& angles) {
  return about(order[0], angles.x) * about(order[1], angles.y) * about(order[2], angles.z);
}

double difference(const glm::dmat3& a, const glm::dmat3& b) {
  double largest = 0.0;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(a[c][r] - b[c][r]));
  }
  return largest;
}

const std::array<const char*, 6> kOrders = {"ZXY", "XYZ", "XZY", "YXZ", "YZX", "ZYX"};

TEST(BvhEulerAngles, EveryOrderGivesBackTheRotation) {
  std::mt19937 random(22);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  std::uniform_real_distribution<double> middle(-89.0, 89.0);
  for (const char* name : kOrders) {
    const auto order = bvh::parseRotationOrder(name);
    ASSERT_TRUE(order.ok()) << name;
    for (int sample = 0; sample < 500; ++sample) {
      const glm::dvec3 wanted{angle(random), middle(random), angle(random)};
      const glm::dmat3 rotation = compose(*order, wanted);
      const glm::dvec3 found = bvh::eulerAngles(rotation, *order, glm::dvec3(0.0));
      EXPECT_LT(difference(compose(*order, found), rotation), 1e-12) << name;
      // Seeded with the angles themselves, the decomposition answers them.
      const glm::dvec3 again = bvh::eulerAngles(rotation, *order, wanted);
      EXPECT_LT(glm::length(again - wanted), 1e-9) << name;
    }
  }
}

TEST(BvhEulerAngles, TheSolutionNearestThePreviousFrameIsChosen) {
  const auto order = bvh::parseRotationOrder("ZXY");
  ASSERT_TRUE(order.ok());
  // Past +-180 degrees the angle goes on rather than wrapping.
  const glm::dvec3 turned = bvh::eulerAngles(compose(*order, {190.0, 10.0, -200.0}), *order,
                                             glm::dvec3{185.0, 8.0, -195.0});
  EXPECT_NEAR(turned.x, 190.0, 1e-9);
  EXPECT_NEAR(turned.y, 10.0, 1e-9);
  EXPECT_NEAR(turned.z, -200.0, 1e-9);
  // The other solution (a + 180, 180 - b, c + 180) when the previous frame was on it.
  const glm::dvec3 other =
      bvh::eulerAngles(compose(*order, {30.0, 100.0, 20.0}), *order, glm::dvec3{28.0, 98.0, 21.0});
  EXPECT_NEAR(other.x, 30.0, 1e-9);
  EXPECT_NEAR(other.y, 100.0, 1e-9);
  EXPECT_NEAR(other.z, 20.0, 1e-9);
  // From rest, (170, 100, 170) is written as the same rotation nearer zero.
  const glm::dvec3 fromRest =
      bvh::eulerAngles(compose(*order, {170.0, 100.0, 170.0}), *order, glm::dvec3(0.0));
  EXPECT_NEAR(fromRest.x, -10.0, 1e-9);
  EXPECT_NEAR(fromRest.y, 80.0, 1e-9);
  EXPECT_NEAR(fromRest.z, -10.0, 1e-9);
}

TEST(BvhEulerAngles, AtAndNearGimbalLockTheRotationComesBackAndTheFirstAngleHolds) {
  for (const char* name : kOrders) {
    const auto order = bvh::parseRotationOrder(name);
    ASSERT_TRUE(order.ok());
    for (double b : {90.0, -90.0}) {
      for (double off : {0.0, 1e-9, 1e-7, 1e-5, 1e-3, 0.1}) {
        const glm::dvec3 wanted{40.0, b - off * (b > 0 ? 1.0 : -1.0), -25.0};
        // Rotations from single-precision forward kinematics are this far from exact.
        const glm::dmat3 rotation = glm::dmat3(glm::mat3(compose(*order, wanted)));
        const glm::dvec3 previous{12.0, b, 3.0};
        const glm::dvec3 found = bvh::eulerAngles(rotation, *order, previous);
        EXPECT_LT(difference(compose(*order, found), rotation), 1e-6)
            << name << " b " << b << " off " << off;
      }
      // Exactly locked: a keeps the previous frame's value, c takes the rest.
      const glm::dmat3 locked = compose(*order, {40.0, b, -25.0});
      const glm::dvec3 found = bvh::eulerAngles(locked, *order, glm::dvec3{12.0, b, 3.0});
      EXPECT_NEAR(found.x, 12.0, 1e-9) << name;
      EXPECT_NEAR(std::abs(found.y), 90.0, 1e-6) << name;
      EXPECT_LT(difference(compose(*order, found), locked), 1e-9) << name;
    }
  }
}

TEST(BvhRotationOrder, ThreeDifferentAxesAreRequired) {
  const auto order = bvh::parseRotationOrder("YZX");
  ASSERT_TRUE(order.ok());
  EXPECT_EQ((*order)[0], Axis::Y);
  EXPECT_EQ((*order)[1], Axis::Z);
  EXPECT_EQ((*order)[2], Axis::X);
  for (const char* bad : {"", "XY", "XXY", "ZXYX", "zxy", "ABC"})
    EXPECT_FALSE(bvh::parseRotationOrder(bad).ok()) << bad;
}

TEST(BvhJointMap, TheBundledMapFitsTheCanonicalBody) {
  const auto map = bvh::parseJointMap(bvh::bundledJointMapJson());
  ASSERT_TRUE(map.ok()) << map.error().message;
  EXPECT_EQ(map->mixamoPrefix, "mixamorig:");
  ASSERT_EQ(map->joints.size(), kCanonicalJointCount);
  std::size_t endSites = 0;
  for (const bvh::JointEntry& joint : map->joints) {
    if (!joint.endSite) continue;
    ++endSites;
    EXPECT_EQ(joint.canonical.substr(joint.canonical.size() - 3), "Tip") << joint.canonical;
  }
  EXPECT_EQ(endSites, 10u);
  EXPECT_EQ(map->joints[index(CanonicalJoint::torso)].mixamo, "Hips");
  EXPECT_EQ(map->joints[index(CanonicalJoint::jaw)].mixamo, "");
}

TEST(BvhJointMap, AMapThatDoesNotFitIsRefusedSayingWhy) {
  const nlohmann::json bundled = nlohmann::json::parse(bvh::bundledJointMapJson());
  struct Case {
    const char* what;
    void (*spoil)(nlohmann::json&);
    const char* message;
  };
  const Case cases[] = {
      {"another format", [](nlohmann::json& m) { m["format"] = "signwright.bvhjoints/2"; },
       "format"},
      {"a field it does not know", [](nlohmann::json& m) { m["scale"] = 1; }, "scale: unknown"},
      {"a joint missing", [](nlohmann::json& m) { m["joints"].erase(m["joints"].size() - 1); },
       "64 entries"},
      {"two joints swapped", [](nlohmann::json& m) { std::swap(m["joints"][2], m["joints"][3]); },
       "joints[2].canonical"},
      {"a Mixamo name twice", [](nlohmann::json& m) { m["joints"][3]["mixamo"] = "RightUpLeg"; },
       "used twice"},
      {"a Mixamo name that is not a string",
       [](nlohmann::json& m) { m["joints"][3]["mixamo"] = 3; }, "joints[3].mixamo"},
      {"an End Site with children",
       [](nlohmann::json& m) { m["joints"][index(CanonicalJoint::rWrist)]["endSite"] = true; },
       "rWrist is not a leaf"},
      {"an End Site beside a sibling (the eyes share the head)",
       [](nlohmann::json& m) { m["joints"][index(CanonicalJoint::rEye)]["endSite"] = true; },
       "rEye is not a leaf that is its parent's only child"},
      {"a canonical name that is another joint's Mixamo name",
       [](nlohmann::json& m) {
         m["joints"][index(CanonicalJoint::jaw)]["mixamo"] = nullptr;
         m["joints"][index(CanonicalJoint::neck)]["mixamo"] = "jaw";
       },
       "jaw: the canonical name is also a Mixamo name"},
  };
  for (const Case& test : cases) {
    nlohmann::json spoilt = bundled;
    test.spoil(spoilt);
    const auto map = bvh::parseJointMap(spoilt.dump());
    ASSERT_FALSE(map.ok()) << test.what;
    EXPECT_NE(map.error().message.find(test.message), std::string::npos)
        << test.what << ": " << map.error().message;
    EXPECT_EQ(map.error().message.rfind("bvh_joints.json: ", 0), 0u) << map.error().message;
  }
  EXPECT_FALSE(bvh::parseJointMap("not json").ok());
}

}  // namespace
}  // namespace signwright::test
