// `signwright export ... --out FILE.bvh` end to end: the real executable, the plugins of the build
// and a copy of the default lexicon; the files read back by the tests' own reader and compared
// with what `signwright posture fk` prints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "bvh_reader.hpp"
#include "run_command.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// A folder of its own with a copy of the default lexicon; removed at the end.
class Scratch {
 public:
  Scratch() {
    std::string pattern = (fs::temp_directory_path() / "signwright-bvh-cli-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    directory_ = pattern;
    lexicon_ = (directory_ / "lexicon.sqlite").string();
    fs::copy_file(SIGNWRIGHT_BINARY_DIR "/share/signwright/default-lexicon.sqlite", lexicon_);
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(directory_, ignored);
  }
  const fs::path& directory() const { return directory_; }
  CommandResult run(const std::vector<std::string>& args) const {
    std::vector<std::string> all{"--db", lexicon_};
    all.insert(all.end(), args.begin(), args.end());
    return runSignwright(all, "", {{"XDG_DATA_HOME", (directory_ / "data").string()}});
  }

 private:
  fs::path directory_;
  std::string lexicon_;
};

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Both arms up and bent, the body turned and moved, fingers and thumbs bent, the head turned.
constexpr const char* kPosture = R"({
  "format": "signwright.posture/1",
  "center": [0.05, 0.1, -0.2],
  "orientation": [5, -35, 10],
  "head": {"nodA": 12, "turnA": -20, "gazeTurnA": 10},
  "rShoulder": {"raiseA": 50, "swingA": 70, "rotateA": 15},
  "rForearm": {"bendA": 95, "rotateA": 40},
  "rHand": {"wristFE": 25, "wristAA": -10,
            "thumb": {"cmcAA": 35, "cmcFE": 10, "mcpFE": 30, "ipFE": 40},
            "index": {"mcpFE": 10, "pipFE": 15},
            "middle": {"mcpFE": 70, "pipFE": 80, "dipFE": 40},
            "ring": {"mcpFE": 75, "pipFE": 85, "dipFE": 45},
            "pinky": {"mcpFE": 80, "pipFE": 90, "dipFE": 50, "mcpAA": 10}},
  "lShoulder": {"raiseA": 20, "swingA": 40},
  "lForearm": {"bendA": 120, "rotateA": -45},
  "lHand": {"wristFE": -30, "index": {"mcpFE": 60, "pipFE": 70}}
})";

TEST(BvhExportCommand, APostureFileIsHeldStillWithEveryJointWherePostureFkPutsIt) {
  Scratch s;
  const fs::path posture = s.directory() / "posture.json";
  std::ofstream(posture) << kPosture;
  const fs::path out = s.directory() / "posture.bvh";
  const auto exported =
      s.run({"export", posture.string(), "--out", out.string(), "--fps", "24", "--json"});
  ASSERT_EQ(exported.exitCode, 0) << exported.err;
  const Json report = Json::parse(exported.out);
  EXPECT_EQ(report["kind"], "bvh");
  EXPECT_EQ(report["exporter"], "org.signwright.export.bvh");

  std::string error;
  const BvhFile file = readBvh(readText(out), error);
  ASSERT_EQ(error, "");
  EXPECT_EQ(file.frameCount, report["frames"].get<std::size_t>());
  EXPECT_GE(file.frameCount, 24u) << "a posture is held for one second";
  EXPECT_NEAR(file.frameTime, 1.0 / 24.0, 1e-9);

  const auto fk = s.run({"posture", "fk", "--json", posture.string()});
  ASSERT_EQ(fk.exitCode, 0) << fk.err;
  const Json joints = Json::parse(fk.out)["joints"];
  ASSERT_EQ(joints.size(), 65u);
  std::size_t compared = 0;
  for (std::size_t f = 0; f < file.frameCount; ++f) {
    const auto positions = bvhPositions(file, f);
    for (const auto& [name, value] : joints.items()) {
      // A finger or thumb tip is its parent's End Site; every other joint is named.
      int node = file.find(name);
      if (node < 0 && name.size() > 3 && name.substr(name.size() - 3) == "Tip") {
        const std::string digit = name.substr(0, name.size() - 3);
        for (const char* parent : {"DIP", "IP"}) {
          if (node < 0) node = file.find(digit + parent + "/End Site");
        }
      }
      ASSERT_GE(node, 0) << name;
      const glm::dvec3 expected(value[0].get<double>(), value[1].get<double>(),
                                value[2].get<double>());
      const glm::dvec3 read = positions[static_cast<std::size_t>(node)] / 100.0;
      EXPECT_LT(glm::length(read - expected), 0.001) << name << " at frame " << f;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 65u * file.frameCount);
}

TEST(BvhExportCommand, ASignOfTheLexiconWithMixamoNames) {
  Scratch s;
  const fs::path out = s.directory() / "learn.bvh";
  const auto exported = s.run(
      {"export", "--sign", "LEARN", "--out", out.string(), "--bone-names", "mixamo", "--json"});
  ASSERT_EQ(exported.exitCode, 0) << exported.err;
  const Json report = Json::parse(exported.out);
  EXPECT_EQ(report["options"]["boneNames"], "mixamo");
  std::string error;
  const BvhFile file = readBvh(readText(out), error);
  ASSERT_EQ(error, "");
  EXPECT_EQ(file.frameCount, report["frames"].get<std::size_t>());
  EXPECT_GT(file.frameCount, 10u);
  EXPECT_NEAR(file.frameTime, 1.0 / 30.0, 1e-9) << "30 fps unless --fps says otherwise";
  EXPECT_NEAR(report["duration"].get<double>(), static_cast<double>(file.frameCount) / 30.0, 1e-6);
  EXPECT_EQ(file.nodes.front().name, "mixamorig:Hips");
  for (const char* name : {"mixamorig:RightHand", "mixamorig:LeftHandIndex3",
                           "mixamorig:RightHandThumb1", "mixamorig:Neck", "mixamorig:LeftUpLeg"})
    EXPECT_GE(file.find(name), 0) << name;
  // The sign moves its right hand.
  const int hand = file.find("mixamorig:RightHand");
  ASSERT_GE(hand, 0);
  double moved = 0.0;
  const glm::dvec3 first = bvhPositions(file, 0)[static_cast<std::size_t>(hand)];
  for (std::size_t f = 1; f < file.frameCount; ++f) {
    moved =
        std::max(moved, glm::length(bvhPositions(file, f)[static_cast<std::size_t>(hand)] - first));
  }
  EXPECT_GT(moved, 2.0) << "centimetres";
}

TEST(BvhExportCommand, ABoneNameItDoesNotKnowIsRefusedAndNothingIsWritten) {
  Scratch s;
  const fs::path out = s.directory() / "refused.bvh";
  const auto refused =
      s.run({"export", "--sign", "LEARN", "--out", out.string(), "--bone-names", "vicon"});
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("boneNames"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace signwright::test
