#include "signwright/notation/signwriting/formal_signwriting.hpp"

#include <array>

#include "signwright/notation/signwriting/iswa2010.hpp"

namespace signwright::signwriting {
namespace {

constexpr char32_t kSwuNull = 0x40000;
constexpr char32_t kSwuFirstSymbol = 0x40001;
constexpr char32_t kSwuLastSymbol = 0x40000 + (kLastBase - kFirstBase + 1) * 96;
constexpr char32_t kSwuSort = 0x1D800;         // A
constexpr char32_t kSwuFirstBox = 0x1D801;     // B L M R
constexpr char32_t kSwuFirstNumber = 0x1D80C;  // 250
constexpr char32_t kSwuLastNumber = 0x1D9FF;   // 749

constexpr std::array<char, 4> kBoxLetters{'B', 'L', 'M', 'R'};

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

std::string keyReason(SymbolKey key, const char* why) {
  return keyText(key) + why;
}

// The reader of one encoding. Each read...() either consumes what it read and answers true, or
// leaves the position where the problem is, records the error and answers false.
class Cursor {
 public:
  explicit Cursor(std::string_view text) : text_(text) {}
  std::size_t pos = 0;
  std::optional<SyntaxError> error;

  bool atEnd() const { return pos >= text_.size(); }
  char byte(std::size_t ahead = 0) const {
    return pos + ahead < text_.size() ? text_[pos + ahead] : '\0';
  }
  std::string_view text() const { return text_; }

  bool fail(std::size_t at, std::size_t length, std::string reason) {
    error = SyntaxError{at, length, std::move(reason)};
    return false;
  }

  // The code point of a 4-byte UTF-8 sequence at pos (every SWU character has four bytes), or 0.
  char32_t swuCharacter() const {
    if (pos + 4 > text_.size()) return 0;
    const auto b0 = static_cast<unsigned char>(text_[pos]);
    const auto b1 = static_cast<unsigned char>(text_[pos + 1]);
    const auto b2 = static_cast<unsigned char>(text_[pos + 2]);
    const auto b3 = static_cast<unsigned char>(text_[pos + 3]);
    if ((b0 & 0xF8) != 0xF0 || (b1 & 0xC0) != 0x80 || (b2 & 0xC0) != 0x80 || (b3 & 0xC0) != 0x80) {
      return 0;
    }
    return (char32_t{b0 & 0x07u} << 18) | (char32_t{b1 & 0x3Fu} << 12) |
           (char32_t{b2 & 0x3Fu} << 6) | char32_t{b3 & 0x3Fu};
  }

 private:
  std::string_view text_;
};

struct FswGrammar {
  static bool atSymbol(const Cursor& c) { return c.byte() == 'S'; }
  static bool atMarker(const Cursor& c, char letter) { return c.byte() == letter; }
  static std::optional<BoxMarker> box(const Cursor& c) {
    switch (c.byte()) {
      case 'B':
        return BoxMarker::Both;
      case 'L':
        return BoxMarker::Left;
      case 'M':
        return BoxMarker::Middle;
      case 'R':
        return BoxMarker::Right;
      default:
        return std::nullopt;
    }
  }
  static void skipMarker(Cursor& c) { ++c.pos; }

  static bool readKey(Cursor& c, SymbolKey& key, bool allowNull) {
    const std::size_t at = c.pos;
    const int b0 = hexValue(c.byte(1)), b1 = hexValue(c.byte(2)), b2 = hexValue(c.byte(3));
    const char fill = c.byte(4);
    const int rotation = hexValue(c.byte(5));
    if (c.byte() != 'S' || b0 < 0 || b1 < 0 || b2 < 0 || fill < '0' || fill > '5' || rotation < 0) {
      return c.fail(at, 1,
                    "expected a symbol key: S, a base 100..38b, a fill 0..5 and a rotation 0..f");
    }
    key = SymbolKey{static_cast<std::uint16_t>(b0 * 256 + b1 * 16 + b2),
                    static_cast<std::uint8_t>(fill - '0'), static_cast<std::uint8_t>(rotation)};
    if (key.base == 0 && key.fill == 0 && key.rotation == 0) {
      if (allowNull) {
        c.pos += 6;
        return true;
      }
      return c.fail(at, 6, "the null symbol S00000 is only allowed in a sort prefix");
    }
    if (key.base < kFirstBase || key.base > kLastBase) {
      return c.fail(at, 6, keyReason(key, ": the base is outside 100..38b"));
    }
    if (!isIswa2010(key)) return c.fail(at, 6, keyReason(key, " is not a symbol of ISWA 2010"));
    c.pos += 6;
    return true;
  }

