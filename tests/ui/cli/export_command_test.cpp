// `signwright export` as a user runs it, for what needs no drawing: bad input exits 2 before any
// work, a destination that cannot be written exits 1, and neither leaves anything behind; a motion
// kind (the test zoo's CSV exporter, with its stick figure) is written under its name and
// reported. The drawn formats and the real exporters are in export_render_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "folder_names.hpp"
#include "round_trip_documents.hpp"
#include "run_command.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kZoo = SIGNWRIGHT_BINARY_DIR "/tests/plugin_zoo";
constexpr const char* kStickFigure = "org.signwright.zoo.stick-figure";

constexpr const char* kBentElbow =
    R"({"format": "signwright.posture/1", "rForearm": {"bendA": 80}})";

class ExportCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = s_.directory() / "out";
    fs::create_directory(out_);
    posture_ = s_.save("bent.posture.json", kBentElbow).string();
  }
  CommandResult zoo(std::vector<std::string> args) const {
    args.insert(args.begin(), {"--plugins", kZoo});
    return s_.run(args);
  }

  RoundTripScratch s_;
  fs::path out_;
  std::string posture_;
};

TEST_F(ExportCommand, AnUnknownFormatIsBadInputNamingTheFormatsThatAre) {
  const auto result = zoo({"export", "--sign", "LEARN", "--out", (out_ / "learn.xyz").string()});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("learn.xyz: .xyz is not a format Signwright exports; it exports "),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find(".csv"), std::string::npos) << result.err;
  EXPECT_TRUE(namesIn(out_).empty());
}

TEST_F(ExportCommand, BadOptionsAreBadInputBeforeAnyWork) {
  const std::string csv = (out_ / "x.csv").string();
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"export", posture_}, "--out FILE is required"},
      {{"export", posture_, "--out", csv, "--fps", "0"}, "--fps: '0' is not a frame rate"},
      {{"export", posture_, "--out", csv, "--size", "640"}, "--size: '640' is not WIDTHxHEIGHT"},
      {{"export", posture_, "--out", csv, "--camera", "top"}, "--camera: 'top' is not one of"},
      {{"export", posture_, "--out", csv, "--option", "speed"},
       "--option: 'speed' is not NAME=VALUE"},
      {{"export", posture_, "--out", csv, "--option", "speed=2"}, "option speed"},
      {{"export", posture_, "--out", csv, "--bone-names", "mixamo"}, "option boneNames"},
      {{"export", posture_, "--out", csv, "--avatar", "org.x.none"}, "--avatar:"},
      {{"export", posture_, "--out", csv, "--colour", "red"}, "--colour"},
      {{"export", "--sign", "FLOOBLE", "--out", csv}, "the lexicon has no sign 'FLOOBLE'"},
      {{"export", posture_, "--sign", "LEARN", "--out", csv}, "give one of FILE, --sign"},
  };
  for (const Case& c : cases) {
    const auto result = zoo(c.args);
    EXPECT_EQ(result.exitCode, 2) << c.args.back() << "\n" << result.err;
    EXPECT_NE(result.err.find(c.says), std::string::npos) << result.err;
  }
  EXPECT_TRUE(namesIn(out_).empty());
}

TEST_F(ExportCommand, ADestinationThatCannotBeWrittenFailsAndLeavesNothing) {
  const auto missing =
      zoo({"export", posture_, "--out", (out_ / "no" / "such" / "x.csv").string()});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("does not exist"), std::string::npos) << missing.err;
  fs::create_directory(out_ / "taken.csv");
  const auto folder = zoo({"export", posture_, "--out", (out_ / "taken.csv").string()});
  EXPECT_EQ(folder.exitCode, 1) << folder.err;
  EXPECT_EQ(namesIn(out_), std::vector<std::string>{"taken.csv"});
  EXPECT_TRUE(fs::is_empty(out_ / "taken.csv"));
}

TEST_F(ExportCommand, AMotionKindIsWrittenAndReported) {
  const fs::path csv = out_ / "bent.csv";
  const auto result = zoo({"export", posture_, "--out", csv.string(), "--avatar", kStickFigure,
                           "--fps", "12", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Json report = Json::parse(result.out);
  EXPECT_EQ(report["format"], "signwright.export/1");
  EXPECT_EQ(report["kind"], "csv");
  EXPECT_EQ(report["exporter"], "org.signwright.zoo.csv-exporter");
  EXPECT_EQ(report["frames"], 12);  // a posture is held for a second
  EXPECT_EQ(report["duration"], 1.0);
  EXPECT_EQ(report["bodyModel"], kStickFigure);
  EXPECT_FALSE(report.contains("renderer"));
  EXPECT_EQ(report["files"], Json::array({csv.string()}));
  std::ifstream in(csv);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("rForearm.bendA,80"), std::string::npos) << text.str();
  EXPECT_EQ(namesIn(out_), std::vector<std::string>{"bent.csv"});

  // Without --json: one line that says what was written.
  const auto plain = zoo({"export", posture_, "--out", csv.string(), "--avatar", kStickFigure});
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_EQ(plain.out,
            "wrote " + csv.string() + ": Posture values (CSV), 30 frames at 30 fps (1.00 s)\n");
}

TEST(ExportHelp, ListsTheFormatsAndTheExitStatus) {
  const auto result = runSignwright({"help", "export"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  for (const char* text : {"usage: signwright export", ".mp4", ".webm", ".gif", "frame-%04d.png",
                           ".bvh", ".glb", ".pose", "Exit status 2"}) {
    EXPECT_NE(result.out.find(text), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace signwright::test
