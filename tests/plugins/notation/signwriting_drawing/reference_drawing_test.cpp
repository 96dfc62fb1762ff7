// The layout against the Sutton fonts' own package: @sutton-signwriting/font-ttf's fsw.signSvg
// (MIT, Steve Slevinski) run with node on every sign of the default lexicon and on the
// specification's example with style strings; the box (viewBox, width, height), each symbol's
// position and its colours must be the same.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../shell_command.hpp"

#include "signwright/notation/signwriting/drawing.hpp"

namespace sw = signwright::signwriting;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> signsToCompare() {
  std::vector<std::string> signs;
  std::ifstream file(std::string(SIGNWRIGHT_SOURCE_DIR) + "/lexicon/data/50-signs.json");
  const auto lexicon = nlohmann::json::parse(file, nullptr, true, true);
  for (const auto& sign : lexicon["signs"]) {
    if (!sign.contains("notations") || !sign["notations"].contains("signwriting")) continue;
    // fsw.signSvg draws one sign: a sign text (a compound such as WE-LEARN) is compared sign by
    // sign (FSW separates them with spaces; punctuation, a lone S symbol, is no sign).
    std::istringstream words(sign["notations"]["signwriting"].get<std::string>());
    std::string word;
    while (words >> word) {
      if (word.front() != 'S') signs.push_back(word);
    }
  }
  const std::string example =
      "AS10011S10019S2e704S2e748M525x535S2e748483x510S10011501x466S2e704510x500S10019476x475";
  for (const char* style :
       {"", "-P10", "-P05G_white_", "-D_blue,yellow_", "-C", "-D_red_", "--D01_cyan_D03_00f,f00_"})
    signs.push_back(example + style);
  return signs;
}

}  // namespace

TEST(FontTtfReference, SignBoxesPositionsAndColoursAreTheSame) {
  auto fonts = sw::SuttonFonts::open(SIGNWRIGHT_SUTTON_FONTS_DIR);
  ASSERT_TRUE(fonts.ok()) << fonts.error().message;
  const auto signs = signsToCompare();
  ASSERT_GT(signs.size(), 30u);
  const fs::path input =
      fs::temp_directory_path() / ("sw_font_ttf_reference_" + std::to_string(::getpid()) + ".txt");
  {
    std::ofstream out(input);
    for (const auto& sign : signs) out << sign << '\n';
  }
  int status = 0;
  const std::string output = signwright::test::runShellCommand(
      "NODE_PATH='" SIGNWRIGHT_SUTTON_NPM_DIR "/node_modules' '" SIGNWRIGHT_NODE "' '" +
          std::string(SIGNWRIGHT_SOURCE_DIR) +
          "/tests/plugins/notation/signwriting_drawing/reference_font_ttf.mjs' < '" +
          input.string() + "'",
      status);
  fs::remove(input);
  ASSERT_EQ(status, 0) << output;
  std::istringstream lines(output);
  std::string line;
  std::size_t index = 0;
  while (std::getline(lines, line)) {
    ASSERT_LT(index, signs.size());
    const std::string& text = signs[index++];
    SCOPED_TRACE(text);
    const auto reference = nlohmann::json::parse(line);
    sw::SignText parsed;
    ASSERT_FALSE(sw::parseText(text, parsed));
    auto drawing = sw::layoutText(parsed, *fonts);
    ASSERT_TRUE(drawing.ok()) << drawing.error().message;
    ASSERT_EQ(reference["viewBox"].size(), 4u);
    EXPECT_EQ(drawing->left, reference["viewBox"][0].get<double>());
    EXPECT_EQ(drawing->top, reference["viewBox"][1].get<double>());
    EXPECT_EQ(drawing->width, reference["viewBox"][2].get<double>());
    EXPECT_EQ(drawing->height, reference["viewBox"][3].get<double>());
    EXPECT_EQ(drawing->width, reference["width"].get<double>());
    EXPECT_EQ(drawing->height, reference["height"].get<double>());
    ASSERT_EQ(drawing->symbols.size(), reference["symbols"].size());
    for (std::size_t s = 0; s < drawing->symbols.size(); ++s) {
      const auto& theirs = reference["symbols"][s];
      const sw::PlacedSymbol& ours = drawing->symbols[s];
      EXPECT_EQ(ours.x, theirs[0].get<double>()) << "symbol " << s + 1;
      EXPECT_EQ(ours.y, theirs[1].get<double>()) << "symbol " << s + 1;
      EXPECT_EQ(sw::parseColour(theirs[2].get<std::string>()), ours.fill) << "symbol " << s + 1;
      EXPECT_EQ(sw::parseColour(theirs[3].get<std::string>()), ours.line) << "symbol " << s + 1;
    }
  }
  EXPECT_EQ(index, signs.size());
}