  static bool readNumber(Cursor& c, std::size_t at, std::int16_t& value) {
    if (!isDigit(c.byte(at)) || !isDigit(c.byte(at + 1)) || !isDigit(c.byte(at + 2))) return false;
    value = static_cast<std::int16_t>((c.byte(at) - '0') * 100 + (c.byte(at + 1) - '0') * 10 +
                                      (c.byte(at + 2) - '0'));
    return true;
  }

  static bool readCoordinate(Cursor& c, Coordinate& coord) {
    const std::size_t at = c.pos;
    if (!readNumber(c, 0, coord.x) || c.byte(3) != 'x' || !readNumber(c, 4, coord.y)) {
      return c.fail(at, 1, "expected a coordinate: three digits, x, three digits (500x500)");
    }
    if (coord.x < kMinCoordinate || coord.x > kMaxCoordinate) {
      return c.fail(at, 3, "coordinate " + std::to_string(coord.x) + " is outside 250..749");
    }
    if (coord.y < kMinCoordinate || coord.y > kMaxCoordinate) {
      return c.fail(at + 4, 3, "coordinate " + std::to_string(coord.y) + " is outside 250..749");
    }
    c.pos += 7;
    return true;
  }
};

struct SwuGrammar {
  static bool atSymbol(const Cursor& c) {
    const char32_t cp = c.swuCharacter();
    return cp >= kSwuNull && cp <= 0x4FFFF;
  }
  static bool atMarker(const Cursor& c, char letter) {
    return letter == 'A' && c.swuCharacter() == kSwuSort;
  }
  static std::optional<BoxMarker> box(const Cursor& c) {
    const char32_t cp = c.swuCharacter();
    if (cp < kSwuFirstBox || cp > kSwuFirstBox + 3) return std::nullopt;
    return static_cast<BoxMarker>(kBoxLetters[cp - kSwuFirstBox]);
  }
  static void skipMarker(Cursor& c) { c.pos += 4; }

  static bool readKey(Cursor& c, SymbolKey& key, bool allowNull) {
    const std::size_t at = c.pos;
    const char32_t cp = c.swuCharacter();
    if (cp == kSwuNull) {
      if (!allowNull) {
        return c.fail(at, 4, "the null symbol U+40000 is only allowed in a sort prefix");
      }
      key = SymbolKey{};
      c.pos += 4;
      return true;
    }
    if (cp < kSwuFirstSymbol || cp > kSwuLastSymbol) {
      return c.fail(at, 1, "expected a symbol character (U+40001..U+4F480)");
    }
    key = SymbolKey::fromId(static_cast<std::uint16_t>(cp - kSwuNull));
    if (!isIswa2010(key)) return c.fail(at, 4, keyReason(key, " is not a symbol of ISWA 2010"));
    c.pos += 4;
    return true;
  }

