// `signwright notation validate|parse|convert|seed|transcribe` as a process, with the real
// notation plugins and the default lexicon: exit codes, messages with positions, and the documents
// and texts it prints.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFsw = "M525x535S2e748483x510S10011501x466";

// A lexicon of its own (the default one, made with `lexicon init`), so no user's is touched.
const std::string& lexicon() {
  return defaultLexiconCopy("sw_notation_cli");
}

TEST(NotationValidate, ExitsZeroForValidTextAndTwoWithThePositionForInvalid) {
  auto valid = runSignwright({"notation", "validate", "--system", "signwriting", kFsw});
  EXPECT_EQ(valid.exitCode, 0) << valid.err;
  EXPECT_NE(valid.out.find("valid"), std::string::npos) << valid.out;

  // The last coordinate lacks a digit: the message names offset 14, and a caret points there.
  auto invalid =
      runSignwright({"notation", "validate", "--system", "signwriting", "M525x535S2e748483x51"});
  EXPECT_EQ(invalid.exitCode, 2);
  EXPECT_NE(invalid.err.find("offset 14"), std::string::npos) << invalid.err;
  EXPECT_NE(invalid.err.find("\n                ^"), std::string::npos) << invalid.err;

  auto hamnosys = runSignwright({"notation", "validate", "--system", "hamnosys", "xyz"});
  EXPECT_EQ(hamnosys.exitCode, 2);
  EXPECT_NE(hamnosys.err.find("offset 0"), std::string::npos) << hamnosys.err;
  EXPECT_NE(hamnosys.err.find("not a HamNoSys 4 symbol"), std::string::npos) << hamnosys.err;

  auto stokoe = runSignwright({"notation", "validate", "--system", "stokoe", "[/G</x,<,x"});
  EXPECT_EQ(stokoe.exitCode, 0) << stokoe.err;

  auto unknown = runSignwright({"notation", "validate", "--system", "klingon", "x"});
  EXPECT_NE(unknown.exitCode, 0);
  EXPECT_NE(unknown.err.find("klingon"), std::string::npos) << unknown.err;
}

TEST(NotationConvert, TurnsFswIntoSwuAndBackUnchanged) {
  auto swu = runSignwright({"notation", "convert", "--system", "signwriting", "--to", "swu", kFsw});
  ASSERT_EQ(swu.exitCode, 0) << swu.err;
  std::string text = swu.out;
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.find('M'), std::string::npos) << "SWU is written in its own characters";
  EXPECT_GE(static_cast<unsigned char>(text[0]), 0xf0u) << "plane 1 and 4 code points in UTF-8";
  auto fsw = runSignwright({"notation", "convert", "--system", "signwriting", "--to", "fsw", text});
  ASSERT_EQ(fsw.exitCode, 0) << fsw.err;
  EXPECT_EQ(fsw.out, std::string(kFsw) + "\n");
}

