// signwright calibrate --device ID [--user NAME] [--hold SECONDS] [--out FILE] [--no-save] [--json]
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <thread>

#include "command.hpp"
#include "device_session.hpp"
#include "lexicon_access.hpp"
#include "posture_input.hpp"
#include "signwright/app/capture.hpp"
#include "signwright/devices/calibration.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/lexicon/calibration_store.hpp"

namespace signwright::cli {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

// The share of each pose's hold that is recorded: its end, once the hand has settled.
constexpr double kRecordedShare = 0.45;

int runCalibrate(CommandContext& ctx) {
  Arguments args(ctx.args, {"--json", "--no-save", "--with-relaxed"},
                 {"--device", "--driver", "--user", "--hold", "--out", "--option"});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  if (!args.positionals().empty()) return ctx.fail(kExitBadInput, "takes no positional arguments");
  int exitCode = kExitOk;
  const auto hold = positiveOption(ctx, args, "--hold", 3.0, exitCode);
  if (!hold) return exitCode;
  auto command = startDeviceCommand(ctx, args, exitCode);
  if (!command) return exitCode;
  const std::string& user = command->user;
  app::ChosenDevice& chosen = command->chosen;
  const std::string& id = chosen.entry.device.id;
  std::optional<lexicon::Lexicon> lexicon;
  if (!args.flag("--no-save")) {
    lexicon = openCommandLexicon(ctx, false, exitCode);
    if (!lexicon) return exitCode;
  }

  // A simulated wearer follows the same routine as the prompts, unless told otherwise.
  Json options = chosen.options;
  if (chosen.entry.simulated()) {
    Json& simulation = options["simulation"];
    if (!simulation.is_object()) simulation = Json::object();
    if (!simulation.contains("motion")) simulation["motion"] = "calibration";
    if (!simulation.contains("hold")) simulation["hold"] = *hold;
  }
  plugin::InputDevice& device = *chosen.driver;
  if (Status opened = device.open(id, options); !opened)
    return ctx.fail(kExitFailed, "cannot open " + id + ": " + opened.error().message);
  // The description belongs to the open device: keep its name for the report after close().
  const std::string deviceName = device.device().name;
  std::vector<plugin::CalibrationPose> poses = device.calibrationPoses();
  const auto& bundled = devices::bundledCalibrationPoses();
  // The optional relaxed pose is recorded with --with-relaxed (and always for a simulated wearer,
  // whose routine includes it).
  std::vector<plugin::CalibrationPose> used;
  for (const plugin::CalibrationPose& pose : poses) {
    bool optional = false;
    for (std::size_t i = 0; i < bundled.poses.size(); ++i)
      optional = optional || (bundled.poses[i].id == pose.id && bundled.optional[i]);
    if (!optional || args.flag("--with-relaxed") || chosen.entry.simulated()) used.push_back(pose);
  }
  if (used.empty()) {
    (void)device.close();
    return ctx.fail(kExitFailed, id + ": the driver offers no calibration poses");
  }

  std::vector<plugin::DeviceSample> batch(64);
  auto drain = [&]() -> Status {
    for (;;) {
      auto read = device.read(batch, 0);
      if (!read) return read.error();
      if (*read == 0) return {};
    }
  };
  if (Status first = drain(); !first) return ctx.fail(kExitFailed, first.error().message);
  const auto start = Clock::now();
  const auto window = std::chrono::duration<double>(*hold);
  std::vector<plugin::CalibrationRecording> recordings;
  for (std::size_t p = 0; p < used.size(); ++p) {
    ctx.err << "[" << p + 1 << "/" << used.size() << "] " << used[p].instruction << " ("
            << formatFloat(static_cast<float>(*hold)) << " s)" << std::endl;
    const auto windowStart =
        start + std::chrono::duration_cast<Clock::duration>(window * static_cast<double>(p));
    const auto recordFrom =
        windowStart + std::chrono::duration_cast<Clock::duration>(window * (1.0 - kRecordedShare));
    const auto recordTo = windowStart + std::chrono::duration_cast<Clock::duration>(window);
    plugin::CalibrationRecording recording{used[p].id, {}};
    while (Clock::now() < recordTo) {
      auto read = device.read(batch, 10);
      if (!read) {
        (void)device.close();
        return ctx.fail(kExitFailed,
                        read.error().message + " (calibration abandoned, nothing was saved)");
      }
      if (Clock::now() < recordFrom) continue;
      recording.samples.insert(recording.samples.end(), batch.begin(),
                               batch.begin() + static_cast<std::ptrdiff_t>(*read));
    }
    if (recording.samples.empty()) {
      (void)device.close();
      return ctx.fail(kExitFailed, id + ": no samples arrived while you held '" + used[p].id + "'");
    }
    recordings.push_back(std::move(recording));
  }
  auto calibration = device.calibrate(recordings);
  (void)device.close();
  if (!calibration) {
    reportProblems(ctx, id, calibration.error().message);
    return kExitFailed;
  }
  auto made = app::userCalibration(*calibration, user, chosen.calibrationKey());
  if (!made) {
    reportProblems(ctx, id, made.error().message);
    return kExitFailed;
  }
  const Json& profile = made->document;
  const devices::CalibrationProfile& parsed = made->profile;
  if (lexicon) {
    if (Status saved =
            lexicon::saveCalibration(*lexicon, {user, chosen.calibrationKey(), profile, ""});
        !saved) {
      return ctx.fail(kExitFailed, saved.error().message);
    }
  }
  if (const auto out = args.option("--out")) {
    if (Status written = writeFileAtomically(*out, profile.dump(2) + '\n'); !written) {
      const std::string recovered = saveRecoveryFile("calibration", profile.dump(2) + '\n');
      return ctx.fail(
          kExitFailed,
          written.error().message +
              (recovered.empty() ? std::string() : "; the calibration is saved in " + recovered));
    }
  }
  for (const std::string& note : parsed.notes) ctx.err << "signwright: calibrate: " << note << '\n';
  if (args.flag("--json")) {
    Json summary = {{"format", "signwright.calibrate/1"},
                    {"device", id},
                    {"user", user},
                    {"key", chosen.calibrationKey()},
                    {"saved", lexicon.has_value()},
                    {"channels", parsed.channels.size()},
                    {"notes", parsed.notes}};
    if (!args.option("--out")) summary["calibration"] = profile;
    ctx.out << summary.dump(2) << '\n';
  } else {
    ctx.out << "calibrated " << parsed.channels.size() << " channels of "
            << (deviceName.empty() ? id : deviceName) << " for " << user;
    if (lexicon) ctx.out << "; stored in " << lexicon->path().string();
    ctx.out << '\n';
  }
  return kExitOk;
}

const CommandRegistration kCalibrate{Command{
    "calibrate", "calibrate a data glove for a user (range capture) and store it in the lexicon",
    "usage: signwright calibrate --device ID [--driver NAME] [--user NAME] [--hold SECONDS] "
    "[--with-relaxed]\n"
    "                            [--out FILE] [--no-save] [--option KEY=VALUE]... [--json]\n"
    "\n"
    "Asks you to hold each calibration pose in turn (flat hand, spread, fist; with --with-relaxed "
    "also a\n"
    "relaxed hand, which helps bend sensors that are not linear) for --hold seconds (default 3), "
    "records\n"
    "the last part of each hold, and fits a map per sensor: linear from two poses, "
    "piecewise-linear from\n"
    "more, abduction sensors corrected for the flexion of the fingers beside them. The calibration "
    "is\n"
    "stored in the lexicon (--db, or the user lexicon) for --user (default: $USER) and this glove, "
    "where\n"
    "`signwright capture` finds it; --out FILE also writes it (signwright.calibration/1).\n"
    "A simulated glove's wearer follows the prompts by itself.\n",
    runCalibrate}};

}  // namespace
}  // namespace signwright::cli