  static bool readCoordinate(Cursor& c, Coordinate& coord) {
    const std::size_t at = c.pos;
    const char32_t x = c.swuCharacter();
    if (x < kSwuFirstNumber || x > kSwuLastNumber) {
      return c.fail(at, 1, "expected a coordinate: two number characters (U+1D80C..U+1D9FF)");
    }
    c.pos += 4;
    const char32_t y = c.swuCharacter();
    if (y < kSwuFirstNumber || y > kSwuLastNumber) {
      c.pos = at;
      return c.fail(at + 4, 1,
                    "expected the coordinate's second number character (U+1D80C..U+1D9FF)");
    }
    c.pos += 4;
    coord.x = static_cast<std::int16_t>(x - kSwuFirstNumber + kMinCoordinate);
    coord.y = static_cast<std::int16_t>(y - kSwuFirstNumber + kMinCoordinate);
    return true;
  }
};

// Reads an optional style after a sign or punctuation.
bool readOptionalStyle(Cursor& c, std::optional<Style>& style, bool spaceEnds) {
  if (c.byte() != '-') {
    style.reset();
    return true;
  }
  Style parsed;
  const StyleParse read = parseStyle(c.text().substr(c.pos), parsed, spaceEnds);
  if (read.errorOffset) return c.fail(c.pos + *read.errorOffset, 1, read.reason);
  c.pos += read.length;
  style = std::move(parsed);
  return true;
}

template <typename G>
bool readSignBody(Cursor& c, Sign& sign) {
  sign.sequence.clear();
  sign.symbols.clear();
  sign.hasPrefix = false;
  if (G::atMarker(c, 'A')) {
    const std::size_t at = c.pos;
    G::skipMarker(c);
    sign.hasPrefix = true;
    while (G::atSymbol(c)) {
      SymbolKey key;
      if (!G::readKey(c, key, true)) return false;
      sign.sequence.push_back(key);
    }
    if (sign.sequence.empty()) return c.fail(at, 1, "a sort prefix A needs at least one symbol");
  }
  const auto box = G::box(c);
  if (!box) {
    if (sign.hasPrefix && !c.atEnd() && !G::atSymbol(c)) {
      return c.fail(c.pos, 1,
                    "expected a symbol of the sort prefix or a box marker (B, L, M or R)");
    }
    return c.fail(c.pos, 1, "expected a box marker (B, L, M or R)");
  }
  sign.box = *box;
  G::skipMarker(c);
  if (!G::readCoordinate(c, sign.max)) return false;
  while (G::atSymbol(c)) {
    SpatialSymbol symbol;
    if (!G::readKey(c, symbol.key, false)) return false;
    if (!G::readCoordinate(c, symbol.coord)) return false;
    sign.symbols.push_back(symbol);
  }
  return true;
}

template <typename G>
bool readPunctuation(Cursor& c, Punctuation& punctuation) {
  const std::size_t at = c.pos;
  if (!G::readKey(c, punctuation.key, false)) return false;
  if (punctuation.key.base < kFirstPunctuationBase) {
    return c.fail(at, c.pos - at,
                  keyText(punctuation.key) +
                      " stands alone between signs, but only punctuation (S387..S38b) may");
  }
  return G::readCoordinate(c, punctuation.coord);
}

bool expectEnd(Cursor& c, bool spaceEnds, const char* what) {
  if (c.atEnd() || (spaceEnds && c.byte() == ' ')) return true;
  return c.fail(c.pos, 1, std::string("unexpected character after the ") + what);
}

template <typename G>
bool readText(Cursor& c, SignText& out) {
  out.items.clear();
  if (c.atEnd()) return c.fail(0, 0, "the text is empty");
  while (true) {
    if (G::atSymbol(c)) {
      Punctuation punctuation;
      if (!readPunctuation<G>(c, punctuation)) return false;
      if (!readOptionalStyle(c, punctuation.style, true)) return false;
      if (!expectEnd(c, true, "punctuation")) return false;
      out.items.emplace_back(std::move(punctuation));
    } else {
      Sign sign;
      if (!readSignBody<G>(c, sign)) return false;
      if (!readOptionalStyle(c, sign.style, true)) return false;
      if (!expectEnd(c, true, "sign")) return false;
      out.items.emplace_back(std::move(sign));
    }
    if (c.atEnd()) return true;
    ++c.pos;  // the space
    if (c.atEnd() || c.byte() == ' ') {
      return c.fail(c.pos, 1, "expected a sign or punctuation after the space");
    }
  }
}

// The reason for a text that starts with neither encoding.
SyntaxError unknownStart() {
  return {0, 1, "expected a sign (A, B, L, M or R) or punctuation (S387..S38b), in FSW or SWU"};
}

}  // namespace

std::string_view categoryName(SymbolCategory category) {
  switch (category) {
    case SymbolCategory::Hand:
      return "hand";
    case SymbolCategory::Movement:
      return "movement";
    case SymbolCategory::Dynamics:
      return "dynamics";
    case SymbolCategory::Head:
      return "head";
    case SymbolCategory::Body:
      return "body";
    case SymbolCategory::Location:
      return "location";
    case SymbolCategory::Punctuation:
      return "punctuation";
  }
  return "unknown";
}

SymbolCategory categoryOf(SymbolKey key) {
  if (key.base <= 0x204) return SymbolCategory::Hand;
  if (key.base <= 0x2f6) return SymbolCategory::Movement;
  if (key.base <= 0x2fe) return SymbolCategory::Dynamics;
  if (key.base <= 0x36c) return SymbolCategory::Head;
  if (key.base <= 0x37e) return SymbolCategory::Body;
  if (key.base <= 0x386) return SymbolCategory::Location;
  return SymbolCategory::Punctuation;
}

void appendKeyText(std::string& out, SymbolKey key) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += 'S';
  out += kHex[(key.base >> 8) & 0xF];
  out += kHex[(key.base >> 4) & 0xF];
  out += kHex[key.base & 0xF];
  out += kHex[key.fill & 0xF];
  out += kHex[key.rotation & 0xF];
}

std::string keyText(SymbolKey key) {
  std::string out;
  appendKeyText(out, key);
  return out;
}

std::optional<SymbolKey> parseKey(std::string_view text) {
  if (text.size() != 6) return std::nullopt;
  Cursor c(text);
  SymbolKey key;
  if (!FswGrammar::readKey(c, key, false)) return std::nullopt;
  return key;
}

std::string_view encodingName(Encoding encoding) {
  return encoding == Encoding::Swu ? "swu" : "fsw";
}

std::optional<Encoding> detectEncoding(std::string_view text) {
  if (text.empty()) return Encoding::Fsw;
  if (static_cast<unsigned char>(text[0]) < 0x80) return Encoding::Fsw;
  Cursor c(text);
  const char32_t cp = c.swuCharacter();
  if ((cp >= kSwuNull && cp <= 0x4FFFF) || (cp >= kSwuSort && cp <= kSwuLastNumber)) {
    return Encoding::Swu;
  }
  return std::nullopt;
}

