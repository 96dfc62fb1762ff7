// HamNoSys 4: the symbol inventory of hamnosys.sty, the example of the HamNoSys4TeX documentation,
// the parts of the grammar one at a time, errors with positions, and SiGML round trips.
#include <gtest/gtest.h>

#include <string>

#include "signwright/notation/hamnosys/hamnosys.hpp"
#include "signwright/notation/hamnosys/sigml.hpp"
#include "signwright/notation/hamnosys/symbols.hpp"

namespace hns = signwright::hamnosys;

namespace {

// The example of the HamNoSys4TeX documentation (\hamnosys{hamceeall,hamthumbopenmod,...}).
constexpr std::string_view kDocumentationExample =
    "hamceeall,hamthumbopenmod,hamfingerstraightmod,hamextfingerul,hampalmdl,hamforehead,hamlrat,"
    "hamclose,hamparbegin,hammover,hamreplace,hampinchall,hamfingerstraightmod,hamparend";

hns::ManualSign parsed(std::string_view text) {
  hns::ManualSign sign;
  const auto error = hns::parseManual(text, sign);
  EXPECT_FALSE(error) << text << ": " << (error ? error->reason : "");
  return sign;
}

hns::SyntaxError errorOf(std::string_view text) {
  hns::ManualSign sign;
  const auto error = hns::parseManual(text, sign);
  EXPECT_TRUE(error) << text << " was accepted";
  return error.value_or(hns::SyntaxError{});
}

std::string unicode(std::string_view names) {
  std::vector<hns::Token> tokens;
  EXPECT_FALSE(hns::tokenize(names, tokens));
  return hns::formatTokens(tokens, hns::Encoding::Unicode);
}

}  // namespace

TEST(SymbolInventory, HoldsEveryHamNoSys4Symbol) {
  // hamnosys.sty declares 209 symbols: 201 in the private use area and 8 ASCII characters.
  EXPECT_EQ(hns::allSymbols().size(), 209u);
  std::size_t privateUse = 0;
  for (const auto& symbol : hns::allSymbols()) {
    if (symbol.code >= 0xE000) ++privateUse;
    EXPECT_EQ(hns::symbolByCode(symbol.code), &symbol);
    EXPECT_EQ(hns::symbolByName(symbol.name), &symbol);
    EXPECT_EQ(hns::symbolByName(symbol.sigmlName), &symbol);
  }
  EXPECT_EQ(privateUse, 201u);
  EXPECT_EQ(hns::symbolByName("hamflathand")->code, 0xE001u);
  EXPECT_EQ(hns::symbolByName("hamfinger23")->name, "hamfingertwothree");
  EXPECT_EQ(hns::symbolByName("hamfingertwothree")->sigmlName, "hamfinger23");
  EXPECT_EQ(hns::symbolByCode(0xE0F1)->name, "hamversionfourzero");
  EXPECT_EQ(hns::symbolByName("hamreplace")->group, hns::Group::Replace);
  EXPECT_EQ(hns::symbolByName("hamneutralspace")->group, hns::Group::Location);
  EXPECT_EQ(hns::symbolByCode(0xE00F), nullptr);  // a gap in the code points
}

