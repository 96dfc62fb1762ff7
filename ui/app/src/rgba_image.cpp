#include "signwright/app/rgba_image.hpp"

#include <algorithm>
#include <cstring>

#include "signwright/notation/signwriting/drawing.hpp"

namespace signwright::app {

RgbaImage::RgbaImage(int w, int h, std::array<std::uint8_t, 4> fill) : width(w), height(h) {
  rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  for (std::size_t i = 0; i < rgba.size(); i += 4) std::memcpy(&rgba[i], fill.data(), 4);
}

void RgbaImage::set(int x, int y, std::array<std::uint8_t, 4> colour) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  std::memcpy(&rgba[(static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4],
              colour.data(), 4);
}

std::array<std::uint8_t, 4> RgbaImage::at(int x, int y) const {
  std::array<std::uint8_t, 4> c{};
  if (x < 0 || y < 0 || x >= width || y >= height) return c;
  std::memcpy(c.data(),
              &rgba[(static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4], 4);
  return c;
}

void RgbaImage::paste(const RgbaImage& source, int x, int y) {
  for (int row = 0; row < source.height; ++row) {
    const int ty = y + row;
    if (ty < 0 || ty >= height) continue;
    const int x0 = std::max(0, x), x1 = std::min(width, x + source.width);
    if (x1 <= x0) continue;
    std::memcpy(&rgba[(static_cast<std::size_t>(ty) * width + static_cast<std::size_t>(x0)) * 4],
                &source.rgba[(static_cast<std::size_t>(row) * source.width +
                              static_cast<std::size_t>(x0 - x)) *
                             4],
                static_cast<std::size_t>(x1 - x0) * 4);
  }
}

void RgbaImage::fillRect(int x, int y, int w, int h, std::array<std::uint8_t, 4> colour) {
  for (int row = std::max(0, y); row < std::min(height, y + h); ++row) {
    for (int column = std::max(0, x); column < std::min(width, x + w); ++column) {
      set(column, row, colour);
    }
  }
}

Status writePng(const std::filesystem::path& path, const RgbaImage& image) {
  return signwriting::writePngFile(path, image.width, image.height, image.rgba.data());
}

}  // namespace signwright::app
