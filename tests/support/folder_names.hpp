#pragma once
// The names in a folder, sorted: what tests of writers check is there, and nothing else.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace signwright::test {

inline std::vector<std::string> namesIn(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace signwright::test
