// The video exporter plugin, loaded through the PluginRegistry from the build's plugin folder,
// writing a clip of synthetic frames (a square moving over a background); the files are read
// back with FFmpeg's ffprobe and ffmpeg, and the MP4's boxes and the GIF's loop by hand
// (video_readers.hpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"
#include "video_readers.hpp"

namespace signwright {
namespace {

namespace fs = std::filesystem;
constexpr const char* kVideoExporter = "org.signwright.export.video";

// Frame kinds use no body model; the clip's checks require one.
class NoBody final : public plugin::BodyModel {
  std::vector<plugin::CharacterVariant> doVariants() const noexcept override { return {}; }
  std::string doSelectedVariant() const noexcept override { return {}; }
  Status doSelectVariant(std::string_view) noexcept override { return Error{"no variants"}; }
  Result<plugin::BodySkeleton> doSkeleton() const noexcept override { return Error{"none"}; }
  std::size_t doJointCount() const noexcept override { return 0; }
  Status doPose(const Posture&, std::span<plugin::JointTransform>) const noexcept override {
    return {};
  }
  std::size_t doLevelOfDetailCount() const noexcept override { return 0; }
  Result<plugin::LevelOfDetail> doLevelOfDetail(std::size_t) const noexcept override {
    return Error{"none"};
  }
  std::vector<std::string> doMorphTargetNames() const noexcept override { return {}; }
  Status doMorphWeights(const Posture&, std::span<float>) const noexcept override { return {}; }
  Result<std::vector<plugin::FacialChoice>> doFacialChoices() const noexcept override {
    return plugin::canonicalFacialChoices();
  }
};

// The synthetic clip: a background with a horizontal ramp and a 40x40 square moving right and
// down, 4 and 2 pixels a frame.
struct Colour {
  int r, g, b;
};
constexpr Colour kSquare{230, 180, 40};
constexpr Colour kBackground{40, 70, 110};
constexpr int kSquareSize = 40;
int squareX(int frame) {
  return 20 + 4 * frame;
}
int squareY(int frame) {
  return 30 + 2 * frame;
}

plugin::Image syntheticFrame(int width, int height, int frame) {
  plugin::Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool inSquare = x >= squareX(frame) && x < squareX(frame) + kSquareSize &&
                            y >= squareY(frame) && y < squareY(frame) + kSquareSize;
      // The bottom eighth is a ramp, so the content is not only two colours.
      const bool ramp = y >= height * 7 / 8;
      Colour c = inSquare ? kSquare : kBackground;
      if (ramp && !inSquare) c = Colour{x * 255 / width, 128, 255 - x * 255 / width};
      std::uint8_t* p = image.rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
      p[0] = static_cast<std::uint8_t>(c.r);
      p[1] = static_cast<std::uint8_t>(c.g);
      p[2] = static_cast<std::uint8_t>(c.b);
      p[3] = 255;
    }
  }
  return image;
}

