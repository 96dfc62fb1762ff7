#pragma once
// One palette for a whole clip: a histogram of every frame's colours, cut into at most 256 boxes
// by median cut, and each frame mapped to it with Floyd-Steinberg error diffusion that leaves
// clean what the palette already holds: a pixel whose colour is within kCleanDistance of an entry
// takes that entry and passes no error on. Flat and gently shaded surfaces (the signer's skin and
// clothes, the background) stay free of dither noise, and the error of a moving hand does not
// spill into the still pixels after it, which would make them shimmer from frame to frame.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace signwright::export_video {

using Rgb = std::array<std::uint8_t, 3>;

// The squared RGB distance within which a pixel is taken as its nearest entry undithered: 3 levels
// a channel, below what the eye tells apart on a screen.
inline constexpr int kCleanDistance = 27;

// Colour counts at 5 bits per channel, with each cell's exact colour sums for the boxes' means.
class ColourHistogram {
 public:
  ColourHistogram();
  // Counts `pixels` (RGB, 3 bytes each).
  void add(std::span<const std::uint8_t> rgb);
  // At most `colours` colours (>= 1): each box's mean, boxes split at the weighted median of their
  // longest side. Cells that hold one colour give it exactly; fewer distinct cells than `colours`
  // give one colour each. Empty histogram: one black colour.
  std::vector<Rgb> medianCut(std::size_t colours) const;

 private:
  struct Cell {
    std::uint64_t count = 0;
    std::array<std::uint64_t, 3> sum{};
  };
  std::vector<Cell> cells_;
};

// Maps colours to a palette's nearest entry (squared RGB distance, exact).
class PaletteMapper {
 public:
  explicit PaletteMapper(std::vector<Rgb> palette);
  const std::vector<Rgb>& palette() const { return palette_; }
  std::uint8_t nearest(int r, int g, int b);
  // The squared distance from the colour to entry `index`.
  int distance(std::uint8_t index, int r, int g, int b) const;
  // `rgb` (width x height, 3 bytes a pixel, rows from the top) dithered into palette indices, rows
  // in alternating directions; pixels within `cleanDistance` (squared) of an entry take it and
  // pass no error on (0: plain Floyd-Steinberg, every pixel dithered).
  void dither(std::span<const std::uint8_t> rgb, int width, int height,
              std::span<std::uint8_t> indices, int cleanDistance = kCleanDistance);

 private:
  std::span<const std::uint8_t> candidates(int cell);
  std::vector<Rgb> palette_;
  // For each 5-bit cell, the entries that can be nearest to a colour in it (computed when first
  // needed): candidateStart_[cell] .. + candidateCount_[cell] in candidateList_.
  std::vector<std::uint32_t> candidateStart_;
  std::vector<std::uint16_t> candidateCount_;
  std::vector<std::uint8_t> candidateList_;
  // The colours looked up last, by a hash of the colour: cacheKeys_ holds the colour (0xRRGGBB,
  // or kNoColour), cacheIndices_ its entry. Rendered frames repeat their colours a lot.
  static constexpr std::uint32_t kNoColour = 0xFFFFFFFFu;
  std::vector<std::uint32_t> cacheKeys_;
  std::vector<std::uint8_t> cacheIndices_;
  std::vector<int> errors_;
};

}  // namespace signwright::export_video