std::optional<SyntaxError> parseSign(std::string_view text, Sign& sign, Encoding* encoding) {
  const auto detected = detectEncoding(text);
  if (!detected) return unknownStart();
  if (encoding) *encoding = *detected;
  Cursor c(text);
  const bool ok = *detected == Encoding::Fsw ? readSignBody<FswGrammar>(c, sign)
                                             : readSignBody<SwuGrammar>(c, sign);
  if (!ok) return c.error;
  if (!readOptionalStyle(c, sign.style, false)) return c.error;
  if (!expectEnd(c, false, "sign")) return c.error;
  return std::nullopt;
}

std::optional<SyntaxError> parseText(std::string_view text, SignText& signText,
                                     Encoding* encoding) {
  const auto detected = detectEncoding(text);
  if (!detected) return unknownStart();
  if (encoding) *encoding = *detected;
  Cursor c(text);
  const bool ok = *detected == Encoding::Fsw ? readText<FswGrammar>(c, signText)
                                             : readText<SwuGrammar>(c, signText);
  if (!ok) return c.error;
  return std::nullopt;
}

std::optional<SyntaxError> validateText(std::string_view text) {
  SignText ignored;
  return parseText(text, ignored);
}

namespace {

void appendUtf8(std::string& out, char32_t cp) {
  out += static_cast<char>(0xF0 | (cp >> 18));
  out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
  out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
  out += static_cast<char>(0x80 | (cp & 0x3F));
}

void appendFswNumber(std::string& out, int number) {
  out += static_cast<char>('0' + number / 100);
  out += static_cast<char>('0' + (number / 10) % 10);
  out += static_cast<char>('0' + number % 10);
}

void appendCoordinate(std::string& out, Coordinate coord, Encoding encoding) {
  if (encoding == Encoding::Swu) {
    appendSwuNumber(out, coord.x);
    appendSwuNumber(out, coord.y);
  } else {
    appendFswNumber(out, coord.x);
    out += 'x';
    appendFswNumber(out, coord.y);
  }
}

void appendKey(std::string& out, SymbolKey key, Encoding encoding) {
  if (encoding == Encoding::Swu) {
    appendSwuKey(out, key);
  } else {
    appendKeyText(out, key);
  }
}

void appendPunctuation(std::string& out, const Punctuation& punctuation, Encoding encoding) {
  appendKey(out, punctuation.key, encoding);
  appendCoordinate(out, punctuation.coord, encoding);
  if (punctuation.style) appendStyle(out, *punctuation.style);
}

}  // namespace

void appendSwuKey(std::string& out, SymbolKey key) {
  appendUtf8(out, kSwuNull + key.id());
}

void appendSwuNumber(std::string& out, int number) {
  appendUtf8(out, kSwuFirstNumber + static_cast<char32_t>(number - kMinCoordinate));
}

void appendSign(std::string& out, const Sign& sign, Encoding encoding) {
  if (sign.hasPrefix || !sign.sequence.empty()) {
    if (encoding == Encoding::Swu) {
      appendUtf8(out, kSwuSort);
    } else {
      out += 'A';
    }
    for (SymbolKey key : sign.sequence) appendKey(out, key, encoding);
  }
  if (encoding == Encoding::Swu) {
    const char letter = static_cast<char>(sign.box);
    std::size_t box = 2;
    for (std::size_t i = 0; i < kBoxLetters.size(); ++i) {
      if (kBoxLetters[i] == letter) box = i;
    }
    appendUtf8(out, kSwuFirstBox + static_cast<char32_t>(box));
  } else {
    out += static_cast<char>(sign.box);
  }
  appendCoordinate(out, sign.max, encoding);
  for (const SpatialSymbol& symbol : sign.symbols) {
    appendKey(out, symbol.key, encoding);
    appendCoordinate(out, symbol.coord, encoding);
  }
  if (sign.style) appendStyle(out, *sign.style);
}

std::string formatSign(const Sign& sign, Encoding encoding) {
  std::string out;
  appendSign(out, sign, encoding);
  return out;
}

std::string formatText(const SignText& text, Encoding encoding) {
  std::string out;
  for (std::size_t i = 0; i < text.items.size(); ++i) {
    if (i > 0) out += ' ';
    if (const auto* sign = std::get_if<Sign>(&text.items[i])) {
      appendSign(out, *sign, encoding);
    } else {
      appendPunctuation(out, std::get<Punctuation>(text.items[i]), encoding);
    }
  }
  return out;
}

ConvertResult convertText(std::string_view text, Encoding to) {
  SignText parsed;
  ConvertResult result;
  result.error = parseText(text, parsed);
  if (!result.error) result.text = formatText(parsed, to);
  return result;
}

}  // namespace signwright::signwriting
