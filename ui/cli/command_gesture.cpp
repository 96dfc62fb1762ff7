// signwright gesture frames | sample | promote
#include <cmath>
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "lexicon_access.hpp"
#include "posture_input.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/gesture.hpp"
#include "signwright/kernel/gesture_sampler.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace signwright::cli {
namespace {

using Json = nlohmann::ordered_json;

// The gesture document at `path` ("-": stdin); the names its keyframes use come from the
// command's lexicon (lexicon_access.hpp), which is opened only when there are names.
std::optional<Gesture> loadGesture(const CommandContext& ctx, const std::string& path,
                                   int& exitCode) {
  const auto text = readInput(ctx, path);
  if (!text) {
    exitCode = kExitFailed;
    return std::nullopt;
  }
  auto names = commandResolver(ctx);
  GestureJsonOptions options;
  options.resolver = &names;
  auto gesture = parseGesture(*text, options);
  if (!gesture) {
    reportProblems(ctx, path == "-" ? "stdin" : path, gesture.error().message);
    exitCode = resolutionFailure(ctx, names, kExitBadInput);
    return std::nullopt;
  }
  return std::move(gesture).value();
}

std::optional<double> number(const CommandContext& ctx, const Arguments& args, const char* name,
                             double fallback, bool required, int& exitCode) {
  const auto text = args.option(name);
  if (!text) {
    if (required) {
      ctx.fail(kExitBadInput, std::string(name) + " is required");
      exitCode = kExitBadInput;
      return std::nullopt;
    }
    return fallback;
  }
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  if (end == text->c_str() || *end != '\0' || !std::isfinite(value)) {
    ctx.fail(kExitBadInput, std::string(name) + ": '" + *text + "' is not a number");
    exitCode = kExitBadInput;
    return std::nullopt;
  }
  return value;
}

int runFrames(CommandContext& ctx) {
  Arguments args(ctx.args, {"--json"}, {"--fps"});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  if (args.positionals().size() != 1)
    return ctx.fail(kExitBadInput, "takes one gesture file (or -)");
  int exitCode = kExitOk;
  const auto fps = number(ctx, args, "--fps", kDefaultFrameRate, false, exitCode);
  if (!fps) return exitCode;
  if (!(*fps > 0.0)) return ctx.fail(kExitBadInput, "--fps must be > 0");
  auto gesture = loadGesture(ctx, args.positionals()[0], exitCode);
  if (!gesture) return exitCode;
  const auto frames = playbackFrames(*gesture, *fps);
  std::size_t inBetweens = 0;
  for (const Frame& frame : frames) inBetweens += frame.isInBetween();
  if (args.flag("--json")) {
    Json list = Json::array();
    for (const Frame& frame : frames) {
      Json entry = {{"index", frame.index}, {"time", frame.time}};
      if (frame.isInBetween())
        entry["inBetween"] = true;
      else
        entry["keyframe"] = frame.keyframe;
      list.push_back(std::move(entry));
    }
    ctx.out << Json{{"fps", *fps},
                    {"frames", frames.size()},
                    {"keyframes", gesture->keyframes.size()},
                    {"inBetweens", inBetweens},
                    {"list", list}}
                   .dump(2)
            << '\n';
    return kExitOk;
  }
  ctx.out << frames.size() << " frames at " << formatFloat(static_cast<float>(*fps))
          << " fps: " << gesture->keyframes.size() << " keyframes, " << inBetweens
          << " in-betweens\n";
  for (const Frame& frame : frames) {
    char line[96];
    if (frame.isInBetween()) {
      std::snprintf(line, sizeof line, "%5zu  %8.4f s  in-between\n", frame.index, frame.time);
    } else {
      std::snprintf(line, sizeof line, "%5zu  %8.4f s  keyframe %d\n", frame.index, frame.time,
                    frame.keyframe);
    }
    ctx.out << line;
  }
  return kExitOk;
}

// The gesture FILE|- of `args` sampled at --time (required): what `sample` prints and `promote`
// edits. Reports and sets exitCode on failure.
struct SampledGesture {
  Gesture gesture;
  double time = 0.0;
  Posture posture;
};
std::optional<SampledGesture> sampleArgument(const CommandContext& ctx, const Arguments& args,
                                             int& exitCode) {
  if (!args.ok()) {
    exitCode = ctx.fail(kExitBadInput, args.error());
    return std::nullopt;
  }
  if (args.positionals().size() != 1) {
    exitCode = ctx.fail(kExitBadInput, "takes one gesture file (or -)");
    return std::nullopt;
  }
  const auto time = number(ctx, args, "--time", 0.0, true, exitCode);
  if (!time) return std::nullopt;
  auto gesture = loadGesture(ctx, args.positionals()[0], exitCode);
  if (!gesture) return std::nullopt;
  auto track = GestureTrack::build(*gesture);
  if (!track) {
    exitCode = ctx.fail(kExitBadInput, track.error().message);
    return std::nullopt;
  }
  Posture posture = sampleGesture(*track, *time);
  return SampledGesture{std::move(gesture).value(), *time, std::move(posture)};
}

int runSample(CommandContext& ctx) {
  int exitCode = kExitOk;
  auto sampled = sampleArgument(ctx, Arguments(ctx.args, {}, {"--time"}), exitCode);
  if (!sampled) return exitCode;
  fillComputedFields(sampled->posture);
  ctx.out << postureToJson(sampled->posture).dump(2) << '\n';
  return kExitOk;
}

int runPromote(CommandContext& ctx) {
  const Arguments args(ctx.args, {}, {"--time", "--set"});
  int exitCode = kExitOk;
  auto sampled = sampleArgument(ctx, args, exitCode);
  if (!sampled) return exitCode;
  Posture& posture = sampled->posture;
  // --set PATH=VALUE edits the in-between before it becomes a keyframe.
  for (const std::string& assignment : args.all("--set")) {
    const auto equals = assignment.find('=');
    const auto dof =
        equals == std::string::npos ? std::nullopt : parseDofPath(assignment.substr(0, equals));
    if (!dof)
      return ctx.fail(kExitBadInput,
                      "--set " + assignment + ": expected DOF-PATH=DEGREES (rHand.index.pipFE=40)");
    char* end = nullptr;
    const std::string value = assignment.substr(equals + 1);
    const float v = std::strtof(value.c_str(), &end);
    const DofInfo& info = dofInfo(*dof);
    if (end == value.c_str() || *end != '\0' || v < info.min || v > info.max) {
      return ctx.fail(kExitBadInput, "--set " + assignment + ": value must be a number in [" +
                                         formatFloat(info.min) + ", " + formatFloat(info.max) +
                                         "]");
    }
    posture[*dof] = v;
  }
  auto undo = promoteInBetween(sampled->gesture, sampled->time, posture);
  if (!undo) return ctx.fail(kExitBadInput, undo.error().message);
  ctx.out << gestureToJson(sampled->gesture).dump(2) << '\n';
  return kExitOk;
}

const CommandRegistration group{
    {"gesture", "play and edit gesture documents (signwright.gesture/1)",
     "usage: signwright gesture SUBCOMMAND ...\n\n"
     "A gesture is an ordered list of timed postures. See docs/gestures.md. Names its keyframes\n"
     "use (\"use\": {\"posture\": ...}) are looked up in the lexicon: --db PATH, or the user\n"
     "lexicon.\n",
     nullptr}};
const CommandRegistration frames{{"gesture frames",
                                  "list the playback frames: keyframes and in-betweens",
                                  "usage: signwright gesture frames FILE|- [--fps N] [--json]\n\n"
                                  "Frame i covers [i/fps, (i+1)/fps); it shows the keyframe inside "
                                  "it or the in-between sampled at\n"
                                  "i/fps. Default 24 fps. Keyframe times lie in [0, 3600] s.\n",
                                  runFrames}};
const CommandRegistration sample{{"gesture sample", "the posture of a gesture at a time",
                                  "usage: signwright gesture sample FILE|- --time SECONDS\n\n"
                                  "Prints the sampled posture document with its computed fields.\n",
                                  runSample}};
const CommandRegistration promote{
    {"gesture promote", "make the in-between at a time a keyframe",
     "usage: signwright gesture promote FILE|- --time SECONDS [--set DOF=VALUE ...]\n\n"
     "Samples the gesture at the time, applies the --set edits, inserts the result as a keyframe "
     "and\n"
     "prints the new gesture document.\n",
     runPromote}};

}  // namespace
}  // namespace signwright::cli
