// Formal SignWriting: the specification's own examples (draft-slevinski-formal-signwriting, as
// repeated in the documentation of @sutton-signwriting/core), every ISWA 2010 key through FSW and
// SWU, and errors with their positions.
#include <gtest/gtest.h>

#include <string>

#include "signwright/notation/signwriting/formal_signwriting.hpp"
#include "signwright/notation/signwriting/iswa2010.hpp"

namespace sw = signwright::signwriting;

namespace {

// The sign of the specification's examples ("AS10011S10019S2e704S2e748M525x535...") in both
// encodings.
constexpr std::string_view kExampleFsw =
    "AS10011S10019S2e704S2e748M525x535S2e748483x510S10011501x466S2e704510x500S10019476x475";
constexpr std::string_view kExampleSwu =
    "\U0001D800\U00040012\U0004001A\U0004B6A5\U0004B6E9\U0001D803\U0001D91F\U0001D929"
    "\U0004B6E9\U0001D8F5\U0001D910\U00040012\U0001D907\U0001D8E4\U0004B6A5\U0001D910\U0001D906"
    "\U0004001A\U0001D8EE\U0001D8ED";

sw::Sign parsedSign(std::string_view text) {
  sw::Sign sign;
  const auto error = sw::parseSign(text, sign);
  EXPECT_FALSE(error) << text << ": " << (error ? error->reason : "");
  return sign;
}

sw::SyntaxError errorOf(std::string_view text) {
  sw::SignText parsed;
  const auto error = sw::parseText(text, parsed);
  EXPECT_TRUE(error) << text << " was accepted";
  return error.value_or(sw::SyntaxError{});
}

}  // namespace

TEST(SpecificationExample, ParsesTheSignIntoPrefixBoxAndSymbols) {
  const sw::Sign sign = parsedSign(kExampleFsw);
  EXPECT_TRUE(sign.hasPrefix);
  ASSERT_EQ(sign.sequence.size(), 4u);
  EXPECT_EQ(sw::keyText(sign.sequence[0]), "S10011");
  EXPECT_EQ(sw::keyText(sign.sequence[3]), "S2e748");
  EXPECT_EQ(sign.box, sw::BoxMarker::Middle);
  EXPECT_EQ(sign.max, (sw::Coordinate{525, 535}));
  ASSERT_EQ(sign.symbols.size(), 4u);
  EXPECT_EQ(sw::keyText(sign.symbols[0].key), "S2e748");
  EXPECT_EQ(sign.symbols[0].coord, (sw::Coordinate{483, 510}));
  EXPECT_EQ(sw::keyText(sign.symbols[3].key), "S10019");
  EXPECT_EQ(sign.symbols[3].coord, (sw::Coordinate{476, 475}));
  EXPECT_FALSE(sign.style);
}

TEST(SpecificationExample, ConvertsBetweenFswAndSwu) {
  EXPECT_EQ(sw::convertText(kExampleFsw, sw::Encoding::Swu).text, kExampleSwu);
  EXPECT_EQ(sw::convertText(kExampleSwu, sw::Encoding::Fsw).text, kExampleFsw);
  EXPECT_EQ(sw::convertText("M500x500", sw::Encoding::Swu).text, "\U0001D803\U0001D906\U0001D906");
}

TEST(SpecificationExample, KeepsTheNullSymbolOfAPrefix) {
  const std::string fsw =
      "AS10011S00000S2e704S2e748M525x535S2e748483x510S10011501x466S2e704510x500S10019476x475";
  const sw::Sign sign = parsedSign(fsw);
  EXPECT_TRUE(sign.sequence[1].isNull());
  const auto swu = sw::convertText(fsw, sw::Encoding::Swu);
  ASSERT_FALSE(swu.error);
  EXPECT_NE(swu.text.find("\U00040000"), std::string::npos);
  EXPECT_EQ(sw::convertText(swu.text, sw::Encoding::Fsw).text, fsw);
}

TEST(SpecificationExample, SplitsSignTextIntoSignsAndPunctuation) {
  const std::string text =
      "AS14c20S27106M518x529S14c20481x471S27106503x489 "
      "AS18701S1870aS2e734S20500M518x533S1870a489x515S18701482x490S20500508x496S2e734500x468 "
      "S38800464x496";
  sw::SignText parsed;
  ASSERT_FALSE(sw::parseText(text, parsed));
  ASSERT_EQ(parsed.items.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<sw::Sign>(parsed.items[0]));
  EXPECT_EQ(std::get<sw::Sign>(parsed.items[1]).symbols.size(), 4u);
  const auto& punctuation = std::get<sw::Punctuation>(parsed.items[2]);
  EXPECT_EQ(sw::keyText(punctuation.key), "S38800");
  EXPECT_EQ(punctuation.coord, (sw::Coordinate{464, 496}));
  EXPECT_EQ(sw::formatText(parsed, sw::Encoding::Fsw), text);
  const auto swu = sw::convertText(text, sw::Encoding::Swu);
  ASSERT_FALSE(swu.error);
  EXPECT_EQ(sw::convertText(swu.text, sw::Encoding::Fsw).text, text);
}

