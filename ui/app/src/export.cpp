#include "signwright/app/export.hpp"

#include "signwright/app/avatar_choice.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <regex>
#include <system_error>

#include "signwright/app/files.hpp"
#include "signwright/app/plugin_choice.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::app {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string lowerCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// A file name with one printf-style frame number of at most 9 digits: "frame-%04d.png".
bool isFramePattern(const std::string& name) {
  static const std::regex pattern(R"(^[^%]*%0?[1-9]?d[^%]*$)");
  return std::regex_match(name, pattern);
}

std::string knownDestinations(const std::vector<AvailableExportKind>& kinds) {
  std::string files, folders;
  for (const AvailableExportKind& k : kinds) {
    if (k.kind.destination == plugin::ExportDestination::Folder) {
      folders = "a folder DIR/ of " + k.kind.file.extensions.front() + " frames (or a pattern " +
                "frame-%04d" + k.kind.file.extensions.front() + ")";
      continue;
    }
    for (const std::string& extension : k.kind.file.extensions) {
      files += (files.empty() ? "" : ", ") + extension;
    }
  }
  if (files.empty() && folders.empty()) return "nothing: no exporter plugin is loaded";
  if (folders.empty()) return files;
  return files.empty() ? folders : files + ", or " + folders;
}

std::optional<AvailableExportKind> folderKind(const std::vector<AvailableExportKind>& kinds,
                                              const std::string& extension) {
  for (const AvailableExportKind& k : kinds) {
    if (k.kind.destination != plugin::ExportDestination::Folder) continue;
    const auto& extensions = k.kind.file.extensions;
    if (extension.empty() ||
        std::find(extensions.begin(), extensions.end(), extension) != extensions.end()) {
      return k;
    }
  }
  return std::nullopt;
}

// A new name beside `destination` for the export to write first.
fs::path temporaryBeside(const fs::path& destination) {
  static std::atomic<unsigned> counter{0};
  const fs::path folder = destination.has_parent_path() ? destination.parent_path() : ".";
  const std::string name = destination.filename().empty()
                               ? destination.parent_path().filename().string()
                               : destination.filename().string();
  return folder / ("." + name + ".exporting-" + std::to_string(::getpid()) + "-" +
                   std::to_string(counter.fetch_add(1)));
}

void removeQuietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove_all(path, ignored);
}

// The folder of a Folder kind's destination (a path ending in '/' has an empty file name).
fs::path folderOf(const fs::path& destination) {
  return destination.filename().empty() ? destination.parent_path() : destination;
}

}  // namespace

std::vector<AvailableExportKind> exportKinds(plugin::PluginRegistry& registry) {
  std::vector<AvailableExportKind> kinds;
  for (const std::string& id : registry.loaded(plugin::PluginKind::Exporter)) {
    auto exporter = registry.instance<plugin::Exporter>(id);
    if (!exporter) continue;
    for (plugin::ExportKind& kind : (*exporter)->kinds()) {
      AvailableExportKind available;
      available.exporterId = id;
      available.kind = std::move(kind);
      kinds.push_back(std::move(available));
    }
  }
  return kinds;
}

