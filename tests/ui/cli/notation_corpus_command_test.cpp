// `signwright notation check-corpus` and the warnings of `notation validate --json`, as a process
// with the real notation plugins and a lexicon of its own: counts, messages with their first line,
// SiGML documents of several signs in a folder, another notation system, and bad input.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  static const fs::path folder = [] {
    const fs::path made =
        fs::temp_directory_path() / ("sw_notation_corpus_cli_" + std::to_string(::getpid()));
    fs::create_directories(made);
    return made;
  }();
  return folder;
}

const std::string& lexicon() {
  static const std::string path = [] {
    const std::string file = (scratch() / "lexicon.sqlite").string();
    const auto made = runSignwright({"lexicon", "init", "--db", file});
    EXPECT_EQ(made.exitCode, 0) << made.err;
    return file;
  }();
  return path;
}

fs::path writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Six entries written for this test (symbol names, one per line, one empty line skipped): three
// valid (one of them a compound, which warns), two invalid for the same reason at different
// offsets, one invalid for another.
constexpr const char* kCorpus =
    "hamflathand,hamextfingeru,hampalml,hamchest,hamtouch\n"
    "hamparbegin,hamflathand,hamfist,hamparend,hamextfingero,hampalml,hamchest\n"
    "\n"
    "hamfinger2,hamextfingeru,hampalmd,hamlips,hamplus,hamflathand,hamextfingero,hampalmd,"
    "hamchest\n"
    "hamextfingeru,hampalmd,hamchest\n"
    "hamextfingeru,hampalml,hamchin\n"
    "hamflathand,hamextfingeru,hampalml,hammoveo,hamextfingerol\n";

TEST(NotationCheckCorpus, CountsValidWarningsInvalidAndSeededEntries) {
  const fs::path file = writeFile(scratch() / "corpus.txt", kCorpus);
  auto run = runSignwright({"notation", "check-corpus", "--system", "hamnosys", "--db", lexicon(),
                            "--json", file.string()});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto document = nlohmann::json::parse(run.out);
  EXPECT_EQ(document["system"], "hamnosys");
  EXPECT_EQ(document["entries"], 6);
  EXPECT_EQ(document["valid"], 3);
  EXPECT_EQ(document["validWithWarnings"], 1);
  EXPECT_EQ(document["invalid"], 3);
  EXPECT_EQ(document["seeded"], 3);
  EXPECT_EQ(document["seedFailed"], 0);
  const auto& invalid = document["invalidMessages"];
  ASSERT_EQ(invalid.size(), 2u) << invalid.dump(2);
  EXPECT_EQ(invalid[0]["count"], 2);
  EXPECT_EQ(invalid[0]["reason"],
            "a sign starts with a hand shape (hamfist .. hamceeopen), found hamextfingeru");
  EXPECT_EQ(invalid[0]["example"], "corpus.txt:5");  // line 3 is empty
  EXPECT_EQ(invalid[1]["count"], 1);
  EXPECT_EQ(invalid[1]["example"], "corpus.txt:7");
  const auto& warnings = document["warningMessages"];
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0]["example"], "corpus.txt:4");

  // The same counts for people.
  auto text = runSignwright(
      {"notation", "check-corpus", "--system", "hamnosys", "--db", lexicon(), file.string()});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("valid:          3 (50.00 %)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("invalid:        3 (50.00 %)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("(corpus.txt:5)"), std::string::npos) << text.out;
}

TEST(NotationCheckCorpus, ReadsEveryFileOfAFolderAndEachSignOfASigmlDocument) {
  const fs::path folder = scratch() / "folder";
  writeFile(folder / "a.txt", "hamfist,hamextfingeru,hampalml,hamchin\n");
  writeFile(folder / "b.sigml",
            "<sigml>\n"
            "  <hns_sign gloss=\"ONE\"><hamnosys_manual><hamflathand/><hamextfingeru/><hampalml/>"
            "<hamchest/></hamnosys_manual></hns_sign>\n"
            "  <hns_sign gloss=\"TWO\"><hamnosys_manual><hamfinger2/><hamextfingero/><hampalmd/>"
            "<hammoveo/></hamnosys_manual></hns_sign>\n"
            "</sigml>\n");
  auto run = runSignwright({"notation", "check-corpus", "--system", "hamnosys", "--db", lexicon(),
                            "--json", folder.string()});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto document = nlohmann::json::parse(run.out);
  EXPECT_EQ(document["entries"], 3);
  EXPECT_EQ(document["valid"], 3);
  EXPECT_EQ(document["seeded"], 3);
  ASSERT_EQ(document["files"].size(), 2u);
  EXPECT_EQ(document["files"][0]["file"], "a.txt");
  EXPECT_EQ(document["files"][1]["file"], "b.sigml");
  EXPECT_EQ(document["files"][1]["entries"], 2);
}

TEST(NotationCheckCorpus, WorksForTheOtherSystemsAndRefusesBadInput) {
  const fs::path stokoe = writeFile(scratch() / "stokoe.txt", "l/Bt/x\nc/O</x,t,x\n#/#/#\n");
  auto run = runSignwright({"notation", "check-corpus", "--system", "stokoe", "--db", lexicon(),
                            "--json", stokoe.string()});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto document = nlohmann::json::parse(run.out);
  EXPECT_EQ(document["entries"], 3);
  EXPECT_EQ(document["valid"], 2);
  EXPECT_EQ(document["invalid"], 1);
  EXPECT_EQ(document["invalidMessages"][0]["example"], "stokoe.txt:3");

  auto missing = runSignwright({"notation", "check-corpus", "--system", "hamnosys", "--db",
                                lexicon(), (scratch() / "nothing-here").string()});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("no such file or folder"), std::string::npos) << missing.err;
  auto none = runSignwright({"notation", "check-corpus", "--system", "hamnosys"});
  EXPECT_EQ(none.exitCode, 2);
  auto top = runSignwright(
      {"notation", "check-corpus", "--system", "hamnosys", "--top", "0", stokoe.string()});
  EXPECT_EQ(top.exitCode, 2);
  EXPECT_NE(top.err.find("--top 0"), std::string::npos) << top.err;
}

TEST(NotationValidate, ListsWarningsApartFromErrors) {
  const std::string compound =
      "hamfinger2,hamextfingeru,hampalmd,hamlips,hamplus,hamflathand,hamextfingero,hampalmd";
  auto run = runSignwright({"notation", "validate", "--system", "hamnosys", "--json", compound});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto document = nlohmann::json::parse(run.out);
  EXPECT_EQ(document["valid"], true);
  EXPECT_TRUE(document["issues"].empty());
  ASSERT_EQ(document["warnings"].size(), 1u);
  EXPECT_EQ(document["warnings"][0]["offset"], compound.find("hamplus"));
  EXPECT_EQ(document["warnings"][0]["reason"],
            "hamplus between whole signs: read as the parts of a compound, one after the other");
  // Without --json the warning goes to stderr and the text is still valid.
  auto text = runSignwright({"notation", "validate", "--system", "hamnosys", compound});
  EXPECT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.err.find("warning: offset 42"), std::string::npos) << text.err;
  // An error is listed under "issues", and no warnings.
  auto bad = runSignwright(
      {"notation", "validate", "--system", "hamnosys", "--json", "hamextfingeru,hampalmd"});
  EXPECT_EQ(bad.exitCode, 2);
  const auto refused = nlohmann::json::parse(bad.out);
  EXPECT_EQ(refused["issues"].size(), 1u);
  EXPECT_TRUE(refused["warnings"].empty());
}

}  // namespace
}  // namespace signwright::test
