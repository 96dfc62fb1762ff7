// The video exporter as an Exporter plugin (README.md).
#include <memory>

#include "signwright/export_video/video_export.hpp"
#include "signwright/kernel/plugin/export.hpp"

namespace {

using namespace signwright::plugin;

class VideoExporter final : public Exporter {
 private:
  std::vector<ExportKind> doKinds() const noexcept override {
    try {
      return signwright::export_video::videoExportKinds();
    } catch (...) {
      return {};  // only allocation can fail; no kinds is then refused by the host's checks
    }
  }

  signwright::Result<std::unique_ptr<FrameSink>> doOpenFrames(
      const ExportClip& clip, const ExportKind& kind,
      const std::filesystem::path& path) noexcept override {
    return guarded("openFrames",
                   [&] { return signwright::export_video::openVideoSink(clip, kind, path); });
  }
};

std::unique_ptr<VideoExporter> createVideoExporter(const PluginContext&) {
  return std::make_unique<VideoExporter>();
}

}  // namespace

SIGNWRIGHT_PLUGIN_EXPORTER(createVideoExporter)
