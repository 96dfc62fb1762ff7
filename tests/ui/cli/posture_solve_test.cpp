// Integration tests of `signwright posture solve` (the real executable).
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace signwright::test {
namespace {

double mcp(const nlohmann::json& document, const char* finger) {
  return document["rHand"][finger]["mcpFE"].get<double>();
}

TEST(PostureSolve, BendingTheMiddleMcpMakesTheOtherFingersFollow) {
  const auto result =
      runSignwright({"posture", "solve", "-", "--active", "rHand.middle.mcpFE"},
                    R"({"format": "signwright.posture/1", "rHand": {"middle": {"mcpFE": 90}}})");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;
  const auto document = nlohmann::json::parse(result.out);
  EXPECT_EQ(document["format"], "signwright.posture/1");
  EXPECT_EQ(mcp(document, "middle"), 90);
  EXPECT_GT(mcp(document, "index"), 45);
  EXPECT_GT(mcp(document, "ring"), 60);
  EXPECT_GT(mcp(document, "pinky"), 20);
  EXPECT_LT(mcp(document, "pinky"), mcp(document, "ring"));
  // The computed fields are filled in.
  ASSERT_TRUE(document["rHand"]["palmCenter"].is_array());
  ASSERT_TRUE(document["lForearm"]["elbowCenter"].is_array());
}

TEST(PostureSolve, ExplainListsEveryAdjustmentAndItsConstraintOnStderr) {
  const auto result =
      runSignwright({"posture", "solve", "--explain", "--active", "rHand.middle.mcpFE", "-"},
                    R"({"format": "signwright.posture/1", "rHand": {"middle": {"mcpFE": 90},
                                        "index": {"dipFE": 30}}})");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(nlohmann::json::accept(result.out)) << "stdout stays a pure document";
  EXPECT_NE(
      result.err.find(
          "signwright: posture solve: rHand.ring.mcpFE: 0 -> 75 (influenceFactors: "
          "|ring.mcpFE - middle.mcpFE| <= 15 (middle active, high subrange); source estimate)"),
      std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("rHand.index.pipFE: 0 -> "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("(intraFinger: dipFE = 2/3 pipFE; source diss-2.2.4-item2)"),
            std::string::npos)
      << result.err;
  // The neutral thumb is natural: the CMC-MCP flexion coupling is a lower bound
  // (cmcFE >= 2 (mcpFE - 30), kernel/data/hand_constraints.json), so the thumb is not adjusted.
  EXPECT_EQ(result.err.find("rHand.thumb."), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("constraint groups not applied: mcpPipCoupling"), std::string::npos)
      << result.err;
  // One line per adjustment: every changed joint is listed.
  for (const char* finger : {"index", "ring", "pinky"}) {
    EXPECT_NE(result.err.find(std::string("rHand.") + finger + ".mcpFE: 0 -> "), std::string::npos)
        << finger;
  }
}

TEST(PostureSolve, ANaturalPostureComesBackUnchanged) {
  const auto first =
      runSignwright({"posture", "solve", "-"},
                    R"({"format": "signwright.posture/1", "rHand": {"index": {"mcpFE": 80}}})");
  ASSERT_EQ(first.exitCode, 0) << first.err;
  const auto second = runSignwright({"posture", "solve", "--explain", "-"}, first.out);
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_EQ(second.out, first.out);
  EXPECT_NE(second.err.find("no adjustment: every applied constraint already holds"),
            std::string::npos)
      << second.err;
}

TEST(PostureSolve, SwitchedOffGroupsAreRespectedAndStayRecorded) {
  const auto result =
      runSignwright({"posture", "solve", "--explain", "-", "--active", "rHand.index.mcpFE"},
                    R"({"format": "signwright.posture/1",
                                        "constraintsOff": ["interFinger", "influenceFactors"],
                                        "rHand": {"index": {"mcpFE": 80}}})");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto document = nlohmann::json::parse(result.out);
  EXPECT_EQ(mcp(document, "index"), 80);
  EXPECT_EQ(mcp(document, "middle"), 0) << "nothing pulls the middle finger along";
  EXPECT_EQ(document["constraintsOff"], nlohmann::json({"interFinger", "influenceFactors"}));
  EXPECT_NE(result.err.find(
                "constraint groups not applied: mcpPipCoupling, interFinger, influenceFactors"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find("(interFinger:"), std::string::npos) << result.err;
}

TEST(PostureSolve, TheOptionalCouplingsApplyWhenAsked) {
  const auto result =
      runSignwright({"posture", "solve", "--mcp-pip", "0.5", "--thumb-weak=10", "--active",
                     "rHand.ring.pipFE", "-"},
                    R"({"format": "signwright.posture/1", "rHand": {"ring": {"pipFE": 60},
                                        "thumb": {"cmcAA": 2.8, "mcpAA": 2}}})");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto document = nlohmann::json::parse(result.out);
  EXPECT_EQ(document["rHand"]["ring"]["pipFE"], 60);
  EXPECT_NEAR(mcp(document, "ring"), 30, 1e-4);
  EXPECT_NEAR(document["rHand"]["thumb"]["ipFE"].get<double>(), 20, 1e-4);
}

