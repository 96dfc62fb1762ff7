// Drawing SignWriting with the Sutton SignWriting fonts: the fonts cover ISWA 2010, ink lands
// where the coordinates say, SVG structure and viewBox (compared with what the fonts' own package,
// @sutton-signwriting/font-ttf, writes for the specification's example sign), colours, errors.
#include <gtest/gtest.h>

#include <png.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "signwright/notation/signwriting/drawing.hpp"
#include "signwright/notation/signwriting/iswa2010.hpp"

namespace sw = signwright::signwriting;
namespace fs = std::filesystem;

namespace {

// The specification's example sign (draft-slevinski-formal-signwriting): two index-finger hands
// with two movement arrows.
constexpr const char* kExample =
    "AS10011S10019S2e704S2e748M525x535S2e748483x510S10011501x466S2e704510x500S10019476x475";

const sw::SuttonFonts& fonts() {
  static sw::SuttonFonts opened = [] {
    auto result = sw::SuttonFonts::open(SIGNWRIGHT_SUTTON_FONTS_DIR);
    if (!result) {
      ADD_FAILURE() << result.error().message;
      std::abort();
    }
    return std::move(result).value();
  }();
  return opened;
}

sw::Drawing layout(const std::string& text, const sw::DrawOptions& options = {}) {
  sw::SignText parsed;
  const auto error = sw::parseText(text, parsed);
  EXPECT_FALSE(error) << text << ": " << (error ? error->reason : "");
  auto drawing = sw::layoutText(parsed, fonts(), options);
  EXPECT_TRUE(drawing.ok()) << (drawing.ok() ? "" : drawing.error().message);
  return drawing.ok() ? std::move(drawing).value() : sw::Drawing{};
}

// Reads a PNG file back with libpng (RGBA 8-bit), so the checks see what was written.
sw::RgbaPicture readPng(const fs::path& path) {
  sw::RgbaPicture picture;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return picture;
  image.format = PNG_FORMAT_RGBA;
  picture.width = static_cast<int>(image.width);
  picture.height = static_cast<int>(image.height);
  picture.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, picture.rgba.data(), 0, nullptr)) return {};
  return picture;
}

sw::RgbaPicture drawnPng(const std::string& text, double scale,
                         const sw::DrawOptions& options = {}) {
  const sw::Drawing drawing = layout(text, options);
  const fs::path path =
      fs::temp_directory_path() / ("sw_drawing_test_" + std::to_string(::getpid()) + ".png");
  const auto written = sw::writePngFile(path, sw::rasterise(drawing, fonts(), scale));
  EXPECT_TRUE(written.ok()) << (written.ok() ? "" : written.error().message);
  sw::RgbaPicture picture = readPng(path);
  fs::remove(path);
  return picture;
}

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // inclusive pixel bounds of the ink
  bool empty() const { return x1 < 0; }
};

// The pixels with any opacity within [x0, x1) x [y0, y1).
Box inkBox(const sw::RgbaPicture& picture, int x0 = 0, int y0 = 0, int x1 = 1 << 30,
           int y1 = 1 << 30) {
  Box box;
  for (int y = std::max(0, y0); y < std::min(picture.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(picture.width, x1); ++x) {
      if (picture.at(x, y).a < 128) continue;
      box.x0 = std::min(box.x0, x);
      box.y0 = std::min(box.y0, y);
      box.x1 = std::max(box.x1, x);
      box.y1 = std::max(box.y1, y);
    }
  }
  return box;
}

int countPixels(const sw::RgbaPicture& picture, sw::Rgba colour) {
  int count = 0;
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x) count += picture.at(x, y) == colour ? 1 : 0;
  return count;
}

// Checks that every element is closed in order and every attribute value is quoted; answers the
// problem or "".
std::string xmlProblem(const std::string& text) {
  std::vector<std::string> open;
  std::size_t pos = 0;
  while ((pos = text.find('<', pos)) != std::string::npos) {
    const std::size_t end = text.find('>', pos);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(pos);
    const std::string tag = text.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty()) return "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1))
        return "unbalanced </" + tag.substr(1) + ">";
      open.pop_back();
      continue;
    }
    static const std::regex element(R"(^([A-Za-z][\w:-]*)(\s+[\w:-]+="[^"<>]*")*\s*/?$)");
    std::smatch match;
    if (!std::regex_match(tag, match, element)) return "malformed tag <" + tag.substr(0, 60) + ">";
    if (tag.back() != '/') open.push_back(match[1]);
  }
  if (!open.empty()) return "unclosed <" + open.back() + ">";
  return "";
}

}  // namespace

