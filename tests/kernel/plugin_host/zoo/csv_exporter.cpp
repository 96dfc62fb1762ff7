// The zoo's exporter: a clip's first posture as CSV, one "path,value" line per DOF or field that
// differs from its default, after a "dof,value" header (sw_zoo_csv_importer reads it back); and
// two drawn kinds with which tests drive the host's frame export: "framesums", a line per frame
// (its size and an FNV-1a hash of its pixels), which can fail at a given frame, and "ppm", a folder
// of PPM images named by a pattern.
#include <cstdint>
#include <cstdio>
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
    ExportKind sums;
    sums.file = {"framesums", "Frame sums", {".framesums"}, "", {"signwright.gesture/1"}};
    sums.input = ExportInput::Frames;
    SettingRule frame;
    frame.type = SettingType::Integer;
    frame.min = -1;
    sums.options.push_back({"failAtFrame", "fail when this frame comes (-1: never)", frame, -1});
    ExportKind ppm;
    ppm.file = {"ppm", "PPM frames", {".ppm"}, "", {"signwright.gesture/1"}};
    ppm.input = ExportInput::Frames;
    ppm.destination = ExportDestination::Folder;
    SettingRule pattern;
    pattern.type = SettingType::String;
    ppm.options.push_back({"pattern", "the frames' file names", pattern, "frame_%05d.ppm"});
    return {csv, sums, ppm};
  }

  class Sink final : public FrameSink {
   public:
    Sink(std::filesystem::path path, const ExportKind& kind, const ExportClip& clip)
        : path_(std::move(path)), folder_(kind.destination == ExportDestination::Folder) {
      if (folder_) {
        pattern_ = clip.options["pattern"].get<std::string>();
      } else {
        failAt_ = clip.options["failAtFrame"].get<long>();
        out_.open(path_, std::ios::binary);
      }
    }
    Status add(Image frame) noexcept override {
      if (failAt_ >= 0 && frames_ == static_cast<std::size_t>(failAt_)) {
        return signwright::Error{"the zoo fails at frame " + std::to_string(frames_)};
      }
      if (folder_) {
        char name[256];
        std::snprintf(name, sizeof name, pattern_.c_str(), static_cast<int>(frames_));
        std::ofstream image(path_ / name, std::ios::binary);
        image << "P6\n" << frame.width << " " << frame.height << "\n255\n";
        for (std::size_t i = 0; i < frame.rgba.size(); i += 4) {
          image.write(reinterpret_cast<const char*>(&frame.rgba[i]), 3);
        }
      } else {
        std::uint64_t hash = 14695981039346656037ULL;
        for (const std::uint8_t byte : frame.rgba) hash = (hash ^ byte) * 1099511628211ULL;
        out_ << frame.width << "x" << frame.height << " " << hash << "\n";
      }
      ++frames_;
      return {};
    }
    Status finish() noexcept override {
      if (!folder_) out_.close();
      return {};
    }

   private:
    std::filesystem::path path_;
    bool folder_ = false;
    std::string pattern_;
    long failAt_ = -1;
    std::ofstream out_;
    std::size_t frames_ = 0;
  };

  signwright::Result<std::unique_ptr<FrameSink>> doOpenFrames(
      const ExportClip& clip, const ExportKind& kind,
      const std::filesystem::path& path) noexcept override {
    return guarded("openFrames", [&]() -> signwright::Result<std::unique_ptr<FrameSink>> {
      return std::unique_ptr<FrameSink>(std::make_unique<Sink>(path, kind, clip));
    });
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
