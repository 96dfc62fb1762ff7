// `signwright devices`, `capture` and `calibrate` through the real executable and plugins, on
// simulated gloves.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "signwright/kernel/gesture.hpp"
#include "signwright/lexicon/calibration_store.hpp"
#include "signwright/lexicon/lexicon.hpp"

namespace signwright {
namespace {

using nlohmann::ordered_json;
using test::runSignwright;
namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "signwright-capture-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DevicesCommand, ListsTheSimulatedGloves) {
  const auto result = runSignwright({"devices", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto document = ordered_json::parse(result.out);
  EXPECT_EQ(document["format"], "signwright.devices/1");
  std::map<std::string, std::string> drivers;
  for (const auto& device : document["devices"])
    drivers[device["id"].get<std::string>()] = device["driver"].get<std::string>();
  EXPECT_EQ(drivers["sim:opengloves"], "org.signwright.device.opengloves");
  EXPECT_EQ(drivers["sim:5dt"], "org.signwright.device.5dt");
  EXPECT_EQ(drivers["sim:5dt-5"], "org.signwright.device.5dt");
  EXPECT_EQ(drivers["sim:cyberglove"], "org.signwright.device.cyberglove");
  EXPECT_EQ(drivers["sim:hid-glove"], "org.signwright.device.hid-glove");
  const auto text = runSignwright({"devices", "--driver", "5dt"});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("sim:5dt-left"), std::string::npos);
  EXPECT_EQ(text.out.find("sim:opengloves"), std::string::npos);
  EXPECT_NE(text.out.find("signwright capture --device sim:5dt"), std::string::npos);
}

TEST(CaptureCommand, WritesTheGestureOfAClosingHand) {
  TempDir dir;
  const auto out = dir / "closing.json";
  const auto result =
      runSignwright({"capture", "--device", "sim:5dt-5", "--seconds", "1.2", "--out", out.string(),
                     "--option", "simulation.motion=close", "--option", "simulation.rate=200"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("frames, 0 lost, 0 disconnections; a gesture of"), std::string::npos)
      << result.err;
  auto gesture = parseGesture(readFile(out));
  ASSERT_TRUE(gesture.ok()) << gesture.error().message;
  EXPECT_EQ(gesture->interpolation, Interpolation::Linear);
  ASSERT_GE(gesture->keyframes.size(), 3u);
  EXPECT_LT(gesture->keyframes.front().posture.finger(Side::Right, Digit::Index, FingerDof::PipFE),
            5.0f);
  EXPECT_GT(gesture->keyframes.back().posture.finger(Side::Right, Digit::Index, FingerDof::PipFE),
            85.0f);
  EXPECT_GT(gesture->endTime(), 1.0);
}

TEST(CaptureCommand, KeepsWhatItRecordedWhenTheGloveIsUnplugged) {
  const auto result =
      runSignwright({"capture", "--device", "sim:5dt", "--seconds", "1.5", "--json", "--option",
                     "simulation.unplugAfter=0.4", "--option", "simulation.replugAfter=0.4"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("sim:5dt: simulated 5DT glove sim:5dt: disconnected; the "),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("frames recorded so far are kept; waiting for the device to come back"),
            std::string::npos);
  EXPECT_NE(result.err.find("sim:5dt: reconnected; recording again"), std::string::npos);
  const auto summary = ordered_json::parse(result.out);
  EXPECT_EQ(summary["disconnections"], 1);
  EXPECT_EQ(summary["endedDisconnected"], false);
  // 75 samples/s for the 1.1 s the glove was there (1.5 s less the 0.4 s gap); the reconnect takes
  // a little of that.
  EXPECT_GT(summary["frames"].get<int>(), 50);
  EXPECT_LE(summary["frames"].get<int>(), 113);
  EXPECT_EQ(summary["document"]["format"], "signwright.gesture/1");
}

TEST(CaptureCommand, SaysWhenTheGloveIsGoneAtTheEnd) {
  const auto result = runSignwright({"capture", "--device", "sim:opengloves", "--seconds", "1",
                                     "--as", "posture", "--option", "simulation.unplugAfter=0.4",
                                     "--option", "simulation.replugAfter=5"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("was gone when the capture ended; everything recorded before is kept"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(ordered_json::parse(result.out)["format"], "signwright.posture/1");
}

TEST(CalibrateCommand, StoresTheCalibrationThatCaptureUses) {
  TempDir dir;
  const auto db = dir / "lexicon.sqlite";
  ASSERT_TRUE(lexicon::Lexicon::create(db).ok());
  const auto calibrated =
      runSignwright({"--db", db.string(), "calibrate", "--device", "sim:5dt", "--user", "ana",
                     "--hold", "0.6", "--option", "simulation.seed=4", "--json"});
  ASSERT_EQ(calibrated.exitCode, 0) << calibrated.err;
  EXPECT_NE(calibrated.err.find("[3/4] Make a fist"), std::string::npos) << calibrated.err;
  const auto summary = ordered_json::parse(calibrated.out);
  EXPECT_EQ(summary["key"], "org.signwright.device.5dt:sim:5dt");
  EXPECT_EQ(summary["saved"], true);
  {
    auto lexicon = lexicon::Lexicon::open(db);
    ASSERT_TRUE(lexicon.ok());
    auto stored = lexicon::loadCalibration(*lexicon, "ana", "org.signwright.device.5dt:sim:5dt");
    ASSERT_TRUE(stored.ok() && stored->has_value());
    EXPECT_EQ((**stored).profile["format"], "signwright.calibration/1");
    EXPECT_EQ((**stored).profile["channels"].size(), 14u);
  }
  const auto captured = runSignwright({"--db", db.string(), "capture", "--device", "sim:5dt",
                                       "--user", "ana", "--seconds", "0.6", "--as", "handshape",
                                       "--save-as", "captured-fist", "--json", "--option",
                                       "simulation.motion=fist", "--option", "simulation.seed=4"});
  ASSERT_EQ(captured.exitCode, 0) << captured.err;
  const auto capture = ordered_json::parse(captured.out);
  EXPECT_NE(capture["calibration"].get<std::string>().find("the calibration of ana"),
            std::string::npos);
  EXPECT_EQ(capture["savedAs"], "captured-fist");
  auto lexicon = lexicon::Lexicon::open(db);
  ASSERT_TRUE(lexicon.ok());
  auto shape = lexicon->handConfiguration("captured-fist");
  ASSERT_TRUE(shape.ok() && shape->has_value());
  EXPECT_GT((**shape).angles[kThumbDofCount + 3], 85.0f);  // index pipFE of a fist
  EXPECT_NE((**shape).info.source.find("captured with"), std::string::npos);
  // The name is taken now.
  const auto again =
      runSignwright({"--db", db.string(), "capture", "--device", "sim:5dt", "--seconds", "0.2",
                     "--as", "handshape", "--save-as", "captured-fist"});
  EXPECT_EQ(again.exitCode, 1);
  EXPECT_NE(again.err.find("--save-as captured-fist:"), std::string::npos) << again.err;
}

TEST(DeviceCommandsUsage, BadInputIsExitTwoAndMissingDevicesExitOne) {
  auto noDevice = runSignwright({"capture"});
  EXPECT_EQ(noDevice.exitCode, 2);
  EXPECT_NE(noDevice.err.find("signwright: capture: --device ID is required"), std::string::npos)
      << noDevice.err;
  auto badKind = runSignwright({"capture", "--device", "sim:5dt", "--as", "sculpture"});
  EXPECT_EQ(badKind.exitCode, 2);
  auto badSeconds = runSignwright({"capture", "--device", "sim:5dt", "--seconds", "-3"});
  EXPECT_EQ(badSeconds.exitCode, 2);
  auto badOption = runSignwright({"capture", "--device", "sim:5dt", "--option", "nothing"});
  EXPECT_EQ(badOption.exitCode, 2);
  auto missing = runSignwright({"capture", "--device", "sim:theremin"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("no device 'sim:theremin'"), std::string::npos) << missing.err;
  auto badSimulation =
      runSignwright({"capture", "--device", "sim:5dt", "--option", "simulation.motion=juggle"});
  EXPECT_EQ(badSimulation.exitCode, 2) << "a simulated glove's options are read before it opens";
  EXPECT_NE(badSimulation.err.find("'juggle' is not a motion"), std::string::npos)
      << badSimulation.err;
  auto badWatch = runSignwright({"devices", "--watch", "0"});
  EXPECT_EQ(badWatch.exitCode, 2);
  auto noDriver =
      runSignwright({"calibrate", "--device", "sim:5dt", "--driver", "theremin", "--no-save"});
  EXPECT_EQ(noDriver.exitCode, 1);
  EXPECT_NE(noDriver.err.find("no input-device driver 'theremin'"), std::string::npos)
      << noDriver.err;
}

TEST(DevicesCommand, WatchReportsNothingWhenNothingChanges) {
  const auto result = runSignwright({"devices", "--watch", "0.5", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out;
}

}  // namespace
}  // namespace signwright
