#pragma once
// Export: what a person made, as a file other programs read (video, GIF, PNG frames, BVH, glTF,
// pose files), through the exporter plugins (kernel/plugin/exporter.hpp). The front ends share
// one flow:
//   1. planExport: the exporter and kind the destination's name asks for, and the options, all
//      checked before any work (bad input);
//   2. exportDestinationProblem: whether the destination can be written (a failure);
//   3. clipFrames / stillFrames: the postures of the frames;
//   4. runExport: the body model (and for drawn kinds the renderer and an OpenGL context of its
//      own), the frames written to a temporary name beside the destination, renamed into place
//      only when all is written; a failure or Cancel removes it.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/app/render_session.hpp"
#include "signwright/kernel/gesture_sampler.hpp"
#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"
#include "signwright/renderer_gl/camera_presets.hpp"

namespace signwright::app {

// An export kind of a loaded exporter plugin.
struct AvailableExportKind {
  std::string exporterId;
  plugin::ExportKind kind;
};

// Every kind of every loaded exporter, in load order (for help texts and the editor's dialog).
std::vector<AvailableExportKind> exportKinds(plugin::PluginRegistry& registry);

// What an export writes and with which plugin.
struct ExportPlan {
  std::string exporterId;
  plugin::ExportKind kind;
  // The file, or for a Folder kind the folder the frames go into.
  std::filesystem::path destination;
  nlohmann::ordered_json options;  // the kind's options, checked and completed
};

// The plan for `out`: its extension chooses the kind (case-insensitive); a Folder kind is chosen
// by a name ending in '/' or an existing folder whose name is not a file kind's (frames named
// frame_00000.png, ...), or by a
// file name with a printf-style frame number ("frame-%04d.png": the folder is the name's own,
// the pattern its option "pattern"). Fails, before any work, on an unknown extension (naming the
// ones the exporters write) and on options the kind does not take or whose values break their
// rules ("option boneNames: should be ...").
Result<ExportPlan> planExport(
    plugin::PluginRegistry& registry, const std::string& out,
    const nlohmann::ordered_json& options = nlohmann::ordered_json::object());

// Why the plan's destination cannot be written ("" when it can): its folder is missing or not
// writable, a file's path is a folder, a Folder kind's folder is a file. (A Folder kind's frames
// replace files of the same names in it; other files there are kept.)
std::string exportDestinationProblem(const ExportPlan& plan);

// The frames of a timeline from its start to its end at `fps` (frameTimes in render_session.hpp),
// each sampled through the hand constraints, computed fields filled.
std::vector<Posture> clipFrames(const GestureTrack& track, double fps);
// A posture held still for one second (at least one frame).
std::vector<Posture> stillFrames(const Posture& posture, double fps);

// How the frames look and where they come from.
struct ExportSettings {
  std::string title;  // for the file's metadata
  double fps = 30.0;
  int width = 640;
  int height = 480;
  SceneLook look;  // look.style empty: the renderer's first style
  render::CameraPreset camera = render::CameraPreset::Front;
  // The body model and renderer (the plugin choice rule: empty asks for the preferred one) and
  // the body model's character (empty: its selected one).
  std::string bodyModel;
  std::string renderer;
  std::string character;
};

// The settings' checks that need the plugins but no work: the body model, renderer (drawn kinds
// only), character and style exist, fps and size are in range. A failure is bad input.
Status checkExportSettings(plugin::PluginRegistry& registry, const ExportPlan& plan,
                           const ExportSettings& settings);

// Progress with an estimate of the time left, and Cancel. Thread-safe: the export reports from
// its thread, the front end cancels and reads from its own.
class ExportProgress : public plugin::ExportMonitor {
 public:
  // Heard on the exporting thread after each step: steps done, steps in all, seconds left
  // (negative until there is enough to estimate from).
  using Listener = std::function<void(std::size_t done, std::size_t total, double secondsLeft)>;
  explicit ExportProgress(Listener listener = {});

  void cancel() noexcept;
  bool cancelled() const noexcept override;
  void progress(std::size_t done, std::size_t total) noexcept override;

 private:
  Listener listener_;
  std::atomic<bool> cancelled_{false};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point started_;
  bool startedSet_ = false;
};

struct ExportResult {
  std::filesystem::path destination;
  std::vector<std::filesystem::path> files;  // a File kind: the file; a Folder kind: each frame
  std::size_t frames = 0;
  double duration = 0.0;  // seconds of motion: frames / fps
  std::string bodyModel, character, renderer, style;
};

// Writes the export. `frames` are the clip's postures (clipFrames, stillFrames); drawn kinds
// render each frame on the calling thread while the exporter's sink encodes on its own. A
// cancelled export fails with "cancelled" and leaves nothing behind, as a failed one does.
Result<ExportResult> runExport(std::unique_ptr<plugin::PluginRegistry> registry,
                               const ExportPlan& plan, const ExportSettings& settings,
                               std::vector<Posture> frames, ExportProgress& progress);

}  // namespace signwright::app
