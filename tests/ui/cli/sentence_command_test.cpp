// `signwright sign show`, `sign sample` and `signwright sentence` on the bundled default lexicon.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace signwright::test {
namespace {

const std::string& defaultLexicon() {
  static const std::string path = SIGNWRIGHT_BINARY_DIR "/share/signwright/default-lexicon.sqlite";
  return path;
}

TEST(SignShow, PrintsCompositionSegmentsAndDuration) {
  ASSERT_TRUE(std::filesystem::exists(defaultLexicon()));
  const auto result = runSignwright({"--db", defaultLexicon(), "sign", "show", "LEARN", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto document = nlohmann::json::parse(result.out);
  EXPECT_EQ(document["gloss"], "LEARN");
  EXPECT_GT(document["duration"].get<double>(), 0.3);
  ASSERT_FALSE(document["segments"].empty());
  ASSERT_FALSE(document["composition"].empty());
  bool movement = false;
  for (const auto& segment : document["segments"]) movement |= segment["type"] == "M";
  EXPECT_TRUE(movement);
  const auto text = runSignwright({"--db", defaultLexicon(), "sign", "show", "LEARN"});
  EXPECT_NE(text.out.find("Segments:"), std::string::npos);
}

TEST(SignShow, UnknownGlossIsBadInput) {
  const auto result = runSignwright({"--db", defaultLexicon(), "sign", "show", "FLOOBLE"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("no sign FLOOBLE in ase"), std::string::npos) << result.err;
}

// LEARN ends with the right fingertips at the forehead: sampled at its end the right palm is at
// the head, well above where it starts (on the left palm), and the document reads as a posture.
TEST(SignSample, PrintsThePostureAtATime) {
  const auto show = runSignwright({"--db", defaultLexicon(), "sign", "show", "LEARN", "--json"});
  ASSERT_EQ(show.exitCode, 0) << show.err;
  const double duration = nlohmann::json::parse(show.out)["duration"].get<double>();
  auto sample = [&](double time) {
    const auto result = runSignwright({"--db", defaultLexicon(), "sign", "sample", "LEARN",
                                       "--time", std::to_string(time), "--json"});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    return nlohmann::json::parse(result.out);
  };
  const auto start = sample(0.0);
  const auto end = sample(duration);
  EXPECT_EQ(end["format"], "signwright.posture/1");
  const double startY = start["rHand"]["palmCenter"][1].get<double>();
  const double endY = end["rHand"]["palmCenter"][1].get<double>();
  EXPECT_GT(endY, 0.6) << "the forehead";
  EXPECT_GT(endY - startY, 0.3);
  // Halfway the hand is between the two.
  const double middleY = sample(duration / 2)["rHand"]["palmCenter"][1].get<double>();
  EXPECT_GT(middleY, startY);
  EXPECT_LT(middleY, endY);
  // The text names the segment and the hands.
  const auto text = runSignwright(
      {"--db", defaultLexicon(), "sign", "sample", "LEARN", "--time", std::to_string(duration)});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("LEARN (ase) at"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("right palm"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("rShoulder.swingA = "), std::string::npos) << text.out;
}

// FAMILY starts with the two hands touching: the sampler keeps them apart and says where.
TEST(SignSample, SaysWhereItKeptTheHandsApart) {
  const auto text =
      runSignwright({"--db", defaultLexicon(), "sign", "sample", "FAMILY", "--time", "0"});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("Kept apart: the right hand moved"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("Kept apart: the left hand moved"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(" inside the left "), std::string::npos) << text.out;
  // HELLO's hand at its end touches nothing: nothing to say.
  const auto apart =
      runSignwright({"--db", defaultLexicon(), "sign", "sample", "HELLO", "--time", "0.75"});
  ASSERT_EQ(apart.exitCode, 0) << apart.err;
  EXPECT_EQ(apart.out.find("Kept apart"), std::string::npos) << apart.out;
}

TEST(SignSample, RefusesATimeOutsideTheSignAndBadArguments) {
  const auto late =
      runSignwright({"--db", defaultLexicon(), "sign", "sample", "LEARN", "--time", "60"});
  EXPECT_EQ(late.exitCode, 2);
  EXPECT_NE(late.err.find("signwright: sign sample: --time 60: LEARN lasts from 0.000 to"),
            std::string::npos)
      << late.err;
  EXPECT_TRUE(late.out.empty());
  const auto missing = runSignwright({"--db", defaultLexicon(), "sign", "sample", "LEARN"});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("--time SECONDS is required"), std::string::npos) << missing.err;
  EXPECT_EQ(runSignwright({"--db", defaultLexicon(), "sign", "sample", "LEARN", "--time", "soon"})
                .exitCode,
            2);
  const auto unknown =
      runSignwright({"--db", defaultLexicon(), "sign", "sample", "FLOOBLE", "--time", "0"});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_NE(unknown.err.find("no sign FLOOBLE in ase"), std::string::npos) << unknown.err;
}

TEST(Sentence, WeLearnEnglishHasTransitionsBetweenItsSigns) {
  const auto result =
      runSignwright({"--db", defaultLexicon(), "sentence", "WE LEARN ENGLISH", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto document = nlohmann::json::parse(result.out);
  const auto& timeline = document["timeline"];
  ASSERT_EQ(timeline.size(), 5u);
  EXPECT_EQ(timeline[0]["label"], "WE");
  EXPECT_EQ(timeline[1]["kind"], "transition");
  EXPECT_EQ(timeline[1]["label"], "WE -> LEARN");
  EXPECT_EQ(timeline[2]["label"], "LEARN");
  EXPECT_EQ(timeline[3]["label"], "LEARN -> ENGLISH");
  EXPECT_EQ(timeline[4]["label"], "ENGLISH");
  for (std::size_t i = 1; i < timeline.size(); ++i) {
    EXPECT_NEAR(timeline[i]["start"].get<double>(), timeline[i - 1]["end"].get<double>(), 1e-9);
  }
  bool epenthesis = false;
  for (const auto& step : document["processes"])
    epenthesis |= step["process"] == "movement epenthesis";
  EXPECT_TRUE(epenthesis);
  // Every keyframe names the sign it came from.
  for (const auto& key : document["keyframes"]) EXPECT_GE(key["sign"].get<int>(), 0);
  // Switching the processes off changes the timeline and lists none.
  const auto plain = runSignwright({"--db", defaultLexicon(), "sentence", "WE LEARN ENGLISH",
                                    "--json", "--no-epenthesis", "--no-hold-deletion",
                                    "--no-assimilation", "--no-metathesis"});
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_TRUE(nlohmann::json::parse(plain.out)["processes"].empty());
}

TEST(Sentence, NeedsSigns) {
  EXPECT_EQ(runSignwright({"--db", defaultLexicon(), "sentence"}).exitCode, 2);
  EXPECT_EQ(runSignwright({"--db", defaultLexicon(), "sentence", "WE", "--tempo", "0"}).exitCode,
            2);
}

}  // namespace
}  // namespace signwright::test
