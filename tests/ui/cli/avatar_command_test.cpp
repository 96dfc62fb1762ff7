// `signwright avatars` and `--avatar FILE` as a user runs them, with the real plugins: an avatar
// file the export command writes (the generated signer as VRM 1.0) is listed, poses under the
// canonical names with its palms where the canonical ones are, and exports again; a broken file
// or an unknown name is bad input (exit 2) with the reason, and nothing is written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "folder_names.hpp"
#include "round_trip_documents.hpp"
#include "run_command.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kReach = R"({"format": "signwright.posture/1",
  "rShoulder": {"raiseA": 50, "swingA": 40}, "rForearm": {"bendA": 90, "rotateA": 30},
  "rHand": {"index": {"pipFE": 60}}, "lShoulder": {"swingA": 30}, "lForearm": {"bendA": 70}})";

class AvatarCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new RoundTripScratch();
    avatars_ = scratch_->directory() / "avatars";
    fs::create_directory(avatars_);
    const auto made =
        scratch_->run({"export", scratch_->save("still.posture.json", kReach).string(), "--fps",
                       "2", "--out", (avatars_ / "signer.vrm").string()});
    ASSERT_EQ(made.exitCode, 0) << made.err;
    std::ofstream(avatars_ / "broken.glb") << "glTF, but no more";
  }
  static void TearDownTestSuite() {
    delete scratch_;
    scratch_ = nullptr;
  }
  static RoundTripScratch* scratch_;
  static fs::path avatars_;
};

RoundTripScratch* AvatarCommand::scratch_ = nullptr;
fs::path AvatarCommand::avatars_;

TEST_F(AvatarCommand, ListsThePluginsAndTheFilesOfAFolderSayingWhyOneCannotBeUsed) {
  const auto result = scratch_->run({"avatars", "--json", "--dir", avatars_.string()});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Json doc = Json::parse(result.out);
  EXPECT_EQ(doc["format"], "signwright.avatars/1");
  std::map<std::string, Json> byId;
  for (const Json& avatar : doc["avatars"]) byId[avatar["id"].get<std::string>()] = avatar;
  ASSERT_TRUE(byId.count("org.signwright.avatar.generated"));
  EXPECT_TRUE(byId["org.signwright.avatar.generated"]["file"].is_null());
  EXPECT_GE(byId["org.signwright.avatar.generated"]["characters"].size(), 8u);
  EXPECT_FALSE(byId.count("org.signwright.avatar.gltf")) << "the file plugin without a file";
  ASSERT_TRUE(byId.count("signer"));
  EXPECT_EQ(byId["signer"]["plugin"], "org.signwright.avatar.gltf");
  ASSERT_EQ(byId["signer"]["characters"].size(), 1u);
  EXPECT_NE(byId["signer"]["characters"][0]["description"].get<std::string>().find(
                "VRM 1.0 humanoid from signer.vrm"),
            std::string::npos);
  ASSERT_TRUE(byId.count("broken"));
  EXPECT_TRUE(byId["broken"]["characters"].empty());
  EXPECT_NE(byId["broken"]["problem"].get<std::string>().find("broken.glb: "), std::string::npos)
      << byId["broken"];

  const auto text = scratch_->run({"avatars", "--dir", avatars_.string()});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("broken  (file "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  cannot be used: "), std::string::npos) << text.out;
}

TEST_F(AvatarCommand, PostureFkPrintsTheAvatarsJointsUnderTheCanonicalNames) {
  const std::string posture = scratch_->save("reach.posture.json", kReach).string();
  const auto canonical = scratch_->run({"posture", "fk", posture, "--json"});
  const auto avatar = scratch_->run(
      {"posture", "fk", posture, "--json", "--avatar", (avatars_ / "signer.vrm").string()});
  ASSERT_EQ(canonical.exitCode, 0) << canonical.err;
  ASSERT_EQ(avatar.exitCode, 0) << avatar.err;
  const Json c = Json::parse(canonical.out);
  const Json a = Json::parse(avatar.out);
  EXPECT_EQ(a["avatar"]["plugin"], "org.signwright.avatar.gltf");
  EXPECT_EQ(a["avatar"]["lacks"], "");
  // The VRM file has the canonical proportions, so its palms are the canonical palms.
  for (const char* joint :
       {"rPalmCenter", "lPalmCenter", "rIndexDIP", "rIndexTip", "lElbow", "head"}) {
    ASSERT_TRUE(a["joints"].contains(joint)) << joint;
    double distance = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double d = a["joints"][joint][k].get<double>() - c["joints"][joint][k].get<double>();
      distance += d * d;
    }
    EXPECT_LT(std::sqrt(distance), 0.01) << joint;
  }
  // VRM has no finger tip bones: the tips are the distal bones' only children.
  EXPECT_TRUE(a["joints"].contains("rIndexTip"));

  const auto text =
      scratch_->run({"posture", "fk", posture, "--avatar", (avatars_ / "signer.vrm").string()});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("rPalmCenter"), std::string::npos) << text.out;
}

TEST_F(AvatarCommand, ABrokenFileOrAnUnknownNameIsBadInputWithTheReason) {
  const std::string broken = (avatars_ / "broken.glb").string();
  const std::string posture = scratch_->save("p.posture.json", kReach).string();
  const fs::path out = scratch_->directory() / "out";
  fs::create_directory(out);
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"posture", "fk", posture, "--avatar", broken}, "broken.glb: "},
      {{"posture", "fk", posture, "--avatar", "nobody"}, "'nobody' is neither a loaded body model"},
      {{"posture", "fk", posture, "--avatar", "absent.vrm"}, "absent.vrm: no such avatar file"},
      {{"render", posture, "--avatar", broken, "--out", (out / "x.png").string()}, "broken.glb: "},
      {{"export", posture, "--avatar", broken, "--out", (out / "x.glb").string()},
       "--avatar: " + broken + ": "},
  };
  for (const Case& c : cases) {
    const auto result = scratch_->run(c.args);
    EXPECT_EQ(result.exitCode, 2) << c.args[0] << " " << c.args.back() << ": " << result.err;
    EXPECT_NE(result.err.find("signwright: "), std::string::npos) << result.err;
    EXPECT_NE(result.err.find(c.says), std::string::npos) << result.err;
  }
  EXPECT_TRUE(namesIn(out).empty());
}

TEST_F(AvatarCommand, AnAvatarFileExportsAgainAndLoadsBack) {
  const fs::path again = scratch_->directory() / "again.glb";
  const std::string posture = scratch_->save("q.posture.json", kReach).string();
  const auto result = scratch_->run({"export", posture, "--fps", "2", "--avatar",
                                     (avatars_ / "signer.vrm").string(), "--out", again.string()});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto fk = scratch_->run({"posture", "fk", posture, "--json", "--avatar", again.string()});
  ASSERT_EQ(fk.exitCode, 0) << fk.err;
  EXPECT_TRUE(Json::parse(fk.out)["joints"].contains("rPalmCenter"));
}

}  // namespace
}  // namespace signwright::test
