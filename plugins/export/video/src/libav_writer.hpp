#pragma once
// Video files through FFmpeg's libraries: H.264 in MP4, VP9 in WebM, GIF.

#include <filesystem>
#include <memory>
#include <string>

#include "signwright/export_video/frame_encoder.hpp"

namespace signwright::export_video {

enum class VideoCodec { H264, Vp9, Gif };

struct VideoSettings {
  VideoCodec codec = VideoCodec::H264;
  double fps = 30.0;
  int width = 640;
  int height = 480;
  int quality = 20;                 // H.264 and VP9: the CRF; GIF: unused
  std::string preset = "veryfast";  // H.264: x264's preset
  int speed = 5;                    // VP9: libvpx's cpu-used
  int threads = 2;                  // the encoder's own threads (H.264, VP9)
  std::string title;                // the file's title metadata; empty: none
};

// Creates the file and writes its header (MP4 writes its index at the end and moves it to the
// front: "+faststart"). H.264 needs an even size: an odd width or height is padded by one column
// or row repeating the last one, so the file is that much larger.
Result<std::unique_ptr<FrameEncoder>> openVideoFile(const std::filesystem::path& path,
                                                    const VideoSettings& settings);

}  // namespace signwright::export_video
