#pragma once
// Labels on composed images (contact sheets): a small pixel font drawn for Signwright, scaled
// by whole pixels, so a label looks the same on every machine.

#include <array>
#include <cstdint>
#include <string_view>

#include "signwright/app/rgba_image.hpp"

namespace signwright::app {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;

// Width in pixels of `text` at `scale` (one pixel column between characters).
int labelWidth(std::string_view text, int scale);
// Draws `text` with its top left corner at (x, y).
void drawLabel(RgbaImage& image, int x, int y, std::string_view text, int scale,
               std::array<std::uint8_t, 4> colour);

}  // namespace signwright::app
