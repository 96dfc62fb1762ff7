// Hostile and unlucky input through the real command: every reader bounded (nesting, size,
// expansion), refused with exit 2 and a message that says where, and nothing written.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

class HostileInput : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "signwright-hostile-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    db_ = (dir_ / "lexicon.sqlite").string();
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  // An empty lexicon of the test's own, with the sign language ase.
  void emptyLexicon() {
    auto made = runSignwright({"--db", db_, "lexicon", "init", "--empty"});
    ASSERT_EQ(made.exitCode, 0) << made.err;
  }
  CommandResult import(const Json& document) {
    return runSignwright({"--db", db_, "lexicon", "import", "-"}, document.dump());
  }
  static Json lexiconOf(const Json& signs) {
    return {{"format", "signwright.lexicon/1"},
            {"signLanguages", Json::array({{{"code", "ase"}, {"name", "ASL"}}})},
            {"signs", signs}};
  }
  static Json hold(const std::string& gloss, double seconds = 0.2) {
    return {
        {"format", "signwright.sign/1"},
        {"gloss", gloss},
        {"language", "ase"},
        {"parts",
         Json::array({{{"kind", "hold"}, {"duration", seconds}, {"posture", Json::object()}}})}};
  }
  std::int64_t signCount() {
    auto stats = runSignwright({"--db", db_, "lexicon", "stats", "--json"});
    EXPECT_EQ(stats.exitCode, 0) << stats.err;
    return Json::parse(stats.out)["signs"].get<std::int64_t>();
  }

  fs::path dir_;
  std::string db_;
};

std::string repeated(const std::string& piece, std::size_t times) {
  std::string text;
  text.reserve(piece.size() * times);
  for (std::size_t i = 0; i < times; ++i) text += piece;
  return text;
}

// 5000 movement brackets in the names form, the Unicode form and as SiGML, through every
// notation command that reads a text.
TEST_F(HostileInput, DeeplyNestedNotationIsRefusedWithItsOffsetByEveryNotationCommand) {
  const std::string names =
      "hamflathand,hamextfingeru,hampalml," + repeated("hamparbegin,", 5000) + "hammoveu";
  const std::string unicode = "\uE001\uE020\uE03E" + repeated("\uE0E2", 5000) + "\uE080";
  const std::string sigml =
      "<sigml><hns_sign gloss=\"DEEP\"><hamnosys_manual><hamflathand/><hamextfingeru/><hampalml/>" +
      repeated("<hamparbegin/>", 6000) + "<hammoveu/></hamnosys_manual></hns_sign></sigml>";
  const std::vector<std::string> validate = {"notation", "validate", "--system", "hamnosys", "-"};
  // Every command on the Unicode form; the other forms read through the same parser.
  for (const auto& [text, command] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {names, validate},
           {sigml, validate},
           {unicode, validate},
           {unicode, {"notation", "parse", "--system", "hamnosys", "-"}},
           {unicode, {"notation", "convert", "--system", "hamnosys", "--to", "names", "-"}},
           {unicode, {"notation", "seed", "--system", "hamnosys", "--gloss", "DEEP", "-"}}}) {
    const auto result = runSignwright(command, text);
    EXPECT_EQ(result.exitCode, 2) << command[1] << " " << text.substr(0, 40) << ": " << result.err;
    EXPECT_NE(result.err.find("nested too deeply at offset"), std::string::npos)
        << command[1] << ": " << result.err.substr(0, 300);
    EXPECT_LT(result.err.size(), 2000u) << command[1];
  }
  // Elements nested ten thousand deep: the XML reader's own bound.
  const auto xml = runSignwright({"notation", "validate", "--system", "hamnosys", "-"},
                                 "<sigml>" + repeated("<a>", 10000));
  EXPECT_EQ(xml.exitCode, 2) << xml.err;
  EXPECT_NE(xml.err.find("elements nested too deeply at offset"), std::string::npos) << xml.err;
}

TEST_F(HostileInput, LexiconImportChecksTheNotationsItStores) {
  emptyLexicon();
  Json fine = hold("FINE");
  fine["notations"] = {{"hamnosys", "\uE001\uE020\uE03E\uE080"}};
  Json deep = hold("DEEP");
  deep["notations"] = {{"hamnosys", "\uE001\uE020\uE03E" + repeated("\uE0E2", 5000) + "\uE080"}};
  const auto refused = import(lexiconOf(Json::array({fine, deep})));
  EXPECT_EQ(refused.exitCode, 2) << refused.err;
  EXPECT_NE(refused.err.find("signs[1].notations.hamnosys: sign DEEP (ase): offset "),
            std::string::npos)
      << refused.err.substr(0, 500);
  EXPECT_NE(refused.err.find("nested too deeply"), std::string::npos);
  EXPECT_NE(refused.err.find("nothing was imported"), std::string::npos);
  EXPECT_EQ(signCount(), 0);
  const auto imported = import(lexiconOf(Json::array({fine})));
  EXPECT_EQ(imported.exitCode, 0) << imported.err;
  EXPECT_EQ(signCount(), 1);
}

