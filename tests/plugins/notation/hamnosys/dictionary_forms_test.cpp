// HamNoSys 4 as dictionaries write it: each form below is written here from the notation's rules
// (not copied from a dictionary), one construct at a time, with the structure it must give, the
// warnings for what is unusual but readable, and the errors (message and offset) for what is not
// HamNoSys.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "signwright/notation/hamnosys/hamnosys.hpp"

namespace hns = signwright::hamnosys;

namespace {

hns::ManualSign parsed(std::string_view names) {
  hns::ManualSign sign;
  const auto error = hns::parseManual(names, sign);
  EXPECT_FALSE(error) << names << ": " << (error ? error->reason : "");
  return sign;
}

// The offset of the index-th name of a names text.
std::size_t offsetOf(std::string_view names, std::size_t index) {
  std::vector<hns::Token> tokens;
  EXPECT_FALSE(hns::tokenize(names, tokens));
  return index < tokens.size() ? tokens[index].offset : names.size();
}

std::string name(char32_t code) {
  return hns::nameOf(code);
}

}  // namespace

TEST(TwoHandedForms, ReadBracketsWithAndWithoutHamplus) {
  const auto with =
      parsed("hamparbegin hamflathand hamplus hamfist hamparend hamextfingero hampalml");
  const auto without = parsed("hamparbegin hamflathand hamfist hamparend hamextfingero hampalml");
  for (const auto* sign : {&with, &without}) {
    ASSERT_TRUE(sign->handShape.nonDominant);
    EXPECT_EQ(name(sign->handShape.dominant.shape.base), "hamflathand");
    EXPECT_EQ(name(sign->handShape.nonDominant->shape.base), "hamfist");
  }
  EXPECT_TRUE(with.handShape.plus);
  EXPECT_FALSE(without.handShape.plus);
  EXPECT_TRUE(with.warnings.empty());
  EXPECT_TRUE(without.warnings.empty());
  // The JSON says which it was, beside the existing fields.
  const auto json = hns::manualToJson(without);
  EXPECT_EQ(json["handShape"]["plus"], false);
  EXPECT_EQ(json["handShape"]["nonDominant"]["base"], "hamfist");
}

TEST(TwoHandedForms, ReadEachHandsShapeAndOrientationInOneBracket) {
  const auto sign = parsed(
      "hamparbegin hamflathand hamextfingero hampalml hamplus hamfist hamextfingeror hampalmr "
      "hamparend hamtouch hammover");
  ASSERT_TRUE(sign.orientation.nonDominant);
  EXPECT_EQ(name(sign.orientation.dominant.palm), "hampalml");
  EXPECT_EQ(name(sign.orientation.nonDominant->extendedFinger), "hamextfingeror");
  EXPECT_EQ(name(sign.orientation.nonDominant->palm), "hampalmr");
  ASSERT_TRUE(sign.location);
  EXPECT_EQ(name(sign.location->dominant.contact), "hamtouch");
  // One hand with an orientation and the other without is not a pair.
  hns::ManualSign bad;
  const std::string text =
      "hamparbegin hamflathand hamextfingero hampalml hamplus hamfist hamparend";
  const auto error = hns::parseManual(text, bad);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->reason, "the bracket gives one hand an orientation and the other none");
  EXPECT_EQ(error->offset, 0u);
}

TEST(TwoHandedForms, ReadPalmsPerHandAfterOneFingerDirection) {
  const auto sign = parsed(
      "hamfinger2345 hamextfingerol hamparbegin hampalmd hamplus hampalmu hamparend hamchest");
  ASSERT_TRUE(sign.orientation.nonDominant);
  EXPECT_EQ(name(sign.orientation.dominant.extendedFinger), "hamextfingerol");
  EXPECT_EQ(name(sign.orientation.nonDominant->extendedFinger), "hamextfingerol");
  EXPECT_EQ(name(sign.orientation.dominant.palm), "hampalmd");
  EXPECT_EQ(name(sign.orientation.nonDominant->palm), "hampalmu");
}

