#pragma once
// Option values the drawing commands (render, export) share.

#include <optional>
#include <string>

#include <glm/vec4.hpp>

namespace signwright::cli {

// "WIDTHxHEIGHT", each in 1..kMaxImageSize.
bool parseSize(const std::string& text, int& width, int& height);
// "#rrggbb" (sRGB, like a web colour) or "r,g,b" with linear components in [0, 1].
std::optional<glm::vec4> parseColour(const std::string& text);
// A finite number and nothing after it.
std::optional<double> parseNumber(const std::string& text);

}  // namespace signwright::cli
