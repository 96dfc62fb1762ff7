// PNG sequence file names from a printf-style pattern, parsed here rather than handed to printf,
// so a pattern from the command line can never read arguments that are not there.
#include "signwright/export_video/frame_pattern.hpp"

#include <cctype>
#include <optional>
#include <string>

namespace signwright::export_video {
namespace {

struct Conversion {
  std::size_t begin = 0;  // the '%'
  std::size_t end = 0;    // one past the conversion letter
  bool zeroPad = false;
  int width = 0;
};

// The one integer conversion of `pattern`, or why there is not exactly one.
Result<Conversion> findConversion(std::string_view pattern) {
  std::optional<Conversion> found;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    Conversion conversion;
    conversion.begin = i;
    std::size_t j = i + 1;
    if (j < pattern.size() && pattern[j] == '0') {
      conversion.zeroPad = true;
      ++j;
    }
    const std::size_t digits = j;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
    if (j - digits > 1) {
      return Error{"the frame number's width in '" + std::string(pattern) + "' is more than 9"};
    }
    if (j > digits) conversion.width = pattern[digits] - '0';
    if (j >= pattern.size() || (pattern[j] != 'd' && pattern[j] != 'i' && pattern[j] != 'u')) {
      return Error{"'" + std::string(pattern) + "' has a '%' that is not an integer conversion " +
                   "like %d or %05d (write a literal '%' as %%)"};
    }
    conversion.end = j + 1;
    if (found) {
      return Error{"'" + std::string(pattern) + "' has more than one frame number conversion"};
    }
    found = conversion;
    i = j;
  }
  if (!found) {
    return Error{"'" + std::string(pattern) + "' has no frame number conversion like %d or %05d"};
  }
  return *found;
}

// `text` with "%%" written as "%".
std::string literal(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '%' && i + 1 < text.size() && text[i + 1] == '%') ++i;
  }
  return out;
}

}  // namespace

Status checkFramePattern(std::string_view pattern) {
  const std::string prefix = "option pattern: ";
  if (pattern.empty()) return Error{prefix + "empty"};
  if (pattern.find('/') != std::string_view::npos || pattern.find('\\') != std::string_view::npos) {
    return Error{prefix + "'" + std::string(pattern) + "' is a path; give a file name only"};
  }
  auto conversion = findConversion(pattern);
  if (!conversion) return Error{prefix + conversion.error().message};
  return {};
}

std::string frameFileName(std::string_view pattern, long long number) {
  auto conversion = findConversion(pattern);
  if (!conversion) return {};
  std::string digits = std::to_string(number);
  const auto width = static_cast<std::size_t>(conversion->width);
  if (digits.size() < width) {
    digits.insert(0, width - digits.size(), conversion->zeroPad ? '0' : ' ');
  }
  return literal(pattern.substr(0, conversion->begin)) + digits +
         literal(pattern.substr(conversion->end));
}

}  // namespace signwright::export_video
