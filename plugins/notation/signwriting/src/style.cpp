#include "signwright/notation/signwriting/style.hpp"

#include <cctype>

namespace signwright::signwriting {
namespace {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isLetter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool isHex(char c) {
  return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
bool isNameChar(char c) {
  return isLetter(c) || isDigit(c) || c == '_' || c == '-';
}

constexpr std::size_t kMaxNameTail = 100;  // [_a-zA-Z0-9-]{0,100} after the first character

class StyleReader {
 public:
  StyleReader(std::string_view text, bool spaceEnds) : text_(text), spaceEnds_(spaceEnds) {}

  StyleParse read(Style& style) {
    StyleParse result;
    pos_ = 1;  // the leading '-'
    if (!readFirstSection(style)) return fail();
    const std::size_t afterFirst = pos_;
    // The symbol section is tried first (as the grammar's regular expression does); when what
    // follows it cannot end the style, the text is read again without one.
    if (peek() == '-') {
      Style attempt = style;
      ++pos_;
      if (readSymbolSection(attempt) && readClassSectionIfAny(attempt) && atEnd()) {
        style = std::move(attempt);
        result.length = pos_;
        return result;
      }
      pos_ = afterFirst;
      error_.clear();
      errorAt_ = 0;
    }
    if (!readClassSectionIfAny(style)) return fail();
    if (!atEnd()) {
      if (error_.empty()) setError(pos_, "style: unexpected '" + std::string(1, text_[pos_]) + "'");
      return fail();
    }
    result.length = pos_;
    return result;
  }

 private:
  char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  bool atEnd() const { return pos_ == text_.size() || (spaceEnds_ && text_[pos_] == ' '); }

  void setError(std::size_t at, std::string reason) {
    if (error_.empty() || at >= errorAt_) {
      errorAt_ = at;
      error_ = std::move(reason);
    }
  }
  StyleParse fail() const {
    StyleParse result;
    result.errorOffset = errorAt_;
    result.reason = error_.empty() ? "style: malformed" : error_;
    return result;
  }

  // A colour after '_' or ',': three or six hex digits, or letters.
  bool readColor(std::string& color, const char* option) {
    const std::size_t begin = pos_;
    bool allHex = true;
    bool allLetters = true;
    while (pos_ < text_.size() && (isLetter(text_[pos_]) || isDigit(text_[pos_]))) {
      allHex = allHex && isHex(text_[pos_]);
      allLetters = allLetters && isLetter(text_[pos_]);
      ++pos_;
    }
    const std::size_t length = pos_ - begin;
    if (length == 0 || !((allHex && (length == 3 || length == 6)) || allLetters)) {
      setError(begin, std::string("style: ") + option +
                          " needs a colour: three or six hex digits or a colour name");
      return false;
    }
    color.assign(text_.substr(begin, length));
    return true;
  }

  // "_color_" or "_line,fill_" (withFill).
  bool readColors(StyleColors& colors, bool withFill, const char* option) {
    if (peek() != '_') {
      setError(pos_, std::string("style: ") + option + " needs its colours between underscores");
      return false;
    }
    ++pos_;
    if (!readColor(colors.line, option)) return false;
    colors.fill.clear();
    if (withFill && peek() == ',') {
      ++pos_;
      if (!readColor(colors.fill, option)) return false;
    }
    if (peek() != '_') {
      setError(pos_, std::string("style: ") + option + " needs a closing underscore");
      return false;
    }
    ++pos_;
    return true;
  }

  bool readFirstSection(Style& style) {
    if (peek() == 'C') {
      style.colorize = true;
      ++pos_;
    }
    if (peek() == 'P') {
      if (!isDigit(peek(1)) || !isDigit(peek(2))) {
        setError(pos_, "style: padding P needs two digits (P10)");
        return false;
      }
      style.padding = (peek(1) - '0') * 10 + (peek(2) - '0');
      pos_ += 3;
    }
    if (peek() == 'G') {
      ++pos_;
      StyleColors background;
      if (!readColors(background, false, "background G")) return false;
      style.background = background.line;
    }
    if (peek() == 'D') {
      ++pos_;
      StyleColors detail;
      if (!readColors(detail, true, "detail D")) return false;
      style.detail = detail;
    }
    if (peek() == 'Z') {
      const std::size_t begin = pos_;
      ++pos_;
      if (peek() == 'x') {
        ++pos_;
      } else if (isDigit(peek())) {
        while (isDigit(peek())) ++pos_;
        if (peek() == '.' && isDigit(peek(1))) {
          ++pos_;
          while (isDigit(peek())) ++pos_;
        }
      } else {
        setError(pos_, "style: zoom Z needs a number or x (Z1.5, Zx)");
        return false;
      }
      style.zoom.assign(text_.substr(begin + 1, pos_ - begin - 1));
    }
    return true;
  }