TEST(SuttonFonts, EveryIswa2010KeyHasALineAndAFillGlyphAndNoOtherKeyHasOne) {
  int keys = 0, withFill = 0;
  for (std::uint16_t base = sw::kFirstBase; base <= sw::kLastBase; ++base) {
    for (std::uint8_t fill = 0; fill < 6; ++fill) {
      for (std::uint8_t rotation = 0; rotation < 16; ++rotation) {
        const sw::SymbolKey key{base, fill, rotation};
        const bool valid = sw::isIswa2010(key);
        ASSERT_EQ(fonts().hasLineGlyph(key), valid) << sw::keyText(key);
        if (!valid) continue;
        ++keys;
        withFill += fonts().hasFillGlyph(key) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(keys, static_cast<int>(sw::kIswa2010SymbolCount));
  EXPECT_EQ(withFill, keys);
}

TEST(SuttonFonts, SymbolSizesAreThoseOfTheSymbolSet) {
  // S10000 (index finger, palm facing) is 15 x 30 units, the head S2ff00 36 x 36 in the ISWA 2010
  // symbol sizes; the font's ink may stop a unit short of the nominal size.
  const auto hand = fonts().symbolSize(*sw::parseKey("S10000"));
  ASSERT_TRUE(hand);
  EXPECT_EQ((*hand)[0], 15);
  EXPECT_EQ((*hand)[1], 30);
  const auto head = fonts().symbolSize(*sw::parseKey("S2ff00"));
  ASSERT_TRUE(head);
  EXPECT_NEAR((*head)[0], 36, 1);
  EXPECT_NEAR((*head)[1], 36, 1);
}

TEST(SuttonFonts, AMissingFontNamesTheFileLookedFor) {
  const fs::path empty = fs::temp_directory_path() / ("sw_no_fonts_" + std::to_string(::getpid()));
  fs::create_directories(empty);
  auto opened = sw::SuttonFonts::open(empty);
  ASSERT_FALSE(opened.ok());
  EXPECT_NE(opened.error().message.find((empty / "SuttonSignWritingLine.ttf").string()),
            std::string::npos)
      << opened.error().message;
  // With the line font there, the fill font is the one missing.
  fs::copy_file(fs::path(SIGNWRIGHT_SUTTON_FONTS_DIR) / "SuttonSignWritingLine.ttf",
                empty / "SuttonSignWritingLine.ttf");
  opened = sw::SuttonFonts::open(empty);
  ASSERT_FALSE(opened.ok());
  EXPECT_NE(opened.error().message.find("SuttonSignWritingFill.ttf"), std::string::npos)
      << opened.error().message;
  // A file that is no font.
  std::ofstream(empty / "SuttonSignWritingFill.ttf") << "not a font";
  opened = sw::SuttonFonts::open(empty);
  ASSERT_FALSE(opened.ok());
  EXPECT_NE(opened.error().message.find("cannot read"), std::string::npos);
  fs::remove_all(empty);

  auto found = sw::findSuttonFonts(std::nullopt, {empty});
  ASSERT_FALSE(found.ok());
  EXPECT_NE(
      found.error().message.find(
          (empty / "sw_notation_signwriting" / "fonts" / "SuttonSignWritingLine.ttf").string()),
      std::string::npos)
      << found.error().message;
  EXPECT_TRUE(sw::findSuttonFonts(fs::path(SIGNWRIGHT_SUTTON_FONTS_DIR), {}).ok());
}

TEST(Layout, OneSignKeepsItsBoxAsSuttonsPackageDoes) {
  // @sutton-signwriting/font-ttf's fsw.signSvg documents for this sign: width 49, height 69,
  // viewBox "476 466 49 69", and each symbol at translate(x,y) of its coordinate.
  const sw::Drawing drawing = layout(kExample);
  EXPECT_EQ(drawing.left, 476);
  EXPECT_EQ(drawing.top, 466);
  EXPECT_EQ(drawing.width, 49);
  EXPECT_EQ(drawing.height, 69);
  ASSERT_EQ(drawing.symbols.size(), 4u);
  EXPECT_EQ(sw::keyText(drawing.symbols[0].key), "S2e748");
  EXPECT_EQ(drawing.symbols[0].x, 483);
  EXPECT_EQ(drawing.symbols[0].y, 510);

  const std::string svg = sw::drawingSvg(drawing, fonts());
  EXPECT_EQ(xmlProblem(svg), "");
  EXPECT_NE(svg.find("width=\"49\" height=\"69\" viewBox=\"476 466 49 69\""), std::string::npos);
  std::size_t groups = 0;
  for (std::size_t at = 0; (at = svg.find("<g class=\"symbol\"", at)) != std::string::npos; ++at)
    ++groups;
  EXPECT_EQ(groups, 4u);
  EXPECT_NE(svg.find("data-key=\"S10011\" transform=\"translate(501 466)\""), std::string::npos);
  // Self-contained: outlines, no text and no font reference.
  EXPECT_EQ(svg.find("<text"), std::string::npos);
  EXPECT_EQ(svg.find("font-family"), std::string::npos);
  EXPECT_NE(svg.find("<path class=\"line\" fill=\"#000000\" d=\"M"), std::string::npos);
  EXPECT_NE(svg.find("<path class=\"fill\" fill=\"#ffffff\" d=\"M"), std::string::npos);
}

TEST(Layout, PaddingAndZoomOfTheStyleGrowTheBox) {
  const sw::Drawing padded = layout("M525x535S2e748483x510S10011501x466-P10");
  EXPECT_EQ(padded.left, 473);
  EXPECT_EQ(padded.top, 456);
  EXPECT_EQ(padded.width, 42 + 20);
  EXPECT_EQ(padded.height, 69 + 20);
  const sw::Drawing zoomed = layout("M525x535S2e748483x510S10011501x466-Z2");
  EXPECT_EQ(zoomed.width, 84);
  EXPECT_EQ(zoomed.height, 138);
  EXPECT_EQ(zoomed.symbols[1].x, 483 + (501 - 483) * 2);
  EXPECT_EQ(zoomed.symbols[1].zoom, 2);
}

TEST(Layout, SignTextStacksSignsInAColumnOnTheirCentreLine) {
  sw::DrawOptions options;
  options.spacing = 20;
  const sw::Drawing drawing =
      layout("M514x514S14c20490x490 S38800464x496 M518x529S14c20482x471", options);
  ASSERT_EQ(drawing.items, 3u);
  ASSERT_EQ(drawing.symbols.size(), 3u);
  // x = 500 of every item is on one vertical line.
  const double line0 = drawing.symbols[0].x - (490 - 500);
  EXPECT_DOUBLE_EQ(drawing.symbols[1].x - (464 - 500), line0);
  EXPECT_DOUBLE_EQ(drawing.symbols[2].x - (482 - 500), line0);
  // One below the other, 20 units apart: the first sign is 24 high, the punctuation 8.
  EXPECT_DOUBLE_EQ(drawing.symbols[0].y, 0);
  EXPECT_DOUBLE_EQ(drawing.symbols[1].y, 24 + 20);
  EXPECT_DOUBLE_EQ(drawing.symbols[2].y, 24 + 20 + 8 + 20);
  EXPECT_DOUBLE_EQ(drawing.height, 24 + 20 + 8 + 20 + 58);
  EXPECT_DOUBLE_EQ(drawing.width, 72);  // the punctuation is the widest

  // Signs written right of the centre line: the picture is as wide as they are.
  const sw::Drawing right = layout("M530x520S10000515x490 M530x520S10000515x490", options);
  EXPECT_DOUBLE_EQ(right.width, 15);
  EXPECT_DOUBLE_EQ(right.symbols[0].x, 0);

  options.direction = sw::TextDirection::Row;
  const sw::Drawing row = layout("M514x514S14c20490x490 M518x529S14c20482x471", options);
  EXPECT_DOUBLE_EQ(row.symbols[0].x, 0);
  EXPECT_DOUBLE_EQ(row.symbols[1].x, 24 + 20);
  EXPECT_DOUBLE_EQ(row.symbols[0].y - (490 - 500), row.symbols[1].y - (471 - 500));
}

TEST(Raster, InkLandsWhereTheSymbolsCoordinatesSay) {
  // One symbol alone: S10000 is 15 x 30 units, so at 2 px per unit its ink fills 30 x 60 px.
  const sw::RgbaPicture alone = drawnPng("M515x530S10000500x500", 2.0);
  ASSERT_EQ(alone.width, 30);
  ASSERT_EQ(alone.height, 60);
  const Box single = inkBox(alone);
  ASSERT_FALSE(single.empty());
  EXPECT_LE(single.x0, 1);
  EXPECT_LE(single.y0, 1);
  EXPECT_GE(single.x1, 28);
  EXPECT_GE(single.y1, 58);

  // The same symbol twice, the second 30 units right and 50 down: its ink is the first's moved
  // by (60, 100) px, and nothing is drawn between them.
  const sw::RgbaPicture two = drawnPng("M545x580S10000500x500S10000530x550", 2.0);
  ASSERT_EQ(two.width, 90);
  ASSERT_EQ(two.height, 160);
  const Box first = inkBox(two, 0, 0, 45, 80);
  const Box second = inkBox(two, 45, 80, 90, 160);
  EXPECT_EQ(first.x0, single.x0);
  EXPECT_EQ(first.y0, single.y0);
  EXPECT_EQ(first.x1, single.x1);
  EXPECT_EQ(first.y1, single.y1);
  EXPECT_EQ(second.x0, single.x0 + 60);
  EXPECT_EQ(second.y0, single.y0 + 100);
  EXPECT_EQ(second.x1, single.x1 + 60);
  EXPECT_EQ(second.y1, single.y1 + 100);
  EXPECT_TRUE(inkBox(two, 31, 0, 59, 160).empty());
  EXPECT_TRUE(inkBox(two, 0, 61, 90, 99).empty());
}

TEST(Raster, TheFillIsWhiteInsideBlackLinesAndColoursApply) {
  // S10000: the palm (fill 0) is drawn hollow: white inside the black outline.
  sw::DrawOptions padded;
  padded.padding = 5;  // a margin without ink
  const sw::RgbaPicture plain = drawnPng("M515x530S10000500x500", 4.0, padded);
  EXPECT_GT(countPixels(plain, {255, 255, 255, 255}), 100);
  EXPECT_GT(countPixels(plain, {0, 0, 0, 255}), 100);
  EXPECT_EQ(plain.at(0, 0).a, 0);  // transparent outside the ink
  EXPECT_EQ(plain.width, (15 + 10) * 4);

  // D_line,fill_ of the style.
  const sw::RgbaPicture styled = drawnPng("M515x530S10000500x500-D_ff0000,00ff00_", 4.0);
  EXPECT_GT(countPixels(styled, {255, 0, 0, 255}), 100);
  EXPECT_GT(countPixels(styled, {0, 255, 0, 255}), 100);
  EXPECT_EQ(countPixels(styled, {0, 0, 0, 255}), 0);
  EXPECT_EQ(countPixels(styled, {255, 255, 255, 255}), 0);

  // The options, and a background.
  sw::DrawOptions options;
  options.line = {0, 0, 255, 255};
  options.fill = {255, 255, 0, 255};
  options.background = sw::Rgba{10, 20, 30, 255};
  options.padding = 5;
  const sw::RgbaPicture chosen = drawnPng("M515x530S10000500x500", 4.0, options);
  EXPECT_GT(countPixels(chosen, {0, 0, 255, 255}), 100);
  EXPECT_GT(countPixels(chosen, {255, 255, 0, 255}), 100);
  EXPECT_EQ(chosen.at(0, 0), (sw::Rgba{10, 20, 30, 255}));

  // Colorize: hands blue, movement red (the Sutton package's category colours).
  const sw::RgbaPicture colorized = drawnPng(std::string(kExample) + "-C", 4.0);
  EXPECT_GT(countPixels(colorized, {0, 0, 0xCC, 255}), 100);
  EXPECT_GT(countPixels(colorized, {0xCC, 0, 0, 255}), 100);
  // One symbol's own colour (D02_ = the second symbol, S10011).
  const sw::Drawing perSymbol = layout(std::string(kExample) + "--D02_00ff00_");
  EXPECT_EQ(perSymbol.symbols[1].line, (sw::Rgba{0, 255, 0, 255}));
  EXPECT_EQ(perSymbol.symbols[0].line, (sw::Rgba{0, 0, 0, 255}));
}

TEST(Colours, ReadsHexAndNamesAndRefusesTheRest) {
  EXPECT_EQ(sw::parseColour("#f00"), (sw::Rgba{255, 0, 0, 255}));
  EXPECT_EQ(sw::parseColour("0000cc"), (sw::Rgba{0, 0, 0xCC, 255}));
  EXPECT_EQ(sw::parseColour("Cyan"), (sw::Rgba{0, 255, 255, 255}));
  EXPECT_FALSE(sw::parseColour("#ff00"));
  EXPECT_FALSE(sw::parseColour("rebeccapurple-ish"));
  EXPECT_EQ(sw::colourText({0, 0, 0xCC, 255}), "#0000cc");

  sw::SignText text;
  ASSERT_FALSE(sw::parseText("M515x530S10000500x500-D_chartreusey_", text));
  auto drawing = sw::layoutText(text, fonts());
  ASSERT_FALSE(drawing.ok());
  EXPECT_NE(drawing.error().message.find("'chartreusey'"), std::string::npos)
      << drawing.error().message;
}

TEST(Png, AnUnwritableFileIsAnErrorNamingIt) {
  const sw::Drawing drawing = layout("M515x530S10000500x500");
  const auto written =
      sw::writePngFile("/nonexistent-folder/sign.png", sw::rasterise(drawing, fonts(), 1.0));
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.error().message.find("/nonexistent-folder/sign.png"), std::string::npos);
}