TEST(SpecificationExample, ReadsStyledSignsAndPunctuationInText) {
  const std::string text =
      "AS14c20S27106M518x529S14c20481x471S27106503x489-C "
      "AS18701S1870aS2e734S20500M518x533S1870a489x515S18701482x490S20500508x496S2e734500x468 "
      "S38800464x496-Z2";
  sw::SignText parsed;
  ASSERT_FALSE(sw::parseText(text, parsed));
  ASSERT_EQ(parsed.items.size(), 3u);
  EXPECT_TRUE(std::get<sw::Sign>(parsed.items[0]).style->colorize);
  EXPECT_FALSE(std::get<sw::Sign>(parsed.items[1]).style);
  EXPECT_EQ(std::get<sw::Punctuation>(parsed.items[2]).style->zoom, "2");
  EXPECT_EQ(sw::formatText(parsed, sw::Encoding::Fsw), text);
}

TEST(SpecificationExample, ParsesEveryStyleOption) {
  const std::string fsw =
      "M500x500-CP10G_blue_D_red,Cyan_Z1.1-D01_blue_D02_yellow,green_Z01,10,500x500Z02,5.5"
      "-primary blinking!cursor!";
  const sw::Sign sign = parsedSign(fsw);
  ASSERT_TRUE(sign.style);
  const sw::Style& style = *sign.style;
  EXPECT_TRUE(style.colorize);
  EXPECT_EQ(style.padding, 10);
  EXPECT_EQ(style.background, "blue");
  ASSERT_TRUE(style.detail);
  EXPECT_EQ(style.detail->line, "red");
  EXPECT_EQ(style.detail->fill, "Cyan");
  EXPECT_EQ(style.zoom, "1.1");
  ASSERT_EQ(style.symbols.size(), 2u);
  EXPECT_EQ(style.symbols[1].index, 2);
  EXPECT_EQ(style.symbols[1].colors.fill, "green");
  ASSERT_EQ(style.zooms.size(), 2u);
  EXPECT_EQ(style.zooms[0].offset, "500x500");
  EXPECT_EQ(style.zooms[1].zoom, "5.5");
  EXPECT_EQ(style.classes, "primary blinking");
  EXPECT_EQ(style.id, "cursor");
  EXPECT_EQ(sw::formatSign(sign, sw::Encoding::Fsw), fsw);
}

TEST(SpecificationExample, FormatsEveryStyleStringUnchanged) {
  for (const char* style : {"-", "-CP10G_blue_D_red,Cyan_", "-Zx", "-G_eee_D_fff_-D01_aaa,bababa_",
                            "--D01_yellow_", "---myclass!", "---!myid!", "--!", "-P05-!a!"}) {
    const std::string fsw = std::string("M500x500") + style;
    const sw::Sign sign = parsedSign(fsw);
    ASSERT_TRUE(sign.style) << style;
    EXPECT_EQ(sw::formatSign(sign, sw::Encoding::Fsw), fsw);
    EXPECT_EQ(sw::formatSign(sign, sw::Encoding::Swu).substr(12), style);
  }
  EXPECT_EQ(parsedSign("M500x500---myclass!").style->classes, "myclass");
  EXPECT_TRUE(parsedSign("M500x500---myclass!").style->hasSymbolSection);
  EXPECT_EQ(parsedSign("M500x500---!myid!").style->id, "myid");
}

TEST(EveryIswaKey, RoundTripsThroughFswAndSwu) {
  const auto keys = sw::iswa2010Keys();
  ASSERT_EQ(keys.size(), sw::kIswa2010SymbolCount);
  std::size_t checked = 0;
  sw::Sign sign;
  for (const sw::SymbolKey key : keys) {
    const std::string fsw =
        "AS00000" + sw::keyText(key) + "M518x529" + sw::keyText(key) + "481x471";
    ASSERT_FALSE(sw::parseSign(fsw, sign)) << fsw;
    ASSERT_EQ(sign.symbols.at(0).key, key);
    const auto swu = sw::convertText(fsw, sw::Encoding::Swu);
    ASSERT_FALSE(swu.error) << fsw;
    sw::Encoding encoding = sw::Encoding::Fsw;
    ASSERT_FALSE(sw::parseSign(swu.text, sign, &encoding)) << fsw;
    ASSERT_EQ(encoding, sw::Encoding::Swu);
    ASSERT_EQ(sign.symbols.at(0).key, key);
    ASSERT_EQ(sw::formatSign(sign, sw::Encoding::Fsw), fsw);
    ASSERT_EQ(sw::parseKey(sw::keyText(key)), key);
    ++checked;
  }
  EXPECT_EQ(checked, 37811u);
}

