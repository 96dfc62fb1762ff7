// Exporter, Importer and the file kinds they share; the export kinds' checks.
#include <algorithm>
#include <cctype>
#include <set>
#include <string>

#include "plugin_checks.hpp"
#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/kernel/plugin/file_kind.hpp"
#include "signwright/kernel/plugin/importer.hpp"
#include "signwright/kernel/plugin/setting_rule.hpp"

namespace signwright::plugin {
namespace {

std::string lowerCase(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

std::string formatOf(const nlohmann::ordered_json& document) {
  if (!document.is_object()) return {};
  const auto found = document.find("format");
  if (found == document.end() || !found->is_string()) return {};
  return found->get<std::string>();
}

bool accepts(const FileKind& kind, const std::string& format) {
  return std::find(kind.documentFormats.begin(), kind.documentFormats.end(), format) !=
         kind.documentFormats.end();
}

}  // namespace

std::optional<FileKind> fileKindForPath(std::span<const FileKind> kinds, std::string_view path) {
  const std::string lower = lowerCase(path);
  for (const FileKind& kind : kinds) {
    for (const std::string& extension : kind.extensions) {
      if (lower.size() > extension.size() &&
          lower.compare(lower.size() - extension.size(), extension.size(), lowerCase(extension)) ==
              0) {
        return kind;
      }
    }
  }
  return std::nullopt;
}

Result<FileKind> findFileKind(std::span<const FileKind> kinds, std::string_view id) {
  if (kinds.empty()) return Error{"no file kinds"};
  if (id.empty()) return kinds.front();
  std::vector<std::string> ids;
  for (const FileKind& kind : kinds) {
    if (kind.id == id) return kind;
    ids.push_back(kind.id);
  }
  return Error{"file kind '" + std::string(id) + "' is not one of " + joinQuoted(ids)};
}

Status validateFileKinds(std::span<const FileKind> kinds) {
  Problems problems;
  if (kinds.empty()) problems.add("fileKinds: empty");
  std::set<std::string> ids;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    const FileKind& kind = kinds[k];
    const std::string where = "fileKinds[" + std::to_string(k) + "]";
    if (kind.id.empty()) problems.add(where + ".id: empty");
    if (!ids.insert(kind.id).second) problems.add(where + ".id: '" + kind.id + "' is used twice");
    if (kind.extensions.empty()) problems.add(where + ".extensions: empty");
    for (const std::string& extension : kind.extensions) {
      if (extension.size() < 2 || extension[0] != '.' || extension != lowerCase(extension)) {
        problems.add(where + ".extensions: '" + extension + "' is not a lower case '.ext'");
      }
    }
    if (kind.documentFormats.empty()) problems.add(where + ".documentFormats: empty");
  }
  return problems.status();
}

void ExportMonitor::progress(std::size_t, std::size_t) noexcept {}

bool ExportMonitor::cancelled() const noexcept {
  return false;
}

ExportMonitor& silentExportMonitor() noexcept {
  static ExportMonitor monitor;
  return monitor;
}

Status validateExportKinds(std::span<const ExportKind> kinds) {
  Problems problems;
  std::vector<FileKind> files;
  for (const ExportKind& kind : kinds) files.push_back(kind.file);
  if (Status checked = validateFileKinds(files); !checked.ok())
    problems.add(checked.error().message);
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    const std::string where = "kinds[" + std::to_string(k) + "].options";
    std::set<std::string> names;
    for (const ExportOption& option : kinds[k].options) {
      if (option.name.empty()) problems.add(where + ": a name is empty");
      if (!names.insert(option.name).second) {
        problems.add(where + ": '" + option.name + "' is used twice");
      }
      if (auto why = settingProblem(option.rule, option.value)) {
        problems.add(where + "." + option.name + ": the default should be " + *why);
      }
    }
  }
  return problems.status();
}

Result<ExportKind> findExportKind(std::span<const ExportKind> kinds, std::string_view id) {
  if (kinds.empty()) return Error{"no export kinds"};
  if (id.empty()) return kinds.front();
  std::vector<std::string> ids;
  for (const ExportKind& kind : kinds) {
    if (kind.file.id == id) return kind;
    ids.push_back(kind.file.id);
  }
  return Error{"export kind '" + std::string(id) + "' is not one of " + joinQuoted(ids)};
}

Result<nlohmann::ordered_json> completeExportOptions(const ExportKind& kind,
                                                     const nlohmann::ordered_json& given) {
  if (!given.is_null() && !given.is_object()) return Error{"options: not an object"};
  Problems problems;
  nlohmann::ordered_json options = nlohmann::ordered_json::object();
  if (given.is_object()) {
    for (const auto& item : given.items()) {
      const std::string& name = item.key();
      const nlohmann::ordered_json& value = item.value();
      const auto found = std::find_if(kind.options.begin(), kind.options.end(),
                                      [&](const ExportOption& o) { return o.name == name; });
      if (found == kind.options.end()) {
        std::vector<std::string> names;
        for (const ExportOption& o : kind.options) names.push_back(o.name);
        problems.add("option " + name + ": " + kind.file.id + " takes " +
                     (names.empty() ? std::string("no options") : joinQuoted(names)));
        continue;
      }
      if (auto why = settingProblem(found->rule, value)) {
        problems.add("option " + name + ": should be " + *why);
      }
    }
  }
  if (!problems.empty()) return problems.status().error();
  for (const ExportOption& option : kind.options) {
    options[option.name] =
        given.is_object() && given.contains(option.name) ? given[option.name] : option.value;
  }
  return options;
}

