// The app layer's export flow (ui/app/export.hpp) with the test zoo's exporters, stick figure and
// CPU dots renderer, loaded by the real plugin loader: the destination's name chooses the kind,
// options are checked before any work, and a written export appears only under its own name: a
// failure at a frame, or Cancel mid-way, leaves the folder as it was.
#include "signwright/app/export.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <sstream>

#include "folder_names.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/gesture.hpp"

namespace signwright::app {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using test::namesIn;

constexpr const char* kZooExporter = "org.signwright.zoo.csv-exporter";
constexpr const char* kStickFigure = "org.signwright.zoo.stick-figure";
constexpr const char* kDots = "org.signwright.zoo.dots";

std::unique_ptr<plugin::PluginRegistry> zooRegistry() {
  plugin::SearchPathInputs inputs;
  inputs.options = {SIGNWRIGHT_PLUGIN_ZOO_DIR};
  inputs.includeInstallPrefix = false;
  auto registry = std::make_unique<plugin::PluginRegistry>(plugin::pluginSearchPath(inputs));
  registry->discover();
  registry->loadAll();
  return registry;
}

std::string contentsOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class ExportFlow : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "signwright-export-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    folder_ = pattern;
    registry_ = zooRegistry();
    settings_.bodyModel = kStickFigure;
    settings_.renderer = kDots;
    settings_.width = 64;
    settings_.height = 48;
    settings_.fps = 10.0;
  }
  void TearDown() override { fs::remove_all(folder_); }

  ExportPlan plan(const std::string& out, const Json& options = Json::object()) {
    auto planned = planExport(*registry_, out, options);
    EXPECT_TRUE(planned) << planned.error().message;
    return planned ? *planned : ExportPlan{};
  }

  // A posture whose right elbow bends a little more each frame, so the frames differ.
  std::vector<Posture> bendingFrames(std::size_t count) const {
    std::vector<Posture> frames;
    for (std::size_t f = 0; f < count; ++f) {
      Posture posture = Posture::neutral();
      posture[Dof::rForearm_bendA] = 10.0f + 8.0f * static_cast<float>(f);
      fillComputedFields(posture);
      frames.push_back(posture);
    }
    return frames;
  }

  fs::path folder_;
  std::unique_ptr<plugin::PluginRegistry> registry_;
  ExportSettings settings_;
};

TEST_F(ExportFlow, TheNameChoosesTheKind) {
  EXPECT_EQ(plan("x.csv").kind.file.id, "csv");
  EXPECT_EQ(plan("x.CSV").kind.file.id, "csv");
  EXPECT_EQ(plan("x.csv").exporterId, kZooExporter);
  const ExportPlan sums = plan("clip.framesums");
  EXPECT_EQ(sums.kind.input, plugin::ExportInput::Frames);
  EXPECT_EQ(sums.options, (Json{{"failAtFrame", -1}}));

  // A folder: the name ends in '/', or it is one already.
  const ExportPlan frames = plan((folder_ / "frames/").string());
  EXPECT_EQ(frames.kind.file.id, "ppm");
  EXPECT_EQ(frames.destination, folder_ / "frames");
  EXPECT_EQ(frames.options, (Json{{"pattern", "frame_%05d.ppm"}}));
  EXPECT_EQ(plan(folder_.string()).destination, folder_);

  // A pattern: its folder is the name's, the pattern an option.
  const ExportPlan pattern = plan((folder_ / "shots" / "f-%03d.ppm").string());
  EXPECT_EQ(pattern.kind.file.id, "ppm");
  EXPECT_EQ(pattern.destination, folder_ / "shots");
  EXPECT_EQ(pattern.options, (Json{{"pattern", "f-%03d.ppm"}}));
}

TEST_F(ExportFlow, BadNamesAndOptionsAreRefusedNamingWhatIsWritten) {
  auto unknown = planExport(*registry_, "learn.mp4");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().message,
            "learn.mp4: .mp4 is not a format Signwright exports; it exports .csv, .framesums, or "
            "a folder DIR/ of .ppm frames (or a pattern frame-%04d.ppm)");
  auto bare = planExport(*registry_, "learn");
  ASSERT_FALSE(bare);
  EXPECT_NE(bare.error().message.find("learn: the name has no extension; it exports .csv"),
            std::string::npos)
      << bare.error().message;
  auto tooWide = planExport(*registry_, "f-%012d.ppm");
  ASSERT_FALSE(tooWide);
  EXPECT_NE(tooWide.error().message.find("one frame number"), std::string::npos);
  auto twoNumbers = planExport(*registry_, "f-%d-%d.ppm");
  ASSERT_FALSE(twoNumbers);
  EXPECT_NE(twoNumbers.error().message.find("one frame number"), std::string::npos);
  auto noFolderKind = planExport(*registry_, "f-%d.png");
  ASSERT_FALSE(noFolderKind);
  EXPECT_NE(noFolderKind.error().message.find("no exporter writes .png frames"), std::string::npos);
  auto twice = planExport(*registry_, "f-%d.ppm", Json{{"pattern", "g-%d.ppm"}});
  ASSERT_FALSE(twice);
  EXPECT_EQ(twice.error().message, "option pattern: the name f-%d.ppm gives it");

  auto badValue = planExport(*registry_, "x.framesums", Json{{"failAtFrame", -5}});
  ASSERT_FALSE(badValue);
  EXPECT_NE(badValue.error().message.find("option failAtFrame"), std::string::npos)
      << badValue.error().message;
  auto notTaken = planExport(*registry_, "x.csv", Json{{"boneNames", "mixamo"}});
  ASSERT_FALSE(notTaken);
  EXPECT_NE(notTaken.error().message.find("boneNames"), std::string::npos)
      << notTaken.error().message;
}

