#pragma once
// A strict JSON reader (RFC 8259) that tells a handler what it reads, with the events and values of
// nlohmann::json::sax_parse: the same documents are accepted (but for a number too small for a
// double, which nlohmann reads as 0), the same strings, numbers and structure come out. It is about
// four times faster on the lexicon's documents, reads a part of a text in place (no copy), and
// tells where each container starts and ends in the text.
//
// It does not say why a text is not JSON: on false the caller reads the text again with nlohmann's
// parser, whose message names the place. (So a text this reader refused by mistake would still be
// read, only slower; tests/lexicon/json_reader_test.cpp compares the two readers.)

#include <array>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "signwright/kernel/utf8.hpp"

namespace signwright::lexicon::json {

// A handler that declares `static constexpr bool kNumberText = false` is given an empty text with
// each double instead of the number as written (which nlohmann gives).
template <typename Handler>
constexpr bool wantsNumberText() {
  if constexpr (requires { Handler::kNumberText; }) {
    return Handler::kNumberText;
  } else {
    return true;
  }
}

// Where the reader is: the first byte of the token it is telling the handler about ('{', '[', '}',
// ']' for containers).
struct Cursor {
  const char* token = nullptr;
};

template <typename Handler>
class Reader {
 public:
  Reader(std::string_view text, Handler& handler)
      : begin_(text.data()), end_(text.data() + text.size()), handler_(handler) {}

  const Cursor& cursor() const { return cursor_; }

  // The text past `from` up to `to` is left out, as if it were not there (`from` must be where a
  // ',' or a closing bracket may stand).
  void skip(std::size_t from, std::size_t to) {
    skipFrom_ = begin_ + from;
    skipTo_ = begin_ + to;
  }

  // One whole document: a value with nothing but white space around it (and a byte order mark
  // before it, as nlohmann allows).
  bool document() {
    const char* p = begin_;
    if (end_ - p >= 3 && static_cast<unsigned char>(p[0]) == 0xEF &&
        static_cast<unsigned char>(p[1]) == 0xBB && static_cast<unsigned char>(p[2]) == 0xBF) {
      p += 3;
    }
    stack_.clear();
    if (!values(p, 0)) return false;
    p = space(p_);
    return p == end_ || *p == '\0';  // nlohmann takes a NUL byte for the end of the text
  }

  // The entries of an array that starts before `from` (past its '[' or a ','), up to its closing
  // bracket, which must be at `close`. The handler is told of that bracket (end_array) but not of
  // the array's start.
  bool elements(std::size_t from, std::size_t close) {
    stack_.assign(1, kArray);
    if (!values(begin_ + from, 0, /*inArray=*/true)) return false;
    return p_ == begin_ + close + 1;
  }

 private:
  static constexpr char kObject = 'o', kArray = 'a';

  // The bytes a string may hold as they are: printable ASCII but for the quote and the backslash.
  static constexpr auto kPlain = [] {
    std::array<bool, 256> plain{};
    for (int c = 0x20; c < 0x80; ++c) plain[static_cast<std::size_t>(c)] = c != '"' && c != '\\';
    return plain;
  }();

  static bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
  const char* space(const char* p) const {
    while (p != end_ && isSpace(*p)) ++p;
    return p;
  }

