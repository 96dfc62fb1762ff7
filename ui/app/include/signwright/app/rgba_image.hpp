#pragma once
// Images composed without Qt: an 8-bit RGBA picture (rows from the top), composed into sheets and
// written as PNG (libpng, through the PNG writer of the SignWriting drawing library). The command
// line deliberately does not load Qt (the editor is a module of its own), so images and labels
// are drawn here.

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "signwright/kernel/result.hpp"

namespace signwright::app {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4

  RgbaImage() = default;
  RgbaImage(int w, int h, std::array<std::uint8_t, 4> fill);

  void set(int x, int y, std::array<std::uint8_t, 4> colour);  // ignores points outside
  std::array<std::uint8_t, 4> at(int x, int y) const;
  // Copies `source` with its top left corner at (x, y), clipped.
  void paste(const RgbaImage& source, int x, int y);
  void fillRect(int x, int y, int w, int h, std::array<std::uint8_t, 4> colour);
};

// Writes an RGBA PNG; the error names the file.
Status writePng(const std::filesystem::path& path, const RgbaImage& image);

}  // namespace signwright::app
