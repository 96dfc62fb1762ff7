// signwright capture --device ID [--seconds N] [--out FILE] [--save-as NAME] [--as KIND] ...
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "device_session.hpp"
#include "lexicon_access.hpp"
#include "posture_input.hpp"
#include "signwright/devices/capture_pipeline.hpp"
#include "signwright/devices/capture_recording.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/gesture.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/posture_json.hpp"
#include "signwright/lexicon/calibration_store.hpp"
#include "signwright/lexicon/interchange.hpp"
#include "signwright/lexicon/user_lexicon.hpp"

namespace signwright::cli {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

std::optional<std::string> readText(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The stored calibration of this user and glove in the command's lexicon. A glove works
// uncalibrated: when the lexicon cannot be opened the capture says why and goes on.
std::optional<devices::CalibrationProfile> storedCalibration(const CommandContext& ctx,
                                                             const std::string& user,
                                                             const std::string& key,
                                                             std::string& source) {
  int exitCode = kExitOk;
  auto opened = openCommandLexicon(ctx, true, exitCode);
  if (!opened) {
    ctx.err << "signwright: capture: capturing without a stored calibration\n";
    return std::nullopt;
  }
  auto record = lexicon::loadCalibration(*opened, user, key);
  if (!record || !record->has_value()) return std::nullopt;
  auto profile = devices::calibrationFromJson((**record).profile);
  if (!profile) {
    reportProblems(ctx, "stored calibration of " + user + " for " + key, profile.error().message);
    return std::nullopt;
  }
  source = "the calibration of " + user + " from " + (**record).updated;
  return std::move(profile).value();
}

std::string eventLine(const devices::PipelineEvent& event, const std::string& id,
                      std::size_t frames) {
  switch (event.kind) {
    case devices::PipelineEventKind::Disconnected:
      return id + ": " + event.message + "; the " + std::to_string(frames) +
             " frames recorded so far are kept; waiting for the device to come back";
    case devices::PipelineEventKind::Reconnected:
      return id + ": reconnected; recording again";
    case devices::PipelineEventKind::Stopped:
      return id + ": " + event.message;
    case devices::PipelineEventKind::Connected:
      return "";
  }
  return "";
}

int runCapture(CommandContext& ctx) {
  Arguments args(ctx.args, {"--json", "--no-calibration"},
                 {"--device", "--driver", "--seconds", "--out", "--save-as", "--as", "--tolerance",
                  "--rate", "--user", "--option", "--calibration"});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  if (!args.positionals().empty()) return ctx.fail(kExitBadInput, "takes no positional arguments");
  int exitCode = kExitOk;
  const std::string as = args.option("--as").value_or("gesture");
  if (as != "gesture" && as != "posture" && as != "handshape") {
    return ctx.fail(kExitBadInput, "--as: gesture, posture or handshape, not '" + as + "'");
  }
  const auto seconds = positiveOption(ctx, args, "--seconds", 5.0, exitCode);
  if (!seconds) return exitCode;
  const auto tolerance = positiveOption(ctx, args, "--tolerance", 1.0, exitCode);
  if (!tolerance) return exitCode;
  const auto rate = positiveOption(ctx, args, "--rate", 60.0, exitCode);
  if (!rate) return exitCode;
  const auto saveAs = args.option("--save-as");
  if (saveAs && saveAs->empty()) return ctx.fail(kExitBadInput, "--save-as needs a name");
  const std::string user = deviceUser(args);
  // The destination is checked before the recording, not after it.
  if (const auto out = args.option("--out")) {
    if (const std::string problem = outputFileProblem(*out); !problem.empty())
      return ctx.fail(kExitBadInput, "--out " + problem);
  }

  DeviceSession session = openDeviceSession(ctx);
  auto chosen = chooseDevice(ctx, args, session, exitCode);
  if (!chosen) return exitCode;
  const std::string& id = chosen->entry.device.id;

  devices::PipelineOptions options;
  options.deviceId = id;
  options.openOptions = chosen->options;
  std::string calibrationSource = "the default maps (not calibrated)";
  if (const auto file = args.option("--calibration")) {
    const auto text = readText(*file);
    if (!text) return ctx.fail(kExitFailed, *file + ": cannot be read");
    const Json document = Json::parse(*text, nullptr, false);
    auto profile = document.is_discarded()
                       ? Result<devices::CalibrationProfile>(Error{"not valid JSON"})
                       : devices::calibrationFromJson(document);
    if (!profile) {
      reportProblems(ctx, *file, profile.error().message);
      return kExitBadInput;
    }
    options.calibration = std::move(profile).value();
    calibrationSource = *file;
  } else if (!args.flag("--no-calibration")) {
    options.calibration = storedCalibration(ctx, user, chosen->calibrationKey(), calibrationSource);
  }

  devices::DevicePipeline pipeline(*chosen->driver, options);
  if (Status started = pipeline.start(); !started)
    return ctx.fail(kExitFailed, "cannot open " + id + ": " + started.error().message);
  const std::string deviceName = chosen->driver->device().name;
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  if (terminal) ctx.err << "capturing from " << deviceName << " with " << calibrationSource << '\n';

  devices::CaptureRecording recording;
  std::size_t reported = 0;
  auto report = [&] {
    for (; reported < recording.events.size(); ++reported) {
      const std::string line = eventLine(recording.events[reported], id, recording.frames.size());
      if (!line.empty())
        ctx.err << (terminal ? "\n" : "") << "signwright: capture: " << line << std::endl;
    }
  };
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + std::chrono::duration<double>(*seconds);
  while (std::chrono::steady_clock::now() < end && pipeline.running()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    recording.collect(pipeline);
    report();
    if (terminal) {
      char line[96];
      std::snprintf(line, sizeof line, "\r%5.1f / %.1f s  %zu frames  ",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                    *seconds, recording.frames.size());
      ctx.err << line << std::flush;
    }
  }
  pipeline.stop();
  recording.collect(pipeline);
  report();
  if (terminal) ctx.err << '\n';
  const devices::PipelineStats stats = pipeline.stats();
  if (recording.frames.empty()) return ctx.fail(kExitFailed, "no frames were captured from " + id);
  if (recording.endedDisconnected()) {
    ctx.err << "signwright: capture: " << id
            << " was gone when the capture ended; everything recorded before is kept\n";
  }

  const std::string name = saveAs.value_or("capture");
  Json document;
  std::size_t keyframes = 0;
  std::optional<Gesture> gesture;
  std::optional<Posture> posture;
  std::optional<HandConfiguration> shape;
  if (as == "gesture") {
    auto made = devices::captureToGesture(
        recording,
        {.name = name, .toleranceDegrees = static_cast<float>(*tolerance), .sampleRate = *rate});
    if (!made) return ctx.fail(kExitFailed, made.error().message);
    gesture = std::move(made).value();
    keyframes = gesture->keyframes.size();
    document = gestureToJson(*gesture);
  } else if (as == "posture") {
    auto made = devices::capturePosture(recording);
    if (!made) return ctx.fail(kExitFailed, made.error().message);
    posture = std::move(made).value();
    fillComputedFields(*posture);
    document = postureToJson(*posture);
  } else {
    auto made = devices::captureHandConfiguration(recording);
    if (!made) return ctx.fail(kExitFailed, made.error().message);
    shape = *made;
    lexicon::HandConfigurationEntry entry;
    entry.name = name;
    entry.angles = *shape;
    // A lexicon document of one hand configuration, which 'lexicon import' reads.
    document = Json{{"format", lexicon::kLexiconFormat},
                    {"handConfigurations", Json::array({lexicon::handConfigurationToJson(entry)})}};
  }

  // A recording is never lost: what cannot be written where it was asked to go is saved in a
  // recovery file, and the command says where.
  const std::string documentText = document.dump(2) + '\n';
  auto recover = [&](const std::string& why) {
    const std::string recovered = saveRecoveryFile("capture", documentText);
    if (recovered.empty())
      return ctx.fail(kExitFailed, why + "; the recording could not be saved anywhere else");
    return ctx.fail(kExitFailed, why + "; the recording is saved in " + recovered);
  };
  bool writtenOut = false;
  if (const auto out = args.option("--out")) {
    if (Status written = writeFileAtomically(*out, documentText); !written)
      return recover(written.error().message);
    writtenOut = true;
  }
  if (saveAs) {
    auto lexicon = openDeviceLexicon(ctx, false, exitCode);
    if (!lexicon) {
      if (writtenOut) return exitCode;
      return recover("--save-as " + name + ": the lexicon cannot be opened");
    }
    lexicon::EntryInfo info;
    info.source = "captured with " + deviceName + " (" + chosen->entry.driver + ")";
    info.description =
        "Captured by " + user + " on " + isoNow() + " with " + calibrationSource + ".";
    Result<std::int64_t> added = Error{""};
    if (gesture) {
      added = lexicon->add(lexicon::GestureEntry{0, name, document, info});
    } else if (posture) {
      lexicon::PostureEntry entry;
      entry.name = name;
      entry.posture = *posture;
      entry.info = info;
      added = lexicon->add(entry);
    } else {
      lexicon::HandConfigurationEntry entry;
      entry.name = name;
      entry.angles = *shape;
      entry.info = info;
      added = lexicon->add(entry);
    }
    if (!added) {
      const std::string why = "--save-as " + name + ": " + added.error().message;
      if (writtenOut)
        return ctx.fail(kExitFailed, why + "; the recording is in " + *args.option("--out"));
      return recover(why);
    }
  }

  const double duration = recording.durationSeconds();
  if (args.flag("--json")) {
    Json summary = {{"format", "signwright.capture/1"},
                    {"device", id},
                    {"driver", chosen->entry.driver},
                    {"name", deviceName},
                    {"calibration", calibrationSource},
                    {"seconds", duration},
                    {"frames", recording.frames.size()},
                    {"lost", stats.lost},
                    {"dropped", stats.dropped},
                    {"disconnections", recording.disconnections()},
                    {"endedDisconnected", recording.endedDisconnected()},
                    {"as", as}};
    if (gesture) summary["keyframes"] = keyframes;
    if (saveAs) summary["savedAs"] = *saveAs;
    if (const auto out = args.option("--out")) {
      summary["out"] = *out;
    } else {
      summary["document"] = document;
    }
    ctx.out << summary.dump(2) << '\n';
  } else if (!args.option("--out") && !saveAs) {
    ctx.out << document.dump(2) << '\n';
  }
  ctx.err << "signwright: capture: " << formatFloat(static_cast<float>(duration)) << " s from "
          << deviceName << ": " << recording.frames.size() << " frames, " << stats.lost << " lost, "
          << recording.disconnections() << " disconnections";
  if (gesture)
    ctx.err << "; a gesture of " << keyframes << " keyframes within "
            << formatFloat(static_cast<float>(*tolerance)) << " degrees";
  if (saveAs) ctx.err << "; saved as " << as << " '" << *saveAs << "'";
  ctx.err << '\n';
  return kExitOk;
}

const CommandRegistration kCapture{Command{
    "capture", "capture hand postures from a data glove as a gesture, posture or hand shape",
    "usage: signwright capture --device ID [--driver NAME] [--seconds N] [--out FILE] [--save-as "
    "NAME]\n"
    "                          [--as gesture|posture|handshape] [--tolerance DEGREES] [--rate HZ]\n"
    "                          [--user NAME] [--calibration FILE | --no-calibration] [--option "
    "KEY=VALUE]... [--json]\n"
    "\n"
    "Records the glove for N seconds (default 5): every sample is calibrated, filtered (One Euro) "
    "and\n"
    "turned into a natural hand by the constraint solver. The result is a gesture reduced to the\n"
    "fewest keyframes that stay within --tolerance degrees (default 1) of the recording, resampled "
    "at\n"
    "--rate Hz (default 60) first; or with --as posture / handshape, the pose held at the end.\n"
    "It is written to --out FILE, saved in the lexicon with --save-as NAME, or printed; a hand\n"
    "shape is written as a lexicon document ('lexicon import' reads it). --out is checked before\n"
    "recording; a recording that cannot be written or saved goes to a recovery file, whose path\n"
    "is printed, so nothing recorded is lost.\n"
    "\n"
    "The calibration is --calibration FILE, else the one `signwright calibrate` stored for --user\n"
    "(default: $USER) and this glove, else the glove's default maps. If the glove is unplugged "
    "the\n"
    "capture keeps what it recorded, says so, and goes on recording when it comes back.\n"
    "\n"
    "--option KEY=VALUE passes driver options (baud=921600, maxAnalog=1023, hidBackend=libusb,\n"
    "mode=poll); simulated gloves take simulation.KEY, e.g. --option simulation.motion=close.\n"
    "Exit status: 0 captured (even if the glove went away meanwhile), 1 no device or no frames, 2 "
    "usage.\n",
    runCapture}};

}  // namespace
}  // namespace signwright::cli