TEST(DocumentationExample, ParsesIntoHandShapeOrientationLocationAndActions) {
  const hns::ManualSign sign = parsed(kDocumentationExample);
  EXPECT_EQ(sign.symmetry, 0u);
  const hns::HandShape& shape = sign.handShape.dominant.shape;
  EXPECT_EQ(hns::nameOf(shape.base), "hamceeall");
  EXPECT_EQ(hns::nameOf(shape.thumb), "hamthumbopenmod");
  EXPECT_EQ(hns::nameOf(shape.bending), "hamfingerstraightmod");
  EXPECT_EQ(hns::nameOf(sign.orientation.dominant.extendedFinger), "hamextfingerul");
  EXPECT_EQ(hns::nameOf(sign.orientation.dominant.palm), "hampalmdl");
  ASSERT_TRUE(sign.location);
  EXPECT_EQ(sign.location->dominant.places, std::vector<char32_t>{0xE042});  // hamforehead
  EXPECT_EQ(hns::nameOf(sign.location->dominant.side), "hamlrat");
  EXPECT_EQ(hns::nameOf(sign.location->dominant.contact), "hamclose");
  ASSERT_EQ(sign.actions.size(), 1u);
  const hns::Action& together = sign.actions[0];
  EXPECT_EQ(together.kind, hns::ActionKind::Simultaneous);
  ASSERT_EQ(together.children.size(), 2u);
  EXPECT_EQ(together.children[0].kind, hns::ActionKind::Straight);
  EXPECT_EQ(together.children[1].kind, hns::ActionKind::Replace);
  ASSERT_TRUE(together.children[1].handShape);
  EXPECT_EQ(hns::nameOf(together.children[1].handShape->dominant.shape.base), "hampinchall");
  EXPECT_EQ(sign.tokens.size(), 14u);
}

TEST(DocumentationExample, ReadsTheSameInUnicodeAndNames) {
  const std::string text = unicode(kDocumentationExample);
  EXPECT_EQ(text.size(), 14u * 3u);  // each symbol is a three-byte UTF-8 private use character
  hns::Encoding encoding = hns::Encoding::Names;
  hns::ManualSign sign;
  ASSERT_FALSE(hns::parseManual(text, sign, &encoding));
  EXPECT_EQ(encoding, hns::Encoding::Unicode);
  EXPECT_EQ(hns::manualToJson(sign), hns::manualToJson(parsed(kDocumentationExample)));
  EXPECT_EQ(hns::formatTokens(sign.tokens, hns::Encoding::Names), kDocumentationExample);
}

TEST(Grammar, ReadsSymmetryAndTwoHandConfigurations) {
  const hns::ManualSign sign = parsed(
      "hamsymmlr hamalternatingmotion hamparbegin hamflathand hamplus hamfist hamthumbacrossmod "
      "hamparend hamextfingero hampalml hamchest hamtouch");
  EXPECT_EQ(hns::nameOf(sign.symmetry), "hamsymmlr");
  EXPECT_EQ(sign.symmetryModifiers.size(), 1u);
  ASSERT_TRUE(sign.handShape.nonDominant);
  EXPECT_EQ(hns::nameOf(sign.handShape.nonDominant->shape.base), "hamfist");
  EXPECT_EQ(hns::nameOf(sign.handShape.nonDominant->shape.thumb), "hamthumbacrossmod");
  EXPECT_EQ(hns::nameOf(sign.location->dominant.contact), "hamtouch");
}

// Crossed fingers (the R hand) are written with hamcross inside the hand shape; elsewhere hamcross
// is a contact (the hands cross).
TEST(Grammar, ReadsCrossedFingersInAHandShape) {
  const hns::ManualSign sign =
      parsed("hamfinger23 hamcross hamextfingeru hampalmu hamneutralspace");
  EXPECT_EQ(hns::nameOf(sign.handShape.dominant.shape.base), "hamfingertwothree");
  ASSERT_EQ(sign.handShape.dominant.shape.details.size(), 1u);
  EXPECT_EQ(hns::nameOf(sign.handShape.dominant.shape.details.front()), "hamcross");
  const hns::ManualSign contact = parsed("hamflathand hamextfingeru hampalml hamchest hamcross");
  EXPECT_TRUE(contact.handShape.dominant.shape.details.empty());
  EXPECT_EQ(hns::nameOf(contact.location->dominant.contact), "hamcross");
  // Any other contact symbol right after a hand shape is still an error, at that symbol.
  EXPECT_EQ(errorOf("hamfinger23 hamtouch hamextfingeru hampalmu").offset,
            std::string_view("hamfinger23 ").size());
}

