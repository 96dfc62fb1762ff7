#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace signwright::test {
namespace {

constexpr const char* kFourKeys = R"({"format": "signwright.gesture/1", "keyframes": [
  {"time": 0, "posture": {}},
  {"time": 1.5, "posture": {"rShoulder": {"swingA": 60}}},
  {"time": 2.8, "posture": {"rShoulder": {"swingA": 30}}},
  {"time": 4.2, "posture": {"rShoulder": {"swingA": 90}}}]})";

TEST(GestureFrames, FourKeyframesGive101FramesOf97InBetweens) {
  const auto result = runSignwright({"gesture", "frames", "-", "--json"}, kFourKeys);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto document = nlohmann::json::parse(result.out);
  EXPECT_EQ(document["frames"], 101);
  EXPECT_EQ(document["inBetweens"], 97);
  EXPECT_EQ(document["list"][75]["inBetween"], true);
}

TEST(GesturePromote, TheInBetweenAt3Point12BecomesAFifthKeyframe) {
  const auto result = runSignwright(
      {"gesture", "promote", "-", "--time", "3.125", "--set", "rForearm.bendA=70"}, kFourKeys);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto document = nlohmann::json::parse(result.out);
  ASSERT_EQ(document["keyframes"].size(), 5u);
  EXPECT_EQ(document["keyframes"][3]["time"], 3.125);
  EXPECT_EQ(document["keyframes"][3]["posture"]["rForearm"]["bendA"], 70);
  const auto frames = runSignwright({"gesture", "frames", "-", "--json"}, result.out);
  EXPECT_EQ(nlohmann::json::parse(frames.out)["inBetweens"], 96);
}

TEST(GestureSample, PrintsThePostureAtATime) {
  const auto result = runSignwright({"gesture", "sample", "-", "--time", "1.5"}, kFourKeys);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto posture = nlohmann::json::parse(result.out);
  EXPECT_NEAR(posture["rShoulder"]["swingA"].get<double>(), 60.0, 1e-3);
  EXPECT_TRUE(posture["rHand"].contains("palmCenter"));
}

TEST(GestureCommand, BadInputIsStatus2WithThePath) {
  auto result =
      runSignwright({"gesture", "frames", "-"}, R"({"format": "signwright.gesture/1", "keyframes": [
      {"time": 1, "posture": {}}, {"time": 1, "posture": {}}]})");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("keyframes[1] (1 s) must come after keyframes[0] (1 s)"),
            std::string::npos)
      << result.err;
  result = runSignwright({"gesture", "promote", "-", "--time", "1.5"}, kFourKeys);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("already a keyframe"), std::string::npos);
  result = runSignwright({"gesture", "sample", "-"}, kFourKeys);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(result.err, "signwright: gesture sample: --time is required\n");
}

}  // namespace
}  // namespace signwright::test
