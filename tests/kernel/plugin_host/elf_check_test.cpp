// The ELF structure check the host runs before it loads a library (elf_check.hpp): a real ELF
// file (this test program) whole passes, cut at any length it is refused with the reason.
#include "signwright/plugin_host/elf_check.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace signwright::plugin {
namespace {

namespace fs = std::filesystem;

class ElfCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "signwright-elf-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    std::ifstream self("/proc/self/exe", std::ios::binary);
    bytes_.assign(std::istreambuf_iterator<char>(self), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes_.size(), 64u * 1024);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path cut(std::size_t length) {
    const fs::path path = dir_ / ("cut-" + std::to_string(length) + ".so");
    std::ofstream(path, std::ios::binary)
        .write(bytes_.data(), static_cast<std::streamsize>(length));
    return path;
  }

  fs::path dir_;
  std::vector<char> bytes_;
};

TEST_F(ElfCheck, AWholeLibraryPassesAndEveryCutOneIsRefusedWithTheReason) {
  EXPECT_EQ(elfStructureProblem(cut(bytes_.size())), std::nullopt);
  for (std::size_t length : {std::size_t{20}, std::size_t{63}, std::size_t{1024},
                             std::size_t{64 * 1024}, bytes_.size() / 2, bytes_.size() - 1}) {
    const auto problem = elfStructureProblem(cut(length));
    ASSERT_TRUE(problem) << length;
    EXPECT_EQ(problem->rfind("truncated: ", 0), 0u) << *problem;
    EXPECT_NE(problem->find("the file has " + std::to_string(length) + " bytes"), std::string::npos)
        << *problem;
  }
  EXPECT_NE(elfStructureProblem(cut(1024))->find("ends at byte"), std::string::npos);
}

TEST_F(ElfCheck, WhatIsNotAnElfFileIsLeftToTheLoader) {
  const fs::path text = dir_ / "text.so";
  std::ofstream(text) << "not a library\n";
  EXPECT_EQ(elfStructureProblem(text), std::nullopt);
  EXPECT_EQ(elfStructureProblem(dir_ / "absent.so"), std::nullopt);
  EXPECT_EQ(elfStructureProblem(cut(3)), std::nullopt) << "too short to be called ELF";
}

}  // namespace
}  // namespace signwright::plugin
