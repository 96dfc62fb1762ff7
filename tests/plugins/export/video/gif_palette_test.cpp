// The GIF palette: median cut over a clip's histogram and the dithering to it.
#include "signwright/export_video/gif_palette.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace signwright::export_video {
namespace {

std::vector<std::uint8_t> pixels(const std::vector<Rgb>& colours, std::size_t each) {
  std::vector<std::uint8_t> rgb;
  for (const Rgb& c : colours) {
    for (std::size_t i = 0; i < each; ++i) rgb.insert(rgb.end(), c.begin(), c.end());
  }
  return rgb;
}

bool contains(const std::vector<Rgb>& palette, const Rgb& colour) {
  return std::find(palette.begin(), palette.end(), colour) != palette.end();
}

TEST(GifPalette, FewColoursAreKeptExactly) {
  const std::vector<Rgb> colours = {{10, 20, 30}, {230, 180, 40}, {255, 255, 255}, {0, 0, 0}};
  ColourHistogram histogram;
  histogram.add(pixels(colours, 100));
  const std::vector<Rgb> palette = histogram.medianCut(256);
  EXPECT_EQ(palette.size(), colours.size());
  for (const Rgb& c : colours) EXPECT_TRUE(contains(palette, c));
  // Asked for fewer, the two that dominate the count stay apart.
  ColourHistogram weighted;
  weighted.add(pixels({{250, 0, 0}}, 1000));
  weighted.add(pixels({{0, 0, 250}}, 1000));
  weighted.add(pixels({{0, 0, 240}}, 1));
  const std::vector<Rgb> two = weighted.medianCut(2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_TRUE(contains(two, Rgb{250, 0, 0}));
}

TEST(GifPalette, AGradientIsCutIntoAtMost256ColoursSpreadOverIt) {
  ColourHistogram histogram;
  std::vector<std::uint8_t> rgb;
  for (int r = 0; r < 256; r += 2) {
    for (int g = 0; g < 256; g += 4) {
      rgb.insert(rgb.end(), {static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), 128});
    }
  }
  histogram.add(rgb);
  const std::vector<Rgb> palette = histogram.medianCut(256);
  EXPECT_EQ(palette.size(), 256u);
  // Every colour of the gradient finds an entry close to it.
  PaletteMapper mapper(palette);
  int worst = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    const Rgb& p = palette[mapper.nearest(rgb[i], rgb[i + 1], rgb[i + 2])];
    worst = std::max({worst, std::abs(p[0] - rgb[i]), std::abs(p[1] - rgb[i + 1])});
  }
  EXPECT_LE(worst, 16);
}

TEST(GifPalette, NearestIsExactAgainstAFullSearch) {
  std::vector<Rgb> palette;
  for (int i = 0; i < 200; ++i) {
    palette.push_back(Rgb{static_cast<std::uint8_t>((i * 73) % 256),
                          static_cast<std::uint8_t>((i * 151) % 256),
                          static_cast<std::uint8_t>((i * 29) % 256)});
  }
  PaletteMapper mapper(palette);
  for (int r = 0; r < 256; r += 7) {
    for (int g = 0; g < 256; g += 11) {
      for (int b = 0; b < 256; b += 13) {
        int best = 1 << 30;
        for (const Rgb& c : palette) {
          best = std::min(
              best, (c[0] - r) * (c[0] - r) + (c[1] - g) * (c[1] - g) + (c[2] - b) * (c[2] - b));
        }
        const Rgb& chosen = palette[mapper.nearest(r, g, b)];
        const int d = (chosen[0] - r) * (chosen[0] - r) + (chosen[1] - g) * (chosen[1] - g) +
                      (chosen[2] - b) * (chosen[2] - b);
        ASSERT_EQ(d, best) << r << "," << g << "," << b;
      }
    }
  }
}

TEST(GifPalette, DitheringKeepsPaletteColoursAndTheMeanOfOthers) {
  const std::vector<Rgb> palette = {{0, 0, 0}, {255, 255, 255}, {200, 30, 30}};
  PaletteMapper mapper(palette);
  const int width = 32, height = 16;
  // Left half: the palette's red, exactly; right half: mid grey, between black and white.
  std::vector<std::uint8_t> rgb;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (x < width / 2) {
        rgb.insert(rgb.end(), {200, 30, 30});
      } else {
        rgb.insert(rgb.end(), {128, 128, 128});
      }
    }
  }
  std::vector<std::uint8_t> indices(static_cast<std::size_t>(width * height));
  mapper.dither(rgb, width, height, indices);
  // The red half stays red; the grey half's mean is grey (error diffusion keeps local means).
  std::array<double, 3> sum{};
  int greys = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t index = indices[static_cast<std::size_t>(y * width + x)];
      if (x < width / 2 - 1) {
        EXPECT_EQ(index, 2) << x << "," << y;
      } else if (x >= width / 2 + 1) {
        for (std::size_t a = 0; a < 3; ++a) sum[a] += palette[index][a];
        ++greys;
      }
    }
  }
  for (std::size_t a = 0; a < 3; ++a) EXPECT_NEAR(sum[a] / greys, 128.0, 8.0) << a;
}

TEST(GifPalette, AColourCloseToAnEntryStaysCleanWhilePlainDitheringSpecklesIt) {
  // Two close greys; a surface of a grey between them, nearer the first, after a band of a colour
  // far from both, whose error would otherwise run into it.
  const std::vector<Rgb> palette = {{100, 100, 100}, {108, 108, 108}, {0, 0, 0}, {255, 255, 255}};
  const int width = 40, height = 20;
  std::vector<std::uint8_t> rgb;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (x < 8) {
        rgb.insert(rgb.end(), {180, 180, 180});
      } else {
        rgb.insert(rgb.end(), {102, 102, 102});
      }
    }
  }
  auto surfaceCounts = [&](int cleanDistance) {
    PaletteMapper mapper(palette);
    std::vector<std::uint8_t> indices(static_cast<std::size_t>(width * height));
    mapper.dither(rgb, width, height, indices, cleanDistance);
    std::array<int, 4> counts{};
    for (int y = 0; y < height; ++y) {
      for (int x = 8; x < width; ++x) ++counts[indices[static_cast<std::size_t>(y * width + x)]];
    }
    return counts;
  };
  const std::array<int, 4> clean = surfaceCounts(kCleanDistance);
  EXPECT_EQ(clean[0], (width - 8) * height);
  // Plain Floyd-Steinberg spreads the surface over both greys (and the band's error beyond).
  const std::array<int, 4> plain = surfaceCounts(0);
  EXPECT_GT(plain[1], (width - 8) * height / 10);
  EXPECT_LT(plain[0], (width - 8) * height);
  // The band, far from every entry, is still dithered (between the lighter grey and white).
  PaletteMapper mapper(palette);
  std::vector<std::uint8_t> indices(static_cast<std::size_t>(width * height));
  mapper.dither(rgb, width, height, indices);
  int whites = 0, band = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 1; x < 7; ++x, ++band)
      whites += indices[static_cast<std::size_t>(y * width + x)] == 3;
  }
  EXPECT_GT(whites, 0);
  EXPECT_LT(whites, band);
}

}  // namespace
}  // namespace signwright::export_video