TEST(Symmetry, LeavesTheNonDominantValuesOutAndTakesItsModifiers) {
  const auto sign = parsed(
      "hamsymmlr hamfingerstraightmod hamlargemod hamalternatingmotion hamflathand hamextfingeruo "
      "hampalmd hamchest hamcircleo");
  EXPECT_EQ(name(sign.symmetry), "hamsymmlr");
  ASSERT_EQ(sign.symmetryModifiers.size(), 3u);
  EXPECT_EQ(name(sign.symmetryModifiers[0]), "hamfingerstraightmod");
  EXPECT_EQ(name(sign.symmetryModifiers[2]), "hamalternatingmotion");
  EXPECT_FALSE(sign.handShape.nonDominant);
  EXPECT_FALSE(sign.orientation.nonDominant);
  EXPECT_TRUE(sign.warnings.empty());
  // Without a symmetry operator hamalternatingmotion still reads, with a warning at it.
  const auto alone = parsed("hamalternatingmotion hamflathand hamextfingeru hampalml");
  ASSERT_EQ(alone.warnings.size(), 1u);
  EXPECT_EQ(alone.warnings[0].reason, "hamalternatingmotion without a symmetry operator before it");
  EXPECT_EQ(alone.warnings[0].offset, 0u);
}

TEST(Orientation, LeavesThePalmOutAndCombinesDirections) {
  const auto noPalm = parsed("hamfinger2 hamextfingeru hamchest");
  EXPECT_EQ(noPalm.orientation.dominant.palm, 0u);
  EXPECT_EQ(hns::manualToJson(noPalm)["orientation"]["dominant"]["palm"], nullptr);
  const auto combined = parsed("hamfist hamextfingeruo hamextfingerol hampalmdl hamshoulders");
  EXPECT_EQ(name(combined.orientation.dominant.extendedFinger), "hamextfingeruo");
  EXPECT_EQ(name(combined.orientation.dominant.extendedFingerCombined), "hamextfingerol");
  EXPECT_EQ(name(combined.orientation.dominant.palm), "hampalmdl");
  // hamorirelative after the palm, as after the finger direction.
  const auto relative = parsed("hamfinger2 hamextfingerul hampalmdl hamorirelative hamnose");
  EXPECT_TRUE(relative.orientation.dominant.relative);
  const auto twice =
      parsed("hamflathand hamextfingeruo hamorirelative hampalml hamorirelative hamchest");
  ASSERT_EQ(twice.warnings.size(), 1u);
  EXPECT_EQ(twice.warnings[0].reason, "hamorirelative is written twice");
  EXPECT_EQ(twice.warnings[0].offset,
            offsetOf("hamflathand hamextfingeruo hamorirelative hampalml hamorirelative", 4));
}

TEST(Replacement, ChangesAnySubset) {
  struct Case {
    std::string names;
    bool shape, finger, palm;
  };
  const Case cases[] = {
      {"hamreplace hamfist", true, false, false},
      {"hamreplace hamextfingeru", false, true, false},
      {"hamreplace hampalmul", false, false, true},
      {"hamreplace hamextfingeruo hampalml", false, true, true},
      {"hamreplace hamfist hamthumbacrossmod hamextfingeruo hampalml", true, true, true},
      {"hamreplace hamfinger2345 hampalmd", true, false, true},
      {"hamreplace hamincreasing hamfinger2345 hamthumboutmod", true, false, false},
  };
  for (const Case& c : cases) {
    const auto sign = parsed("hamflathand hamextfingero hampalml hamchest hamparbegin hammoveo " +
                             c.names + " hamparend");
    ASSERT_EQ(sign.actions.size(), 1u) << c.names;
    ASSERT_EQ(sign.actions[0].children.size(), 2u) << c.names;
    const hns::Action& replace = sign.actions[0].children[1];
    EXPECT_EQ(replace.kind, hns::ActionKind::Replace) << c.names;
    EXPECT_EQ(replace.handShape.has_value(), c.shape) << c.names;
    const bool finger = replace.orientation && replace.orientation->dominant.extendedFinger != 0;
    const bool palm = replace.orientation && replace.orientation->dominant.palm != 0;
    EXPECT_EQ(finger, c.finger) << c.names;
    EXPECT_EQ(palm, c.palm) << c.names;
  }
  // Two hands' new palms.
  const auto both = parsed(
      "hamsymmpar hamflathand hamextfingero hampalml hamreplace hamparbegin hampalmd hamplus "
      "hampalmu hamparend");
  ASSERT_TRUE(both.actions[0].orientation->nonDominant);
  EXPECT_EQ(name(both.actions[0].orientation->nonDominant->palm), "hampalmu");
  // hamnomotion for the hand that keeps its orientation.
  const auto one = parsed(
      "hamsymmlr hamfinger2 hamextfingeruo hampalmdl hamreplace hamparbegin hampalml hamplus "
      "hamnomotion hamparend hamrepeatfromstartseveral");
  ASSERT_TRUE(one.actions[0].orientation->nonDominant);
  EXPECT_EQ(one.actions[0].orientation->nonDominant->palm, 0u);
  EXPECT_EQ(name(one.actions[0].orientation->dominant.palm), "hampalml");
}