// 2 MB of '[' (the report's 200 MB refused the same way, at the same offset): refused at once
// with the position by every command that reads a document.
TEST_F(HostileInput, DeeplyNestedJsonIsRefusedWithItsPositionByEveryDocumentReader) {
  emptyLexicon();
  const std::string file = write("deep.json", std::string(2 << 20, '['));
  for (const std::vector<std::string>& command :
       {std::vector<std::string>{"posture", "fk", file},
        {"notation", "transcribe", "--system", "hamnosys", file},
        {"gesture", "frames", file},
        {"text", "show", file},
        {"lexicon", "import", file}}) {
    std::vector<std::string> args = command;
    if (command[0] == "lexicon") args.insert(args.begin(), {"--db", db_});
    const auto start = std::chrono::steady_clock::now();
    const auto result = runSignwright(args);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(result.exitCode, 2) << command[0] << " " << command[1] << ": " << result.err;
    EXPECT_NE(result.err.find(file), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("nested deeper than 64 at offset 64"), std::string::npos)
        << command[0] << " " << command[1] << ": " << result.err.substr(0, 300);
    EXPECT_LT(seconds, 20.0) << command[0] << " " << command[1];
  }
}

TEST_F(HostileInput, NumbersBeyondADoubleHugeTimesAndLongTextsAreRefusedReadably) {
  const std::string huge =
      write("huge.json", R"({"format": "signwright.posture/1", "rForearm": {"bendA": 1e999}})");
  auto result = runSignwright({"posture", "fk", huge});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_NE(result.err.find(huge + ": rForearm.bendA: the number 1e999 is too large"),
            std::string::npos)
      << result.err;
  const std::string digits =
      write("digits.json", R"({"format": "signwright.posture/1", "rForearm": {"bendA": )" +
                               std::string(1000000, '9') + "}}");
  result = runSignwright({"posture", "fk", digits});
  EXPECT_EQ(result.exitCode, 2) << result.err.substr(0, 300);
  EXPECT_NE(result.err.find("rForearm.bendA: the number 9999"), std::string::npos);
  EXPECT_LT(result.err.size(), 400u);
  const std::string late =
      write("late.json",
            R"({"format": "signwright.gesture/1", "keyframes": [{"time": 0, "posture": {}},
        {"time": 1e12, "posture": {"rForearm": {"bendA": 30}}}]})");
  result = runSignwright({"gesture", "frames", late});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_NE(result.err.find("keyframes[1].time: expected a number of seconds in [0, 3600]"),
            std::string::npos)
      << result.err;
  // An invalid string of 4 MB is quoted by its start, not echoed whole.
  result =
      runSignwright({"posture", "fk", "-"}, "{\"a\": \"" + std::string(4 << 20, 'x') + "\n\"}");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("not valid JSON"), std::string::npos) << result.err.substr(0, 300);
  EXPECT_LT(result.err.size(), 1000u);
}

TEST_F(HostileInput, DuplicateKeysAndNulsAreRefusedAndLongListsOfProblemsCapped) {
  emptyLexicon();
  auto result = runSignwright({"--db", db_, "lexicon", "import", "-"},
                              R"({"format": "signwright.lexicon/1", "signs": [], "signs": []})");
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_NE(result.err.find("signs: the key appears twice in its object"), std::string::npos)
      << result.err;
  Json nul = lexiconOf(Json::array({hold(std::string("HO\0USE", 6))}));
  result = import(nul);
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_NE(result.err.find("signs[0].gloss: holds \\u0000, which no text may"), std::string::npos)
      << result.err;
  EXPECT_EQ(signCount(), 0);
  // 300 signs imported twice: the second import's 300 duplicates are 50 lines and a count.
  Json signs = Json::array();
  for (int i = 0; i < 300; ++i) signs.push_back(hold("S" + std::to_string(i)));
  ASSERT_EQ(import(lexiconOf(signs)).exitCode, 0);
  result = import(lexiconOf(signs));
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 52) << result.err;
  EXPECT_NE(result.err.find(": and 250 more problems\n"), std::string::npos) << result.err;
}

// Eight signs, each using the one before eight times (2.8 KB): refused at once naming the sign
// and the limit, where the whole import once ran for minutes into gigabytes.
TEST_F(HostileInput, ExponentialSignsAreRefusedQuicklyByImport) {
  emptyLexicon();
  Json signs = Json::array({hold("S0", 0.01)});  // short: the counts come before the duration
  for (int k = 1; k <= 8; ++k) {
    Json parts = Json::array();
    for (int u = 0; u < 8; ++u)
      parts.push_back({{"kind", "sign"}, {"ref", "S" + std::to_string(k - 1)}});
    signs.push_back({{"format", "signwright.sign/1"},
                     {"gloss", "S" + std::to_string(k)},
                     {"language", "ase"},
                     {"parts", parts}});
  }
  const auto start = std::chrono::steady_clock::now();
  const auto result = import(lexiconOf(signs));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_NE(result.err.find("signs[8].parts: the sign S8 (ase) flattens to more than 10000 "),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("(the limit of a sign, nested signs included)"), std::string::npos);
  EXPECT_LT(seconds, 20.0);
  EXPECT_EQ(signCount(), 0);
}

TEST_F(HostileInput, OutOfRangeSimulatorOptionsAreBadInputWithReadableRanges) {
  const auto result =
      runSignwright({"capture", "--device", "sim:5dt", "--seconds", "0.1", "--option",
                     "simulation.noise=2", "--option", "simulation.seed=-1"});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_NE(result.err.find("simulation.noise: a number in [0, 0.5]"), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("simulation.seed: a number in [0, 4294967295]"), std::string::npos)
      << result.err;
}

TEST_F(HostileInput, AFifoAsTheLexiconIsRefusedByName) {
  const std::string fifo = (dir_ / "lexicon.fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto result = runSignwright({"--db", fifo, "lexicon", "stats"});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(result.err,
            "signwright: --db: " + fifo + ": is a FIFO (named pipe), not a lexicon file\n");
}

}  // namespace
}  // namespace signwright::test