TEST(Grammar, ReadsBetweenValuesAndRelativeOrientation) {
  const hns::ManualSign sign = parsed(
      "hamfinger2 hambetween hamfinger23 hamextfingeru hambetween hamextfingerur hamorirelative "
      "hampalml hambetween hampalmul hamshoulders hambetween hamchest");
  ASSERT_TRUE(sign.handShape.dominant.between);
  EXPECT_EQ(hns::nameOf(sign.handShape.dominant.between->base), "hamfingertwothree");
  EXPECT_EQ(hns::nameOf(sign.orientation.dominant.extendedFingerBetween), "hamextfingerur");
  EXPECT_TRUE(sign.orientation.dominant.relative);
  EXPECT_EQ(hns::nameOf(sign.orientation.dominant.palmBetween), "hampalmul");
  EXPECT_EQ(sign.location->dominant.between, std::vector<char32_t>{0xE052});
}

TEST(Grammar, ReadsMovementsWithModifiersRepetitionsAndBrackets) {
  const hns::ManualSign sign = parsed(
      "hamflathand hamextfingero hampalmd hamneutralspace "
      "hammoveo hamarcu hamsmallmod hamfast hamchest hamtouch "
      "hamcircleo hamclockfull hamellipseh "
      "hamseqbegin hamnodding hamtwisting hamseqend hamrepeatfromstart "
      "hamfusionbegin hammoveu hammover hamfusionend "
      "hamparbegin hammoveu hamplus hammoved hamparend "
      "hamreplace hamextfingeru hampalml hamnomotion hamhalt");
  ASSERT_EQ(sign.actions.size(), 8u);
  EXPECT_EQ(sign.actions[0].kind, hns::ActionKind::Straight);
  EXPECT_EQ(sign.actions[0].symbols.size(), 4u);
  ASSERT_TRUE(sign.actions[0].target);
  EXPECT_EQ(hns::nameOf(sign.actions[0].target->dominant.contact), "hamtouch");
  EXPECT_EQ(sign.actions[1].kind, hns::ActionKind::Circular);
  EXPECT_EQ(sign.actions[2].kind, hns::ActionKind::Sequence);
  EXPECT_EQ(sign.actions[2].children.size(), 2u);
  EXPECT_EQ(sign.actions[3].kind, hns::ActionKind::Repetition);
  EXPECT_EQ(sign.actions[4].kind, hns::ActionKind::Fusion);
  EXPECT_EQ(sign.actions[5].kind, hns::ActionKind::Simultaneous);
  EXPECT_TRUE(sign.actions[5].hasPlus);
  EXPECT_EQ(sign.actions[5].second.size(), 1u);
  EXPECT_EQ(sign.actions[6].kind, hns::ActionKind::Replace);
  EXPECT_TRUE(sign.actions[6].orientation);
  EXPECT_EQ(sign.actions[7].kind, hns::ActionKind::NoMotion);
}

TEST(SyntaxErrors, NameTheSymbolThatDoesNotFit) {
  struct Case {
    std::string names;
    std::size_t token;  // index of the offending name; npos: the end of the text
    std::string reason;
  };
  const Case cases[] = {
      {"hamextfingeru hampalml", 0,
       "a sign starts with a hand shape (hamfist .. hamceeopen), found hamextfingeru"},
      {"hamflathand hampalml", 1,
       "expected an extended finger direction (hamextfingeru .. hamextfingeruo) after the hand "
       "shape, found hampalml"},
      {"hamflathand hamextfingeru hambetween hampalml", 3,
       "hambetween needs a second extended finger direction, found hampalml"},
      {"hamflathand hamextfingeru hampalml hamseqbegin hammoveu", 3,
       "hamseqbegin is not closed (expected hamseqend)"},
      {"hamflathand hamextfingeru hampalml hammoveu hamparend", 4,
       "hamparend closes a bracket that was not opened"},
      {"hamflathand hamextfingeru hampalml hamplus", std::string::npos,
       "a sign starts with a hand shape (hamfist .. hamceeopen), found the end"},
      {"hamflathand hamextfingeru hampalml hamfist", 3,
       "hamfist: a new hand shape or orientation among the movements needs hamreplace before it"},
      {"hamflathand hamextfingeru hampalml hamrepeatfromstart", 3,
       "hamrepeatfromstart repeats a movement: write it after one"},
      {"hamflathand hamextfingeru hampalml hamarcu", 3,
       "hamarcu modifies a movement: write it right after one"},
      {"hamflathand hamextfingeru hampalml hamreplace hamchest", 4,
       "hamreplace needs a new hand shape or orientation after it, found hamchest"},
      {"hamparbegin hamflathand hamextfingeru hamparend", 3,
       "expected hamplus between the two hands' values of the bracket opened at offset 0, found "
       "hamparend"},
  };
  for (const Case& c : cases) {
    const auto error = errorOf(c.names);
    EXPECT_EQ(error.reason, c.reason) << c.names;
    std::vector<hns::Token> tokens;
    ASSERT_FALSE(hns::tokenize(c.names, tokens));
    const std::size_t expected =
        c.token == std::string::npos ? c.names.size() : tokens.at(c.token).offset;
    EXPECT_EQ(error.offset, expected) << c.names;
  }
}

