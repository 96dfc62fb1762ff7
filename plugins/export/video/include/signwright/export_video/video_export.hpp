#pragma once
// The video exporter's kinds and sinks (README.md): what the plugin offers, also for the tests
// and the benchmark, which use it without the plugin loader.

#include <filesystem>
#include <memory>
#include <vector>

#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::export_video {

// "mp4" (H.264), "webm" (VP9), "gif", "png" (a folder of PNG files); all take Frames.
std::vector<plugin::ExportKind> videoExportKinds();

// The sink of `kind` (one of videoExportKinds()) writing `path`, for a clip the host checked
// (checkExportClip). The file is created here, so a path that cannot be written or a bad option
// fails now rather than at the first frame.
Result<std::unique_ptr<plugin::FrameSink>> openVideoSink(const plugin::ExportClip& clip,
                                                         const plugin::ExportKind& kind,
                                                         const std::filesystem::path& path);

// The options' defaults (README.md says why): H.264's CRF and x264 preset, VP9's CRF and
// libvpx's cpu-used.
inline constexpr int kDefaultMp4Quality = 20;
inline constexpr const char* kDefaultMp4Preset = "veryfast";
inline constexpr int kDefaultWebmQuality = 32;
inline constexpr int kDefaultWebmSpeed = 5;

}  // namespace signwright::export_video