  bool readSymbolSection(Style& style) {
    style.hasSymbolSection = true;
    style.symbols.clear();
    while (peek() == 'D') {
      if (!isDigit(peek(1)) || !isDigit(peek(2))) {
        setError(pos_, "style: a symbol's detail needs a two-digit index (D01_red_)");
        return false;
      }
      SymbolStyle symbol;
      symbol.index = (peek(1) - '0') * 10 + (peek(2) - '0');
      pos_ += 3;
      if (!readColors(symbol.colors, true, "symbol detail D")) return false;
      style.symbols.push_back(std::move(symbol));
    }
    style.zooms.clear();
    while (peek() == 'Z') {
      const std::size_t at = pos_;
      if (!isDigit(peek(1)) || !isDigit(peek(2)) || peek(3) != ',' || !isDigit(peek(4))) {
        setError(at, "style: a symbol's zoom needs a two-digit index and a number (Z01,1.5)");
        return false;
      }
      SymbolZoom zoom;
      zoom.index = (peek(1) - '0') * 10 + (peek(2) - '0');
      pos_ += 4;
      const std::size_t begin = pos_;
      while (isDigit(peek())) ++pos_;
      if (peek() == '.' && isDigit(peek(1))) {
        ++pos_;
        while (isDigit(peek())) ++pos_;
      }
      zoom.zoom.assign(text_.substr(begin, pos_ - begin));
      if (peek() == ',' && isDigit(peek(1)) && isDigit(peek(2)) && isDigit(peek(3)) &&
          peek(4) == 'x' && isDigit(peek(5)) && isDigit(peek(6)) && isDigit(peek(7))) {
        zoom.offset.assign(text_.substr(pos_ + 1, 7));
        pos_ += 8;
      }
      style.zooms.push_back(std::move(zoom));
    }
    return true;
  }

  // classbase: -?[_a-zA-Z][_a-zA-Z0-9-]{0,100}
  bool readClassName() {
    const std::size_t begin = pos_;
    if (peek() == '-') ++pos_;
    if (!(isLetter(peek()) || peek() == '_')) {
      pos_ = begin;
      return false;
    }
    ++pos_;
    std::size_t tail = 0;
    while (isNameChar(peek()) && tail < kMaxNameTail) ++pos_, ++tail;
    return true;
  }

  bool readClassSectionIfAny(Style& style) {
    if (peek() != '-') return true;
    const std::size_t begin = pos_;
    ++pos_;
    const std::size_t classesBegin = pos_;
    if (readClassName()) {
      while (peek() == ' ') {
        const std::size_t space = pos_;
        ++pos_;
        if (!readClassName()) {
          pos_ = space;
          break;
        }
      }
    }
    style.classes.assign(text_.substr(classesBegin, pos_ - classesBegin));
    if (peek() != '!') {
      setError(pos_, "style: the classes section ends with '!' (-primary blinking!)");
      pos_ = begin;
      return false;
    }
    ++pos_;
    style.hasClassSection = true;
    style.id.clear();
    // An id: [a-zA-Z][_a-zA-Z0-9-]{0,100} and '!'.
    if (isLetter(peek())) {
      const std::size_t idBegin = pos_;
      ++pos_;
      std::size_t tail = 0;
      while (isNameChar(peek()) && tail < kMaxNameTail) ++pos_, ++tail;
      if (peek() == '!') {
        style.id.assign(text_.substr(idBegin, pos_ - idBegin));
        ++pos_;
      } else {
        pos_ = idBegin;
      }
    }
    return true;
  }

  std::string_view text_;
  bool spaceEnds_;
  std::size_t pos_ = 0;
  std::string error_;
  std::size_t errorAt_ = 0;
};

}  // namespace

StyleParse parseStyle(std::string_view text, Style& style, bool spaceEnds) {
  style = Style{};
  if (text.empty() || text[0] != '-') {
    StyleParse result;
    result.errorOffset = 0;
    result.reason = "style: a style string starts with '-'";
    return result;
  }
  return StyleReader(text, spaceEnds).read(style);
}

namespace {
void appendColors(std::string& out, const StyleColors& colors) {
  out += '_';
  out += colors.line;
  if (!colors.fill.empty()) {
    out += ',';
    out += colors.fill;
  }
  out += '_';
}
void appendTwoDigits(std::string& out, int value) {
  out += static_cast<char>('0' + (value / 10) % 10);
  out += static_cast<char>('0' + value % 10);
}
}  // namespace

void appendStyle(std::string& out, const Style& style) {
  out += '-';
  if (style.colorize) out += 'C';
  if (style.padding) {
    out += 'P';
    appendTwoDigits(out, *style.padding);
  }
  if (!style.background.empty()) {
    out += "G_";
    out += style.background;
    out += '_';
  }
  if (style.detail) {
    out += 'D';
    appendColors(out, *style.detail);
  }
  if (!style.zoom.empty()) {
    out += 'Z';
    out += style.zoom;
  }
  if (style.hasSymbolSection || !style.symbols.empty() || !style.zooms.empty()) {
    out += '-';
    for (const SymbolStyle& symbol : style.symbols) {
      out += 'D';
      appendTwoDigits(out, symbol.index);
      appendColors(out, symbol.colors);
    }
    for (const SymbolZoom& zoom : style.zooms) {
      out += 'Z';
      appendTwoDigits(out, zoom.index);
      out += ',';
      out += zoom.zoom;
      if (!zoom.offset.empty()) {
        out += ',';
        out += zoom.offset;
      }
    }
  }
  if (style.hasClassSection || !style.classes.empty() || !style.id.empty()) {
    out += '-';
    out += style.classes;
    out += '!';
    if (!style.id.empty()) {
      out += style.id;
      out += '!';
    }
  }
}

}  // namespace signwright::signwriting