Result<ExportPlan> planExport(plugin::PluginRegistry& registry, const std::string& out,
                              const Json& options) {
  if (out.empty()) return Error{"--out: an empty name"};
  const std::vector<AvailableExportKind> kinds = exportKinds(registry);
  const fs::path path(out);
  const std::string name = path.filename().string();
  const std::string extension = lowerCase(path.extension().string());
  std::error_code ec;

  std::optional<AvailableExportKind> chosen;
  Json given = options.is_object() ? options : Json::object();
  ExportPlan plan;
  std::optional<AvailableExportKind> fileKind;
  for (const AvailableExportKind& k : kinds) {
    if (k.kind.destination != plugin::ExportDestination::File) continue;
    const std::vector<plugin::FileKind> files{k.kind.file};
    if (plugin::fileKindForPath(files, out)) {
      fileKind = k;
      break;
    }
  }
  // An existing folder is a folder of frames unless its name says a file ("learn.mp4" made a
  // folder once: it is still a video, and the destination check says the folder is in the way).
  if (out.back() == '/' || (!fileKind && fs::is_directory(path, ec))) {
    chosen = folderKind(kinds, "");
    if (!chosen) {
      return Error{out + ": no exporter writes a folder of frames; Signwright exports " +
                   knownDestinations(kinds)};
    }
    plan.destination = folderOf(path);
  } else if (name.find('%') != std::string::npos) {
    chosen = folderKind(kinds, extension);
    if (!chosen) {
      return Error{out + ": no exporter writes " + (extension.empty() ? "frames" : extension) +
                   " frames; Signwright exports " + knownDestinations(kinds)};
    }
    if (!isFramePattern(name)) {
      return Error{out +
                   ": a frame pattern has one frame number such as %d or %04d (at most 9 digits) "
                   "(frame-%04d.png)"};
    }
    if (given.contains("pattern")) return Error{"option pattern: the name " + out + " gives it"};
    given["pattern"] = name;
    plan.destination = path.has_parent_path() ? path.parent_path() : fs::path(".");
  } else {
    chosen = fileKind;
    if (!chosen) {
      return Error{out + ": " +
                   (extension.empty() ? std::string("the name has no extension")
                                      : extension + " is not a format Signwright exports") +
                   "; it exports " + knownDestinations(kinds)};
    }
    plan.destination = path;
  }
  auto completed = plugin::completeExportOptions(chosen->kind, given);
  if (!completed) return completed.error();
  plan.exporterId = chosen->exporterId;
  plan.kind = std::move(chosen->kind);
  plan.options = std::move(completed).value();
  return plan;
}

std::string exportDestinationProblem(const ExportPlan& plan) {
  if (plan.kind.destination == plugin::ExportDestination::File) {
    return outputFileProblem(plan.destination.string());
  }
  const fs::path folder = plan.destination;
  std::error_code ec;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec)) return folder.string() + ": is a file, not a folder";
    if (::access(folder.c_str(), W_OK) != 0) return folder.string() + ": cannot be written";
    return "";
  }
  const fs::path parent = folder.has_parent_path() ? folder.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) {
    return folder.string() + ": the folder " + parent.string() + " does not exist";
  }
  if (::access(parent.c_str(), W_OK) != 0) {
    return folder.string() + ": the folder " + parent.string() + " cannot be written";
  }
  return "";
}

std::vector<Posture> clipFrames(const GestureTrack& track, double fps) {
  const std::vector<double> times = frameTimes(track.startTime(), track.endTime(), fps);
  std::vector<Posture> frames(times.size());
  for (std::size_t f = 0; f < times.size(); ++f) {
    GestureSampleJob job;
    job.track = &track;
    job.time = times[f];
    job.output = &frames[f];
    job.Run();
    fillComputedFields(frames[f]);
  }
  return frames;
}

std::vector<Posture> stillFrames(const Posture& posture, double fps) {
  Posture still = posture;
  fillComputedFields(still);
  const auto count = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(fps)));
  return std::vector<Posture>(count, still);
}

