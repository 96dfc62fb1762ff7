// `signwright posture reach`: the arm inverse kinematics from the command line.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace signwright::test {
namespace {

TEST(PostureReach, PutsThePalmCentreOnTheTargetAndKeepsTheOtherSide) {
  const auto result = runSignwright({"posture", "reach", "-", "--palm", "-0.03,0.72,0.17",
                                     "--normal", "0.3,-0.75,-0.6", "--fingers", "0.1,0.62,-0.78"},
                                    R"({"format": "signwright.posture/1",
                                        "lForearm": {"bendA": 45}})");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto document = nlohmann::json::parse(result.out);
  const auto& palm = document["rHand"]["palmCenter"];
  EXPECT_NEAR(palm[0].get<double>(), -0.03, 1e-3);
  EXPECT_NEAR(palm[1].get<double>(), 0.72, 1e-3);
  EXPECT_NEAR(palm[2].get<double>(), 0.17, 1e-3);
  // The fingers point where asked, within the wrist's reach (a few degrees).
  const auto& fingers = document["rHand"]["palmDirection"];
  const double dot = fingers[0].get<double>() * 0.1 + fingers[1].get<double>() * 0.62 +
                     fingers[2].get<double>() * -0.78;
  EXPECT_GT(dot / std::sqrt(0.01 + 0.62 * 0.62 + 0.78 * 0.78), std::cos(5.0 * M_PI / 180.0));
  EXPECT_DOUBLE_EQ(document["lForearm"]["bendA"].get<double>(), 45.0);
  EXPECT_NE(result.err.find("right palm centre"), std::string::npos) << result.err;
}

TEST(PostureReach, SaysWhenTheTargetIsOutOfReach) {
  const auto result =
      runSignwright({"posture", "reach", "-", "--side", "left", "--palm", "1.5,0.4,0.3"},
                    R"({"format": "signwright.posture/1"})");
  EXPECT_EQ(result.exitCode, 1) << result.err;
  EXPECT_NE(result.err.find("out of the arm's reach"), std::string::npos) << result.err;
}

TEST(PostureReach, RefusesBadOptions) {
  EXPECT_EQ(runSignwright({"posture", "reach"}).exitCode, 2);
  EXPECT_EQ(runSignwright({"posture", "reach", "--palm", "0,1"}).exitCode, 2);
  EXPECT_EQ(runSignwright({"posture", "reach", "--palm", "0,0.5,0.3", "--side", "middle"}).exitCode,
            2);
  EXPECT_EQ(
      runSignwright({"posture", "reach", "--palm", "0,0.5,0.3", "--normal", "0,0,0"}).exitCode, 2);
}

}  // namespace
}  // namespace signwright::test
