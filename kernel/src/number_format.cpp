#include "signwright/kernel/number_format.hpp"

#include <cstdio>
#include <cstdlib>
#include <limits>

namespace signwright {

std::string formatFloat(float value) {
  char buffer[32];
  for (int precision = 6; precision <= 9; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, static_cast<double>(value));
    if (std::strtof(buffer, nullptr) == value) break;
  }
  std::string text(buffer);
  if (text == "-0") text = "0";
  return text;
}

double shortestDouble(float value) {
  return std::strtod(formatFloat(value).c_str(), nullptr);
}

namespace {

// The float a double is stored as; beyond the float range an infinity (a plain cast would be
// undefined there).
float storedAsFloat(double value) {
  constexpr double kLargest = std::numeric_limits<float>::max();
  if (value > kLargest) return std::numeric_limits<float>::infinity();
  if (value < -kLargest) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(value);  // NaN stays NaN
}

}  // namespace

bool insideLimits(double value, double min, double max) {
  const float stored = storedAsFloat(value);
  return stored >= storedAsFloat(min) && stored <= storedAsFloat(max);
}

}  // namespace signwright
