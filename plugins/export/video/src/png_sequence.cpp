// PNG frames through libpng's simplified writing API (no setjmp error handling needed here).
#include "png_sequence.hpp"

#include <png.h>

#include <system_error>
#include <vector>

#include "signwright/export_video/frame_pattern.hpp"

namespace signwright::export_video {
namespace {

class PngSequence final : public FrameEncoder {
 public:
  PngSequence(std::filesystem::path folder, std::string pattern)
      : folder_(std::move(folder)), pattern_(std::move(pattern)) {}

  Status encode(const plugin::Image& frame) override {
    const std::filesystem::path path = folder_ / frameFileName(pattern_, number_);
    // Video frames are opaque: the alpha channel is dropped, as the video kinds drop it.
    const std::size_t pixels =
        static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height);
    rgb_.resize(pixels * 3);
    for (std::size_t i = 0; i < pixels; ++i) {
      rgb_[i * 3] = frame.rgba[i * 4];
      rgb_[i * 3 + 1] = frame.rgba[i * 4 + 1];
      rgb_[i * 3 + 2] = frame.rgba[i * 4 + 2];
    }
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = static_cast<png_uint_32>(frame.width);
    image.height = static_cast<png_uint_32>(frame.height);
    image.format = PNG_FORMAT_RGB;
    image.flags = PNG_IMAGE_FLAG_FAST;
    const int written =
        png_image_write_to_file(&image, path.c_str(), 0, rgb_.data(), frame.width * 3, nullptr);
    std::string message = image.message;
    png_image_free(&image);
    if (written == 0) {
      return Error{path.string() + ": cannot be written (" + message + ")"};
    }
    ++number_;
    return {};
  }

  Status finish() override { return {}; }

 private:
  std::filesystem::path folder_;
  std::string pattern_;
  long long number_ = 0;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace

Result<std::unique_ptr<FrameEncoder>> openPngSequence(const std::filesystem::path& folder,
                                                      const std::string& pattern) {
  if (Status checked = checkFramePattern(pattern); !checked.ok()) return checked.error();
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    return Error{folder.string() + ": not a folder (a PNG sequence is written into one)"};
  }
  return std::unique_ptr<FrameEncoder>(std::make_unique<PngSequence>(folder, pattern));
}

}  // namespace signwright::export_video