TEST(SyntaxErrors, RejectWhatIsNotHamNoSys) {
  auto error = errorOf("hamflathand hamfoo");
  EXPECT_EQ(error.offset, 12u);
  EXPECT_EQ(error.reason, "'hamfoo' is not a HamNoSys symbol name");
  error = errorOf("\xEE\x80\x81\xEE\x80\x8F");  // U+E001 then U+E00F (a gap)
  EXPECT_EQ(error.offset, 3u);
  EXPECT_EQ(error.reason, "U+E00F is not a HamNoSys 4 symbol");
  error = errorOf("\xEE\x80");
  EXPECT_EQ(error.reason, "not valid UTF-8");
  error = errorOf("");
  EXPECT_EQ(error.reason, "the text is empty: a sign starts with a hand shape");
}

TEST(Sigml, ReadsASignWithNonManualsAndWritesItBackTheSame) {
  const std::string sigml = R"(<?xml version="1.0" encoding="utf-8"?>
<!-- a comment -->
<sigml>
  <hns_sign gloss="HOUSE &amp; HOME">
    <hamnosys_nonmanual>
      <hnm_mouthpicture picture="haUs"/>
      <hnm_head tag="NO"/>
    </hamnosys_nonmanual>
    <hamnosys_manual>
      <hamsymmpar/>
      <hamflathand/>
      <hamextfingeruo/>
      <hampalml/>
      <hamlrbeside/>
      <hamshoulders/>
      <hamparbegin/>
      <hammoveol/>
      <hamplus/>
      <hammoveor/>
      <hamparend/>
    </hamnosys_manual>
  </hns_sign>
  <hns_sign gloss="TWO">
    <hamnosys_manual><hamfinger23spread/><hamextfingeru/><hampalmu/></hamnosys_manual>
  </hns_sign>
</sigml>
)";
  hns::SigmlDocument document;
  const auto error = hns::parseSigml(sigml, document);
  ASSERT_FALSE(error) << error->reason << " at " << error->offset;
  ASSERT_EQ(document.signs.size(), 2u);
  EXPECT_EQ(document.signs[0].gloss, "HOUSE & HOME");
  ASSERT_EQ(document.signs[0].nonManual.size(), 2u);
  EXPECT_EQ(document.signs[0].nonManual[0].attributes[0].second, "haUs");
  EXPECT_EQ(document.signs[0].manual.size(), 11u);
  EXPECT_EQ(hns::nameOf(document.signs[1].manual[0].code), "hamfingertwothreespread");
  // The manual part is the same HamNoSys as written in Unicode.
  hns::ManualSign manual;
  ASSERT_FALSE(hns::parseTokens(document.signs[0].manual, sigml.size(), manual));
  EXPECT_EQ(hns::nameOf(manual.symmetry), "hamsymmpar");

  const std::string written = hns::writeSigml(document);
  EXPECT_NE(written.find("<hamfinger23spread/>"), std::string::npos);
  EXPECT_NE(written.find("gloss=\"HOUSE &amp; HOME\""), std::string::npos);
  hns::SigmlDocument again;
  ASSERT_FALSE(hns::parseSigml(written, again));
  EXPECT_EQ(hns::writeSigml(again), written);
  ASSERT_EQ(again.signs.size(), 2u);
  EXPECT_EQ(again.signs[0].nonManual, document.signs[0].nonManual);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(hns::formatTokens(again.signs[s].manual, hns::Encoding::Unicode),
              hns::formatTokens(document.signs[s].manual, hns::Encoding::Unicode));
  }
}

