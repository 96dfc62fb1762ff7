// This parser against the reference implementation, @sutton-signwriting/core (npm, MIT), run
// with node: every ISWA 2010 key in a sign and a few thousand generated signs, converted to SWU
// and back and parsed by both. Also checks that data/iswa2010.json is what the installed font says,
// and that data/iswa2010_hands.json gives each hand base the symbol ID the reference gives it.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../shell_command.hpp"

#include "signwright/notation/signwriting/formal_signwriting.hpp"
#include "signwright/notation/signwriting/iswa2010.hpp"

namespace sw = signwright::signwriting;
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> corpus() {
  std::vector<std::string> signs;
  const auto keys = sw::iswa2010Keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const sw::SymbolKey next = keys[(i * 7919) % keys.size()];
    signs.push_back("AS00000" + sw::keyText(keys[i]) + "M518x529" + sw::keyText(keys[i]) +
                    "481x471" + sw::keyText(next) + "250x749");
  }
  std::uint32_t state = 99;
  auto random = [&state]() {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  const char* styles[] = {"", "-C", "-P10G_blue_D_red,Cyan_Z1.1", "--D01_yellow_", "---myclass!"};
  const char boxes[] = {'B', 'L', 'M', 'R'};
  for (int i = 0; i < 3000; ++i) {
    sw::Sign sign;
    sign.hasPrefix = random() % 2 == 0;
    sign.box = static_cast<sw::BoxMarker>(boxes[random() % 4]);
    sign.max = {static_cast<std::int16_t>(250 + random() % 500),
                static_cast<std::int16_t>(250 + random() % 500)};
    const auto count = random() % 7;
    for (std::uint32_t s = 0; s < count; ++s) {
      const sw::SymbolKey key = keys[random() % keys.size()];
      if (sign.hasPrefix) sign.sequence.push_back(key);
      sign.symbols.push_back({key,
                              {static_cast<std::int16_t>(250 + random() % 500),
                               static_cast<std::int16_t>(250 + random() % 500)}});
    }
    if (sign.hasPrefix && sign.sequence.empty()) sign.sequence.push_back({});
    signs.push_back(sw::formatSign(sign, sw::Encoding::Fsw) + styles[random() % 5]);
  }
  return signs;
}

// What reference_core.mjs answers for the signs, one JSON object each (none when node fails, which
// is a test failure): the signs are written into the build tree as `name` and piped into node.
std::vector<nlohmann::json> referenceAnswers(const std::vector<std::string>& signs,
                                             const std::string& name) {
  const fs::path dir =
      fs::path(SIGNWRIGHT_BINARY_DIR) / "tests" / "plugins" / "notation" / "reference";
  fs::create_directories(dir);
  {
    std::ofstream input(dir / name);
    for (const auto& s : signs) input << s << '\n';
  }
  int status = 0;
  const std::string output = signwright::test::runShellCommand(
      "NODE_PATH='" SIGNWRIGHT_SUTTON_NPM_DIR "/node_modules' '" SIGNWRIGHT_NODE "' '" +
          std::string(SIGNWRIGHT_SOURCE_DIR) +
          "/tests/plugins/notation/signwriting/reference_core.mjs' < '" + (dir / name).string() +
          "'",
      status);
  std::vector<nlohmann::json> answers;
  if (status != 0) {
    ADD_FAILURE() << "node exited with " << status << ": " << output;
    return answers;
  }
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) answers.push_back(nlohmann::json::parse(line));
  return answers;
}

}  // namespace

