// The OpenGloves driver plugin against simulated firmware on a pseudo-terminal: the real plugin,
// the real serial transport, the firmware's bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "device_test_support.hpp"
#include "signwright/devices/channel_meaning.hpp"
#include "signwright/devices/codecs/opengloves.hpp"
#include "signwright/devices/pty_bridge.hpp"
#include "signwright/devices/simulators/simulated_gloves.hpp"

namespace signwright::devices {
namespace {

using namespace std::chrono_literals;
using nlohmann::ordered_json;
constexpr const char* kDriver = "org.signwright.device.opengloves";

struct Firmware {
  std::unique_ptr<PtyBridge> bridge;
  explicit Firmware(ordered_json simulation, std::uint32_t baud = 115200) {
    auto options = parseSimulationOptions(simulation);
    if (!options.ok()) throw std::runtime_error(options.error().message);
    auto started = PtyBridge::start(std::make_unique<OpenGlovesModel>(std::move(options).value()),
                                    {.deviceBaud = baud});
    if (!started.ok()) throw std::runtime_error(started.error().message);
    bridge = std::move(started).value();
  }
  template <typename Read>
  auto model(Read read) {
    return bridge->withModel(
        [&](DeviceModel& m) { return read(static_cast<OpenGlovesModel&>(m)); });
  }
};

TEST(OpenGlovesOnPty, StreamsNumberedTimestampedSamples) {
  Firmware firmware({{"motion", "fist"}, {"rate", 200}});
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(driver->open(firmware.bridge->devicePath(), {{"baud", 115200}}).ok());
  EXPECT_EQ(driver->device().channels.size(), kOpenGlovesChannelCount);
  EXPECT_NE(driver->device().name.find("LucidGloves firmware 42"), std::string::npos)
      << driver->device().name;
  const std::int64_t before = steadyNow();
  const auto samples = test::readSamples(*driver, 40, 3s);
  ASSERT_EQ(samples.size(), 40u);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_GT(samples[i].sequence, samples[i - 1].sequence);
    EXPECT_GE(samples[i].timestamp, samples[i - 1].timestamp);
  }
  EXPECT_GE(samples.front().timestamp, before - 1'000'000'000);
  EXPECT_LE(samples.back().timestamp, steadyNow());
  EXPECT_EQ(test::missing(samples), 0u);
  // A fist: every curl near the top of the range, splay near the middle, joints not sent.
  const auto& last = samples.back();
  for (std::size_t f = 1; f < 5; ++f) EXPECT_GT(last.values[f], 0.95f);
  EXPECT_NEAR(last.values[kOpenGlovesSplayChannel + 2], 0.5f, 0.05f);
  EXPECT_TRUE(std::isnan(last.values[kOpenGlovesJointChannel + 5]));
  EXPECT_FLOAT_EQ(last.values[kOpenGlovesJoystickChannel], 2047.0f / 4095.0f);
  ASSERT_TRUE(driver->close().ok());
}

TEST(OpenGlovesLockStep, TheHostAnswersEveryPacket) {
  Firmware firmware({{"motion", "flat"}, {"rate", 100}, {"lockStep", true}});
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(driver->open(firmware.bridge->devicePath()).ok());
  const auto samples = test::readFor(*driver, 600ms);
  EXPECT_GT(samples.size(), 40u);  // 100 Hz, answered at once
  ASSERT_TRUE(driver->close().ok());
  std::this_thread::sleep_for(20ms);
  const auto [packets, answers, stalls] = firmware.model([](OpenGlovesModel& m) {
    return std::tuple{m.packetsSent(), m.answers(), m.stalls()};
  });
  EXPECT_EQ(stalls, 0u);
  EXPECT_GE(answers + 2, packets + 1);  // one line per packet, and the info packet
}

TEST(OpenGlovesLockStep, WithoutAnswersTheFirmwareStalls) {
  Firmware firmware({{"motion", "flat"}, {"rate", 100}, {"lockStep", true}});
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(
      driver->open(firmware.bridge->devicePath(), {{"lockStep", false}, {"infoWait", 0}}).ok());
  const auto samples = test::readFor(*driver, 1500ms);
  EXPECT_LE(samples.size(), 3u);  // the firmware waits a second for each answer
  EXPECT_GE(firmware.model([](OpenGlovesModel& m) { return m.stalls(); }), 1u);
}

TEST(OpenGlovesForceFeedback, IsSentInTheLockStepAnswer) {
  Firmware firmware({{"motion", "flat"}, {"rate", 100}});
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(
      driver->open(firmware.bridge->devicePath(), {{"forceFeedback", {0.0, 0.25, 0.5, 0.75, 1.0}}})
          .ok());
  (void)test::readSamples(*driver, 5, 2s);
  std::this_thread::sleep_for(20ms);
  const auto [commands, force] = firmware.model([](OpenGlovesModel& m) {
    return std::pair{m.forceFeedbackCommands(), m.forceFeedback()};
  });
  EXPECT_EQ(commands, 1u);
  EXPECT_FLOAT_EQ(force[1], 0.25f);
  EXPECT_FLOAT_EQ(force[4], 1.0f);
  ASSERT_TRUE(driver->close().ok());
  auto bad = driver->open(firmware.bridge->devicePath(), {{"forceFeedback", {1, 2}}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("forceFeedback: five numbers in [0, 1]"), std::string::npos)
      << bad.error().message;
}

TEST(OpenGlovesBaudRate, AWrongRateGivesNoPackets) {
  Firmware firmware({{"motion", "flat"}, {"rate", 100}}, 115200);
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(driver->open(firmware.bridge->devicePath(), {{"baud", 9600}, {"infoWait", 0}}).ok());
  const auto samples = test::readFor(*driver, 500ms);
  EXPECT_TRUE(samples.empty());
  EXPECT_GT(firmware.bridge->counters().garbledBytes, 0u);
  EXPECT_EQ(firmware.model([](OpenGlovesModel& m) { return m.answers(); }),
            0u);  // nothing readable came back either
}

TEST(OpenGlovesMaximumAnalogValue, BothMaximaReadAsFractions) {
  for (int max : {1023, 4095}) {
    Firmware firmware({{"motion", "fist"}, {"rate", 200}, {"maxAnalog", max}});
    auto driver = test::makeDriver(kDriver);
    ASSERT_TRUE(driver->open(firmware.bridge->devicePath(), {{"maxAnalog", max}}).ok());
    const auto samples = test::readSamples(*driver, 10, 2s);
    ASSERT_EQ(samples.size(), 10u) << max;
    EXPECT_NEAR(samples.back().values[2], 1.0f, 0.01f) << max;
    EXPECT_EQ(test::missing(samples), 0u);
  }
}

TEST(OpenGlovesMaximumAnalogValue, TooSmallAConfiguredMaximumDropsThePackets) {
  Firmware firmware({{"motion", "fist"}, {"rate", 200}, {"maxAnalog", 4095}});
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(driver->open(firmware.bridge->devicePath(), {{"maxAnalog", 1023}}).ok());
  const auto samples = test::readFor(*driver, 400ms);
  EXPECT_TRUE(samples.empty());  // every curl of a fist is above 1023: malformed, skipped
  EXPECT_GT(firmware.model([](OpenGlovesModel& m) { return m.packetsSent(); }), 20u);
}

TEST(OpenGlovesGarbage, IsSkippedAndCountedAsGaps) {
  Firmware firmware({{"motion", "flat"}, {"rate", 200}, {"garbageEvery", 5}});
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(driver->open(firmware.bridge->devicePath()).ok());
  const auto samples = test::readSamples(*driver, 60, 3s);
  ASSERT_EQ(samples.size(), 60u);
  EXPECT_GE(test::missing(samples), 10u);  // one garbage line before every fifth packet
  EXPECT_LE(test::missing(samples), 14u);
}

TEST(OpenGlovesSplitPackets, AreJoined) {
  Firmware firmware({{"motion", "fist"}, {"rate", 200}, {"splitPackets", true}});
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(driver->open(firmware.bridge->devicePath()).ok());
  const auto samples = test::readSamples(*driver, 50, 3s);
  ASSERT_EQ(samples.size(), 50u);
  EXPECT_EQ(test::missing(samples), 0u);
  EXPECT_GT(samples.back().values[1], 0.95f);
}

TEST(OpenGlovesInfoPacket, NamesTheHand) {
  Firmware firmware({{"motion", "flat"}, {"side", "left"}, {"joints", true}});
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(driver->open(firmware.bridge->devicePath(), {{"hand", "right"}}).ok());
  EXPECT_EQ(driver->device().channels.front(), "lHand.thumb.flexion") << driver->device().name;
  const auto samples = test::readSamples(*driver, 5, 2s);
  ASSERT_FALSE(samples.empty());
  // Per-joint firmware: joint 0 comes as the finger's letter, joints 1 and 2 as keys.
  EXPECT_FALSE(std::isnan(samples.back().values[kOpenGlovesJointChannel + 4]));
  EXPECT_FALSE(std::isnan(samples.back().values[kOpenGlovesJointChannel + 5]));
  EXPECT_TRUE(std::isnan(samples.back().values[kOpenGlovesJointChannel + 7]));
}

TEST(OpenGlovesUnplugged, ReadReportsTheDisconnection) {
  Firmware firmware({{"motion", "flat"}, {"rate", 200}});
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(driver->open(firmware.bridge->devicePath()).ok());
  ASSERT_FALSE(test::readSamples(*driver, 5, 2s).empty());
  firmware.bridge->unplug();
  std::string error;
  (void)test::readFor(*driver, 1s, &error);
  EXPECT_NE(error.find("disconnected"), std::string::npos) << error;
  (void)driver->close();
}

TEST(OpenGlovesSimulatedDevice, IsListedAndOpensThroughThePlugin) {
  auto driver = test::makeDriver(kDriver);
  const auto devices = driver->enumerate();
  const auto found = std::find_if(devices.begin(), devices.end(),
                                  [](const auto& d) { return d.id == "sim:opengloves"; });
  ASSERT_NE(found, devices.end());
  EXPECT_EQ(found->transport, "simulated");
  ASSERT_TRUE(
      driver->open("sim:opengloves", {{"simulation", {{"motion", "fist"}, {"rate", 200}}}}).ok());
  EXPECT_NE(driver->device().name.find("/dev/pts/"), std::string::npos);
  const auto samples = test::readSamples(*driver, 20, 2s);
  ASSERT_EQ(samples.size(), 20u);
  EXPECT_GT(samples.back().values[1], 0.95f);
  Posture posture = Posture::neutral();
  ASSERT_TRUE(driver->toPosture(samples.back(), posture).ok());
  EXPECT_GT(posture.finger(Side::Right, Digit::Index, FingerDof::PipFE), 80.0f);
  auto bad = test::makeDriver(kDriver)->open("sim:opengloves", {{"simulation", {{"wobble", 1}}}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("simulation.wobble: unknown option"), std::string::npos)
      << bad.error().message;
}

// The metadata's rules check the open options: the driver keeps no range of its own.
TEST(OpenGlovesSettings, OpenOptionsAreCheckedByTheMetadata) {
  auto driver = test::makeDriver(kDriver);
  const std::pair<ordered_json, std::string> cases[] = {
      {{{"baud", 10}}, "baud: an integer in [50, 4e+06]"},
      {{{"maxAnalog", 1023.5}}, "maxAnalog: an integer in [1, 65535]"},
      {{{"lockStep", "yes"}}, "lockStep: true or false"},
      {{{"hand", "middle"}}, "hand: \"right\" or \"left\""},
  };
  for (const auto& [options, message] : cases) {
    auto opened = driver->open("sim:opengloves", options);
    ASSERT_FALSE(opened.ok()) << options.dump();
    EXPECT_EQ(opened.error().message, message) << options.dump();
  }
}

TEST(OpenGlovesTrace, RecordedSessionReplaysAsFastAsPossible) {
  test::TemporaryDirectory directory;
  const std::string trace = (directory.path() / "glove.trace").string();
  std::vector<plugin::DeviceSample> live;
  {
    auto driver = test::makeDriver(kDriver);
    ASSERT_TRUE(driver
                    ->open("sim:opengloves",
                           {{"record", trace}, {"simulation", {{"motion", "demo"}, {"rate", 100}}}})
                    .ok());
    live = test::readSamples(*driver, 50, 3s);
    ASSERT_TRUE(driver->close().ok());
  }
  ASSERT_EQ(live.size(), 50u);
  auto driver = test::makeDriver(kDriver);
  ASSERT_TRUE(
      driver->open("replay", {{"trace", trace}, {"replay", "fast"}, {"lockStep", false}}).ok());
  const auto start = std::chrono::steady_clock::now();
  const auto replayed = test::readSamples(*driver, 50, 2s);
  EXPECT_LT(std::chrono::steady_clock::now() - start,
            400ms);  // half a second of recording, at once
  ASSERT_GE(replayed.size(), 49u);
  // The same values, and the same spacing in time.
  const std::size_t offset = live.size() - replayed.size();
  for (std::size_t i = 0; i < replayed.size(); ++i) {
    EXPECT_EQ(replayed[i].values[1], live[i + offset].values[1]) << i;
  }
  EXPECT_NEAR(static_cast<double>(replayed.back().timestamp - replayed.front().timestamp),
              static_cast<double>(live.back().timestamp - live[offset].timestamp), 2e6);
}

}  // namespace
}  // namespace signwright::devices
