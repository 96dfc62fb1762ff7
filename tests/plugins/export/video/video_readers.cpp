// The readers of video_readers.hpp.
#include "video_readers.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>

namespace signwright::test {
namespace {

// `text` quoted for the shell.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

// The command's standard output.
std::string output(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

}  // namespace

bool videoReadersMissing() {
  return std::string(SIGNWRIGHT_FFPROBE).empty() || std::string(SIGNWRIGHT_FFMPEG).empty();
}

nlohmann::json probeVideo(const std::filesystem::path& file) {
  const std::string out = output(quoted(SIGNWRIGHT_FFPROBE) +
                                 " -v error -show_streams -show_format -count_frames -of json " +
                                 quoted(file.string()));
  return nlohmann::json::parse(out, nullptr, false);
}

std::string streamSummary(const nlohmann::json& info) {
  if (info.is_discarded() || !info.contains("streams") || info["streams"].empty()) {
    return "unreadable";
  }
  const nlohmann::json& stream = info["streams"][0];
  std::string summary = stream.value("codec_name", "?") + " " + stream.value("pix_fmt", "?") + " " +
                        std::to_string(stream.value("width", 0)) + "x" +
                        std::to_string(stream.value("height", 0)) + ", " +
                        stream.value("nb_read_frames", "?") + " frames";
  if (info["streams"].size() > 1) {
    summary += ", " + std::to_string(info["streams"].size()) + " streams";
  }
  return summary;
}

double probedDuration(const nlohmann::json& info) {
  if (info.is_discarded() || !info.contains("format") || !info["format"].contains("duration")) {
    return -1.0;
  }
  return std::stod(info["format"]["duration"].get<std::string>());
}

std::vector<std::uint8_t> decodeVideoFrame(const std::filesystem::path& file, int index,
                                           const std::filesystem::path& rawFile) {
  std::filesystem::remove(rawFile);
  output(quoted(SIGNWRIGHT_FFMPEG) + " -v error -y -i " + quoted(file.string()) + " -vf " +
         quoted("select=eq(n\\," + std::to_string(index) + ")") +
         " -frames:v 1 -f rawvideo -pix_fmt rgb24 " + quoted(rawFile.string()));
  return fileBytes(rawFile);
}

std::vector<std::uint8_t> fileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> topLevelBoxes(const std::vector<std::uint8_t>& data) {
  std::vector<std::string> boxes;
  std::size_t at = 0;
  while (at + 8 <= data.size()) {
    std::uint64_t size = (std::uint64_t{data[at]} << 24) | (std::uint64_t{data[at + 1]} << 16) |
                         (std::uint64_t{data[at + 2]} << 8) | data[at + 3];
    boxes.emplace_back(data.begin() + static_cast<std::ptrdiff_t>(at + 4),
                       data.begin() + static_cast<std::ptrdiff_t>(at + 8));
    if (size == 1 && at + 16 <= data.size()) {  // a 64-bit size follows the type
      size = 0;
      for (std::size_t i = 0; i < 8; ++i) size = (size << 8) | data[at + 8 + i];
    } else if (size == 0) {  // to the end of the file
      size = data.size() - at;
    }
    if (size < 8) break;
    at += size;
  }
  return boxes;
}

std::optional<bool> indexBeforeMedia(const std::vector<std::uint8_t>& data) {
  const std::vector<std::string> boxes = topLevelBoxes(data);
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
  const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  if (moov == boxes.end() || mdat == boxes.end()) return std::nullopt;
  return moov < mdat;
}

std::vector<std::string> sortedFileNames(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<int> gifLoopCount(const std::vector<std::uint8_t>& data) {
  // Extension introducer 0x21, application label 0xFF, block size 11, "NETSCAPE2.0", then a
  // sub-block of 3 bytes: 1 and the loop count, little-endian.
  const std::vector<std::uint8_t> header = {0x21, 0xFF, 11,  'N', 'E', 'T', 'S', 'C',
                                            'A',  'P',  'E', '2', '.', '0', 3,   1};
  const auto found = std::search(data.begin(), data.end(), header.begin(), header.end());
  if (found == data.end() || data.end() - found < static_cast<std::ptrdiff_t>(header.size() + 2)) {
    return std::nullopt;
  }
  const auto at = static_cast<std::size_t>(found - data.begin()) + header.size();
  return data[at] | (data[at + 1] << 8);
}

}  // namespace signwright::test