TEST(EveryIswaKey, IsTheOnlyKeyAccepted) {
  std::size_t accepted = 0;
  for (std::uint16_t base = sw::kFirstBase; base <= sw::kLastBase; ++base) {
    for (std::uint8_t fill = 0; fill < 6; ++fill) {
      for (std::uint8_t rotation = 0; rotation < 16; ++rotation) {
        const sw::SymbolKey key{base, fill, rotation};
        sw::Sign sign;
        const std::string fsw = "M518x529" + sw::keyText(key) + "481x471";
        const auto error = sw::parseSign(fsw, sign);
        ASSERT_EQ(!error, sw::isIswa2010(key)) << fsw;
        if (error) {
          EXPECT_EQ(error->offset, 8u);
          EXPECT_EQ(error->reason, sw::keyText(key) + " is not a symbol of ISWA 2010");
          std::string swu;
          sw::appendSwuKey(swu, key);
          EXPECT_TRUE(
              sw::parseSign("\U0001D803\U0001D906\U0001D906" + swu + "\U0001D906\U0001D906", sign));
        } else {
          ++accepted;
        }
      }
    }
  }
  EXPECT_EQ(accepted, 37811u);
  // Some bases with gaps: S10000 exists, S38b07 is the last punctuation, S38b08 is not in the set.
  EXPECT_TRUE(sw::isIswa2010(*sw::parseKey("S10000")));
  EXPECT_TRUE(sw::parseKey("S38b07"));
  EXPECT_FALSE(sw::parseKey("S38b08"));
  EXPECT_FALSE(sw::parseKey("S38c00"));
  EXPECT_FALSE(sw::parseKey("S10060"));
}

TEST(Coordinates, AcceptTheRange250To749) {
  sw::Sign sign;
  EXPECT_FALSE(sw::parseSign("M749x749S10000250x250", sign));
  auto error = errorOf("M750x500");
  EXPECT_EQ(error.offset, 1u);
  EXPECT_EQ(error.reason, "coordinate 750 is outside 250..749");
  error = errorOf("M500x500S10000500x249");
  EXPECT_EQ(error.offset, 18u);
  EXPECT_EQ(error.reason, "coordinate 249 is outside 250..749");
}

TEST(SyntaxErrors, NameThePositionOfTheFirstProblem) {
  struct Case {
    std::string text;
    std::size_t offset;
    std::string reason;
  };
  const Case cases[] = {
      {"", 0, "the text is empty"},
      {"X500x500", 0, "expected a box marker (B, L, M or R)"},
      {"AM500x500", 0, "a sort prefix A needs at least one symbol"},
      {"AS10000Q500x500", 7, "expected a symbol of the sort prefix or a box marker (B, L, M or R)"},
      {"M500x50", 1, "expected a coordinate: three digits, x, three digits (500x500)"},
      {"M500x500S1000", 8,
       "expected a symbol key: S, a base 100..38b, a fill 0..5 and a rotation 0..f"},
      {"M500x500S00000500x500", 8, "the null symbol S00000 is only allowed in a sort prefix"},
      {"M500x500S14d00500x500", 8, "S14d00 is not a symbol of ISWA 2010"},
      {"M500x500S10060500x500", 8,
       "expected a symbol key: S, a base 100..38b, a fill 0..5 and a rotation 0..f"},
      {"M500x500S10000500x500x", 21, "unexpected character after the sign"},
      {"M500x500  M500x500", 9, "expected a sign or punctuation after the space"},
      {"M500x500 ", 9, "expected a sign or punctuation after the space"},
      {"M500x500 S10000500x500", 9,
       "S10000 stands alone between signs, but only punctuation (S387..S38b) may"},
      {"M500x500-P1", 9, "style: padding P needs two digits (P10)"},
      {"M500x500-G_blue", 15, "style: background G needs a closing underscore"},
      {"M500x500-D_12345_", 11,
       "style: detail D needs a colour: three or six hex digits or a colour name"},
      {"M500x500-x", 9, "style: unexpected 'x'"},
      {"\U0001D803\U0001D906", 8,
       "expected the coordinate's second number character (U+1D80C..U+1D9FF)"},
      {"\xC3\xA9", 0,
       "expected a sign (A, B, L, M or R) or punctuation (S387..S38b), in FSW or SWU"},
  };
  for (const Case& c : cases) {
    const auto error = errorOf(c.text);
    EXPECT_EQ(error.offset, c.offset) << c.text;
    EXPECT_EQ(error.reason, c.reason) << c.text;
    EXPECT_LE(error.offset, c.text.size()) << c.text;
  }
}

TEST(SyntaxErrors, RejectMixedEncodings) {
  const auto error = errorOf("M500x500 \U0001D803\U0001D906\U0001D906");
  EXPECT_EQ(error.offset, 9u);
}

TEST(Categories, FollowTheIswaRanges) {
  EXPECT_EQ(sw::categoryOf(*sw::parseKey("S14c20")), sw::SymbolCategory::Hand);
  EXPECT_EQ(sw::categoryOf(*sw::parseKey("S27106")), sw::SymbolCategory::Movement);
  EXPECT_EQ(sw::categoryOf(*sw::parseKey("S2f900")), sw::SymbolCategory::Dynamics);
  EXPECT_EQ(sw::categoryOf(*sw::parseKey("S30a00")), sw::SymbolCategory::Head);
  EXPECT_EQ(sw::categoryOf(*sw::parseKey("S36d00")), sw::SymbolCategory::Body);
  EXPECT_EQ(sw::categoryOf(*sw::parseKey("S38800")), sw::SymbolCategory::Punctuation);
}