TEST_F(ExportFlow, SettingsAreCheckedBeforeAnyWork) {
  const ExportPlan sums = plan("x.framesums");
  EXPECT_TRUE(checkExportSettings(*registry_, sums, settings_));
  ExportSettings bad = settings_;
  bad.fps = 0.0;
  EXPECT_EQ(checkExportSettings(*registry_, sums, bad).error().message,
            "--fps: not a frame rate in (0, 1000]");
  bad = settings_;
  bad.width = 0;
  EXPECT_NE(checkExportSettings(*registry_, sums, bad).error().message.find("--size: 0x48"),
            std::string::npos);
  bad = settings_;
  bad.look.style = "glossy";
  EXPECT_EQ(checkExportSettings(*registry_, sums, bad).error().message,
            "--style: 'glossy' is not one of dots, inverse");
  bad = settings_;
  bad.renderer = "org.x.none";
  EXPECT_NE(checkExportSettings(*registry_, sums, bad).error().message.find("--renderer:"),
            std::string::npos);
  // A motion kind needs no renderer, so an unknown one does not matter to it.
  EXPECT_TRUE(checkExportSettings(*registry_, plan("x.csv"), bad));
}

TEST_F(ExportFlow, TheDestinationMustBeWritable) {
  EXPECT_EQ(exportDestinationProblem(plan((folder_ / "x.csv").string())), "");
  EXPECT_NE(exportDestinationProblem(plan((folder_ / "missing" / "x.csv").string())), "");
  fs::create_directory(folder_ / "taken.csv");
  EXPECT_NE(exportDestinationProblem(plan((folder_ / "taken.csv").string())), "");
  // A folder of frames may be new, in a folder that exists.
  EXPECT_EQ(exportDestinationProblem(plan((folder_ / "frames/").string())), "");
  EXPECT_NE(exportDestinationProblem(plan((folder_ / "a" / "b" / "f-%d.ppm").string())), "");
  std::ofstream(folder_ / "file") << "x";
  EXPECT_EQ(exportDestinationProblem(plan((folder_ / "file" / "f-%d.ppm").string())),
            (folder_ / "file").string() + ": is a file, not a folder");
}

TEST_F(ExportFlow, AMotionKindIsWrittenUnderItsName) {
  const fs::path out = folder_ / "still.csv";
  ExportProgress progress;
  auto written =
      runExport(zooRegistry(), plan(out.string()), settings_, bendingFrames(3), progress);
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_EQ(written->files, std::vector<fs::path>{out});
  EXPECT_EQ(written->frames, 3u);
  EXPECT_DOUBLE_EQ(written->duration, 0.3);
  EXPECT_EQ(written->bodyModel, kStickFigure);
  EXPECT_EQ(written->renderer, "");  // motion needs no renderer
  const std::string csv = contentsOf(out);
  EXPECT_EQ(csv.rfind("dof,value\n", 0), 0u) << csv;
  EXPECT_NE(csv.find("rForearm.bendA,10"), std::string::npos) << csv;
  EXPECT_EQ(namesIn(folder_), std::vector<std::string>{"still.csv"});
}

