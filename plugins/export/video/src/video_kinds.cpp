// The exporter's kinds and how each opens its sink.
#include <string>

#include "libav_writer.hpp"
#include "png_sequence.hpp"
#include "signwright/export_video/frame_encoder.hpp"
#include "signwright/export_video/video_export.hpp"

namespace signwright::export_video {
namespace {

const std::vector<std::string> kDocumentFormats = {"signwright.posture/1", "signwright.gesture/1",
                                                   "signwright.sign/1", "signwright.text/1"};

plugin::ExportKind framesKind(std::string id, std::string name, std::string extension,
                              std::string mediaType) {
  plugin::ExportKind kind;
  kind.file.id = std::move(id);
  kind.file.name = std::move(name);
  kind.file.extensions = {std::move(extension)};
  kind.file.mediaType = std::move(mediaType);
  kind.file.documentFormats = kDocumentFormats;
  kind.input = plugin::ExportInput::Frames;
  return kind;
}

plugin::ExportOption qualityOption(int maximum, int value, const std::string& scale) {
  plugin::ExportOption option;
  option.name = "quality";
  option.description = "the encoder's constant rate factor (CRF), 0 to " + std::to_string(maximum) +
                       ": lower is sharper and larger (" + scale + ")";
  option.rule.type = plugin::SettingType::Integer;
  option.rule.min = 0;
  option.rule.max = maximum;
  option.value = value;
  return option;
}

plugin::ExportOption choiceOption(std::string name, std::string description,
                                  std::vector<std::string> values, std::string value) {
  plugin::ExportOption option;
  option.name = std::move(name);
  option.description = std::move(description);
  option.rule.type = plugin::SettingType::String;
  option.rule.values = std::move(values);
  option.value = std::move(value);
  return option;
}

}  // namespace

std::vector<plugin::ExportKind> videoExportKinds() {
  plugin::ExportKind mp4 = framesKind("mp4", "MP4 video (H.264)", ".mp4", "video/mp4");
  mp4.options.push_back(qualityOption(51, kDefaultMp4Quality, "x264's scale; 18 looks lossless"));
  mp4.options.push_back(
      choiceOption("preset", "x264's speed preset: slower ones compress better and take longer",
                   {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow",
                    "slower", "veryslow"},
                   kDefaultMp4Preset));
  plugin::ExportKind webm = framesKind("webm", "WebM video (VP9)", ".webm", "video/webm");
  webm.options.push_back(qualityOption(63, kDefaultWebmQuality, "libvpx's scale"));
  plugin::ExportOption speed;
  speed.name = "speed";
  speed.description =
      "libvpx's cpu-used in its good-quality mode, 0 to 5: higher encodes faster, the file a "
      "little larger";
  speed.rule.type = plugin::SettingType::Integer;
  speed.rule.min = 0;
  speed.rule.max = 5;
  speed.value = kDefaultWebmSpeed;
  webm.options.push_back(speed);
  plugin::ExportKind gif = framesKind("gif", "Animated GIF (loops)", ".gif", "image/gif");
  plugin::ExportKind png = framesKind("png", "PNG images, one per frame", ".png", "image/png");
  png.destination = plugin::ExportDestination::Folder;
  plugin::ExportOption pattern;
  pattern.name = "pattern";
  pattern.description =
      "the frames' file names, with one printf-style frame number from 0 (%d, %05d)";
  pattern.rule.type = plugin::SettingType::String;
  pattern.value = "frame_%05d.png";
  png.options.push_back(pattern);
  return {mp4, webm, gif, png};
}

Result<std::unique_ptr<plugin::FrameSink>> openVideoSink(const plugin::ExportClip& clip,
                                                         const plugin::ExportKind& kind,
                                                         const std::filesystem::path& path) {
  Result<std::unique_ptr<FrameEncoder>> encoder = Error{"unknown kind '" + kind.file.id + "'"};
  if (kind.file.id == "png") {
    encoder = openPngSequence(path, clip.options.value("pattern", std::string("frame_%05d.png")));
  } else {
    VideoSettings settings;
    settings.fps = clip.fps;
    settings.width = clip.width;
    settings.height = clip.height;
    settings.title = clip.title;
    if (kind.file.id == "mp4") {
      settings.codec = VideoCodec::H264;
      settings.quality = clip.options.value("quality", kDefaultMp4Quality);
      settings.preset = clip.options.value("preset", std::string(kDefaultMp4Preset));
    } else if (kind.file.id == "webm") {
      settings.codec = VideoCodec::Vp9;
      settings.quality = clip.options.value("quality", kDefaultWebmQuality);
      settings.speed = clip.options.value("speed", kDefaultWebmSpeed);
    } else if (kind.file.id == "gif") {
      settings.codec = VideoCodec::Gif;
    } else {
      return encoder.error();
    }
    encoder = openVideoFile(path, settings);
  }
  if (!encoder) return encoder.error();
  return threadedSink(std::move(encoder).value(), clip.width, clip.height);
}

}  // namespace signwright::export_video
