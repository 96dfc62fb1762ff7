#pragma once
// The file names of a PNG sequence: a printf-style pattern with exactly one integer conversion
// ("frame_%05d.png").

#include <string>
#include <string_view>

#include "signwright/kernel/result.hpp"

namespace signwright::export_video {

// Fails, saying why, unless `pattern` is a file name (no '/') with exactly one conversion "%d" or
// "%<width>d" / "%0<width>d" (also 'i' or 'u'), width at most 9, and any other '%' written "%%".
Status checkFramePattern(std::string_view pattern);
// The name of frame `number` (a checked pattern).
std::string frameFileName(std::string_view pattern, long long number);

}  // namespace signwright::export_video