TEST(Locations, ReadHandConstellationsAndPlacesTouchedInTurn) {
  const auto constellation = parsed(
      "hamparbegin hamfist hamextfingeruo hampalml hamplus hamfist hamextfingeror hampalmr "
      "hamparend hamparbegin hamthumbside hamplus hampinkyside hamparend hamclose hammoved");
  ASSERT_TRUE(constellation.location && constellation.location->nonDominant);
  EXPECT_EQ(name(constellation.location->dominant.places.at(0)), "hamthumbside");
  EXPECT_EQ(name(constellation.location->nonDominant->places.at(0)), "hampinkyside");
  EXPECT_EQ(name(constellation.location->contact), "hamclose");
  EXPECT_EQ(hns::manualToJson(constellation)["location"]["contact"], "hamclose");

  const auto inTurn = parsed(
      "hamsymmlr hamflathand hamextfingerl hampalml hamparbegin hamhandback hamseqbegin hamclose "
      "hamfingermidjoint hampalm hamseqend hamplus hamchest hamclose hamparend hamcirclel");
  ASSERT_TRUE(inTurn.location && inTurn.location->nonDominant);
  ASSERT_EQ(inTurn.location->dominant.then.size(), 1u);
  EXPECT_EQ(name(inTurn.location->dominant.then[0].contact), "hamclose");
  EXPECT_EQ(inTurn.location->dominant.then[0].places.size(), 2u);
  EXPECT_EQ(name(inTurn.location->nonDominant->places.at(0)), "hamchest");

  const auto sides = parsed(
      "hamfist hamextfingeru hampalml hamparbegin hamchest hamlrat hamclose hamplus hamlrat "
      "hamchest hamparend hamshouldertop hamlrat hamarmextended");
  EXPECT_EQ(name(sides.location->dominant.side), "hamlrat");
  EXPECT_EQ(name(sides.location->nonDominant->side), "hamlrat");
}

TEST(Actions, ReadRepetitionsBetweenAndCompounds) {
  // A repetition at the start of a bracket repeats what came before the bracket.
  const auto bracketStart = parsed(
      "hamfinger2 hamextfingeru hampalmd hamshoulders hamparbegin hammoved hamparend hamseqbegin "
      "hamrepeatfromstartseveral hammoved hamsmallmod hamseqend");
  EXPECT_TRUE(bracketStart.warnings.empty());
  // After a location alone it repeats the contact: readable, with a warning.
  const auto contact =
      parsed("hamfist hamextfingeril hampalml hamshouldertop hamtouch hamrepeatfromstart");
  ASSERT_EQ(contact.warnings.size(), 1u);
  EXPECT_EQ(contact.warnings[0].reason,
            "hamrepeatfromstart after the location: read as repeating the contact");
  // hambetween in movements and in hand shapes' fingers.
  parsed(
      "hamfist hammiddlefinger hambetween hamringfinger hamextfingeru hampalmd hammoveo "
      "hambetween hammoveol");
  // hamplus between whole signs: a compound, each part a sign of its own.
  const std::string compound =
      "hampinch12 hamextfingeru hampalmdl hamlips hamtouch hamfingerplay hamplus hamflathand "
      "hamextfingero hampalmd hamchest hammoved";
  const auto sign = parsed(compound);
  ASSERT_EQ(sign.parts.size(), 1u);
  EXPECT_EQ(name(sign.parts[0].handShape.dominant.shape.base), "hamflathand");
  EXPECT_EQ(sign.parts[0].actions.size(), 1u);
  ASSERT_EQ(sign.warnings.size(), 1u);
  EXPECT_EQ(sign.warnings[0].offset, offsetOf(compound, 6));
  EXPECT_EQ(hns::manualToJson(sign)["parts"][0]["handShape"]["dominant"]["base"], "hamflathand");
}

