// The pose-format exporter as a plugin.
#include "signwright/export_pose/pose_export.hpp"
#include "signwright/kernel/plugin/export.hpp"

namespace {

std::unique_ptr<signwright::plugin::Exporter> createPoseExporter(
    const signwright::plugin::PluginContext&) {
  return signwright::exporting::pose::makePoseExporter();
}

}  // namespace

SIGNWRIGHT_PLUGIN_EXPORTER(createPoseExporter)