struct BadSolve {
  const char* name;
  std::vector<std::string> args;
  const char* input;
  const char* message;
};

class PostureSolveRejects : public ::testing::TestWithParam<BadSolve> {};

TEST_P(PostureSolveRejects, WithStatus2AndSaysWhy) {
  const auto result = runSignwright(GetParam().args, GetParam().input);
  EXPECT_EQ(result.exitCode, 2) << result.out;
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_NE(result.err.find(GetParam().message), std::string::npos) << result.err;
}

INSTANTIATE_TEST_SUITE_P(
    Input, PostureSolveRejects,
    ::testing::Values(
        BadSolve{"AngleOutOfRange",
                 {"posture", "solve", "-"},
                 R"({"format": "signwright.posture/1", "rHand": {"index": {"pipFE": 170}}})",
                 "signwright: posture solve: stdin: rHand.index.pipFE: 170 is outside [-12, 101]"},
        BadSolve{"UnknownField",
                 {"posture", "solve", "-"},
                 R"({"format": "signwright.posture/1", "rHand": {"index": {"pipF": 10}}})",
                 "rHand.index.pipF: unknown field"},
        BadSolve{"UnknownGroup",
                 {"posture", "solve", "-"},
                 R"({"format": "signwright.posture/1", "constraintsOff": ["gravity"]})",
                 "constraintsOff[0]: unknown constraint group \"gravity\""},
        BadSolve{"UnknownActivePath",
                 {"posture", "solve", "--active", "rHand.middle.mcp", "-"},
                 R"({"format": "signwright.posture/1"})",
                 "signwright: posture solve: --active: unknown DOF path 'rHand.middle.mcp'"},
        BadSolve{"KOutOfRange",
                 {"posture", "solve", "--mcp-pip", "0.7", "-"},
                 R"({"format": "signwright.posture/1"})",
                 "--mcp-pip: '0.7' is not a k in [0, 0.5]"},
        BadSolve{"NegativeA",
                 {"posture", "solve", "--thumb-weak", "-1", "-"},
                 R"({"format": "signwright.posture/1"})",
                 "--thumb-weak: '-1' is not an a >= 0"},
        BadSolve{"UnknownOption",
                 {"posture", "solve", "--gently", "-"},
                 R"({"format": "signwright.posture/1"})",
                 "unknown option --gently"}),
    [](const ::testing::TestParamInfo<BadSolve>& test) { return test.param.name; });

TEST(PostureSolve, HelpDescribesTheCommand) {
  const auto result = runSignwright({"help", "posture", "solve"});
  EXPECT_EQ(result.exitCode, 0);
  EXPECT_NE(result.out.find("usage: signwright posture solve [FILE|-] [--active PATH] [--explain]"),
            std::string::npos)
      << result.out;
}

}  // namespace
}  // namespace signwright::test