Status checkExportSettings(plugin::PluginRegistry& registry, const ExportPlan& plan,
                           const ExportSettings& settings) {
  if (!(settings.fps > 0.0 && settings.fps <= 1000.0)) {
    return Error{"--fps: not a frame rate in (0, 1000]"};
  }
  if (settings.width < 1 || settings.height < 1 || settings.width > plugin::kMaxImageSize ||
      settings.height > plugin::kMaxImageSize) {
    return Error{"--size: " + std::to_string(settings.width) + "x" +
                 std::to_string(settings.height) + " is not in 1.." +
                 std::to_string(plugin::kMaxImageSize) + " each"};
  }
  auto asked = [](const std::string& id) {
    return id.empty() ? std::nullopt : std::optional<std::string>(id);
  };
  auto avatar = chooseAvatar(registry, asked(settings.bodyModel));
  if (!avatar) return Error{"--avatar: " + avatar.error().message};
  // An avatar file is read now: a broken one is bad input, found before any work.
  std::shared_ptr<plugin::BodyModel> model;
  if (!avatar->file.empty()) {
    auto made = makeAvatar(registry, *avatar);
    if (!made) return Error{"--avatar: " + made.error().message};
    model = std::move(made).value();
  } else if (!settings.character.empty()) {
    auto found = registry.instance<plugin::BodyModel>(avatar->plugin);
    if (!found) return Error{avatar->plugin + ": " + found.error().message};
    model = *found;
  }
  if (!settings.character.empty()) {
    std::string ids;
    bool known = false;
    for (const plugin::CharacterVariant& v : model->variants()) {
      ids += (ids.empty() ? "" : ", ") + v.id;
      known = known || v.id == settings.character;
    }
    if (!known) return Error{"--character: '" + settings.character + "' is not one of " + ids};
  }
  if (plan.kind.input == plugin::ExportInput::Frames) {
    auto rendererId =
        choosePlugin(registry, plugin::PluginKind::Renderer, asked(settings.renderer));
    if (!rendererId) return Error{"--renderer: " + rendererId.error().message};
    if (!settings.look.style.empty()) {
      auto renderer = registry.instance<plugin::Renderer>(*rendererId);
      if (!renderer) return Error{*rendererId + ": " + renderer.error().message};
      std::string ids;
      bool known = false;
      for (const plugin::RenderStyle& style : (*renderer)->styles()) {
        ids += (ids.empty() ? "" : ", ") + style.id;
        known = known || style.id == settings.look.style;
      }
      if (!known) return Error{"--style: '" + settings.look.style + "' is not one of " + ids};
    }
  }
  return {};
}

ExportProgress::ExportProgress(Listener listener) : listener_(std::move(listener)) {}

void ExportProgress::cancel() noexcept {
  cancelled_.store(true);
}

bool ExportProgress::cancelled() const noexcept {
  return cancelled_.load();
}

void ExportProgress::progress(std::size_t done, std::size_t total) noexcept {
  double left = -1.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (!startedSet_) {
      started_ = now;
      startedSet_ = true;
    } else if (done > 1 && total >= done) {
      // Measured from the first report, so the time before work began does not count.
      const double elapsed = std::chrono::duration<double>(now - started_).count();
      left = elapsed / static_cast<double>(done - 1) * static_cast<double>(total - done);
    }
  }
  if (listener_) {
    try {
      listener_(done, total, left);
    } catch (...) {
      // A listener's failure does not stop the export.
    }
  }
}

