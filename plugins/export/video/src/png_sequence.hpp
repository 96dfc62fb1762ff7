#pragma once
// A PNG sequence: one RGB PNG file per frame in a folder, named by a pattern.

#include <filesystem>
#include <memory>
#include <string>

#include "signwright/export_video/frame_encoder.hpp"

namespace signwright::export_video {

// Checks the pattern (checkFramePattern) and that `folder` is a folder.
Result<std::unique_ptr<FrameEncoder>> openPngSequence(const std::filesystem::path& folder,
                                                      const std::string& pattern);

}  // namespace signwright::export_video
