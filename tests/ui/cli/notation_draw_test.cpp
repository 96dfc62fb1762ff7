// `signwright notation draw`: the real executable with the real plugin and the fonts the build
// installed; exit codes, messages and the files it writes.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "run_command.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSign =
    "AS10011S10019S2e704S2e748M525x535S2e748483x510S10011501x466S2e704510x500S10019476x475";

fs::path scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("sw_draw_cli_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  return folder / name;
}

std::string contents(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

TEST(NotationDraw, WritesAPngOfTheSignsSizeTimesTheScale) {
  const fs::path out = scratch("sign.png");
  const auto result = runSignwright({"notation", "draw", "--system", "signwriting", kSign, "--out",
                                     out.string(), "--scale", "2"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("(98 x 138, 1 item, 4 symbols)"), std::string::npos) << result.out;
  const std::string png = contents(out);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR: width and height, big-endian, at bytes 16..23.
  auto word = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(word(16), 98);
  EXPECT_EQ(word(20), 138);
}

TEST(NotationDraw, WritesASvgWithOneGroupPerSymbolAndTheSignsBox) {
  const fs::path out = scratch("text.svg");
  const auto result = runSignwright({"notation", "draw", "--system", "signwriting", "-", "--out",
                                     out.string(), "--line", "#0000cc", "--fill", "yellow"},
                                    std::string(kSign) + "\n");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::string svg = contents(out);
  EXPECT_NE(svg.find("viewBox=\"476 466 49 69\""), std::string::npos);
  std::size_t groups = 0;
  for (std::size_t at = 0; (at = svg.find("<g class=\"symbol\"", at)) != std::string::npos; ++at)
    ++groups;
  EXPECT_EQ(groups, 4u);
  EXPECT_NE(svg.find("class=\"line\" fill=\"#0000cc\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"fill\" fill=\"#ffff00\""), std::string::npos);
}

TEST(NotationDraw, InvalidTextIsExit2WithItsOffset) {
  const auto result = runSignwright({"notation", "draw", "--system", "signwriting",
                                     "M525x535S2e748483x51", "--out", scratch("bad.png").string()});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("signwright: notation draw: offset 14:"), std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(scratch("bad.png")));
}

TEST(NotationDraw, AnUnknownExtensionOrABadOptionIsExit2) {
  auto result = runSignwright({"notation", "draw", "--system", "signwriting", kSign, "--out",
                               scratch("sign.gif").string()});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("unknown picture type"), std::string::npos) << result.err;
  result = runSignwright({"notation", "draw", "--system", "signwriting", kSign});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("--out"), std::string::npos);
  result = runSignwright({"notation", "draw", "--system", "signwriting", kSign, "--out",
                          scratch("x.png").string(), "--line", "sunshine"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("--line sunshine"), std::string::npos) << result.err;
  result = runSignwright({"notation", "draw", "--system", "signwriting", kSign, "--out",
                          scratch("x.png").string(), "--scale", "0"});
  EXPECT_EQ(result.exitCode, 2);
  result = runSignwright({"notation", "draw", "--system", "hamnosys", "hamflathand", "--out",
                          scratch("x.png").string()});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("signwriting only"), std::string::npos) << result.err;
}

TEST(NotationDraw, AnUnwritableFileOrMissingFontsIsExit1) {
  auto result = runSignwright({"notation", "draw", "--system", "signwriting", kSign, "--out",
                               "/nonexistent-folder/sign.svg"});
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find("/nonexistent-folder/sign.svg: cannot write"), std::string::npos)
      << result.err;
  const fs::path noFonts = scratch("no-fonts");
  fs::create_directories(noFonts);
  result = runSignwright({"notation", "draw", "--system", "signwriting", kSign, "--out",
                          scratch("y.png").string(), "--fonts", noFonts.string()});
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find((noFonts / "SuttonSignWritingLine.ttf").string()), std::string::npos)
      << result.err;
}

TEST(NotationDraw, IsDocumentedInHelp) {
  auto result = runSignwright({"help", "notation"});
  EXPECT_NE(result.out.find("notation draw - draw SignWriting"), std::string::npos) << result.out;
  result = runSignwright({"help", "notation", "draw"});
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("--out FILE.svg|FILE.png"), std::string::npos) << result.out;
}

}  // namespace
}  // namespace signwright::test
