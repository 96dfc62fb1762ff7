// `signwright export` to the video exporter's kinds, end to end: a sign of the bundled lexicon
// drawn by the real avatar and renderer, encoded by the plugin, and read back with ffprobe and
// ffmpeg (video_readers.hpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "video_readers.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;

const std::string& defaultLexicon() {
  static const std::string path = SIGNWRIGHT_BINARY_DIR "/share/signwright/default-lexicon.sqlite";
  return path;
}

class ExportCommand : public testing::Test {
 protected:
  void SetUp() override {
    if (videoReadersMissing()) GTEST_SKIP() << "ffprobe and ffmpeg are needed to read the files";
    ASSERT_TRUE(fs::exists(defaultLexicon())) << defaultLexicon();
    dir_ = fs::temp_directory_path() /
           ("signwright-export-command-" + std::to_string(::getpid()) + "-" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `signwright export` with `args`, its --json report.
  nlohmann::json exportWith(std::vector<std::string> args) {
    args.insert(args.begin(), {"--db", defaultLexicon(), "export"});
    args.push_back("--json");
    const CommandResult result = runSignwright(args, "", {}, dir_.string());
    EXPECT_EQ(result.exitCode, 0) << result.err;
    return nlohmann::json::parse(result.out, nullptr, false);
  }

  // How many of the pixels differ by more than 16 in some channel.
  static std::size_t differing(const std::vector<std::uint8_t>& a,
                               const std::vector<std::uint8_t>& b) {
    std::size_t count = 0;
    for (std::size_t i = 0; i + 2 < std::min(a.size(), b.size()); i += 3) {
      count += std::abs(a[i] - b[i]) > 16 || std::abs(a[i + 1] - b[i + 1]) > 16 ||
               std::abs(a[i + 2] - b[i + 2]) > 16;
    }
    return count;
  }

  fs::path dir_;
};

TEST_F(ExportCommand, ASignToMp4IsAStreamableH264VideoOfEveryFrame) {
  const nlohmann::json report =
      exportWith({"--sign", "LEARN", "--fps", "24", "--size", "320x240", "--out", "learn.mp4"});
  ASSERT_FALSE(report.is_discarded());
  EXPECT_EQ(report["exporter"], "org.signwright.export.video");
  EXPECT_EQ(report["kind"], "mp4");
  const int frames = report["frames"].get<int>();
  ASSERT_GT(frames, 12);
  const fs::path file = dir_ / "learn.mp4";
  const nlohmann::json info = probeVideo(file);
  ASSERT_EQ(streamSummary(info), "h264 yuv420p 320x240, " + std::to_string(frames) + " frames")
      << info.dump();
  EXPECT_EQ(info["streams"][0]["r_frame_rate"], "24/1");
  EXPECT_NEAR(probedDuration(info), frames / 24.0, 1 / 24.0);
  EXPECT_EQ(info["format"]["tags"]["title"], "LEARN");
  EXPECT_EQ(indexBeforeMedia(fileBytes(file)), std::optional<bool>(true));
  // The signer moves: the middle frame differs from the first in a part of the picture, not all.
  const auto first = decodeVideoFrame(file, 0, dir_ / "first.rgb");
  const auto middle = decodeVideoFrame(file, frames / 2, dir_ / "middle.rgb");
  ASSERT_EQ(first.size(), 320u * 240u * 3u);
  ASSERT_EQ(middle.size(), first.size());
  const std::size_t moved = differing(first, middle);
  EXPECT_GT(moved, 100u);
  EXPECT_LT(moved, 320u * 240u / 2);
  // Nothing but the video is left beside it.
  EXPECT_EQ(sortedFileNames(dir_),
            (std::vector<std::string>{"first.rgb", "learn.mp4", "middle.rgb"}));
}

TEST_F(ExportCommand, AFramePatternWritesOnePngPerFrameUnderItsNames) {
  const nlohmann::json report = exportWith(
      {"--sign", "LEARN", "--fps", "10", "--size", "160x120", "--out", "frames/f-%03d.png"});
  ASSERT_FALSE(report.is_discarded());
  EXPECT_EQ(report["kind"], "png");
  EXPECT_EQ(report["options"]["pattern"], "f-%03d.png");
  const int frames = report["frames"].get<int>();
  ASSERT_GT(frames, 3);
  const std::vector<std::string> names = sortedFileNames(dir_ / "frames");
  ASSERT_EQ(names.size(), static_cast<std::size_t>(frames));
  EXPECT_EQ(names.front(), "f-000.png");
  std::string last = std::to_string(frames - 1);
  last.insert(0, 3 - std::min<std::size_t>(3, last.size()), '0');
  EXPECT_EQ(names.back(), "f-" + last + ".png");
  EXPECT_EQ(streamSummary(probeVideo(dir_ / "frames" / names.back())),
            "png rgb24 160x120, 1 frames");
}

}  // namespace
}  // namespace signwright::test
