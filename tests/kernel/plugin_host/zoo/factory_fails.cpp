// An exporter whose factory fails the way a real one would: the data file its configuration names
// is not in its data directory.
#include <filesystem>
#include <memory>

#include "signwright/kernel/plugin/export.hpp"

namespace {

using namespace signwright::plugin;

class TableExporter final : public Exporter {
 private:
  std::vector<ExportKind> doKinds() const noexcept override {
    ExportKind table;
    table.file = {"table", "Table", {".table"}, "", {"signwright.posture/1"}};
    return {table};
  }
};

signwright::Result<std::unique_ptr<TableExporter>> createTableExporter(
    const PluginContext& context) {
  const std::filesystem::path table = std::filesystem::path(context.dataDirectory) /
                                      context.configuration.at("table").get<std::string>();
  if (!std::filesystem::is_regular_file(table)) {
    return signwright::Error{"table file " + table.string() + " does not exist"};
  }
  return std::make_unique<TableExporter>();
}

}  // namespace

SIGNWRIGHT_PLUGIN_EXPORTER(createTableExporter)
