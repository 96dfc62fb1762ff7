#pragma once
// Formal SignWriting: signs and sign text of Sutton SignWriting as ASCII (FSW) or as Unicode
// characters (SWU), after S. Slevinski, "Formal SignWriting", draft-slevinski-formal-signwriting
// (IETF Internet-Draft, versions 07-10), and the ISWA 2010 symbol set.
//
//   symbol key   S + base (100..38b hex) + fill (0..5) + rotation (0..f): "S14c20". Only the
//                37,811 keys of ISWA 2010 are valid (iswa2010.hpp).
//   coordinate   x and y, each 250..749, written "518x529" (FSW) or as two number characters.
//   sign         an optional sort prefix "A" + one or more symbol keys (S00000, the null symbol,
//                allowed), a box marker B | L | M | R, the box's maximum coordinate, and zero or
//                more symbols each with its coordinate (the top left corner of the symbol).
//   punctuation  a punctuation symbol (bases 387..38b) with a coordinate, between signs.
//   sign text    signs and punctuation separated by single spaces.
//   style        after a sign or punctuation: "-C P10 G_c_ D_c,c_ Z1.5 -D01_c_... --classes!id!"
//                (style.hpp).
//
// SWU code points: symbols U+40001 + (base - 0x100) * 96 + fill * 16 + rotation (null U+40000),
// markers A B L M R at U+1D800..U+1D804, numbers 250..749 at U+1D80C..U+1D9FF. FSW and SWU carry
// the same information, so converting one into the other and back gives the text unchanged.
//
// Parsing never allocates once the output's vectors have grown (the benchmark reuses one Sign);
// a failure answers the byte offset of the first problem and why.

#include <compare>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "signwright/notation/signwriting/style.hpp"

namespace signwright::signwriting {

inline constexpr std::uint16_t kFirstBase = 0x100;
inline constexpr std::uint16_t kLastBase = 0x38b;
inline constexpr std::uint16_t kFirstPunctuationBase = 0x387;
inline constexpr int kMinCoordinate = 250;
inline constexpr int kMaxCoordinate = 749;

// A symbol key. base 0 is the null symbol S00000, which only a sort prefix may hold.
struct SymbolKey {
  std::uint16_t base = 0;
  std::uint8_t fill = 0;      // 0..5
  std::uint8_t rotation = 0;  // 0..15

  constexpr bool isNull() const { return base == 0; }
  // 1 + (base - 0x100) * 96 + fill * 16 + rotation, 1..62592; 0 for the null symbol.
  constexpr std::uint16_t id() const {
    if (base == 0) return 0;
    return static_cast<std::uint16_t>(1 + (base - kFirstBase) * 96 + fill * 16 + rotation);
  }
  static constexpr SymbolKey fromId(std::uint16_t id) {
    if (id == 0) return {};
    const int code = id - 1;
    return {static_cast<std::uint16_t>(kFirstBase + code / 96),
            static_cast<std::uint8_t>((code % 96) / 16), static_cast<std::uint8_t>(code % 16)};
  }
  friend constexpr auto operator<=>(const SymbolKey&, const SymbolKey&) = default;
};

// The ISWA 2010 categories (Formal SignWriting, "symbol categories").
enum class SymbolCategory : std::uint8_t {
  Hand = 1,         // 100..204
  Movement = 2,     // 205..2f6
  Dynamics = 3,     // 2f7..2fe: dynamics and timing
  Head = 4,         // 2ff..36c: head and faces
  Body = 5,         // 36d..37e: trunk and limbs
  Location = 6,     // 37f..386: detailed location
  Punctuation = 7,  // 387..38b
};
std::string_view categoryName(SymbolCategory category);  // "hand", "movement", ...
// The category of a non-null key with a base in 100..38b.
SymbolCategory categoryOf(SymbolKey key);

// "S14c20" (the null symbol "S00000").
std::string keyText(SymbolKey key);
void appendKeyText(std::string& out, SymbolKey key);
// Reads exactly one key "S14c20"; nullopt when the text is not six characters of that shape or the
// key is not in ISWA 2010.
std::optional<SymbolKey> parseKey(std::string_view text);

struct Coordinate {
  std::int16_t x = 500;
  std::int16_t y = 500;
  friend constexpr bool operator==(const Coordinate&, const Coordinate&) = default;
};

enum class BoxMarker : char {
  Both = 'B',    // a sign written in the middle of the lane (horizontal text: both sides)
  Left = 'L',    // lane offset to the left
  Middle = 'M',  // the usual marker
  Right = 'R',   // lane offset to the right
};

struct SpatialSymbol {
  SymbolKey key;
  Coordinate coord;
  friend bool operator==(const SpatialSymbol&, const SpatialSymbol&) = default;
};

struct Sign {
  bool hasPrefix = false;           // written with an "A" sort prefix
  std::vector<SymbolKey> sequence;  // the prefix's symbols (may hold null symbols)
  BoxMarker box = BoxMarker::Middle;
  Coordinate max;  // the sign box's bottom right corner
  std::vector<SpatialSymbol> symbols;
  std::optional<Style> style;
  friend bool operator==(const Sign&, const Sign&) = default;
};

struct Punctuation {
  SymbolKey key;
  Coordinate coord;
  std::optional<Style> style;
  friend bool operator==(const Punctuation&, const Punctuation&) = default;
};

using TextItem = std::variant<Sign, Punctuation>;

struct SignText {
  std::vector<TextItem> items;
  friend bool operator==(const SignText&, const SignText&) = default;
};

enum class Encoding : std::uint8_t {
  Fsw = 1,  // ASCII
  Swu = 2,  // Unicode characters, written as UTF-8
};
std::string_view encodingName(Encoding encoding);  // "fsw", "swu"

// Where a text goes wrong: bytes [offset, offset + length) and why.
struct SyntaxError {
  std::size_t offset = 0;
  std::size_t length = 1;
  std::string reason;
};

// What a text is written in: FSW when it starts with an ASCII character, SWU when it starts with
// an SWU character, nullopt otherwise (an empty text is FSW).
std::optional<Encoding> detectEncoding(std::string_view text);

// One sign, optionally styled: the whole text must be the sign. `sign` is overwritten (its
// vectors keep their capacity). `encoding` receives what the text was written in.
std::optional<SyntaxError> parseSign(std::string_view text, Sign& sign,
                                     Encoding* encoding = nullptr);
// Signs and punctuation separated by single spaces; one encoding throughout.
std::optional<SyntaxError> parseText(std::string_view text, SignText& signText,
                                     Encoding* encoding = nullptr);

// The first problem of a text, nullopt when it is a valid sign text.
std::optional<SyntaxError> validateText(std::string_view text);

void appendSign(std::string& out, const Sign& sign, Encoding encoding);
std::string formatSign(const Sign& sign, Encoding encoding);
std::string formatText(const SignText& text, Encoding encoding);

// The text in the other encoding (or in the same, normalised); fails with the first problem.
struct ConvertResult {
  std::string text;
  std::optional<SyntaxError> error;
};
ConvertResult convertText(std::string_view text, Encoding to);

// UTF-8 of one SWU character for a key, a marker or a number.
void appendSwuKey(std::string& out, SymbolKey key);
void appendSwuNumber(std::string& out, int number);

}  // namespace signwright::signwriting
