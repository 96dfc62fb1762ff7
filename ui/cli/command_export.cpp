// signwright export: postures, gestures, signs, sentences and texts as video, GIF, PNG frames,
// BVH, glTF and pose files, through the exporter plugins (ui/app export.hpp).
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "lexicon_access.hpp"
#include "option_values.hpp"
#include "signwright/app/export.hpp"
#include "signwright/app/session.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/renderer_gl/camera_presets.hpp"
#include "timeline_input.hpp"

namespace signwright::cli {
namespace {

using Json = nlohmann::ordered_json;

// --option NAME=VALUE: VALUE as JSON when it reads as JSON (3, true, "x"), else as a string.
bool addOption(const std::string& text, Json& options, std::string& why) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    why = "--option: '" + text + "' is not NAME=VALUE";
    return false;
  }
  const std::string name = text.substr(0, equals);
  const std::string value = text.substr(equals + 1);
  Json parsed = Json::parse(value, nullptr, false);
  options[name] = parsed.is_discarded() || parsed.is_object() || parsed.is_array()
                      ? Json(value)
                      : std::move(parsed);
  return true;
}

// Ctrl-C (SIGINT) and SIGTERM cancel the export under way, which then removes what it wrote.
std::atomic<app::ExportProgress*> interruptible{nullptr};

extern "C" void cancelOnSignal(int) {
  if (app::ExportProgress* progress = interruptible.load()) progress->cancel();
}

// Cancels `progress` on SIGINT and SIGTERM while it lives; the old handlers come back after.
class CancelOnSignals {
 public:
  explicit CancelOnSignals(app::ExportProgress& progress) {
    interruptible.store(&progress);
    struct sigaction action {};
    action.sa_handler = cancelOnSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &oldInterrupt_);
    sigaction(SIGTERM, &action, &oldTerminate_);
  }
  ~CancelOnSignals() {
    sigaction(SIGINT, &oldInterrupt_, nullptr);
    sigaction(SIGTERM, &oldTerminate_, nullptr);
    interruptible.store(nullptr);
  }
  CancelOnSignals(const CancelOnSignals&) = delete;
  CancelOnSignals& operator=(const CancelOnSignals&) = delete;

 private:
  struct sigaction oldInterrupt_ {};
  struct sigaction oldTerminate_ {};
};

std::string secondsText(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", seconds);
  return buffer;
}

int runExport(CommandContext& ctx) {
  Arguments args(
      ctx.args, {"--json", "--no-box"},
      {"--out", "--fps", "--size", "--style", "--camera", "--avatar", "--renderer", "--character",
       "--background", "--language", "--sign", "--sentence", "--text", "--bone-names", "--option"});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  const auto out = args.option("--out");
  if (!out || out->empty()) {
    return ctx.fail(kExitBadInput,
                    "--out FILE is required (.mp4, .webm, .gif, DIR/, .bvh, "
                    ".glb, .gltf, .vrm, .pose: see signwright help export)");
  }

  // Everything that can be checked without work first: options, plugins, the destination.
  app::ExportSettings settings;
  if (const auto text = args.option("--fps")) {
    const auto fps = parseNumber(*text);
    if (!fps || *fps <= 0 || *fps > 1000) {
      return ctx.fail(kExitBadInput, "--fps: '" + *text + "' is not a frame rate in (0, 1000]");
    }
    settings.fps = *fps;
  }
  if (const auto size = args.option("--size")) {
    if (!parseSize(*size, settings.width, settings.height)) {
      return ctx.fail(kExitBadInput, "--size: '" + *size + "' is not WIDTHxHEIGHT (1.." +
                                         std::to_string(plugin::kMaxImageSize) + " each)");
    }
  }
  if (const auto camera = args.option("--camera")) {
    const auto preset = render::parseCameraPreset(*camera);
    if (!preset) {
      return ctx.fail(kExitBadInput,
                      "--camera: '" + *camera + "' is not one of " + render::cameraPresetList());
    }
    settings.camera = *preset;
  }
  if (const auto background = args.option("--background")) {
    const auto colour = parseColour(*background);
    if (!colour) {
      return ctx.fail(kExitBadInput,
                      "--background: '" + *background + "' is not #rrggbb or r,g,b in [0, 1]");
    }
    settings.look.background = *colour;
  }
  settings.look.room = !args.flag("--no-box");
  settings.look.style = args.option("--style").value_or("");
  settings.bodyModel = args.option("--avatar").value_or("");
  settings.renderer = args.option("--renderer").value_or("");
  settings.character = args.option("--character").value_or("");
  Json options = Json::object();
  if (const auto names = args.option("--bone-names")) options["boneNames"] = *names;
  for (const std::string& option : args.all("--option")) {
    std::string why;
    if (!addOption(option, options, why)) return ctx.fail(kExitBadInput, why);
  }

  auto registry = app::loadPlugins(sessionOptions(ctx));
  auto plan = app::planExport(*registry, *out, options);
  if (!plan) return ctx.fail(kExitBadInput, plan.error().message);
  if (Status checked = app::checkExportSettings(*registry, *plan, settings); !checked) {
    const bool missing = checked.error().message.find("no plugin") != std::string::npos;
    return ctx.fail(missing ? kExitFailed : kExitBadInput, checked.error().message);
  }
  if (const std::string problem = app::exportDestinationProblem(*plan); !problem.empty()) {
    return ctx.fail(kExitFailed, problem);
  }

  int exitCode = kExitOk;
  auto input = loadTimelineInput(ctx, args, exitCode);
  if (!input) return exitCode;
  settings.title = input->name;
  std::vector<Posture> frames = input->track ? app::clipFrames(*input->track, settings.fps)
                                             : app::stillFrames(*input->posture, settings.fps);

  const bool terminal = isatty(STDERR_FILENO) == 1;
  app::ExportProgress progress([&](std::size_t done, std::size_t total, double secondsLeft) {
    if (!terminal) return;
    ctx.err << "\rsignwright: export: " << done << "/" << total;
    if (secondsLeft >= 0) ctx.err << ", " << std::lround(secondsLeft) << " s left";
    ctx.err << "      " << std::flush;
  });
  Result<app::ExportResult> result = Error{"not run"};
  {
    const CancelOnSignals signals(progress);
    result = app::runExport(std::move(registry), *plan, settings, std::move(frames), progress);
  }
  if (terminal) ctx.err << '\n';
  if (!result) {
    return ctx.fail(kExitFailed, result.error().message == "cancelled"
                                     ? "cancelled: nothing was written"
                                     : result.error().message);
  }

  if (args.flag("--json")) {
    Json files = Json::array();
    for (const auto& file : result->files) files.push_back(file.string());
    Json report{{"format", "signwright.export/1"},
                {"destination", result->destination.string()},
                {"kind", plan->kind.file.id},
                {"exporter", plan->exporterId},
                {"frames", result->frames},
                {"fps", settings.fps},
                {"duration", std::round(result->duration * 1e6) / 1e6},
                {"width", settings.width},
                {"height", settings.height},
                {"bodyModel", result->bodyModel},
                {"character", result->character},
                {"options", plan->options},
                {"files", files}};
    if (!result->renderer.empty()) {
      report["renderer"] = result->renderer;
      report["style"] = result->style;
      report["camera"] = std::string(render::cameraPresetName(settings.camera));
    }
    ctx.out << report.dump(2) << '\n';
    return kExitOk;
  }
  ctx.out << "wrote " << result->destination.string() << ": " << plan->kind.file.name << ", "
          << result->frames << " frames at " << formatFloat(static_cast<float>(settings.fps))
          << " fps (" << secondsText(result->duration) << " s)";
  if (!result->renderer.empty()) {
    ctx.out << ", " << settings.width << "x" << settings.height << ", " << result->style << ", "
            << render::cameraPresetName(settings.camera) << " camera";
  }
  if (plan->kind.destination == plugin::ExportDestination::Folder) {
    ctx.out << ", " << result->files.size() << " files";
  }
  ctx.out << '\n';
  return kExitOk;
}