TEST(Sigml, ErrorsPointIntoTheXml) {
  struct Case {
    std::string xml;
    std::string where;  // the text the error offset points at
    std::string reason;
  };
  const Case cases[] = {
      {"<sigml><hns_sign "
       "gloss='A'><hamnosys_manual><hamflathand/><hamfoo/></hamnosys_manual></hns_sign></sigml>",
       "<hamfoo/>", "SiGML: <hamfoo> is not a HamNoSys symbol"},
      {"<sigml><hns_sign><hamnosys_manual><hamflathand/><hampalml/></hamnosys_manual></hns_sign></"
       "sigml>",
       "<hampalml/>",
       "SiGML sign '': expected an extended finger direction (hamextfingeru .. hamextfingeruo) "
       "after "
       "the hand shape, found hampalml"},
      {"<sigml><hns_sign><hamnosys_manual></hns_sign></sigml>", "hns_sign></sigml>",
       "SiGML: </hns_sign> closes <hamnosys_manual>"},
      {"<sigml><hamgestural_sign/></sigml>", "<hamgestural_sign/>",
       "gestural SiGML: <hamgestural_sign> needs a <sign_manual>"},
      {"<sigml><hns_signs/></sigml>", "<hns_signs/>",
       "SiGML: <hns_signs> is not a sign: <sigml> holds <hns_sign> (H-SiGML) and "
       "<hamgestural_sign> (gestural SiGML)"},
      {"<sigml><hns_sign gloss=\"A\"/></sigml>", "<hns_sign",
       "SiGML: <hns_sign> needs a <hamnosys_manual>"},
      {"<sigml>", "<sigml>", "SiGML: <sigml> is not closed"},
      {"<sigml a='&bogus;'/>", "&bogus;", "SiGML: unknown entity &bogus;"},
  };
  for (const Case& c : cases) {
    hns::SigmlDocument document;
    const auto error = hns::parseSigml(c.xml, document);
    ASSERT_TRUE(error) << c.xml;
    EXPECT_EQ(error->reason, c.reason) << c.xml;
    EXPECT_EQ(error->offset, c.xml.find(c.where)) << c.xml;
  }
}

namespace {

// Movement brackets nested n deep around one movement, as symbol names.
std::string nested(int n) {
  std::string text = "hamflathand,hamextfingeru,hampalml";
  for (int i = 0; i < n; ++i) text += ",hamparbegin";
  text += ",hammoveu";
  for (int i = 0; i < n; ++i) text += ",hamparend";
  return text;
}

}  // namespace

// The reader's recursion is bounded: 64 levels read, deeper is an error at the bracket that
// goes too deep (found by fuzz_hamnosys as a stack overflow at a few thousand levels).
TEST(Nesting, DeepBracketsAreRefusedAtTheBracketThatGoesTooDeep) {
  hns::ManualSign sign;
  EXPECT_FALSE(hns::parseManual(nested(64), sign));
  for (const int depth : {65, 6000}) {
    const auto error = hns::parseManual(nested(depth), sign);
    ASSERT_TRUE(error) << depth;
    EXPECT_NE(error->reason.find("nested too deeply at offset " + std::to_string(error->offset)),
              std::string::npos)
        << error->reason;
    // The 65th hamparbegin: after the three symbols of the hand and 64 brackets.
    EXPECT_EQ(error->offset, std::string("hamflathand,hamextfingeru,hampalml").size() + 1 +
                                 64 * std::string("hamparbegin,").size());
  }
}
