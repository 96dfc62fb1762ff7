// The app layer's export flow (ui/app/export.hpp) without drawing: the destination's name
// chooses the kind, options and settings are checked before any work, a motion kind is written
// under its own name. The drawn kinds are in export_drawn_test.cpp.
#include "export_fixture.hpp"
#include "signwright/kernel/gesture.hpp"

namespace signwright::app::test_export {
namespace {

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
}  // namespace signwright::app::test_export
