// The app layer's export flow (ui/app/export.hpp) for drawn kinds, rendered by the zoo's CPU dots
// renderer in a headless OpenGL context (hence the render label): the frames reach the sink with
// progress and an estimate, and a failure at a frame or Cancel mid-way leaves the folder as it
// was; a folder of frames is moved into place whole.
#include "export_fixture.hpp"

namespace signwright::app::test_export {
namespace {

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

}  // namespace
}  // namespace signwright::app::test_export