TEST_F(ExportFlow, DrawnFramesReachTheSinkWithProgressAndAnEstimate) {
  const fs::path out = folder_ / "clip.framesums";
  std::vector<std::size_t> done;
  std::size_t total = 0;
  double lastLeft = -2.0;
  ExportProgress progress([&](std::size_t d, std::size_t t, double left) {
    done.push_back(d);
    total = t;
    lastLeft = left;
  });
  auto written =
      runExport(zooRegistry(), plan(out.string()), settings_, bendingFrames(6), progress);
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_EQ(written->renderer, kDots);
  EXPECT_EQ(written->style, "dots");  // the renderer's first
  EXPECT_EQ(done, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(total, 6u);
  EXPECT_DOUBLE_EQ(lastLeft, 0.0);  // nothing left at the end

  // One line a frame, each of the asked size; the bending arm makes the frames differ.
  std::istringstream lines(contentsOf(out));
  std::vector<std::string> sums;
  for (std::string size, sum; lines >> size >> sum;) {
    EXPECT_EQ(size, "64x48");
    sums.push_back(sum);
  }
  ASSERT_EQ(sums.size(), 6u);
  EXPECT_NE(sums.front(), sums.back());
  EXPECT_EQ(namesIn(folder_), std::vector<std::string>{"clip.framesums"});
}

TEST_F(ExportFlow, AFailureAtAFrameLeavesNothing) {
  const fs::path out = folder_ / "clip.framesums";
  ExportProgress progress;
  auto failed = runExport(zooRegistry(), plan(out.string(), Json{{"failAtFrame", 2}}), settings_,
                          bendingFrames(5), progress);
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error().message, "frame 2: the zoo fails at frame 2");
  EXPECT_TRUE(namesIn(folder_).empty());
}

TEST_F(ExportFlow, CancelMidWayLeavesNothingAndAnOldFileAsItWas) {
  const fs::path out = folder_ / "clip.framesums";
  std::ofstream(out) << "an earlier export\n";
  ExportProgress* self = nullptr;
  ExportProgress progress([&](std::size_t done, std::size_t, double) {
    if (done == 3) self->cancel();
  });
  self = &progress;
  auto cancelled =
      runExport(zooRegistry(), plan(out.string()), settings_, bendingFrames(8), progress);
  ASSERT_FALSE(cancelled);
  EXPECT_EQ(cancelled.error().message, "cancelled");
  EXPECT_EQ(namesIn(folder_), std::vector<std::string>{"clip.framesums"});
  EXPECT_EQ(contentsOf(out), "an earlier export\n");

  // Cancelled before it began: a motion kind is not written either.
  ExportProgress early;
  early.cancel();
  auto motion = runExport(zooRegistry(), plan((folder_ / "m.csv").string()), settings_,
                          bendingFrames(2), early);
  ASSERT_FALSE(motion);
  EXPECT_EQ(namesIn(folder_), std::vector<std::string>{"clip.framesums"});
}

TEST_F(ExportFlow, AFolderOfFramesIsMovedIntoPlaceWhole) {
  const fs::path frames = folder_ / "frames";
  ExportProgress progress;
  auto written =
      runExport(zooRegistry(), plan(frames.string() + "/"), settings_, bendingFrames(3), progress);
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_EQ(namesIn(frames),
            (std::vector<std::string>{"frame_00000.ppm", "frame_00001.ppm", "frame_00002.ppm"}));
  EXPECT_EQ(written->files.size(), 3u);
  EXPECT_EQ(contentsOf(frames / "frame_00001.ppm").rfind("P6\n64 48\n255\n", 0), 0u);
  EXPECT_EQ(namesIn(folder_), std::vector<std::string>{"frames"});

  // A pattern into a folder that exists keeps what else is there; a cancelled one adds nothing.
  std::ofstream(frames / "notes.txt") << "mine";
  ExportProgress again;
  auto patterned = runExport(zooRegistry(), plan((frames / "take2-%02d.ppm").string()), settings_,
                             bendingFrames(2), again);
  ASSERT_TRUE(patterned) << patterned.error().message;
  EXPECT_EQ(namesIn(frames),
            (std::vector<std::string>{"frame_00000.ppm", "frame_00001.ppm", "frame_00002.ppm",
                                      "notes.txt", "take2-00.ppm", "take2-01.ppm"}));
  ExportProgress* self = nullptr;
  ExportProgress cancelling([&](std::size_t done, std::size_t, double) {
    if (done == 1) self->cancel();
  });
  self = &cancelling;
  auto cancelled = runExport(zooRegistry(), plan((frames / "take3-%d.ppm").string()), settings_,
                             bendingFrames(4), cancelling);
  ASSERT_FALSE(cancelled);
  EXPECT_EQ(namesIn(frames).size(), 6u);
  EXPECT_EQ(namesIn(folder_), std::vector<std::string>{"frames"});
}

TEST(ExportFrames, AGestureIsSampledAtTheFrameRateAndAPostureHeldForASecond) {
  auto track = GestureTrack::build(Gesture::makeDefault());  // 0 s to 2 s
  ASSERT_TRUE(track) << track.error().message;
  const std::vector<Posture> frames = clipFrames(*track, 30.0);
  EXPECT_EQ(frames.size(), 61u);
  const std::vector<Posture> still = stillFrames(Posture::neutral(), 25.0);
  EXPECT_EQ(still.size(), 25u);
  EXPECT_EQ(stillFrames(Posture::neutral(), 0.5).size(), 1u);
}

}  // namespace
}  // namespace signwright::app
