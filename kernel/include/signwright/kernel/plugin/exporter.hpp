#pragma once
// The exporter interface: writes what a person made (a posture, a gesture, a sign, a sentence, a
// text), sampled into a clip of frames, as a file other programs read. A motion exporter (BVH,
// glTF, pose files) takes the clip's postures; a frame exporter (video, GIF, PNG sequences) takes
// the images the host renders, one per frame, through a FrameSink, and may encode them on a
// thread of its own while the host renders the next.
//
// The host writes to a temporary path and renames it when the export succeeds, so a failed or
// cancelled export leaves nothing behind; an exporter writes only to the path it is given (a file,
// or for a kind whose destination is a folder, that folder, which exists and is empty).
//
// Version 2: version 1 answered a document's bytes; nothing could be exported from a timeline or
// drawn, so the interface changed (docs/plugins.md).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/plugin/file_kind.hpp"
#include "signwright/kernel/plugin/plugin_interface.hpp"
#include "signwright/kernel/plugin/renderer.hpp"
#include "signwright/kernel/plugin/setting_rule.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

#define SIGNWRIGHT_EXPORTER_INTERFACE_ID "org.signwright.Exporter/2"

namespace signwright::plugin {

// What an export kind takes from the host.
enum class ExportInput : std::uint8_t {
  Motion,  // the clip's postures: Exporter::writeMotion
  Frames,  // one rendered image per frame: Exporter::openFrames
};

// Where an export kind writes.
enum class ExportDestination : std::uint8_t {
  File,    // one file, named with one of the kind's extensions
  Folder,  // a folder of files (PNG sequences); the file names follow the "pattern" option
};

// One option of an export kind, as the command line and the editor offer it.
struct ExportOption {
  std::string name;  // the key in ExportClip::options, lowerCamelCase ("boneNames")
  std::string description;
  SettingRule rule;              // what it takes (type, range, the strings it may be)
  nlohmann::ordered_json value;  // its default, which keeps the rule
};

struct ExportKind {
  // documentFormats: the documents it can be exported from ("signwright.gesture/1", ...).
  FileKind file;
  ExportInput input = ExportInput::Motion;
  ExportDestination destination = ExportDestination::File;
  std::vector<ExportOption> options;
};

// What is exported: the timeline sampled at `fps`, frame i at i / fps seconds.
struct ExportClip {
  std::string title;  // what was exported, for the file's metadata ("LEARN", a text's title)
  double fps = 30.0;  // frames per second, in (0, 1000]
  // One per frame, computed fields filled (fillComputedFields), at least one. Frame exporters
  // get them too (for metadata); the images come through the FrameSink.
  std::vector<Posture> postures;
  // The avatar the clip is drawn with; not owned, required, used only during the call. Its
  // skeleton keeps the canonical joints (names, rest offsets, axes), so its joints stand where
  // the kernel's forward kinematics puts them.
  const BodyModel* bodyModel = nullptr;
  // The view of each frame (one per posture: a camera may follow the body or a hand), for image
  // coordinates (pose files); the frames a frame exporter gets were drawn with them.
  std::vector<Camera> cameras;
  int width = 640;
  int height = 480;  // the image size, pixels, in [1, kMaxImageSize]
  // The kind's options: every ExportOption of the kind by name, checked against its rule,
  // defaults filled in by the host.
  nlohmann::ordered_json options = nlohmann::ordered_json::object();
};

// How an exporter reports progress and learns of Cancel. Both may be called from any thread.
class ExportMonitor {
 public:
  virtual ~ExportMonitor() = default;
  // `done` of `total` steps (frames, usually).
  virtual void progress(std::size_t done, std::size_t total) noexcept;
  // True once the person cancelled: the exporter stops soon and fails with "cancelled".
  virtual bool cancelled() const noexcept;
};

// A monitor that never cancels and hears nothing.
ExportMonitor& silentExportMonitor() noexcept;

// The images of a frame export, in frame order, each clip.width x clip.height. add() may return
// before the frame is encoded (a bounded queue and a thread of the sink's own); finish() encodes
// what is queued and completes the file. A sink destroyed without finish() stops its thread and
// leaves an unfinished file for the host to remove.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual Status add(Image frame) noexcept = 0;
  virtual Status finish() noexcept = 0;
};

class Exporter : public PluginInterface {
 public:
  static constexpr std::string_view kInterfaceId = SIGNWRIGHT_EXPORTER_INTERFACE_ID;
  static constexpr PluginKind kKind = PluginKind::Exporter;

  // The kinds this exporter writes; at least one, each checked (validateExportKinds).
  std::vector<ExportKind> kinds() const noexcept;
  std::vector<FileKind> fileKinds() const noexcept;  // the kinds' files, in the same order

  // Writes a Motion kind's file `path` from the clip. Checks the clip (checkExportClip) and that
  // `kindId` is a Motion kind of this exporter first.
  Status writeMotion(const ExportClip& clip, std::string_view kindId,
                     const std::filesystem::path& path, ExportMonitor& monitor) noexcept;
  // Opens a Frames kind's sink writing `path` (a file, or the folder of a Folder kind). Checks
  // the clip and the kind first.
  Result<std::unique_ptr<FrameSink>> openFrames(const ExportClip& clip, std::string_view kindId,
                                                const std::filesystem::path& path) noexcept;

 private:
  virtual std::vector<ExportKind> doKinds() const noexcept = 0;
  // Default: fails ("writes no motion kinds").
  virtual Status doWriteMotion(const ExportClip& clip, const ExportKind& kind,
                               const std::filesystem::path& path, ExportMonitor& monitor) noexcept;
  // Default: fails ("writes no frame kinds").
  virtual Result<std::unique_ptr<FrameSink>> doOpenFrames(
      const ExportClip& clip, const ExportKind& kind, const std::filesystem::path& path) noexcept;
};

// Ids unique and not empty, the files' extensions (validateFileKinds), option names unique and
// each default keeping its rule.
Status validateExportKinds(std::span<const ExportKind> kinds);
// The kind with `id` (empty: the first). Fails naming the known ids.
Result<ExportKind> findExportKind(std::span<const ExportKind> kinds, std::string_view id);
// The clip's checks: fps, size, at least one posture, finite values, one camera per posture, a
// body model, the options
// (each of the kind's options present and keeping its rule, no others).
Status checkExportClip(const ExportClip& clip, const ExportKind& kind);
// `given` checked against the kind's options and completed with their defaults; an unknown name
// or a value that breaks its rule fails with "option NAME: ...".
Result<nlohmann::ordered_json> completeExportOptions(const ExportKind& kind,
                                                     const nlohmann::ordered_json& given);

}  // namespace signwright::plugin