class VideoExport : public testing::Test {
 protected:
  void SetUp() override {
    plugin::SearchPathInputs inputs;
    inputs.options = {SIGNWRIGHT_PLUGIN_DIR};
    inputs.includeInstallPrefix = false;
    registry_ = std::make_unique<plugin::PluginRegistry>(plugin::pluginSearchPath(inputs));
    registry_->discover();
    registry_->loadAll();
    auto exporter = registry_->instance<plugin::Exporter>(kVideoExporter);
    ASSERT_TRUE(exporter) << exporter.error().message;
    exporter_ = *exporter;
    dir_ =
        fs::temp_directory_path() / ("signwright-video-" + std::to_string(::getpid()) + "-" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    exporter_.reset();
    fs::remove_all(dir_);
  }

  plugin::ExportKind kind(const std::string& id) {
    auto found = plugin::findExportKind(exporter_->kinds(), id);
    EXPECT_TRUE(found) << found.error().message;
    return found ? *found : plugin::ExportKind{};
  }

  plugin::ExportClip clip(const std::string& kindId, int frames, double fps, int width, int height,
                          nlohmann::ordered_json options = {}) {
    plugin::ExportClip c;
    c.title = "MOVING SQUARE";
    c.fps = fps;
    c.width = width;
    c.height = height;
    c.postures.assign(static_cast<std::size_t>(frames), Posture::neutral());
    c.cameras.assign(static_cast<std::size_t>(frames), plugin::Camera{});
    c.bodyModel = &body_;
    auto completed = plugin::completeExportOptions(kind(kindId), options);
    EXPECT_TRUE(completed) << completed.error().message;
    if (completed) c.options = *completed;
    return c;
  }

  // Writes the clip's frames through the plugin's sink.
  Status write(const plugin::ExportClip& c, const std::string& kindId, const fs::path& path) {
    auto sink = exporter_->openFrames(c, kindId, path);
    if (!sink) return sink.error();
    for (std::size_t f = 0; f < c.postures.size(); ++f) {
      if (Status added = (*sink)->add(syntheticFrame(c.width, c.height, static_cast<int>(f)));
          !added.ok()) {
        return added;
      }
    }
    return (*sink)->finish();
  }

  static nlohmann::json probe(const fs::path& file) { return test::probeVideo(file); }
  static std::vector<std::uint8_t> decodeFrame(const fs::path& file, int index,
                                               const fs::path& rawFile) {
    return test::decodeVideoFrame(file, index, rawFile);
  }

  static void expectColour(const std::vector<std::uint8_t>& rgb, int width, int x, int y, Colour c,
                           int tolerance) {
    const std::size_t at = (static_cast<std::size_t>(y) * width + x) * 3;
    ASSERT_LT(at + 2, rgb.size());
    EXPECT_NEAR(rgb[at], c.r, tolerance) << "red at " << x << "," << y;
    EXPECT_NEAR(rgb[at + 1], c.g, tolerance) << "green at " << x << "," << y;
    EXPECT_NEAR(rgb[at + 2], c.b, tolerance) << "blue at " << x << "," << y;
  }

  // The square of frame `frame` where it was drawn: inside and just outside each edge.
  void expectSquare(const fs::path& file, int frame, int width, int height, int tolerance) {
    const std::vector<std::uint8_t> rgb = decodeFrame(file, frame, dir_ / "frame.rgb");
    ASSERT_EQ(rgb.size(), static_cast<std::size_t>(width * height * 3));
    const int x = squareX(frame), y = squareY(frame);
    expectColour(rgb, width, x + kSquareSize / 2, y + kSquareSize / 2, kSquare, tolerance);
    expectColour(rgb, width, x + 3, y + 3, kSquare, tolerance);
    expectColour(rgb, width, x + kSquareSize - 4, y + kSquareSize - 4, kSquare, tolerance);
    expectColour(rgb, width, x - 4, y + kSquareSize / 2, kBackground, tolerance);
    expectColour(rgb, width, x + kSquareSize + 3, y + kSquareSize / 2, kBackground, tolerance);
    expectColour(rgb, width, x + kSquareSize / 2, y - 4, kBackground, tolerance);
    expectColour(rgb, width, x + kSquareSize / 2, y + kSquareSize + 3, kBackground, tolerance);
  }

  static std::vector<std::uint8_t> bytes(const fs::path& file) { return test::fileBytes(file); }

  static std::size_t threadCount() {
    std::size_t count = 0;
    for (const auto& entry : fs::directory_iterator("/proc/self/task")) {
      (void)entry;
      ++count;
    }
    return count;
  }

  NoBody body_;
  std::unique_ptr<plugin::PluginRegistry> registry_;
  std::shared_ptr<plugin::Exporter> exporter_;
  fs::path dir_;
};

#define SKIP_WITHOUT_FFMPEG()      \
  if (test::videoReadersMissing()) \
  GTEST_SKIP() << "ffprobe and ffmpeg are needed to read the files back"

TEST_F(VideoExport, ThePluginOffersTheFourFrameKinds) {
  const auto kinds = exporter_->kinds();
  ASSERT_EQ(kinds.size(), 4u);
  EXPECT_EQ(kinds[0].file.id, "mp4");
  EXPECT_EQ(kinds[1].file.id, "webm");
  EXPECT_EQ(kinds[2].file.id, "gif");
  EXPECT_EQ(kinds[3].file.id, "png");
  for (const auto& k : kinds) EXPECT_EQ(k.input, plugin::ExportInput::Frames) << k.file.id;
  EXPECT_EQ(kinds[3].destination, plugin::ExportDestination::Folder);
  EXPECT_TRUE(plugin::validateExportKinds(kinds).ok());
}

TEST_F(VideoExport, Mp4IsH264InYuv420AtTheClipsRateWithTheIndexFirst) {
  SKIP_WITHOUT_FFMPEG();
  const fs::path file = dir_ / "square.mp4";
  const auto c = clip("mp4", 64, 25.0, 320, 240);
  ASSERT_TRUE(write(c, "mp4", file).ok());
  const nlohmann::json info = probe(file);
  ASSERT_EQ(test::streamSummary(info), "h264 yuv420p 320x240, 64 frames") << info.dump();
  const auto& video = info["streams"][0];
  EXPECT_EQ(video["r_frame_rate"], "25/1");
  EXPECT_EQ(video["color_space"], "bt709");
  EXPECT_NEAR(test::probedDuration(info), 64 / 25.0, 1 / 25.0);
  EXPECT_NEAR(std::stod(video["duration"].get<std::string>()), 64 / 25.0, 1 / 25.0);
  EXPECT_EQ(info["format"]["tags"]["title"], "MOVING SQUARE");
  // +faststart: the index (moov) before the media data (mdat), so a browser plays while it loads.
  const std::vector<std::string> boxes = test::topLevelBoxes(bytes(file));
  ASSERT_FALSE(boxes.empty());
  EXPECT_EQ(boxes.front(), "ftyp");
  EXPECT_EQ(test::indexBeforeMedia(bytes(file)), std::optional<bool>(true));
  expectSquare(file, 0, 320, 240, 10);
  expectSquare(file, 40, 320, 240, 10);
}

TEST_F(VideoExport, Mp4AtAFractionalRateKeepsItExactly) {
  SKIP_WITHOUT_FFMPEG();
  const fs::path file = dir_ / "ntsc.mp4";
  const double fps = 30000.0 / 1001.0;
  ASSERT_TRUE(write(clip("mp4", 30, fps, 160, 120), "mp4", file).ok());
  const nlohmann::json info = probe(file);
  ASSERT_EQ(test::streamSummary(info), "h264 yuv420p 160x120, 30 frames") << info.dump();
  EXPECT_EQ(info["streams"][0]["r_frame_rate"], "30000/1001");
  EXPECT_NEAR(test::probedDuration(info), 30 / fps, 1 / fps);
}

TEST_F(VideoExport, Mp4OfAnOddSizeIsPaddedToTheNextEvenOne) {
  SKIP_WITHOUT_FFMPEG();
  const fs::path file = dir_ / "odd.mp4";
  ASSERT_TRUE(write(clip("mp4", 10, 25.0, 161, 121), "mp4", file).ok());
  EXPECT_EQ(test::streamSummary(probe(file)), "h264 yuv420p 162x122, 10 frames");
  // The added column and row repeat the last ones: the ramp's end in the bottom right corner.
  const std::vector<std::uint8_t> rgb = decodeFrame(file, 5, dir_ / "odd.rgb");
  ASSERT_EQ(rgb.size(), 162u * 122u * 3u);
  expectColour(rgb, 162, 161, 121, Colour{160 * 255 / 161, 128, 255 - 160 * 255 / 161}, 12);
  expectColour(rgb, 162, 161, 40, kBackground, 10);
}

TEST_F(VideoExport, WebmIsVp9InYuv420) {
  SKIP_WITHOUT_FFMPEG();
  const fs::path file = dir_ / "square.webm";
  ASSERT_TRUE(write(clip("webm", 64, 25.0, 320, 240), "webm", file).ok());
  const nlohmann::json info = probe(file);
  ASSERT_EQ(test::streamSummary(info), "vp9 yuv420p 320x240, 64 frames") << info.dump();
  EXPECT_EQ(info["streams"][0]["r_frame_rate"], "25/1");
  EXPECT_NEAR(test::probedDuration(info), 64 / 25.0, 1 / 25.0);
  expectSquare(file, 0, 320, 240, 12);
  expectSquare(file, 50, 320, 240, 12);
}

TEST_F(VideoExport, GifLoopsForeverWithOnePaletteAndTheClipsDuration) {
  SKIP_WITHOUT_FFMPEG();
  const fs::path file = dir_ / "square.gif";
  ASSERT_TRUE(write(clip("gif", 64, 25.0, 320, 240), "gif", file).ok());
  const nlohmann::json info = probe(file);
  // FFmpeg's GIF decoder gives BGRA.
  ASSERT_EQ(test::streamSummary(info), "gif bgra 320x240, 64 frames") << info.dump();
  EXPECT_NEAR(test::probedDuration(info), 64 / 25.0, 1 / 25.0);
  // The application extension NETSCAPE2.0 with loop count 0: forever.
  EXPECT_EQ(test::gifLoopCount(bytes(file)), std::optional<int>(0));
  // Flat colours are in the palette exactly.
  expectSquare(file, 0, 320, 240, 2);
  expectSquare(file, 63, 320, 240, 2);
}

TEST_F(VideoExport, GifAtSixtyFramesASecondKeepsItsDuration) {
  SKIP_WITHOUT_FFMPEG();
  // A GIF delay under 2 hundredths is played as 10: such frames are left out, the duration kept.
  const fs::path file = dir_ / "fast.gif";
  ASSERT_TRUE(write(clip("gif", 60, 60.0, 160, 120), "gif", file).ok());
  const nlohmann::json info = probe(file);
  ASSERT_TRUE(info.contains("streams")) << info.dump();
  EXPECT_NEAR(test::probedDuration(info), 1.0, 1 / 60.0);
  const int frames = std::stoi(info["streams"][0]["nb_read_frames"].get<std::string>());
  EXPECT_GE(frames, 30);
  EXPECT_LE(frames, 50);
}

TEST_F(VideoExport, PngFramesAreNamedByThePatternAndDecodeToTheClipsSize) {
  SKIP_WITHOUT_FFMPEG();
  const fs::path folder = dir_ / "frames";
  fs::create_directories(folder);
  ASSERT_TRUE(
      write(clip("png", 12, 25.0, 320, 240, {{"pattern", "sq-%03d.png"}}), "png", folder).ok());
  const std::vector<std::string> names = test::sortedFileNames(folder);
  ASSERT_EQ(names.size(), 12u);
  EXPECT_EQ(names.front(), "sq-000.png");
  EXPECT_EQ(names.back(), "sq-011.png");
  for (const std::string& name : {std::string("sq-000.png"), std::string("sq-011.png")}) {
    // RGB: the frames are opaque.
    EXPECT_EQ(test::streamSummary(probe(folder / name)), "png rgb24 320x240, 1 frames");
  }
  // Lossless: frame 11 exactly as drawn.
  const std::vector<std::uint8_t> rgb = decodeFrame(folder / "sq-011.png", 0, dir_ / "png.rgb");
  const plugin::Image drawn = syntheticFrame(320, 240, 11);
  ASSERT_EQ(rgb.size(), 320u * 240u * 3u);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < 320u * 240u; ++i) {
    for (std::size_t a = 0; a < 3; ++a) differing += rgb[i * 3 + a] != drawn.rgba[i * 4 + a];
  }
  EXPECT_EQ(differing, 0u);
}

