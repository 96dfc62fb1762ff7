#pragma once
// Structured inputs for the document fuzzers, besides the bytes as they come: the first byte
// chooses what the rest makes. Random bytes rarely nest ten thousand deep, repeat an entry a
// hundred thousand times or write 1e999; these do, so that every reader meets its limits.
//   0, 1   the bytes as they are (after the first)
//   2      deep nesting: '[' or '{"k":' as many times as the next two bytes say (x8), then the rest
//   3      a huge count: the rest repeated (as many times as the next two bytes say, x4, up to
//          2 MiB) in an array
//   4      the seed document with the rest put in at a place the next two bytes choose
//   5      the seed document with an extreme value in place of one of its numbers: 1e999, a
//          thousand digits, -0, a duplicate key, \u0000 in a string
//   6      self-reference: the seed with its first string value (a name, a gloss) put in where the
//          next byte chooses, so that a document names itself
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "fuzz_check.hpp"

namespace signwright::fuzz {

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::size_t twoBytes() { return (std::size_t{byte()} << 8) | byte(); }
  std::string_view rest() const {
    return {reinterpret_cast<const char*>(data_) + at_, size_ - at_};
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

inline std::string structuredDocument(const std::uint8_t* data, std::size_t size,
                                      std::string_view seed) {
  Input in(data, size);
  const std::uint8_t mode = in.byte() % 7;
  switch (mode) {
    case 2: {
      const bool object = (in.byte() & 1) != 0;
      const std::size_t depth = in.twoBytes() * 8;
      std::string text;
      text.reserve(depth * 6 + in.rest().size());
      for (std::size_t i = 0; i < depth; ++i) text += object ? "{\"k\":" : "[";
      text += in.rest();
      return text;
    }
    case 3: {
      const std::size_t count = in.twoBytes() * 4;
      const std::string_view item = in.rest().empty() ? std::string_view("0") : in.rest();
      std::string text = "[";
      text.reserve(count * (item.size() + 1) + 2);
      for (std::size_t i = 0; i < count && text.size() < (std::size_t{2} << 20); ++i) {
        if (i > 0) text += ',';
        text += item;
      }
      return text + "]";
    }
    case 4: {
      std::string text(seed);
      text.insert(in.twoBytes() % (text.size() + 1), in.rest());
      return text;
    }
    case 5: {
      static constexpr std::string_view kValues[] = {"1e999",
                                                     "-1e999",
                                                     "1e-999",
                                                     "-0",
                                                     "\"\\u0000\"",
                                                     "\"a\\u0000b\"",
                                                     "18446744073709551616"};
      std::string text(seed);
      const std::uint8_t which = in.byte();
      std::string value =
          which % 8 == 7 ? std::string(1000, '9') : std::string(kValues[which % 8 % 7]);
      // Which number of the seed (or, for a duplicate key, which member) is replaced.
      std::size_t skip = in.byte(), at = 0;
      for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if ((c >= '0' && c <= '9') || c == '-') {
          at = i;
          if (skip-- == 0) break;
          while (i < text.size() && text[i] != ',' && text[i] != '}' && text[i] != ']') ++i;
        }
      }
      std::size_t end = at;
      while (end < text.size() && text[end] != ',' && text[end] != '}' && text[end] != ']') ++end;
      if ((which & 0x80) != 0) {
        // A duplicate key: the member before the number once more, after it.
        const std::size_t keyEnd = text.rfind('"', at);
        const std::size_t key =
            keyEnd == std::string::npos || keyEnd == 0 ? keyEnd : text.rfind('"', keyEnd - 1);
        if (key != std::string::npos && keyEnd != 0)
          return text.substr(0, end) + "," + text.substr(key, end - key) + text.substr(end);
      }
      return text.substr(0, at) + value + text.substr(end) + std::string(in.rest());
    }
    case 6: {
      std::string text(seed);
      const std::size_t open = text.find(": \"");
      if (open == std::string::npos) return text;
      const std::size_t close = text.find('"', open + 3);
      const std::string name = text.substr(open + 2, close - open - 1);
      std::size_t at = in.byte() % (text.size() + 1);
      text.insert(at, name);
      return text + std::string(in.rest());
    }
    default:
      return std::string(in.rest());
  }
}

// A refusal has a line per problem, none empty, and quotes no more of the input than a person can
// read (the readers cap what they quote).
inline void checkProblems(const std::string& problems) {
  if (problems.empty()) failed("a refusal without a reason", "");
  std::size_t start = 0;
  while (start <= problems.size()) {
    std::size_t end = problems.find('\n', start);
    if (end == std::string::npos) end = problems.size();
    const std::string_view line(problems.data() + start, end - start);
    if (line.empty()) failed("an empty problem line", problems.substr(0, 300));
    if (line.size() > 4096) failed("a problem line longer than 4096 bytes", line.substr(0, 300));
    start = end + 1;
  }
}

// A document read with `parse`: refused with well-formed problems (checkProblems), or accepted,
// and then written with `write` (to a string) it reads again and writes the same. What was read.
template <typename Parse, typename Write>
auto readAndWriteAgain(const std::string& text, Parse parse, Write write, const char* kind)
    -> std::optional<std::decay_t<decltype(*parse(text))>> {
  auto read = parse(text);
  if (!read) {
    checkProblems(read.error().message);
    return std::nullopt;
  }
  const std::string written = write(*read);
  auto again = parse(written);
  if (!again) failed(kind, "a written document did not read: " + again.error().message);
  if (write(*again) != written) failed(kind, "the round trip changed the document: " + written);
  return std::move(read).value();
}

}  // namespace signwright::fuzz
