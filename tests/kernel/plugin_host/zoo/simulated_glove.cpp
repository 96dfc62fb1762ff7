// The zoo's input device: a simulated glove with two flexion sensors (index and middle finger),
// sampled at 1 kHz. Sample k (from 0 after open) carries sequence k, the timestamp of the open plus
// k milliseconds, an index sensor value of 500 + 500 sin(k / 100) and a middle value of k mod 1000.
// Raw values map linearly onto rHand.{index,middle}.pipFE between the calibrated "flat" and "fist"
// values (0 and 1000 until calibrated).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "signwright/kernel/plugin/export.hpp"

namespace {

using nlohmann::ordered_json;
using signwright::Digit;
using signwright::Dof;
using signwright::Error;
using signwright::FingerDof;
using signwright::Posture;
using signwright::Result;
using signwright::Side;
using signwright::Status;
using namespace signwright::plugin;

constexpr const char* kDeviceId = "sim-right";
constexpr std::size_t kChannels = 2;
constexpr std::int64_t kPeriodNanoseconds = 1'000'000;  // 1 kHz
constexpr std::size_t kMaxSamplesPerRead = 16;

const std::array<Dof, kChannels> kDofs{
    signwright::fingerDof(Side::Right, Digit::Index, FingerDof::PipFE),
    signwright::fingerDof(Side::Right, Digit::Middle, FingerDof::PipFE)};

DeviceDescription description() {
  return {kDeviceId, "Zoo simulated glove (right)", "simulated", {"index", "middle"}, 1000.0};
}

class SimulatedGlove final : public InputDevice {
 private:
  std::vector<DeviceDescription> doEnumerate() noexcept override { return {description()}; }

  Result<DeviceDescription> doOpen(std::string_view deviceId,
                                   const ordered_json&) noexcept override {
    if (deviceId != kDeviceId) {
      return Error{"no device '" + std::string(deviceId) + "' (the zoo glove offers '" + kDeviceId +
                   "')"};
    }
    next_ = 0;
    openedAt_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::steady_clock::now().time_since_epoch())
                    .count();
    return description();
  }

  Result<std::size_t> doRead(std::span<DeviceSample> samples, std::uint32_t) noexcept override {
    const std::size_t count = std::min(samples.size(), kMaxSamplesPerRead);
    for (std::size_t i = 0; i < count; ++i, ++next_) {
      DeviceSample& sample = samples[i];
      sample.sequence = next_;
      sample.timestamp = openedAt_ + static_cast<std::int64_t>(next_) * kPeriodNanoseconds;
      sample.channelCount = kChannels;
      sample.values[0] = 500.0f + 500.0f * std::sin(static_cast<float>(next_) / 100.0f);
      sample.values[1] = static_cast<float>(next_ % 1000);
    }
    return count;
  }

  std::vector<CalibrationPose> doCalibrationPoses() const noexcept override {
    Posture fist = Posture::neutral();
    for (Dof dof : kDofs) fist[dof] = signwright::dofInfo(dof).max;
    return {{"flat", "Hold the hand flat, fingers straight", Posture::neutral()},
            {"fist", "Make a fist", fist}};
  }

  Result<ordered_json> doCalibrate(
      std::span<const CalibrationRecording> recordings) noexcept override {
    return guarded("calibrate", [&]() -> Result<ordered_json> {
      std::array<float, kChannels> flat = flat_, fist = fist_;
      for (const CalibrationRecording& recording : recordings) {
        for (std::size_t c = 0; c < kChannels; ++c) {
          float sum = 0.0f;
          for (const DeviceSample& sample : recording.samples) sum += sample.values[c];
          const float mean = sum / static_cast<float>(recording.samples.size());
          (recording.pose == "flat" ? flat : fist)[c] = mean;
        }
      }
      ordered_json calibration = ordered_json::object();
      for (std::size_t c = 0; c < kChannels; ++c) {
        calibration[description().channels[c]] = {{"flat", flat[c]}, {"fist", fist[c]}};
      }
      if (Status applied = doApplyCalibration(calibration); !applied) return applied.error();
      return calibration;
    });
  }

  Status doApplyCalibration(const ordered_json& calibration) noexcept override {
    return guarded("applyCalibration", [&]() -> Status {
      std::array<float, kChannels> flat{}, fist{};
      for (std::size_t c = 0; c < kChannels; ++c) {
        const ordered_json& channel = calibration.at(description().channels[c]);
        flat[c] = channel.at("flat").get<float>();
        fist[c] = channel.at("fist").get<float>();
        if (!(std::fabs(fist[c] - flat[c]) > 1e-3f)) {
          return Error{description().channels[c] + ": flat and fist readings are the same"};
        }
      }
      flat_ = flat;
      fist_ = fist;
      return {};
    });
  }

  Status doToPosture(const DeviceSample& sample, Posture& posture) const noexcept override {
    for (std::size_t c = 0; c < kChannels; ++c) {
      const auto& info = signwright::dofInfo(kDofs[c]);
      const float fraction = (sample.values[c] - flat_[c]) / (fist_[c] - flat_[c]);
      posture[kDofs[c]] = std::clamp(fraction * info.max, info.min, info.max);
    }
    return {};
  }

  Status doClose() noexcept override { return {}; }

  // The glove "arrives" once, at the first poll.
  std::vector<HotplugEvent> doPollHotplug() noexcept override {
    if (announced_) return {};
    announced_ = true;
    return {{HotplugKind::Arrived, description()}};
  }

  std::uint64_t next_ = 0;
  std::int64_t openedAt_ = 0;
  std::array<float, kChannels> flat_{0.0f, 0.0f};
  std::array<float, kChannels> fist_{1000.0f, 1000.0f};
  bool announced_ = false;
};

std::unique_ptr<SimulatedGlove> createSimulatedGlove(const PluginContext&) {
  return std::make_unique<SimulatedGlove>();
}

}  // namespace

SIGNWRIGHT_PLUGIN_INPUT_DEVICE(createSimulatedGlove)
