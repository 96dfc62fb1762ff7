#pragma once
// Drawing SignWriting with the Sutton SignWriting fonts (npm @sutton-signwriting/font-ttf, MIT,
// Steve Slevinski), through FreeType, without Qt: the command line, the editor and the tests use
// the same layout and the same rasteriser.
//
// The fonts hold one glyph per ISWA 2010 symbol, the line at U+F0000 + id and the fill at
// U+100000 + id (id as SymbolKey::id()). A glyph is designed for a font size of 30 pixels, at
// which one pixel is one FSW coordinate unit; its origin is the symbol's top left corner (the
// outline lies below the baseline). A symbol is drawn as its fill glyph in the fill colour under
// its line glyph in the line colour, each symbol over the ones before it.
//
//   SuttonFonts   the Line and Fill faces, loaded once (not thread safe: one per thread)
//   layoutText    places every symbol of a sign text: one sign in its own box (the minimum of
//                 its symbols' coordinates to the box's maximum); several signs and punctuation
//                 in a column (centred on x = 500 of each sign, lanes L/R 50 units aside) or a
//                 row (on y = 500), spaced; the style strings' colours, padding and zoom
//   drawingSvg    self-contained SVG: glyph outlines as path data, viewBox in layout units
//   rasterise     8-bit RGBA (straight alpha), `scale` pixels per layout unit

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/kernel/result.hpp"
#include "signwright/notation/signwriting/formal_signwriting.hpp"

namespace signwright::signwriting {

inline constexpr const char* kLineFontFile = "SuttonSignWritingLine.ttf";
inline constexpr const char* kFillFontFile = "SuttonSignWritingFill.ttf";
inline constexpr char32_t kLineGlyphBase = 0xF0000;
inline constexpr char32_t kFillGlyphBase = 0x100000;
// The font size at which one pixel is one FSW unit.
inline constexpr double kGlyphFontSize = 30.0;

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};
// "#rgb", "#rrggbb", "rgb", "rrggbb" (as style strings write them) or one of the 16 CSS basic
// colour names, "orange", "transparent"; nullopt for anything else.
std::optional<Rgba> parseColour(std::string_view text);
// "#rrggbb" (alpha is not written; fully transparent answers "none").
std::string colourText(Rgba colour);

// The colour of each category when a style asks for colorize ("-C"), as the Sutton fonts'
// package defines them: hand blue #0000CC, movement red #CC0000, dynamics pink #FF0099, head
// green #006600, body black, location brown #884411, punctuation orange #FF9900.
Rgba categoryColour(SymbolCategory category);

class SuttonFonts {
 public:
  // Opens `folder`/SuttonSignWritingLine.ttf and SuttonSignWritingFill.ttf; the error names the
  // file that is missing or unreadable.
  static Result<SuttonFonts> open(const std::filesystem::path& folder);
  SuttonFonts(SuttonFonts&&) noexcept;
  SuttonFonts& operator=(SuttonFonts&&) noexcept;
  ~SuttonFonts();

  const std::filesystem::path& folder() const;
  bool hasLineGlyph(SymbolKey key) const;
  bool hasFillGlyph(SymbolKey key) const;
  // Width and height of the symbol's line glyph in FSW units (its ink, from the origin, rounded
  // up); nullopt when the font has no glyph for it.
  std::optional<std::array<int, 2>> symbolSize(SymbolKey key) const;

  struct Faces;
  Faces& faces() const { return *faces_; }

 private:
  explicit SuttonFonts(std::unique_ptr<Faces> faces);
  std::unique_ptr<Faces> faces_;
};

// The first folder holding the Line font among: `given` (when set), then each plugin directory's
// sw_notation_signwriting/fonts. The error lists the files looked for.
Result<std::filesystem::path> findSuttonFonts(
    const std::optional<std::filesystem::path>& given,
    const std::vector<std::filesystem::path>& pluginDirectories);

enum class TextDirection : std::uint8_t {
  Column = 1,  // top to bottom, as SignWriting is usually written
  Row = 2,     // left to right
};

struct DrawOptions {
  Rgba line{0, 0, 0, 255};         // a sign's style (D_line,fill_, -C, D01_..) wins
  Rgba fill{255, 255, 255, 255};   // white inside black lines
  std::optional<Rgba> background;  // none: transparent; a sign's G_c_ fills its own box
  int padding = 0;                 // FSW units around the drawing (a sign's P.. adds its own)
  double spacing = 20.0;           // FSW units between the items of a sign text
  TextDirection direction = TextDirection::Column;
};

struct PlacedSymbol {
  SymbolKey key;
  double x = 0.0, y = 0.0;  // top left corner, layout units
  double zoom = 1.0;        // the glyph's size relative to 30 px per unit
  Rgba line, fill;
  std::size_t item = 0;  // index of the sign or punctuation in the text
};

struct BackgroundBox {
  double x = 0.0, y = 0.0, width = 0.0, height = 0.0;
  Rgba colour;
};

struct Drawing {
  // The picture's extent in layout units: FSW coordinates for a single sign (its box, so that
  // viewBox is the sign's minimum and size), otherwise from (0, 0).
  double left = 0.0, top = 0.0, width = 0.0, height = 0.0;
  std::optional<Rgba> background;     // the whole picture
  std::vector<BackgroundBox> boxes;   // backgrounds of single signs (style G_c_)
  std::vector<PlacedSymbol> symbols;  // in drawing order
  std::size_t items = 0;
};

// Lays out a parsed sign text. Fails when the font has no glyph for a symbol or a style colour
// is not one parseColour() reads (the error names the sign's position and the colour). The zoom
// "Zx" (fit the lane) and the per-symbol zooms (Z01,..) are not honoured: they are drawn at 1.
Result<Drawing> layoutText(const SignText& text, const SuttonFonts& fonts,
                           const DrawOptions& options = {});

// An SVG document of `drawing`, `scale` user units (pixels) per layout unit: one <g> per symbol
// (class "symbol", data-key), its fill and line outlines as <path>s.
std::string drawingSvg(const Drawing& drawing, const SuttonFonts& fonts, double scale = 1.0);

struct RgbaPicture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows from the top, straight (not premultiplied) alpha
  Rgba at(int x, int y) const;
};

// The drawing in pixels: ceil(width * scale) x ceil(height * scale).
RgbaPicture rasterise(const Drawing& drawing, const SuttonFonts& fonts, double scale = 1.0);

// PNG (libpng) of 8-bit RGBA pixels (width * height * 4, rows from the top), in memory or to a
// file; the error names the file. The command line's other images are written with it too.
Result<std::vector<std::uint8_t>> encodePng(int width, int height, const std::uint8_t* rgba);
Status writePngFile(const std::filesystem::path& path, int width, int height,
                    const std::uint8_t* rgba);
inline Result<std::vector<std::uint8_t>> encodePng(const RgbaPicture& picture) {
  return encodePng(picture.width, picture.height, picture.rgba.data());
}
inline Status writePngFile(const std::filesystem::path& path, const RgbaPicture& picture) {
  return writePngFile(path, picture.width, picture.height, picture.rgba.data());
}

}  // namespace signwright::signwriting
