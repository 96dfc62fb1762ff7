// The zoo's exporter: a clip's first posture as CSV, one "path,value" line per DOF or field that
// differs from its default, after a "dof,value" header. sw_zoo_csv_importer reads it back.
#include <fstream>
#include <memory>
#include <string>

#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/plugin/export.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace {

using signwright::Status;
using namespace signwright::plugin;

class CsvExporter final : public Exporter {
 private:
  std::vector<ExportKind> doKinds() const noexcept override {
    ExportKind csv;
    csv.file = {"csv", "Posture values (CSV)", {".csv"}, "text/csv", {"signwright.posture/1"}};
    return {csv};
  }

  Status doWriteMotion(const ExportClip& clip, const ExportKind&, const std::filesystem::path& path,
                       ExportMonitor&) noexcept override {
    return guarded("write", [&]() -> Status {
      const signwright::Posture& posture = clip.postures.front();
      const signwright::Posture neutral = signwright::Posture::neutral();
      std::string text = "dof,value\n";
      for (std::size_t i = 0; i < signwright::kDofCount; ++i) {
        if (posture.dofs[i] == neutral.dofs[i]) continue;
        text += signwright::dofDisplayPath(static_cast<signwright::Dof>(i)) + "," +
                signwright::formatFloat(posture.dofs[i]) + "\n";
      }
      for (std::size_t i = 0; i < signwright::kFieldCount; ++i) {
        if (posture.fields[i] == neutral.fields[i]) continue;
        text += std::string(signwright::fieldTable()[i].path) + "," +
                std::to_string(posture.fields[i]) + "\n";
      }
      std::ofstream out(path, std::ios::binary);
      out << text;
      out.close();
      if (!out) return signwright::Error{path.string() + ": cannot be written"};
      return {};
    });
  }
};

std::unique_ptr<CsvExporter> createCsvExporter(const PluginContext&) {
  return std::make_unique<CsvExporter>();
}

}  // namespace

SIGNWRIGHT_PLUGIN_EXPORTER(createCsvExporter)