TEST_F(VideoExport, ABadPatternIsRefusedWhenTheSinkOpens) {
  const fs::path folder = dir_ / "frames";
  fs::create_directories(folder);
  auto sink = exporter_->openFrames(clip("png", 3, 25.0, 32, 32, {{"pattern", "frame.png"}}), "png",
                                    folder);
  ASSERT_FALSE(sink);
  EXPECT_NE(sink.error().message.find("option pattern: 'frame.png' has no frame number"),
            std::string::npos)
      << sink.error().message;
  auto twice = exporter_->openFrames(clip("png", 3, 25.0, 32, 32, {{"pattern", "%d-%d.png"}}),
                                     "png", folder);
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.error().message.find("more than one"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST_F(VideoExport, AQualityOutOfItsRangeIsRefusedBeforeAnyWork) {
  auto options = plugin::completeExportOptions(kind("mp4"), {{"quality", 60}});
  ASSERT_FALSE(options);
  EXPECT_NE(options.error().message.find("option quality"), std::string::npos);
  // A lower CRF gives a larger file.
  SKIP_WITHOUT_FFMPEG();
  ASSERT_TRUE(
      write(clip("mp4", 20, 25.0, 320, 240, {{"quality", 10}}), "mp4", dir_ / "a.mp4").ok());
  ASSERT_TRUE(
      write(clip("mp4", 20, 25.0, 320, 240, {{"quality", 35}}), "mp4", dir_ / "b.mp4").ok());
  EXPECT_GT(fs::file_size(dir_ / "a.mp4"), fs::file_size(dir_ / "b.mp4"));
}

TEST_F(VideoExport, TheMp4OptionsReachTheEncoder) {
  auto preset = plugin::completeExportOptions(kind("mp4"), {{"preset", "fastest"}});
  ASSERT_FALSE(preset);
  EXPECT_NE(preset.error().message.find("option preset"), std::string::npos);
  // x264 writes its settings into the stream (an SEI message): "crf=27.0", and the preset's
  // choices (ultrafast turns CABAC off; veryfast keeps it, with subpixel refinement 2).
  auto settings = [&](const nlohmann::ordered_json& options, const std::string& name) {
    EXPECT_TRUE(write(clip("mp4", 8, 25.0, 160, 120, options), "mp4", dir_ / name).ok());
    const std::vector<std::uint8_t> data = bytes(dir_ / name);
    const std::string text(data.begin(), data.end());
    const auto at = text.find("options: ");
    return at == std::string::npos ? std::string() : text.substr(at, text.find('\0', at) - at);
  };
  const std::string fast = settings({{"preset", "ultrafast"}, {"quality", 27}}, "fast.mp4");
  EXPECT_NE(fast.find(" cabac=0 "), std::string::npos) << fast;
  EXPECT_NE(fast.find(" crf=27.0 "), std::string::npos) << fast;
  const std::string usual = settings({}, "usual.mp4");
  EXPECT_NE(usual.find(" cabac=1 "), std::string::npos) << usual;
  EXPECT_NE(usual.find(" subme=2 "), std::string::npos) << usual;
  EXPECT_NE(usual.find(" crf=20.0 "), std::string::npos) << usual;
}

TEST_F(VideoExport, AWriteFailureComesBackNamingTheFileAndTheReason) {
  // The device that is always full. The MP4 muxer flushes its header at once, so that fails when
  // the sink opens; WebM (clusters) and GIF (the palette waits for every frame) first write when
  // they finish, on the sink's thread, and finish() answers the failure.
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full to write to";
  auto expectFull = [](const Error& error) {
    EXPECT_EQ(error.message.rfind("/dev/full: ", 0), 0u) << error.message;
    EXPECT_NE(error.message.find("No space left on device"), std::string::npos) << error.message;
  };
  auto mp4 = exporter_->openFrames(clip("mp4", 64, 25.0, 320, 240), "mp4", "/dev/full");
  ASSERT_FALSE(mp4);
  expectFull(mp4.error());
  for (const char* id : {"webm", "gif"}) {
    auto sink = exporter_->openFrames(clip(id, 64, 25.0, 320, 240), id, "/dev/full");
    ASSERT_TRUE(sink) << sink.error().message;
    for (int f = 0; f < 64; ++f) ASSERT_TRUE((*sink)->add(syntheticFrame(320, 240, f)).ok()) << id;
    const Status finished = (*sink)->finish();
    ASSERT_FALSE(finished.ok()) << id;
    expectFull(finished.error());
  }
}

TEST_F(VideoExport, AFileThatCannotBeCreatedFailsWhenTheSinkOpens) {
  auto sink = exporter_->openFrames(clip("mp4", 3, 25.0, 32, 32), "mp4",
                                    dir_ / "missing" / "folder" / "x.mp4");
  ASSERT_FALSE(sink);
  EXPECT_NE(sink.error().message.find("x.mp4: cannot be created"), std::string::npos)
      << sink.error().message;
}

TEST_F(VideoExport, ASinkDestroyedUnfinishedStopsItsThreads) {
  for (const char* id : {"mp4", "webm", "gif"}) {
    const std::size_t before = threadCount();
    const fs::path file = dir_ / (std::string("cancelled.") + id);
    {
      const auto c = clip(id, 64, 25.0, 320, 240);
      auto sink = exporter_->openFrames(c, id, file);
      ASSERT_TRUE(sink) << sink.error().message;
      EXPECT_GT(threadCount(), before) << id;
      for (int f = 0; f < 20; ++f) ASSERT_TRUE((*sink)->add(syntheticFrame(320, 240, f)).ok());
    }
    EXPECT_EQ(threadCount(), before) << id;
    // What is left is the host's to remove.
    EXPECT_TRUE(fs::remove(file)) << id;
  }
}

}  // namespace
}  // namespace signwright