TEST(ReferenceImplementation, AgreesOnEverySignOfTheCorpus) {
  const auto signs = corpus();
  const auto answers = referenceAnswers(signs, "signs.txt");
  ASSERT_EQ(answers.size(), signs.size());
  for (std::size_t index = 0; index < signs.size(); ++index) {
    const std::string& fsw = signs[index];
    const auto& reference = answers[index];
    const auto swu = sw::convertText(fsw, sw::Encoding::Swu);
    ASSERT_FALSE(swu.error) << fsw << ": " << swu.error->reason;
    ASSERT_EQ(swu.text, reference.at("swu").get<std::string>()) << fsw;
    ASSERT_EQ(reference.at("back").get<std::string>(), fsw) << fsw;
    sw::Sign sign;
    ASSERT_FALSE(sw::parseSign(fsw, sign));
    std::vector<std::string> sequence;
    for (const auto key : sign.sequence) sequence.push_back(sw::keyText(key));
    ASSERT_EQ(reference.at("sequence").get<std::vector<std::string>>(), sequence) << fsw;
    ASSERT_EQ(reference.at("box").get<std::string>(), std::string(1, static_cast<char>(sign.box)));
    ASSERT_EQ(reference.at("max").at(0).get<int>(), sign.max.x) << fsw;
    ASSERT_EQ(reference.at("max").at(1).get<int>(), sign.max.y) << fsw;
    const auto& spatials = reference.at("spatials");
    ASSERT_EQ(spatials.size(), sign.symbols.size()) << fsw;
    for (std::size_t s = 0; s < spatials.size(); ++s) {
      ASSERT_EQ(spatials[s].at(0).get<std::string>(), sw::keyText(sign.symbols[s].key)) << fsw;
      ASSERT_EQ(spatials[s].at(1).get<int>(), sign.symbols[s].coord.x) << fsw;
      ASSERT_EQ(spatials[s].at(2).get<int>(), sign.symbols[s].coord.y) << fsw;
    }
    std::string style;
    if (sign.style) sw::appendStyle(style, *sign.style);
    ASSERT_EQ(reference.at("style").get<std::string>(), style) << fsw;
  }
}

TEST(ReferenceImplementation, GivesEachHandBaseTheIswaIdOfTheHandTable) {
  const auto hands = nlohmann::json::parse(readFile(
      fs::path(SIGNWRIGHT_SOURCE_DIR) / "plugins/notation/signwriting/data/iswa2010_hands.json"));
  // One sign per hand base, with the first key of the base that ISWA 2010 has.
  std::vector<std::string> bases, signs;
  for (const sw::SymbolKey key : sw::iswa2010Keys()) {
    if (key.base < 0x100 || key.base > 0x204) continue;
    const std::string base = sw::keyText(key).substr(0, 4);
    if (!bases.empty() && bases.back() == base) continue;
    bases.push_back(base);
    signs.push_back("M518x529" + sw::keyText(key) + "481x471");
  }
  ASSERT_EQ(bases.size(), hands.at("hands").size());
  const auto answers = referenceAnswers(signs, "hands.txt");
  ASSERT_EQ(answers.size(), bases.size());
  for (std::size_t i = 0; i < bases.size(); ++i) {
    const auto& hand = hands.at("hands").at(i);
    EXPECT_EQ(hand.at("base").get<std::string>(), bases[i]);
    EXPECT_EQ(hand.at("iswaId").get<std::string>(),
              answers[i].at("baseSymids").at(0).get<std::string>())
        << bases[i];
  }
}

TEST(ReferenceImplementation, FontHasExactlyTheKeysOfTheTable) {
  int status = 0;
  const std::string derived = signwright::test::runShellCommand(
      "'" SIGNWRIGHT_NODE "' '" + std::string(SIGNWRIGHT_SOURCE_DIR) +
          "/plugins/notation/signwriting/tools/derive_iswa2010.mjs' '" SIGNWRIGHT_SUTTON_NPM_DIR
          "/node_modules/@sutton-signwriting/font-ttf/font/SuttonSignWritingLine.ttf'",
      status);
  ASSERT_EQ(status, 0);
  EXPECT_EQ(derived, readFile(fs::path(SIGNWRIGHT_SOURCE_DIR) /
                              "plugins/notation/signwriting/data/iswa2010.json"));
}
