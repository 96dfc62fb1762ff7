// Export budgets (issue: Export): a 10 s sentence at 30 frames/s, 640x480, to MP4 in at most 5 s,
// the whole export as `signwright export` runs it (plugins made, avatar and GL context, every
// frame rendered while the exporter encodes on its own thread, the file renamed into place); BVH,
// glTF and pose files of the same 300 frames in at most 50 ms each (the exporter's writeMotion,
// its avatar made once). The sentence comes from the bundled default lexicon.
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <filesystem>

#include "signwright/app/export.hpp"
#include "signwright/app/plugin_choice.hpp"
#include "signwright/app/sentence_composition.hpp"
#include "signwright/lexicon/lexicon.hpp"

namespace {

using namespace signwright;
namespace fs = std::filesystem;

std::unique_ptr<plugin::PluginRegistry> registry() {
  plugin::SearchPathInputs inputs;
  inputs.options = {SIGNWRIGHT_PLUGIN_DIR};
  inputs.includeInstallPrefix = false;
  auto made = std::make_unique<plugin::PluginRegistry>(plugin::pluginSearchPath(inputs));
  made->discover();
  made->loadAll();
  return made;
}

// 300 frames (10 s at 30 frames/s) of a sentence of the default lexicon, its signs said again
// until it is long enough.
const std::vector<Posture>& sentenceFrames() {
  static const std::vector<Posture> frames = [] {
    lexicon::OpenOptions options;
    options.readOnly = true;
    auto opened = lexicon::Lexicon::open(SIGNWRIGHT_DEFAULT_LEXICON_FILE, options);
    if (!opened) throw std::runtime_error(opened.error().message);
    auto names = opened->resolver();
    const std::vector<std::string> said{"WE", "LEARN", "ENGLISH", "THANK-YOU", "EASY"};
    std::vector<std::string> glosses;
    for (;;) {
      glosses.insert(glosses.end(), said.begin(), said.end());
      auto sentence = app::composeSentence(*names, glosses, "ase", SentenceOptions{});
      if (!sentence) throw std::runtime_error(sentence.error().message);
      auto track = GestureTrack::build(sentence->toGesture());
      if (!track) throw std::runtime_error(track.error().message);
      if (track->endTime() - track->startTime() < 10.0) continue;
      std::vector<Posture> all = app::clipFrames(*track, 30.0);
      all.resize(300);
      return all;
    }
  }();
  return frames;
}

fs::path scratchFolder() {
  static const fs::path folder = [] {
    std::string pattern = (fs::temp_directory_path() / "signwright-bench-export-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    return fs::path(pattern);
  }();
  return folder;
}

void BM_ExportMp4Sentence10s640x480(benchmark::State& state) {
  const std::vector<Posture>& frames = sentenceFrames();
  const fs::path out = scratchFolder() / "sentence.mp4";
  std::size_t bytes = 0;
  for (auto _ : state) {
    auto plugins = registry();
    auto plan = app::planExport(*plugins, out.string());
    if (!plan) {
      state.SkipWithError(plan.error().message.c_str());
      return;
    }
    app::ExportSettings settings;
    settings.width = 640;
    settings.height = 480;
    settings.fps = 30.0;
    app::ExportProgress progress;
    auto written = app::runExport(std::move(plugins), *plan, settings, frames, progress);
    if (!written) {
      state.SkipWithError(written.error().message.c_str());
      return;
    }
    bytes = fs::file_size(out);
  }
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["budget_s"] = 5.0;
}
BENCHMARK(BM_ExportMp4Sentence10s640x480)->Unit(benchmark::kSecond)->Iterations(3);

// writeMotion of the kind `extension` names, for the 300 frames.
void exportMotion(benchmark::State& state, const std::string& extension) {
  const std::vector<Posture>& frames = sentenceFrames();
  auto plugins = registry();
  const fs::path out = scratchFolder() / ("sentence" + extension);
  auto plan = app::planExport(*plugins, out.string());
  if (!plan) {
    state.SkipWithError(plan.error().message.c_str());
    return;
  }
  auto exporter = plugins->create<plugin::Exporter>(plan->exporterId);
  auto bodyId = app::choosePlugin(*plugins, plugin::PluginKind::BodyModel, std::nullopt);
  if (!exporter || !bodyId) {
    state.SkipWithError("no exporter or avatar");
    return;
  }
  auto body = plugins->create<plugin::BodyModel>(*bodyId);
  if (!body) {
    state.SkipWithError(body.error().message.c_str());
    return;
  }
  plugin::ExportClip clip;
  clip.title = "bench";
  clip.fps = 30.0;
  clip.bodyModel = body->get();
  clip.width = 640;
  clip.height = 480;
  clip.options = plan->options;
  clip.postures = frames;
  for (const Posture& posture : frames) {
    clip.cameras.push_back(render::presetCamera(render::CameraPreset::Front, posture));
  }
  // The avatar's first use (its mesh, if it makes one lazily) is not the export's.
  if (Status warm =
          (*exporter)->writeMotion(clip, plan->kind.file.id, out, plugin::silentExportMonitor());
      !warm) {
    state.SkipWithError(warm.error().message.c_str());
    return;
  }
  for (auto _ : state) {
    Status written =
        (*exporter)->writeMotion(clip, plan->kind.file.id, out, plugin::silentExportMonitor());
    if (!written) {
      state.SkipWithError(written.error().message.c_str());
      return;
    }
  }
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["bytes"] = static_cast<double>(fs::file_size(out));
  state.counters["budget_ms"] = 50.0;
}

void BM_ExportBvhSentence10s(benchmark::State& state) {
  exportMotion(state, ".bvh");
}
BENCHMARK(BM_ExportBvhSentence10s)->Unit(benchmark::kMillisecond);

void BM_ExportGlbSentence10s(benchmark::State& state) {
  exportMotion(state, ".glb");
}
BENCHMARK(BM_ExportGlbSentence10s)->Unit(benchmark::kMillisecond);

void BM_ExportPoseSentence10s(benchmark::State& state) {
  exportMotion(state, ".pose");
}
BENCHMARK(BM_ExportPoseSentence10s)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ignored;
  fs::remove_all(scratchFolder(), ignored);
  return 0;
}
