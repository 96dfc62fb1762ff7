#pragma once
// Inside the drawing library: the FreeType faces of the Sutton fonts and what is cached of them.
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdint>
#include <filesystem>
#include <string>
#include <unordered_map>

#include "signwright/notation/signwriting/drawing.hpp"

namespace signwright::signwriting {

enum class GlyphLayer : std::uint8_t { Fill = 1, Line = 2 };

struct SuttonFonts::Faces {
  FT_Library library = nullptr;
  FT_Face line = nullptr;
  FT_Face fill = nullptr;
  std::filesystem::path folder;
  // SVG path data of a glyph in FSW units (origin at the symbol's top left, y down), by
  // id * 2 + (line ? 1 : 0); an empty string is a glyph without ink.
  std::unordered_map<std::uint32_t, std::string> paths;
  // The char size each face was last set to (26.6 pixels), so that drawing at one scale sets it
  // once.
  FT_F26Dot6 lineSize = 0, fillSize = 0;

  ~Faces();
  FT_Face face(GlyphLayer layer) const { return layer == GlyphLayer::Line ? line : fill; }
  // The glyph index of a symbol in a layer, 0 when the font has none.
  FT_UInt glyphIndex(SymbolKey key, GlyphLayer layer) const;
  // FSW units per font unit (30 px per em).
  double unitsPerFontUnit(GlyphLayer layer) const;
  // The glyph's outline as SVG path data (cached).
  const std::string& pathData(SymbolKey key, GlyphLayer layer);
};

}  // namespace signwright::signwriting