TEST(HandShapes, ReadFingersWithTheirOwnModifiersAndWarnOfOneWrittenTwice) {
  const auto sign = parsed(
      "hamfinger2345 hamthumboutmod hamindexfinger hamdoublebent hammiddlefinger hamlargemod "
      "hamextfingeru hampalml");
  EXPECT_EQ(sign.handShape.dominant.shape.details.size(), 4u);
  EXPECT_TRUE(sign.warnings.empty());
  const std::string twice =
      "hamflathand hamindexfinger hamfingerbendmod hamfingerbendmod hamextfingeru hampalml";
  const auto doubled = parsed(twice);
  ASSERT_EQ(doubled.warnings.size(), 1u);
  EXPECT_EQ(doubled.warnings[0].reason, "hamfingerbendmod is written twice in the hand shape");
  EXPECT_EQ(doubled.warnings[0].offset, offsetOf(twice, 3));
}

TEST(Marks, AreKeptBeforeTheSign) {
  const auto sign = parsed("hamversionfourzero hammime hamflathand hamextfingeru hampalml");
  ASSERT_EQ(sign.marks.size(), 2u);
  EXPECT_EQ(name(sign.marks[1]), "hammime");
  EXPECT_EQ(hns::manualToJson(sign)["marks"][0], "hamversionfourzero");
  EXPECT_FALSE(hns::manualToJson(parsed("hamfist hamextfingeru hampalml")).contains("marks"));
}

TEST(GenuineErrors, ExitWithTheirOffset) {
  struct Case {
    std::string names;
    std::size_t token;  // npos: the end
    std::string reason;
  };
  const Case cases[] = {
      {"hamextfingeru hampalmd hamshoulders hammoved", 0,
       "a sign starts with a hand shape (hamfist .. hamceeopen), found hamextfingeru"},
      {"hamflathand hamchest", 1,
       "expected an extended finger direction (hamextfingeru .. hamextfingeruo) after the hand "
       "shape, found hamchest"},
      {"hamflathand hamextfingeru hampalml hamparbegin hammoveo hamreplace hampinchall", 3,
       "hamparbegin is not closed (expected hamparend)"},
      {"hamflathand hamextfingeru hampalml hamreplace hamchest", 4,
       "hamreplace needs a new hand shape or orientation after it, found hamchest"},
      {"hamflathand hamextfingeru hampalml hammoveo hamextfingerol", 4,
       "hamextfingerol: a new hand shape or orientation among the movements needs hamreplace "
       "before it"},
      {"hamflathand hamextfingeru hampalml hamrepeatfromstart", 3,
       "hamrepeatfromstart repeats a movement: write it after one"},
      {"hamflathand hamextfingeru hampalml hamplus hamextfingeru", 4,
       "a sign starts with a hand shape (hamfist .. hamceeopen), found hamextfingeru"},
      {"hamparbegin hamflathand hamplus hamfist hamseqend", 4,
       "expected hamparend to close the bracket opened at offset 0, found hamseqend"},
  };
  for (const Case& c : cases) {
    hns::ManualSign sign;
    const auto error = hns::parseManual(c.names, sign);
    ASSERT_TRUE(error) << c.names;
    EXPECT_EQ(error->reason, c.reason) << c.names;
    EXPECT_EQ(error->offset, offsetOf(c.names, c.token)) << c.names;
  }
}