  // Reads values until the stack is back at `depth` (0: one value). With `inArray`, the reader
  // starts inside the array on top of the stack, where a value is expected.
  bool values(const char* p, std::size_t depth, bool inArray = false) {
    if (inArray) goto value;
  value:
    p = space(p);
    if (p == end_) return false;
    switch (*p) {
      case '{':
        cursor_.token = p++;
        if (!handler_.start_object(static_cast<std::size_t>(-1))) return false;
        p = space(p);
        if (p != end_ && *p == '}') {
          cursor_.token = p++;
          if (!handler_.end_object()) return false;
          goto after;
        }
        stack_.push_back(kObject);
        goto key;
      case '[':
        cursor_.token = p++;
        if (!handler_.start_array(static_cast<std::size_t>(-1))) return false;
        p = space(p);
        if (p != end_ && *p == ']') {
          cursor_.token = p++;
          if (!handler_.end_array()) return false;
          goto after;
        }
        stack_.push_back(kArray);
        goto value;
      case '"':
        cursor_.token = p;
        if (!string(p) || !handler_.string(buffer_)) return false;
        goto after;
      case 't':
        cursor_.token = p;
        if (!literal(p, "true") || !handler_.boolean(true)) return false;
        goto after;
      case 'f':
        cursor_.token = p;
        if (!literal(p, "false") || !handler_.boolean(false)) return false;
        goto after;
      case 'n':
        cursor_.token = p;
        if (!literal(p, "null") || !handler_.null()) return false;
        goto after;
      default:
        cursor_.token = p;
        if (!number(p)) return false;
        goto after;
    }
  key:
    p = space(p);
    if (p == end_ || *p != '"') return false;
    cursor_.token = p;
    if (!string(p) || !handler_.key(buffer_)) return false;
    p = space(p);
    if (p == end_ || *p != ':') return false;
    ++p;
    goto value;
  after:
    if (stack_.size() == depth) {
      p_ = p;
      return true;
    }
    p = space(p);
    if (p == skipFrom_) p = space(skipTo_);
    if (p == end_) return false;
    if (*p == ',') {
      ++p;
      if (stack_.back() == kObject) goto key;
      goto value;
    }
    if (*p == (stack_.back() == kObject ? '}' : ']')) {
      cursor_.token = p;
      const bool object = stack_.back() == kObject;
      stack_.pop_back();
      ++p;
      if (!(object ? handler_.end_object() : handler_.end_array())) return false;
      goto after;
    }
    return false;
  }

  bool literal(const char*& p, std::string_view word) {
    if (static_cast<std::size_t>(end_ - p) < word.size() ||
        std::string_view(p, word.size()) != word) {
      return false;
    }
    p += word.size();
    return true;
  }

  static int hex(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }
  // Four hex digits after "\u" at p; -1 when they are not there.
  long codeUnit(const char* p) const {
    if (end_ - p < 4) return -1;
    long unit = 0;
    for (int i = 0; i < 4; ++i) {
      const int digit = hex(p[i]);
      if (digit < 0) return -1;
      unit = unit * 16 + digit;
    }
    return unit;
  }
  // The length of the well-formed UTF-8 sequence (RFC 3629) of two or more bytes at p, 0 if there
  // is none.
  std::size_t utf8(const char* p) const {
    auto at = [&](std::ptrdiff_t i) { return static_cast<unsigned char>(p[i]); };
    auto in = [&](std::ptrdiff_t i, unsigned lo, unsigned hi) {
      return p + i < end_ && at(i) >= lo && at(i) <= hi;
    };
    const unsigned char c = at(0);
    if (c >= 0xC2 && c <= 0xDF) return in(1, 0x80, 0xBF) ? 2 : 0;
    if (c == 0xE0) return in(1, 0xA0, 0xBF) && in(2, 0x80, 0xBF) ? 3 : 0;
    if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF)
      return in(1, 0x80, 0xBF) && in(2, 0x80, 0xBF) ? 3 : 0;
    if (c == 0xED) return in(1, 0x80, 0x9F) && in(2, 0x80, 0xBF) ? 3 : 0;
    if (c == 0xF0) return in(1, 0x90, 0xBF) && in(2, 0x80, 0xBF) && in(3, 0x80, 0xBF) ? 4 : 0;
    if (c >= 0xF1 && c <= 0xF3)
      return in(1, 0x80, 0xBF) && in(2, 0x80, 0xBF) && in(3, 0x80, 0xBF) ? 4 : 0;
    if (c == 0xF4) return in(1, 0x80, 0x8F) && in(2, 0x80, 0xBF) && in(3, 0x80, 0xBF) ? 4 : 0;
    return 0;
  }

