// Option values the drawing commands share: sizes, colours, numbers.
#include "option_values.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "signwright/app/render_session.hpp"
#include "signwright/kernel/plugin/renderer.hpp"

namespace signwright::cli {

bool parseSize(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  if (x == std::string::npos) return false;
  try {
    std::size_t used = 0;
    width = std::stoi(text.substr(0, x), &used);
    if (used != x) return false;
    height = std::stoi(text.substr(x + 1), &used);
    if (used != text.size() - x - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return width >= 1 && height >= 1 && width <= plugin::kMaxImageSize &&
         height <= plugin::kMaxImageSize;
}

// "#rrggbb" (sRGB, like a web colour) or "r,g,b" with linear components in [0, 1].
std::optional<glm::vec4> parseColour(const std::string& text) {
  if (text.size() == 7 && text[0] == '#') {
    glm::vec4 c(1.0f);
    for (int i = 0; i < 3; ++i) {
      unsigned value = 0;
      if (std::sscanf(text.c_str() + 1 + 2 * i, "%2x", &value) != 1) return std::nullopt;
      c[i] = app::srgbToLinear(static_cast<float>(value) / 255.0f);
    }
    return c;
  }
  float r = 0, g = 0, b = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%f,%f,%f%c", &r, &g, &b, &tail) == 3 && r >= 0 && r <= 1 &&
      g >= 0 && g <= 1 && b >= 0 && b <= 1) {
    return glm::vec4(r, g, b, 1.0f);
  }
  return std::nullopt;
}

std::optional<double> parseNumber(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace signwright::cli
