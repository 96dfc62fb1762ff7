// `signwright notation` with gestural SiGML, as a process with the real HamNoSys plugin and the
// default lexicon: validate (offsets into the XML), convert to and from HamNoSys text and H-SiGML,
// and seed, which seeds each sign of a document of several.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace signwright::test {
namespace {

const std::string& lexicon() {
  return defaultLexiconCopy("sw_notation_gestural");
}

// Two signs: I (the index at the chest) and HOUSE (both flat hands, a mouth picture).
constexpr const char* kTwoSigns =
    "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    "<sigml>\n"
    "  <hamgestural_sign gloss=\"I\">\n"
    "    <sign_manual>\n"
    "      <handconfig handshape=\"finger2\" thumbpos=\"across\"/>\n"
    "      <handconfig extfidir=\"il\" palmor=\"r\"/>\n"
    "      <location_bodyarm location=\"chest\" contact=\"touch\"/>\n"
    "    </sign_manual>\n"
    "  </hamgestural_sign>\n"
    "  <hamgestural_sign gloss=\"HOUSE\">\n"
    "    <sign_nonmanual>\n"
    "      <mouthing_tier>\n"
    "        <mouth_picture picture=\"haUs\"/>\n"
    "      </mouthing_tier>\n"
    "    </sign_nonmanual>\n"
    "    <sign_manual both_hands=\"true\" lr_symm=\"true\">\n"
    "      <handconfig handshape=\"flat\"/>\n"
    "      <handconfig extfidir=\"uo\" palmor=\"l\"/>\n"
    "      <location_bodyarm location=\"forehead\" contact=\"close\"/>\n"
    "      <directedmotion direction=\"d\" size=\"small\"/>\n"
    "    </sign_manual>\n"
    "  </hamgestural_sign>\n"
    "</sigml>\n";

std::string firstSign() {
  const std::string all = kTwoSigns;
  const std::size_t end = all.find("  <hamgestural_sign gloss=\"HOUSE\">");
  return all.substr(0, end) + "</sigml>\n";
}

TEST(NotationGesturalSigml, ValidatesAndPointsAtTheElementThatIsWrong) {
  auto valid = runSignwright({"notation", "validate", "--system", "hamnosys", "-"}, kTwoSigns);
  EXPECT_EQ(valid.exitCode, 0) << valid.err;
  EXPECT_NE(valid.out.find("valid"), std::string::npos) << valid.out;

  std::string wrong = kTwoSigns;
  const std::size_t at = wrong.find("palmor=\"l\"");
  wrong.replace(at, 10, "palmor=\"x\"");
  const std::size_t element = wrong.rfind("<handconfig", at);
  auto invalid =
      runSignwright({"notation", "validate", "--system", "hamnosys", "--json", "-"}, wrong);
  EXPECT_EQ(invalid.exitCode, 2);
  const auto report = nlohmann::json::parse(invalid.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << invalid.out;
  ASSERT_EQ(report["issues"].size(), 1u) << invalid.out;
  EXPECT_EQ(report["issues"][0]["offset"], element) << invalid.out;
  EXPECT_EQ(report["issues"][0]["reason"],
            "gestural SiGML: palmor=\"x\" is not a palm orientation (u, ur, r, dr, d, dl, l, ul)");
}

TEST(NotationGesturalSigml, ConvertsToHamNoSysAndHSigmlAndBack) {
  // One sign to symbol names: the manual part, and the gloss named as left out.
  auto names = runSignwright({"notation", "convert", "--system", "hamnosys", "--to", "names", "-"},
                             firstSign());
  ASSERT_EQ(names.exitCode, 0) << names.err;
  EXPECT_EQ(names.out,
            "hamfingertwo,hamthumbacrossmod,hamextfingeril,hampalmr,hamchest,hamtouch\n");
  EXPECT_NE(names.err.find("left out: signs[0].gloss"), std::string::npos) << names.err;

  // HamNoSys text to gestural SiGML and back: the same text.
  auto written = runSignwright(
      {"notation", "convert", "--system", "hamnosys", "--to", "gestural-sigml", names.out});
  ASSERT_EQ(written.exitCode, 0) << written.err;
  EXPECT_NE(written.out.find("<hamgestural_sign"), std::string::npos) << written.out;
  EXPECT_NE(written.out.find("<location_bodyarm location=\"chest\" contact=\"touch\"/>"),
            std::string::npos)
      << written.out;
  auto back = runSignwright({"notation", "convert", "--system", "hamnosys", "--to", "names", "-"},
                            written.out);
  ASSERT_EQ(back.exitCode, 0) << back.err;
  EXPECT_EQ(back.out, names.out);

  // Both signs to H-SiGML (the mouth picture as hnm_mouthpicture) and back to gestural SiGML:
  // nothing is lost on the way, and the text is the one the plugin writes.
  auto hns = runSignwright({"notation", "convert", "--system", "hamnosys", "--to", "sigml", "-"},
                           kTwoSigns);
  ASSERT_EQ(hns.exitCode, 0) << hns.err;
  EXPECT_TRUE(hns.err.empty()) << hns.err;
  EXPECT_NE(hns.out.find("<hnm_mouthpicture picture=\"haUs\"/>"), std::string::npos) << hns.out;
  EXPECT_NE(hns.out.find("<hns_sign gloss=\"HOUSE\">"), std::string::npos) << hns.out;
  auto again = runSignwright(
      {"notation", "convert", "--system", "hamnosys", "--to", "gestural-sigml", "-"}, hns.out);
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_TRUE(again.err.empty()) << again.err;
  EXPECT_NE(again.out.find("<mouth_picture picture=\"haUs\"/>"), std::string::npos) << again.out;
  auto same = runSignwright(
      {"notation", "convert", "--system", "hamnosys", "--to", "gestural-sigml", "-"}, kTwoSigns);
  ASSERT_EQ(same.exitCode, 0) << same.err;
  EXPECT_EQ(again.out, same.out);
}

TEST(NotationGesturalSigml, SeedsEachSignOfADocument) {
  auto seeded = runSignwright({"notation", "seed", "--system", "hamnosys", "--db", lexicon(), "-"},
                              kTwoSigns);
  ASSERT_EQ(seeded.exitCode, 0) << seeded.err;
  const auto signs = nlohmann::json::parse(seeded.out, nullptr, false);
  ASSERT_TRUE(signs.is_array()) << seeded.out;
  ASSERT_EQ(signs.size(), 2u);
  EXPECT_EQ(signs[0]["format"], "signwright.sign/1");
  EXPECT_EQ(signs[0]["gloss"], "I");
  EXPECT_EQ(signs[1]["gloss"], "HOUSE");
  // The mouth picture has no place in the seeded sign: the note says so.
  EXPECT_NE(signs[1].value("note", "").find("hnm_mouthpicture picture=haUs"), std::string::npos)
      << signs[1].value("note", "");
  // HOUSE has a movement, I has none: hold, movement, hold against a hold.
  EXPECT_GT(signs[1]["parts"].size(), signs[0]["parts"].size());

  // One sign: one document, as for any notation text, named by the sign's gloss.
  auto one = runSignwright({"notation", "seed", "--system", "hamnosys", "--db", lexicon(), "-"},
                           firstSign());
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const auto sign = nlohmann::json::parse(one.out, nullptr, false);
  ASSERT_TRUE(sign.is_object()) << one.out;
  EXPECT_EQ(sign["gloss"], "I");
}

// A gestural sign with an eye_brows tier (RB: both raised) seeds the lexicon's facial signal
// surprise on every key; the lexicon resolves it when the sign is transcribed.
TEST(NotationGesturalSigml, AnEyeBrowsTierSeedsTheFacialSignal) {
  const std::string what =
      "<sigml><hamgestural_sign gloss=\"WHAT\"><sign_nonmanual><facialexpr_tier>"
      "<eye_brows movement=\"RB\"/></facialexpr_tier></sign_nonmanual><sign_manual>"
      "<handconfig handshape=\"flat\"/><handconfig extfidir=\"u\" palmor=\"l\"/>"
      "<location_bodyarm location=\"chest\"/></sign_manual></hamgestural_sign></sigml>";
  auto seeded =
      runSignwright({"notation", "seed", "--system", "hamnosys", "--db", lexicon(), "-"}, what);
  ASSERT_EQ(seeded.exitCode, 0) << seeded.err;
  const auto sign = nlohmann::json::parse(seeded.out, nullptr, false);
  ASSERT_FALSE(sign.is_discarded()) << seeded.out;
  EXPECT_EQ(sign["gloss"], "WHAT");
  ASSERT_TRUE(sign["parts"][0].contains("use")) << seeded.out;
  EXPECT_EQ(sign["parts"][0]["use"]["facial"], "surprise") << seeded.out;
  EXPECT_EQ(sign.value("note", "").find("the non-manual part is not seeded"), std::string::npos)
      << seeded.out;
  auto transcribed = runSignwright(
      {"notation", "transcribe", "--system", "hamnosys", "--db", lexicon(), "-"}, seeded.out);
  EXPECT_EQ(transcribed.exitCode, 0) << transcribed.err;
}

}  // namespace
}  // namespace signwright::test
