#pragma once
// Reading exported video files back with programs Signwright did not write: FFmpeg's ffprobe and
// ffmpeg (their paths come from the build: SIGNWRIGHT_FFPROBE, SIGNWRIGHT_FFMPEG), and the MP4
// boxes and GIF extensions read by hand from the bytes.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace signwright::test {

// Whether ffprobe or ffmpeg was not found when the build was configured.
bool videoReadersMissing();

// ffprobe's streams and format of `file`, frames counted (nb_read_frames); discarded JSON when
// ffprobe fails.
nlohmann::json probeVideo(const std::filesystem::path& file);

// The first stream of probeVideo's answer in a line: "h264 yuv420p 320x240, 64 frames" (codec,
// pixel format as decoded, size, frames counted), with ", N streams" when there are more than
// one; "unreadable" when ffprobe read nothing.
std::string streamSummary(const nlohmann::json& info);
// The container's duration in seconds (format.duration); -1 without one.
double probedDuration(const nlohmann::json& info);

// Frame `index` of `file` decoded by ffmpeg as RGB (width x height x 3 bytes, rows from the top),
// through the scratch file `rawFile`; empty when ffmpeg fails.
std::vector<std::uint8_t> decodeVideoFrame(const std::filesystem::path& file, int index,
                                           const std::filesystem::path& rawFile);

std::vector<std::uint8_t> fileBytes(const std::filesystem::path& file);

// The types of an MP4 file's top-level boxes, in order ("ftyp", "moov", "mdat", ...).
std::vector<std::string> topLevelBoxes(const std::vector<std::uint8_t>& data);

// Whether the index (moov) comes before the media data (mdat): an MP4 a browser plays while it
// loads; nullopt when either box is missing.
std::optional<bool> indexBeforeMedia(const std::vector<std::uint8_t>& data);

// The names of the files in `folder`, sorted.
std::vector<std::string> sortedFileNames(const std::filesystem::path& folder);

// The loop count of a GIF's NETSCAPE2.0 application extension (0: forever); nullopt without one.
std::optional<int> gifLoopCount(const std::vector<std::uint8_t>& data);

}  // namespace signwright::test
