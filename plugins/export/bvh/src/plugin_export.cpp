// sw_export_bvh: the BVH exporter plugin (README.md).
#include <memory>
#include <string>

#include "signwright/export_bvh/bvh_writer.hpp"
#include "signwright/kernel/gesture.hpp"
#include "signwright/kernel/plugin/export.hpp"
#include "signwright/kernel/posture_json.hpp"
#include "signwright/kernel/sign_document.hpp"
#include "signwright/kernel/text_document.hpp"

namespace {

using signwright::Error;
using signwright::Result;
using signwright::Status;
using namespace signwright::plugin;
namespace bvh = signwright::exporting::bvh;

ExportOption stringOption(std::string name, std::string description,
                          std::vector<std::string> values) {
  ExportOption option;
  option.name = std::move(name);
  option.description = std::move(description);
  option.rule.type = SettingType::String;
  option.value = values.front();
  option.rule.values = std::move(values);
  return option;
}

class BvhExporter final : public Exporter {
 public:
  explicit BvhExporter(bvh::JointMap map) : map_(std::move(map)) {}

 private:
  std::vector<ExportKind> doKinds() const noexcept override {
    ExportKind kind;
    kind.file.id = "bvh";
    kind.file.name = "Biovision Hierarchy motion (BVH)";
    kind.file.extensions = {".bvh"};
    kind.file.documentFormats = {
        std::string(signwright::kPostureFormat), std::string(signwright::kGestureFormat),
        std::string(signwright::kSignFormat), std::string(signwright::kTextFormat)};
    kind.input = ExportInput::Motion;
    kind.destination = ExportDestination::File;
    kind.options = {
        stringOption("boneNames",
                     "joint names: the canonical body's (rWrist, rIndexMCP, ...) or Mixamo's "
                     "(mixamorig:RightHand, mixamorig:RightHandIndex1, ...)",
                     {"canonical", "mixamo"}),
        stringOption("units", "lengths in centimetres (most BVH files) or metres",
                     {"centimetres", "metres"}),
        stringOption("rotationOrder",
                     "the order of every joint's rotation channels (ZXY: Zrotation Xrotation "
                     "Yrotation, the common one)",
                     {"ZXY", "XYZ", "XZY", "YXZ", "YZX", "ZYX"}),
    };
    return {kind};
  }

  Status doWriteMotion(const ExportClip& clip, const ExportKind&, const std::filesystem::path& path,
                       ExportMonitor& monitor) noexcept override {
    return guarded("bvh", [&]() -> Status {
      bvh::BvhOptions options;
      options.boneNames = clip.options.at("boneNames").get<std::string>() == "mixamo"
                              ? bvh::BoneNames::Mixamo
                              : bvh::BoneNames::Canonical;
      options.unitsPerMetre = clip.options.at("units").get<std::string>() == "metres" ? 1.0 : 100.0;
      auto order = bvh::parseRotationOrder(clip.options.at("rotationOrder").get<std::string>());
      if (!order.ok()) return order.error();
      options.rotationOrder = *order;
      return bvh::writeBvhFile(map_, clip.postures, clip.fps, options, path, monitor);
    });
  }

  bvh::JointMap map_;
};

Result<std::unique_ptr<BvhExporter>> createBvhExporter(const PluginContext&) {
  return guarded("bvh", [&]() -> Result<std::unique_ptr<BvhExporter>> {
    auto map = bvh::parseJointMap(bvh::bundledJointMapJson());
    if (!map.ok()) return map.error();
    return std::make_unique<BvhExporter>(std::move(map).value());
  });
}

}  // namespace

SIGNWRIGHT_PLUGIN_EXPORTER(createBvhExporter)