const CommandRegistration exportCommand{
    {"export", "write postures, signs, sentences and texts as video, GIF, PNG, BVH, glTF or pose",
     "usage: signwright export (FILE | --sign GLOSS | --sentence \"GLOSSES\" | --text F.swtext)\n"
     "                         --out OUT [--fps N] [--size WxH] [--style S] [--camera C]\n"
     "                         [--avatar FILE|ID] [--character ID] [--language CODE] [options]\n\n"
     "Writes what is given as a file other programs read. FILE is a posture, gesture, sign or\n"
     "text document (or - for stdin); --sign takes a sign from the lexicon (--language CODE\n"
     "when several sign languages have the gloss), --sentence joins signs into a sentence,\n"
     "--text composes a text (.swtext). A posture is held still for one second.\n\n"
     "The format follows OUT's name; each is an exporter plugin ('signwright plugins'):\n"
     "  .mp4              H.264 video (yuv420p, streamable: the index comes first)\n"
     "  .webm             VP9 video\n"
     "  .gif              an animated GIF, looping, with a palette made for the clip\n"
     "  DIR/ or frame-%04d.png   PNG frames in a folder (frame_00000.png, ... or the pattern)\n"
     "  .bvh              BVH motion of every joint, fingers included (--bone-names mixamo for\n"
     "                    Mixamo-style names)\n"
     "  .glb, .gltf       glTF 2.0: the avatar's mesh, skin and animation, face morph weights\n"
     "  .vrm              VRM 1.0: the same as a VRM humanoid (T pose)\n"
     "  .pose             pose-format v0.2, MediaPipe Holistic landmarks (sign.mt, pose viewers)\n"
     "The drawn formats are rendered headless (EGL, no display needed) while they are encoded.\n"
     "Nothing is left behind when the export fails or is interrupted (Ctrl-C): it is written\n"
     "under a temporary name and renamed at the end.\n\n"
     "Options:\n"
     "  --fps N           frames per second (default 30)\n"
     "  --size WxH        image size for the drawn formats and pose image coordinates\n"
     "                    (default 640x480)\n"
     "  --style ID        lifelike (default), outline or wireframe\n"
     "  --camera NAME     front (default), side, threeQuarter, rightHand, leftHand\n"
     "  --background C, --no-box   as for render\n"
     "  --avatar FILE|ID  the avatar: a .vrm, .glb or .gltf file, an avatar's id or a body\n"
     "                    model plugin (see signwright avatars)\n"
     "  --renderer ID, --character ID   the renderer plugin and the character\n"
     "  --bone-names N    bvh, glb, gltf, vrm: canonical (default) or mixamo\n"
     "  --option NAME=VALUE  an option of the format (see docs/export.md), repeatable\n"
     "  --json            print a signwright.export/1 report of what was written\n\n"
     "Exit status 2 for bad input (an unknown format or option, before any work), 1 when the\n"
     "destination cannot be written or the export fails. See docs/export.md.\n",
     runExport}};

}  // namespace
}  // namespace signwright::cli