TEST(NotationParse, PrintsTheStructureAsJson) {
  auto parsed = runSignwright({"notation", "parse", "--system", "signwriting", "--json", kFsw});
  ASSERT_EQ(parsed.exitCode, 0) << parsed.err;
  const auto document = nlohmann::json::parse(parsed.out, nullptr, false);
  ASSERT_FALSE(document.is_discarded()) << parsed.out;
  EXPECT_EQ(document.value("format", ""), "signwright.notation.signwriting/1") << parsed.out;
  // Both symbols of the sign appear with their keys.
  EXPECT_NE(parsed.out.find("S2e748"), std::string::npos);
  EXPECT_NE(parsed.out.find("S10011"), std::string::npos);

  auto bad = runSignwright({"notation", "parse", "--system", "stokoe", "--json", "B5v"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("offset 1"), std::string::npos) << bad.err;
}

// From notation to a sign and back: the seeded sign, transcribed in the same system, is valid
// notation again.
TEST(NotationSeedAndTranscribe, ASeededSignTranscribesToValidNotation) {
  for (const auto& [system, text] :
       {std::pair{"stokoe", "[/G</x,<,x"}, std::pair{"signwriting", kFsw}}) {
    auto seeded = runSignwright({"notation", "seed", "--system", system, "--db", lexicon(), text});
    ASSERT_EQ(seeded.exitCode, 0) << system << ": " << seeded.err;
    const auto sign = nlohmann::json::parse(seeded.out, nullptr, false);
    ASSERT_FALSE(sign.is_discarded()) << seeded.out;
    EXPECT_EQ(sign.value("format", ""), "signwright.sign/1");
    ASSERT_TRUE(sign.contains("parts"));
    EXPECT_FALSE(sign["parts"].empty());

    auto written = runSignwright(
        {"notation", "transcribe", "--system", system, "--db", lexicon(), "-"}, seeded.out);
    ASSERT_EQ(written.exitCode, 0) << system << ": " << written.err;
    std::string again = written.out;
    while (!again.empty() && (again.back() == '\n' || again.back() == '\r')) again.pop_back();
    ASSERT_FALSE(again.empty()) << system;
    auto checked = runSignwright({"notation", "validate", "--system", system, again});
    EXPECT_EQ(checked.exitCode, 0) << system << ": '" << again << "': " << checked.err;
  }
}

// Any SignWriting hand symbol seeds: the ASL A as SignPuddle writes it through the lexicon's code,
// and a hand no hand configuration has (Hand-Fist Index Thumb Hook) from the ISWA 2010 table, which
// the note names.
TEST(NotationSeed, SeedsEverySignWritingHandSymbol) {
  auto letter = runSignwright(
      {"notation", "seed", "--system", "signwriting", "--db", lexicon(), "M507x507S1f720487x492"});
  ASSERT_EQ(letter.exitCode, 0) << letter.err;
  EXPECT_EQ(letter.out.find("from the notation"), std::string::npos) << letter.out;

  auto table = runSignwright(
      {"notation", "seed", "--system", "signwriting", "--db", lexicon(), "M524x524S1e620500x500"});
  ASSERT_EQ(table.exitCode, 0) << table.err;
  const auto sign = nlohmann::json::parse(table.out, nullptr, false);
  ASSERT_FALSE(sign.is_discarded()) << table.out;
  EXPECT_NE(sign.value("note", "").find("S1e6 Hand-Fist Index Thumb Hook"), std::string::npos)
      << table.out;
}

// The sign `notation seed` prints for a SignWriting text, with the printed text beside it.
struct SeededSign {
  nlohmann::json sign;
  std::string out;
};
SeededSign seedSignWriting(const std::string& fsw) {
  auto seeded =
      runSignwright({"notation", "seed", "--system", "signwriting", "--db", lexicon(), fsw});
  EXPECT_EQ(seeded.exitCode, 0) << fsw << ": " << seeded.err;
  return {nlohmann::json::parse(seeded.out, nullptr, false), seeded.out};
}

// Raised brows (S30a00) seed the lexicon's facial signal surprise on every key, which the lexicon
// resolves when the sign is transcribed; puffed cheeks (S32a00) have none and the note names them.
TEST(NotationSeed, SeedsTheFacialSignalOfRaisedBrows) {
  const auto brows = seedSignWriting("M540x560S2ff00482x483S30a00482x483S14720488x509");
  ASSERT_TRUE(brows.sign.is_object()) << brows.out;
  ASSERT_TRUE(brows.sign["parts"][0].contains("use")) << brows.out;
  EXPECT_EQ(brows.sign["parts"][0]["use"]["facial"], "surprise") << brows.out;
  EXPECT_NE(brows.sign.value("note", "")
                .find("browsRaised (S30a00) seeded as the facial signal surprise"),
            std::string::npos)
      << brows.out;
  auto transcribed = runSignwright(
      {"notation", "transcribe", "--system", "signwriting", "--db", lexicon(), "-"}, brows.out);
  EXPECT_EQ(transcribed.exitCode, 0) << transcribed.err;

  const auto cheeks = seedSignWriting("M540x560S2ff00482x483S32a00482x483S14720488x509");
  ASSERT_TRUE(cheeks.sign.is_object()) << cheeks.out;
  EXPECT_TRUE(cheeks.sign["parts"][0].contains("posture")) << cheeks.out;
  EXPECT_NE(cheeks.sign.value("note", "").find("cheeksPuffed (S32a00): no facial signal"),
            std::string::npos)
      << cheeks.out;
}

}  // namespace
}  // namespace signwright::test
