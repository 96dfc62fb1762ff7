// Integration tests of `signwright` (the real executable) for the foundation commands.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace signwright::test {
namespace {

TEST(SignwrightCommand, PrintsItsVersion) {
  const auto result = runSignwright({"--version"});
  EXPECT_EQ(result.exitCode, 0);
  EXPECT_EQ(result.out.rfind("signwright ", 0), 0u) << result.out;
}

TEST(SignwrightCommand, HelpListsCommandsAndExplainsOne) {
  auto result = runSignwright({"help"});
  EXPECT_EQ(result.exitCode, 0);
  EXPECT_NE(result.out.find("posture"), std::string::npos);
  result = runSignwright({"help", "posture", "fk"});
  EXPECT_EQ(result.exitCode, 0);
  EXPECT_NE(result.out.find("usage: signwright posture fk"), std::string::npos);
  result = runSignwright({"help", "posture"});
  EXPECT_NE(result.out.find("posture fk"), std::string::npos) << "a group lists its subcommands";
  result = runSignwright({"help", "nonsense"});
  EXPECT_EQ(result.exitCode, 2);
}

TEST(SignwrightCommand, UnknownCommandIsAUsageError) {
  const auto result = runSignwright({"teleport"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(result.err, "signwright: unknown command 'teleport' (see 'signwright help')\n");
}

TEST(SignwrightCommand, MainJobWithoutADisplaySaysWhatItProduced) {
  const auto result =
      runSignwright({"--db", SIGNWRIGHT_BINARY_DIR "/share/signwright/default-lexicon.sqlite"});
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("transition  WE -> LEARN"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("Produced: the timeline above and 4 images in"), std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("LEARN.png"), std::string::npos);
}

TEST(PostureFk, PrintsCentresAndTheJointTable) {
  const auto result = runSignwright({"posture", "fk", "-"}, R"({"format": "signwright.posture/1",
      "rForearm": {"bendA": 90}})");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("right palm centre"), std::string::npos);
  EXPECT_NE(result.out.find("left elbow centre"), std::string::npos);
  EXPECT_NE(result.out.find("rIndexTip"), std::string::npos);
}

TEST(PostureFk, JsonFillsComputedFieldsAndJoints) {
  const auto result =
      runSignwright({"posture", "fk", "--json", "-"}, R"({"format": "signwright.posture/1",
      "rForearm": {"bendA": 90}})");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto document = nlohmann::json::parse(result.out);
  EXPECT_EQ(document["format"], "signwright.posture/1");
  ASSERT_TRUE(document["rHand"]["palmCenter"].is_array());
  ASSERT_TRUE(document["rForearm"]["elbowCenter"].is_array());
  const auto& palm = document["rHand"]["palmCenter"];
  const auto& elbow = document["rForearm"]["elbowCenter"];
  // The bent forearm puts the palm in front of the elbow at its height.
  EXPECT_GT(palm[2].get<double>(), elbow[2].get<double>() + 0.2);
  EXPECT_NEAR(palm[1].get<double>(), elbow[1].get<double>(), 1e-4);
  EXPECT_EQ(document["joints"].size(), 65u);
  EXPECT_TRUE(document["joints"].contains("lPinkyTip"));
  // The output is itself a valid posture document (computed fields and joints are ignored).
  const auto again = runSignwright({"posture", "fk", "--json", "-"}, result.out);
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(again.out, result.out);
}

struct BadPosture {
  const char* name;
  const char* document;
  const char* message;
};

class PostureFkRejects : public ::testing::TestWithParam<BadPosture> {};

TEST_P(PostureFkRejects, WithStatus2AndTheFieldNamed) {
  const auto result = runSignwright({"posture", "fk", "-"}, GetParam().document);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find(GetParam().message), std::string::npos) << result.err;
  EXPECT_EQ(result.err.rfind("signwright: posture fk: stdin: ", 0), 0u) << result.err;
  EXPECT_TRUE(result.out.empty());
}

INSTANTIATE_TEST_SUITE_P(
    EachKindOfBadJson, PostureFkRejects,
    ::testing::Values(
        BadPosture{"OutOfRange",
                   R"({"format": "signwright.posture/1", "rHand": {"index": {"pipFE": 170}}})",
                   "rHand.index.pipFE: 170 is outside [-12, 101]"},
        BadPosture{"UnknownField", R"({"format": "signwright.posture/1", "rHand": {"thumbs": {}}})",
                   "rHand.thumbs: unknown field"},
        BadPosture{"WrongType", R"({"format": "signwright.posture/1", "head": {"nodA": true}})",
                   "head.nodA: expected a number, found a boolean"},
        BadPosture{"ShortArray", R"({"format": "signwright.posture/1", "orientation": [0, 0]})",
                   "orientation: expected an array of 3 numbers"},
        BadPosture{"MissingFormat", R"({"rHand": {}})", "format: missing"},
        BadPosture{"WrongFormat", R"({"format": "signwright.gesture/1"})",
                   "format: \"signwright.gesture/1\" is not supported"},
        BadPosture{"NotJson", R"({"format": )", "(document): not valid JSON"},
        BadPosture{"NegativeId", R"({"format": "signwright.posture/1", "lHand": {"ID": -1}})",
                   "lHand.ID: -1 is outside"}),
    [](const ::testing::TestParamInfo<BadPosture>& param) {
      return std::string(param.param.name);
    });

TEST(PostureFk, MissingFileCouldNotBeDone) {
  const auto result = runSignwright({"posture", "fk", "/nonexistent/posture.json"});
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_EQ(result.err,
            "signwright: posture fk: /nonexistent/posture.json: cannot open for reading\n");
}

TEST(PostureFk, UnknownOptionIsAUsageError) {
  const auto result = runSignwright({"posture", "fk", "--fast"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(result.err, "signwright: posture fk: unknown option --fast\n");
}

}  // namespace
}  // namespace signwright::test