Status checkExportClip(const ExportClip& clip, const ExportKind& kind) {
  Problems problems;
  if (!(clip.fps > 0.0 && clip.fps <= 1000.0)) problems.add("fps: not in (0, 1000]");
  if (clip.width < 1 || clip.width > kMaxImageSize || clip.height < 1 ||
      clip.height > kMaxImageSize) {
    problems.add("size: " + std::to_string(clip.width) + "x" + std::to_string(clip.height) +
                 " is not in [1, " + std::to_string(kMaxImageSize) + "] each");
  }
  if (clip.postures.empty()) problems.add("postures: none");
  for (std::size_t f = 0; f < clip.postures.size(); ++f) {
    if (Status finite = checkFinite(clip.postures[f]); !finite.ok()) {
      problems.add("frame " + std::to_string(f) + ": " + finite.error().message);
      break;
    }
  }
  if (clip.cameras.size() != clip.postures.size()) {
    problems.add("cameras: " + std::to_string(clip.cameras.size()) + " for " +
                 std::to_string(clip.postures.size()) + " postures");
  }
  if (clip.bodyModel == nullptr) problems.add("bodyModel: none");
  auto options = completeExportOptions(kind, clip.options);
  if (!options.ok()) {
    problems.add(options.error().message);
  } else if (*options != clip.options) {
    problems.add("options: not completed (completeExportOptions)");
  }
  return problems.status();
}

std::vector<ExportKind> Exporter::kinds() const noexcept {
  return doKinds();
}

std::vector<FileKind> Exporter::fileKinds() const noexcept {
  std::vector<FileKind> files;
  for (ExportKind& kind : doKinds()) files.push_back(std::move(kind.file));
  return files;
}

namespace {

Result<ExportKind> kindFor(const std::vector<ExportKind>& kinds, std::string_view id,
                           ExportInput input) {
  auto kind = findExportKind(kinds, id);
  if (!kind.ok()) return kind.error();
  if (kind->input != input) {
    return Error{
        "export kind '" + kind->file.id + "' takes " +
        (kind->input == ExportInput::Motion ? "postures (writeMotion)" : "frames (openFrames)")};
  }
  return kind;
}

}  // namespace

Status Exporter::writeMotion(const ExportClip& clip, std::string_view kindId,
                             const std::filesystem::path& path, ExportMonitor& monitor) noexcept {
  return guarded("writeMotion", [&]() -> Status {
    auto kind = kindFor(doKinds(), kindId, ExportInput::Motion);
    if (!kind.ok()) return kind.error();
    if (Status checked = checkExportClip(clip, *kind); !checked.ok()) return checked;
    return doWriteMotion(clip, *kind, path, monitor);
  });
}

Result<std::unique_ptr<FrameSink>> Exporter::openFrames(
    const ExportClip& clip, std::string_view kindId, const std::filesystem::path& path) noexcept {
  return guarded("openFrames", [&]() -> Result<std::unique_ptr<FrameSink>> {
    auto kind = kindFor(doKinds(), kindId, ExportInput::Frames);
    if (!kind.ok()) return kind.error();
    if (Status checked = checkExportClip(clip, *kind); !checked.ok()) return checked.error();
    return doOpenFrames(clip, *kind, path);
  });
}

Status Exporter::doWriteMotion(const ExportClip&, const ExportKind&, const std::filesystem::path&,
                               ExportMonitor&) noexcept {
  return Error{"this exporter writes no motion kinds"};
}

Result<std::unique_ptr<FrameSink>> Exporter::doOpenFrames(const ExportClip&, const ExportKind&,
                                                          const std::filesystem::path&) noexcept {
  return Error{"this exporter writes no frame kinds"};
}

std::vector<FileKind> Importer::fileKinds() const noexcept {
  return doFileKinds();
}

Result<nlohmann::ordered_json> Importer::read(std::string_view bytes,
                                              std::string_view fileKind) const noexcept {
  const auto kinds = doFileKinds();
  auto kind = findFileKind(kinds, fileKind);
  if (!kind.ok()) return kind.error();
  auto document = doRead(bytes, *kind);
  if (!document.ok()) return document;
  const std::string format = formatOf(*document);
  if (!accepts(*kind, format)) {
    return Error{"the importer answered a document of format " +
                 (format.empty() ? std::string("none") : "\"" + format + "\"") + ", not one of " +
                 joinQuoted(kind->documentFormats)};
  }
  return document;
}

}  // namespace signwright::plugin