Result<ExportResult> runExport(std::unique_ptr<plugin::PluginRegistry> registry,
                               const ExportPlan& plan, const ExportSettings& settings,
                               std::vector<Posture> frames, ExportProgress& progress) {
  if (frames.empty()) return Error{"nothing to export: no frames"};
  if (Status checked = checkExportSettings(*registry, plan, settings); !checked) {
    return checked.error();
  }
  auto asked = [](const std::string& id) {
    return id.empty() ? std::nullopt : std::optional<std::string>(id);
  };
  auto exporter = registry->create<plugin::Exporter>(plan.exporterId);
  if (!exporter) return Error{plan.exporterId + ": " + exporter.error().message};
  const AvatarChoice avatar = *chooseAvatar(*registry, asked(settings.bodyModel));
  const std::string& bodyId = avatar.plugin;
  auto madeBody = makeAvatar(*registry, avatar);
  if (!madeBody) return madeBody.error();
  const bool drawn = plan.kind.input == plugin::ExportInput::Frames;

  ExportResult result;
  std::unique_ptr<RenderSession> session;
  plugin::PluginPtr<plugin::BodyModel> ownBody;
  plugin::BodyModel* body = nullptr;
  SceneLook look = settings.look;
  if (drawn) {
    const std::string rendererId =
        *choosePlugin(*registry, plugin::PluginKind::Renderer, asked(settings.renderer));
    auto opened =
        RenderSession::open(std::move(registry), std::move(madeBody).value(), bodyId, rendererId);
    if (!opened) return opened.error();
    session = std::move(opened).value();
    body = &session->bodyModel();
    if (look.style.empty()) look.style = session->styles().front().id;
    result.renderer = rendererId;
    result.style = look.style;
  } else {
    ownBody = std::move(madeBody).value();
    body = ownBody.get();
  }
  if (!settings.character.empty()) {
    if (Status selected = body->selectVariant(settings.character); !selected) {
      return Error{"--character: " + selected.error().message};
    }
  }
  result.bodyModel = bodyId;
  result.character = body->selectedVariant();

  plugin::ExportClip clip;
  clip.title = settings.title;
  clip.fps = settings.fps;
  clip.bodyModel = body;
  clip.width = settings.width;
  clip.height = settings.height;
  clip.options = plan.options;
  clip.cameras.reserve(frames.size());
  for (const Posture& posture : frames) {
    clip.cameras.push_back(render::presetCamera(settings.camera, posture));
  }
  clip.postures = std::move(frames);
  const std::size_t count = clip.postures.size();

  const fs::path temporary = temporaryBeside(plan.destination);
  const bool folder = plan.kind.destination == plugin::ExportDestination::Folder;
  std::error_code ec;
  if (folder && !fs::create_directory(temporary, ec)) {
    return Error{temporary.string() + ": a folder cannot be made here (" + ec.message() + ")"};
  }
  auto fail = [&](const Error& error) -> Result<ExportResult> {
    removeQuietly(temporary);
    return error;
  };

  if (!drawn) {
    if (Status written = (*exporter)->writeMotion(clip, plan.kind.file.id, temporary, progress);
        !written) {
      return fail(progress.cancelled() ? Error{"cancelled"} : written.error());
    }
  } else {
    auto sink = (*exporter)->openFrames(clip, plan.kind.file.id, temporary);
    if (!sink) return fail(sink.error());
    progress.progress(0, count);
    // Drawn one frame ahead: frame f is handed to the exporter while f + 1 is being drawn.
    std::size_t added = 0;
    auto hand = [&](Result<std::optional<RgbaImage>> image, std::size_t f) -> Status {
      if (!image) return Error{"frame " + std::to_string(f) + ": " + image.error().message};
      if (!*image) return {};
      plugin::Image frame;
      frame.width = (*image)->width;
      frame.height = (*image)->height;
      frame.rgba = std::move((*image)->rgba);
      if (Status taken = (*sink)->add(std::move(frame)); !taken) {
        return Error{"frame " + std::to_string(added) + ": " + taken.error().message};
      }
      progress.progress(++added, count);
      return {};
    };
    for (std::size_t f = 0; f < count; ++f) {
      if (progress.cancelled()) {
        sink->reset();
        return fail(Error{"cancelled"});
      }
      if (Status handed = hand(session->renderNext(clip.postures[f], look, settings.camera,
                                                   settings.width, settings.height),
                               f);
          !handed) {
        sink->reset();
        return fail(handed.error());
      }
    }
    if (Status handed = hand(session->finishFrames(), count - 1); !handed) {
      sink->reset();
      return fail(handed.error());
    }
    if (progress.cancelled()) {
      sink->reset();
      return fail(Error{"cancelled"});
    }
    const Status finished = (*sink)->finish();
    sink->reset();
    if (!finished) return fail(finished.error());
  }
  if (progress.cancelled()) return fail(Error{"cancelled"});

  // Into place: the file renamed over the destination; a folder's frames moved into it.
  if (!folder) {
    fs::rename(temporary, plan.destination, ec);
    if (ec) {
      return fail(Error{plan.destination.string() + ": cannot be written (" + ec.message() + ")"});
    }
    result.files.push_back(plan.destination);
  } else {
    fs::create_directories(plan.destination, ec);
    if (ec || !fs::is_directory(plan.destination)) {
      return fail(Error{plan.destination.string() + ": the folder cannot be made"});
    }
    std::vector<fs::path> written;
    for (const fs::directory_entry& entry : fs::directory_iterator(temporary, ec)) {
      written.push_back(entry.path());
    }
    std::sort(written.begin(), written.end());
    for (const fs::path& file : written) {
      const fs::path target = plan.destination / file.filename();
      fs::rename(file, target, ec);
      if (ec) {
        return fail(Error{target.string() + ": cannot be written (" + ec.message() + ")"});
      }
      result.files.push_back(target);
    }
    removeQuietly(temporary);
  }
  result.destination = plan.destination;
  result.frames = count;
  result.duration = static_cast<double>(count) / settings.fps;
  return result;
}

}  // namespace signwright::app