  // The string at p (its opening quote) into buffer_; p past its closing quote.
  bool string(const char*& p) {
    buffer_.clear();
    ++p;
    const char* run = p;
    while (true) {
      while (p != end_ && kPlain[static_cast<unsigned char>(*p)]) ++p;  // most of a string
      if (p == end_) return false;
      const auto c = static_cast<unsigned char>(*p);
      if (c == '"') {
        buffer_.append(run, p);
        ++p;
        return true;
      }
      if (c == '\\') {
        buffer_.append(run, p);
        if (++p == end_) return false;
        switch (*p++) {
          case '"':
            buffer_ += '"';
            break;
          case '\\':
            buffer_ += '\\';
            break;
          case '/':
            buffer_ += '/';
            break;
          case 'b':
            buffer_ += '\b';
            break;
          case 'f':
            buffer_ += '\f';
            break;
          case 'n':
            buffer_ += '\n';
            break;
          case 'r':
            buffer_ += '\r';
            break;
          case 't':
            buffer_ += '\t';
            break;
          case 'u': {
            long code = codeUnit(p);
            if (code < 0) return false;
            p += 4;
            if (code >= 0xDC00 && code <= 0xDFFF) return false;  // a low surrogate first
            if (code >= 0xD800 && code <= 0xDBFF) {              // ... must follow a high one
              if (end_ - p < 2 || p[0] != '\\' || p[1] != 'u') return false;
              const long low = codeUnit(p + 2);
              if (low < 0xDC00 || low > 0xDFFF) return false;
              p += 6;
              code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
            }
            appendUtf8(buffer_, static_cast<char32_t>(code));
            break;
          }
          default:
            return false;
        }
        run = p;
        continue;
      }
      if (c < 0x80) return false;  // a control character (the rest of ASCII is plain)
      const std::size_t length = utf8(p);
      if (length == 0) return false;
      p += length;
    }
  }

  // A number as nlohmann reads it: without a fraction or exponent an unsigned integer, or a
  // signed one when it is negative, or else (also when the integer does not fit) a double, which
  // must be finite.
  bool number(const char*& p) {
    const char* start = p;
    const char* q = p;
    if (q != end_ && *q == '-') ++q;
    if (q == end_) return false;
    if (*q == '0') {
      ++q;
    } else if (*q >= '1' && *q <= '9') {
      while (q != end_ && *q >= '0' && *q <= '9') ++q;
    } else {
      return false;
    }
    bool integer = true;
    if (q != end_ && *q == '.') {
      integer = false;
      ++q;
      if (q == end_ || *q < '0' || *q > '9') return false;
      while (q != end_ && *q >= '0' && *q <= '9') ++q;
    }
    if (q != end_ && (*q == 'e' || *q == 'E')) {
      integer = false;
      ++q;
      if (q != end_ && (*q == '+' || *q == '-')) ++q;
      if (q == end_ || *q < '0' || *q > '9') return false;
      while (q != end_ && *q >= '0' && *q <= '9') ++q;
    }
    p = q;
    if (integer) {
      if (*start == '-') {
        std::int64_t value = 0;
        if (const auto [end, error] = std::from_chars(start, q, value);
            error == std::errc() && end == q) {
          return handler_.number_integer(value);
        }
      } else {
        std::uint64_t value = 0;
        if (const auto [end, error] = std::from_chars(start, q, value);
            error == std::errc() && end == q) {
          return handler_.number_unsigned(value);
        }
      }
    }
    // An integer too large falls through to here, as in nlohmann. A double out of range is refused
    // (nlohmann refuses an infinite one and takes one that underflows; both then get its message).
    double value = 0.0;
    if (const auto [end, error] = std::from_chars(start, q, value);
        error != std::errc() || end != q) {
      return false;
    }
    if constexpr (wantsNumberText<Handler>()) number_.assign(start, q);
    return handler_.number_float(value, number_);
  }

  const char* begin_;
  const char* end_;
  Handler& handler_;
  Cursor cursor_;
  const char* skipFrom_ = nullptr;
  const char* skipTo_ = nullptr;
  const char* p_ = nullptr;  // where values() stopped
  std::vector<char> stack_;
  std::string buffer_, number_;
};

}  // namespace signwright::lexicon::json
