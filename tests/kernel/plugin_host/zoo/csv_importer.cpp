// The zoo's importer: reads the CSV that sw_zoo_csv_exporter writes back into a posture document.
// Every bad line is reported with its number.
#include <charconv>
#include <memory>
#include <string>

#include "signwright/kernel/plugin/export.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace {

using signwright::Error;
using signwright::Result;
using namespace signwright::plugin;

class CsvImporter final : public Importer {
 private:
  std::vector<FileKind> doFileKinds() const noexcept override {
    return {{"csv", "Posture values (CSV)", {".csv"}, "text/csv", {"signwright.posture/1"}}};
  }

  Result<nlohmann::ordered_json> doRead(std::string_view bytes,
                                        const FileKind&) const noexcept override {
    return guarded("read", [&]() -> Result<nlohmann::ordered_json> {
      signwright::Posture posture = signwright::Posture::neutral();
      std::string problems;
      std::size_t lineNumber = 0;
      std::size_t begin = 0;
      while (begin < bytes.size()) {
        std::size_t end = bytes.find('\n', begin);
        if (end == std::string_view::npos) end = bytes.size();
        const std::string_view line = bytes.substr(begin, end - begin);
        begin = end + 1;
        ++lineNumber;
        const std::string where = "line " + std::to_string(lineNumber) + ": ";
        if (lineNumber == 1) {
          if (line != "dof,value") problems += where + "expected the header 'dof,value'\n";
          continue;
        }
        if (line.empty()) continue;
        const std::size_t comma = line.find(',');
        if (comma == std::string_view::npos) {
          problems += where + "expected 'path,value'\n";
          continue;
        }
        const std::string_view path = line.substr(0, comma);
        const std::string_view value = line.substr(comma + 1);
        if (auto dof = signwright::parseDofPath(path)) {
          float number = 0.0f;
          const auto [end_, error] =
              std::from_chars(value.data(), value.data() + value.size(), number);
          if (error != std::errc() || end_ != value.data() + value.size()) {
            problems += where + "'" + std::string(value) + "' is not a number\n";
          } else {
            posture[*dof] = number;
          }
        } else if (auto field = signwright::findField(path)) {
          long long number = 0;
          const auto [end_, error] =
              std::from_chars(value.data(), value.data() + value.size(), number);
          if (error != std::errc() || end_ != value.data() + value.size()) {
            problems += where + "'" + std::string(value) + "' is not an integer\n";
          } else {
            posture[*field] = number;
          }
        } else {
          problems += where + "'" + std::string(path) + "' is not a posture DOF or field\n";
        }
      }
      if (lineNumber == 0) problems = "empty file\n";
      if (!problems.empty()) {
        problems.pop_back();
        return Error{problems};
      }
      signwright::PostureWriteOptions options;
      options.includeComputed = false;
      auto document = signwright::postureToJson(posture, options);
      // Range checks live in one place: the posture document reader.
      if (auto checked = signwright::postureFromJson(document); !checked.ok())
        return checked.error();
      return document;
    });
  }
};

std::unique_ptr<CsvImporter> createCsvImporter(const PluginContext&) {
  return std::make_unique<CsvImporter>();
}

}  // namespace

SIGNWRIGHT_PLUGIN_IMPORTER(createCsvImporter)
