#pragma once
// The style string of Formal SignWriting, written after a sign or a punctuation symbol:
//
//   -C P10 G_blue_ D_red,Cyan_ Z1.5 -D01_blue_D02_yellow,green_Z01,10,500x500 -primary!cursor!
//   |  |   |       |           |    |                                         \ classes and id
//   |  |   |       |           |    \ colours and zooms of individual symbols (1-based index)
//   |  |   |       |           \ zoom (a number or "x")
//   |  |   |       \ line and optional fill colour of every symbol
//   |  |   \ background colour
//   |  \ padding (two digits)
//   \ colorize (each symbol in the colours of its category)
//
// (written without the spaces between the options). Colours are three or six hex digits or a CSS
// colour name. Grammar after the "style" section of draft-slevinski-formal-signwriting-10.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace signwright::signwriting {

struct StyleColors {
  std::string line;
  std::string fill;  // empty: not given
  friend bool operator==(const StyleColors&, const StyleColors&) = default;
};

struct SymbolStyle {
  int index = 1;  // 1-based position among the sign's symbols, 0..99 as written
  StyleColors colors;
  friend bool operator==(const SymbolStyle&, const SymbolStyle&) = default;
};

// A zoom of one symbol: "Z01,1.5" or with an offset "Z01,10,500x500".
struct SymbolZoom {
  int index = 1;       // 1-based position among the sign's symbols, 0..99 as written
  std::string zoom;    // a decimal number as written
  std::string offset;  // "500x500" or empty
  friend bool operator==(const SymbolZoom&, const SymbolZoom&) = default;
};

struct Style {
  bool colorize = false;
  std::optional<int> padding;  // 0..99
  std::string background;      // empty: none
  std::optional<StyleColors> detail;
  std::string zoom;               // empty: none; "x" or a decimal number as written ("1.5")
  bool hasSymbolSection = false;  // the second "-" section is written (maybe empty)
  std::vector<SymbolStyle> symbols;
  std::vector<SymbolZoom> zooms;  // after the symbols' colours
  bool hasClassSection = false;   // the third section ("-classes!" or "-classes!id!") is written
  std::string classes;            // space separated, as written
  std::string id;                 // empty: none
  friend bool operator==(const Style&, const Style&) = default;
};

// Reads a style string starting at text[0] == '-' that must end at the end of `text` or before a
// character in `terminators` (a space ends a sign of sign text, but spaces also separate classes).
// Answers the number of bytes read, or the offset of the first problem with its reason.
struct StyleParse {
  std::size_t length = 0;
  std::optional<std::size_t> errorOffset;
  std::string reason;
};
StyleParse parseStyle(std::string_view text, Style& style, bool spaceEnds);

void appendStyle(std::string& out, const Style& style);

}  // namespace signwright::signwriting
