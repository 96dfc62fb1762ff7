// Gestural SiGML: each element read into the HamNoSys symbols it stands for, the non-manual tiers
// kept, round trips with HamNoSys text and H-SiGML, several signs and compounds, what is left out,
// and errors with their offsets.
#include <gtest/gtest.h>

#include <string>

#include "signwright/notation/hamnosys/gestural_sigml.hpp"
#include "signwright/notation/hamnosys/hamnosys.hpp"
#include "signwright/notation/hamnosys/sigml.hpp"

namespace hns = signwright::hamnosys;

namespace {

std::string sign(const std::string& manual, const std::string& nonManual = "") {
  return "<?xml version=\"1.0\"?>\n<sigml><hamgestural_sign gloss=\"TEST\">" + nonManual + manual +
         "</hamgestural_sign></sigml>";
}

hns::SigmlDocument read(const std::string& xml) {
  hns::SigmlDocument document;
  const auto error = hns::parseSigml(xml, document);
  EXPECT_FALSE(error) << xml << "\n" << (error ? error->reason : "");
  return document;
}

// The HamNoSys symbol names a gestural sign reads as.
std::string names(const std::string& xml) {
  const hns::SigmlDocument document = read(xml);
  if (document.signs.empty()) return "";
  return hns::formatTokens(document.signs[0].manual, hns::Encoding::Names);
}

std::string gestural(const hns::SigmlDocument& document) {
  auto written = hns::writeGesturalSigml(document);
  EXPECT_TRUE(written) << (written ? "" : written.error().message);
  return written ? *written : "";
}

// A HamNoSys text as a one-sign document.
hns::SigmlDocument fromText(std::string_view text) {
  hns::SigmlDocument document;
  hns::SigmlSign one;
  one.gloss = "TEXT";
  EXPECT_FALSE(hns::tokenize(text, one.manual)) << text;
  document.signs.push_back(one);
  return document;
}

constexpr const char* kIndexAtChest =
    "<handconfig handshape=\"finger2\" thumbpos=\"across\"/><handconfig extfidir=\"il\"/>"
    "<handconfig palmor=\"r\"/><location_bodyarm location=\"chest\" contact=\"touch\"/>";

constexpr const char* kIndexAtChestNames =
    "hamfingertwo,hamthumbacrossmod,hamextfingeril,hampalmr,hamchest,hamtouch,";

// The symbols of the index hand at the chest, then of `rest` (the movements and the end of the
// manual part).
std::string moving(const std::string& rest) {
  return names(sign("<sign_manual>" + std::string(kIndexAtChest) + rest));
}

// Each text is refused with the reason, at the offset of `where` in it.
void expectRefused(const std::string& xml, const std::string& where, const std::string& reason) {
  hns::SigmlDocument document;
  const auto error = hns::parseSigml(xml, document);
  ASSERT_TRUE(error) << xml;
  EXPECT_EQ(error->reason, reason) << xml;
  EXPECT_EQ(error->offset, xml.find(where)) << xml;
}

}  // namespace

TEST(GesturalSigml, HandConfigurationsReadAsHandShapesAndOrientations) {
  EXPECT_EQ(names(sign("<sign_manual>" + std::string(kIndexAtChest) + "</sign_manual>")),
            "hamfingertwo,hamthumbacrossmod,hamextfingeril,hampalmr,hamchest,hamtouch");
  // Bending, the cee opening, a shape between two, directions between two, relative palm.
  EXPECT_EQ(
      names(sign("<sign_manual><handconfig handshape=\"flat\" mainbend=\"round\" thumbpos=\"out\" "
                 "second_handshape=\"fist\" second_thumbpos=\"across\"/>"
                 "<handconfig extfidir=\"uol\" rel_palmor=\"true\" palmor=\"dl\" "
                 "second_palmor=\"d\"/></sign_manual>")),
      "hamflathand,hamthumboutmod,hamfingerbendmod,hambetween,hamfist,hamthumbacrossmod,"
      "hamextfingeruo,hambetween,hamextfingerol,hamorirelative,hampalmdl,hambetween,hampalmd");
  EXPECT_EQ(names(sign("<sign_manual><handconfig handshape=\"ceeall\" ceeopening=\"slack\" "
                       "extfidir=\"o\" palmor=\"l\"/></sign_manual>")),
            "hamceeall,hamthumbopenmod,hamextfingero,hampalml");
  // Finger details: the special fingers, one finger bent on its own.
  EXPECT_EQ(names(sign("<sign_manual><handconfig handshape=\"fist\" specialfingers=\"5\" "
                       "bend2=\"hooked\" extfidir=\"u\" palmor=\"l\"/></sign_manual>")),
            "hamfist,hampinky,hamindexfinger,hamfingerhookmod,hamextfingeru,hampalml");
  // Two fingers in contact: the thumb's nail on the index.
  EXPECT_EQ(names(sign("<sign_manual><handconfig handshape=\"finger2345\" contactpair=\"12\" "
                       "contactkind=\"nail\" extfidir=\"u\" palmor=\"l\"/></sign_manual>")),
            "hamfingertwothreefourfive,hamthumb,hamfingernail,hamindexfinger,hamextfingeru,"
            "hampalml");
  // Split hands: each hand its own shape and orientation, in brackets with hamplus.
  EXPECT_EQ(names(sign("<sign_manual><split_handconfig><handconfig handshape=\"flat\"/>"
                       "<handconfig handshape=\"finger2\" thumbpos=\"across\"/></split_handconfig>"
                       "<split_handconfig><handconfig extfidir=\"u\" palmor=\"d\"/>"
                       "<handconfig extfidir=\"r\" palmor=\"r\"/></split_handconfig>"
                       "</sign_manual>")),
            "hamparbegin,hamflathand,hamplus,hamfingertwo,hamthumbacrossmod,hamparend,"
            "hamparbegin,hamextfingeru,hampalmd,hamplus,hamextfingerr,hampalmr,hamparend");
}

TEST(GesturalSigml, SymmetryAndTheNonDominantHandAreTheSignsAttributes) {
  const std::string config =
      "<handconfig handshape=\"flat\"/><handconfig extfidir=\"u\" palmor=\"l\"/>";
  EXPECT_EQ(names(sign("<sign_manual both_hands=\"true\">" + config + "</sign_manual>")),
            "hamsymmpar,hamflathand,hamextfingeru,hampalml");
  EXPECT_EQ(names(sign("<sign_manual both_hands=\"true\" lr_symm=\"true\" outofphase=\"true\">" +
                       config + "</sign_manual>")),
            "hamsymmlr,hamalternatingmotion,hamflathand,hamextfingeru,hampalml");
  EXPECT_EQ(names(sign("<sign_manual nondominant=\"true\">" + config + "</sign_manual>")),
            "hamnondominant,hamflathand,hamextfingeru,hampalml");
  // oi_symm has no HamNoSys symbol the reading knows: left out, and said so.
  const auto document =
      read(sign("<sign_manual both_hands=\"true\" oi_symm=\"true\">" + config + "</sign_manual>"));
  ASSERT_EQ(document.signs.size(), 1u);
  ASSERT_EQ(document.signs[0].notes.size(), 1u);
  EXPECT_NE(document.signs[0].notes[0].find("oi_symm"), std::string::npos);
}

TEST(GesturalSigml, LocationsOnTheBodyAndTheHandWithSidesAndContact) {
  const std::string config =
      "<handconfig handshape=\"finger2\"/><handconfig extfidir=\"u\" palmor=\"l\"/>";
  // A right side after the place, a left side before it; a place between two.
  EXPECT_EQ(names(sign("<sign_manual>" + config +
                       "<location_bodyarm location=\"lips\" side=\"right_at\" contact=\"close\"/>"
                       "</sign_manual>")),
            "hamfingertwo,hamextfingeru,hampalml,hamlips,hamlrat,hamclose");
  EXPECT_EQ(names(sign("<sign_manual>" + config +
                       "<location_bodyarm location=\"shoulders\" side=\"left_beside\" "
                       "second_location=\"chest\"/></sign_manual>")),
            "hamfingertwo,hamextfingeru,hampalml,hamlrbeside,hamshoulders,hambetween,hamchest");
  // The part of the hand at the place; a palmar wrist is the pulse side.
  EXPECT_EQ(names(sign("<sign_manual>" + config +
                       "<location_bodyarm location=\"chin\" contact=\"touch\">"
                       "<location_hand location=\"tip\" digits=\"2\"/></location_bodyarm>"
                       "</sign_manual>")),
            "hamfingertwo,hamextfingeru,hampalml,hamindexfinger,hamfingertip,hamchin,hamtouch");
  EXPECT_EQ(names(sign("<sign_manual>" + config +
                       "<location_hand location=\"wristback\" side=\"palmar\" contact=\"touch\"/>"
                       "</sign_manual>")),
            "hamfingertwo,hamextfingeru,hampalml,hamwristpulse,hamtouch");
  // One side per location: the right side of the hand's part before the body place, and the
  // second part's side, are left out and noted.
  const hns::SigmlDocument sided =
      read(sign("<sign_manual>" + config +
                "<location_bodyarm location=\"chin\"><location_hand location=\"tip\" "
                "digits=\"2\" side=\"right_beside\"/></location_bodyarm>"
                "<tgt_motion><location_hand location=\"base\" digits=\"2\" "
                "second_location=\"midjoint\" second_side=\"right_beside\"/></tgt_motion>"
                "</sign_manual>"));
  ASSERT_EQ(sided.signs.size(), 1u);
  EXPECT_EQ(hns::formatTokens(sided.signs[0].manual, hns::Encoding::Names),
            "hamfingertwo,hamextfingeru,hampalml,hamindexfinger,hamfingertip,hamchin,"
            "hamindexfinger,hamfingerbase,hambetween,hamfingermidjoint");
  ASSERT_EQ(sided.signs[0].notes.size(), 2u);
  EXPECT_NE(sided.signs[0].notes[0].find("side=\"right_beside\" is left out"), std::string::npos);
  EXPECT_NE(sided.signs[0].notes[1].find("second_side=\"right_beside\" is left out"),
            std::string::npos);
  // Two hands: each its location; or a constellation of their parts, contact and place.
  EXPECT_EQ(names(sign("<sign_manual>" + config +
                       "<split_location><location_hand digits=\"2\" contact=\"touch\"/>"
                       "<location_hand location=\"palm\"/></split_location></sign_manual>")),
            "hamfingertwo,hamextfingeru,hampalml,hamparbegin,hamindexfinger,hamtouch,hamplus,"
            "hampalm,hamparend");
  EXPECT_EQ(names(sign("<sign_manual>" + config +
                       "<handconstellation contact=\"close\"><location_hand location=\"tip\" "
                       "digits=\"3\"/><location_hand location=\"palm\"/>"
                       "<location_bodyarm location=\"shoulders\"/></handconstellation>"
                       "</sign_manual>")),
            "hamfingertwo,hamextfingeru,hampalml,hamparbegin,hammiddlefinger,hamfingertip,"
            "hamplus,hampalm,hamparend,hamclose,hamshoulders");
}

TEST(GesturalSigml, MovementsWithTheirModifiers) {
  const std::string prefix = kIndexAtChestNames;
  EXPECT_EQ(moving("<directedmotion direction=\"o\" size=\"small\" curve=\"u\" "
                   "curve_size=\"big\" fast=\"true\"/></sign_manual>"),
            prefix + "hammoveo,hamsmallmod,hamarcu,hamlargemod,hamfast");
  EXPECT_EQ(moving("<directedmotion direction=\"do\" second_direction=\"ol\" "
                   "zigzag_style=\"wavy\" zigzag_size=\"small\" manner=\"slow\"/>"
                   "</sign_manual>"),
            prefix + "hammovedo,hambetween,hammoveol,hamwavy,hamsmallmod,hamslow");
  EXPECT_EQ(moving("<circularmotion axis=\"l\" start=\"u\" clockplus=\"true\" end=\"d\" "
                   "size=\"big\" ellipse_direction=\"h\"/></sign_manual>"),
            prefix + "hamcirclel,hamclocku,hamclockfull,hamclockd,hamlargemod,hamellipseh");
  EXPECT_EQ(moving("<wristmotion motion=\"twisting\" size=\"small\"/></sign_manual>"),
            prefix + "hamtwisting,hamsmallmod");
  EXPECT_EQ(moving("<fingerplay/></sign_manual>"), prefix + "hamfingerplay");
  EXPECT_EQ(moving("<nomotion/></sign_manual>"), prefix + "hamnomotion");
  // Where a movement goes; a change of hand shape (the orientation kept where a hand part
  // follows); a new palm alone keeps the finger direction.
  EXPECT_EQ(moving("<tgt_motion><directedmotion direction=\"u\"/>"
                   "<location_bodyarm location=\"chin\" contact=\"touch\"/></tgt_motion>"
                   "</sign_manual>"),
            prefix + "hammoveu,hamchin,hamtouch");
  EXPECT_EQ(moving("<tgt_motion><changeposture/><handconfig palmor=\"u\"/></tgt_motion>"
                   "</sign_manual>"),
            prefix + "hamreplace,hamextfingeril,hampalmu");
  EXPECT_EQ(moving("<tgt_motion><changeposture/><handconfig handshape=\"fist\"/>"
                   "<location_bodyarm location=\"chest\"><location_hand location=\"base\" "
                   "digits=\"2\"/></location_bodyarm></tgt_motion></sign_manual>"),
            prefix +
                "hamreplace,hamfist,hamextfingeril,hampalmr,hamindexfinger,hamfingerbase,"
                "hamchest");
}

TEST(GesturalSigml, AChangeKeepsTheFirstOfTwoDirectionsItLeavesOut) {
  // extfidir="uol" is uo hambetween ol; a new palm alone keeps uo.
  EXPECT_EQ(names(sign("<sign_manual><handconfig handshape=\"flat\"/>"
                       "<handconfig extfidir=\"uol\" palmor=\"d\"/><tgt_motion><changeposture/>"
                       "<handconfig palmor=\"l\"/></tgt_motion></sign_manual>")),
            "hamflathand,hamextfingeruo,hambetween,hamextfingerol,hampalmd,hamreplace,"
            "hamextfingeruo,hampalml");
}

TEST(GesturalSigml, SimultaneousSequentialSplitAndRepeatedMovements) {
  const std::string prefix = kIndexAtChestNames;
  EXPECT_EQ(moving("<par_motion><directedmotion direction=\"r\"/><tgt_motion><changeposture/>"
                   "<handconfig handshape=\"pinchall\"/></tgt_motion></par_motion>"
                   "</sign_manual>"),
            prefix + "hamparbegin,hammover,hamreplace,hampinchall,hamparend");
  EXPECT_EQ(moving("<seq_motion><directedmotion direction=\"u\"/><directedmotion "
                   "direction=\"d\"/></seq_motion><seq_motion fused=\"true\">"
                   "<directedmotion direction=\"l\"/><wristmotion motion=\"nodding\"/>"
                   "</seq_motion></sign_manual>"),
            prefix +
                "hamseqbegin,hammoveu,hammoved,hamseqend,hamfusionbegin,hammovel,hamnodding,"
                "hamfusionend");
  EXPECT_EQ(moving("<split_motion manner=\"fast\"><directedmotion direction=\"u\"/><nomotion/>"
                   "</split_motion></sign_manual>"),
            prefix + "hamparbegin,hammoveu,hamplus,hamnomotion,hamparend,hamfast");
  EXPECT_EQ(moving("<rpt_motion repetition=\"fromstart_several\" second_repetition=\"reverse\" "
                   "repetition_baseshift=\"r\"><directedmotion direction=\"o\" "
                   "size=\"small\"/></rpt_motion></sign_manual>"),
            prefix + "hammoveo,hamsmallmod,hamrepeatfromstartseveral,hamrepeatreverse,hammover");
  EXPECT_EQ(moving("<rpt_motion repetition=\"continue\" repetition_incrdecr=\"decreasing\" "
                   "repetition_incrdecr_size=\"big\"><directedmotion direction=\"u\" "
                   "incrdecr=\"increasing\"/></rpt_motion></sign_manual>"),
            prefix + "hammoveu,hamincreasing,hamrepeatcontinue,hamdecreasing,hamlargemod");
  EXPECT_EQ(moving("<rpt_motion repetition=\"continue\"><directedmotion direction=\"u\"/>"
                   "<directedmotion direction=\"d\"/></rpt_motion></sign_manual>"),
            prefix + "hamseqbegin,hammoveu,hammoved,hamseqend,hamrepeatcontinue");
}

TEST(GesturalSigml, EverySymbolPointsAtItsElement) {
  const std::string xml = sign("<sign_manual>" + std::string(kIndexAtChest) + "</sign_manual>");
  const hns::SigmlDocument document = read(xml);
  ASSERT_EQ(document.signs.size(), 1u);
  const auto& tokens = document.signs[0].manual;
  ASSERT_EQ(tokens.size(), 6u);
  EXPECT_EQ(xml.substr(tokens[0].offset, tokens[0].length),
            "<handconfig handshape=\"finger2\" thumbpos=\"across\"/>");
  EXPECT_EQ(xml.substr(tokens[4].offset, tokens[4].length),
            "<location_bodyarm location=\"chest\" contact=\"touch\"/>");
}

TEST(GesturalSigml, NonManualTiersAreKeptAndWrittenBack) {
  const std::string nonManual =
      "<sign_nonmanual><mouthing_tier><mouth_picture picture=\"haUs\"/></mouthing_tier>"
      "<facialexpr_tier><eye_brows movement=\"RB\" speed=\"0.8\"/><eye_lids movement=\"SB\"/>"
      "</facialexpr_tier><head_tier><head_par><head_movement movement=\"NO\"/>"
      "<head_movement movement=\"SL\"/></head_par></head_tier>"
      "<body_tier><body_movement movement=\"TB\"/></body_tier>"
      "<shoulder_tier><shoulder_movement movement=\"UB\"/></shoulder_tier>"
      "<eyegaze_tier><eye_gaze movement=\"DN\"/></eyegaze_tier>"
      "<mouthing_tier><mouth_gesture movement=\"L06\"/></mouthing_tier></sign_nonmanual>";
  const hns::SigmlDocument document =
      read(sign("<sign_manual>" + std::string(kIndexAtChest) + "</sign_manual>", nonManual));
  ASSERT_EQ(document.signs.size(), 1u);
  const auto& elements = document.signs[0].nonManual;
  ASSERT_EQ(elements.size(), 8u);
  EXPECT_EQ(elements[0], (hns::XmlElement{"hnm_mouthpicture", {{"picture", "haUs"}}, {}, ""}));
  EXPECT_EQ(elements[1],
            (hns::XmlElement{"hnm_eyebrows", {{"tag", "RB"}, {"speed", "0.8"}}, {}, ""}));
  EXPECT_EQ(elements[2], (hns::XmlElement{"hnm_eyelids", {{"tag", "SB"}}, {}, ""}));
  // A tier of parallel groups has no H-SiGML element: kept as written.
  EXPECT_EQ(elements[3].name, "head_tier");
  EXPECT_EQ(elements[4], (hns::XmlElement{"hnm_body", {{"tag", "TB"}}, {}, ""}));
  EXPECT_EQ(elements[5], (hns::XmlElement{"hnm_shoulder", {{"tag", "UB"}}, {}, ""}));
  EXPECT_EQ(elements[6], (hns::XmlElement{"hnm_eyegaze", {{"tag", "DN"}}, {}, ""}));
  EXPECT_EQ(elements[7], (hns::XmlElement{"hnm_mouthgesture", {{"tag", "L06"}}, {}, ""}));
  // Written and read again: the same tiers, so the same elements.
  const std::string again = gestural(document);
  EXPECT_NE(again.find("<mouthing_tier>\n        <mouth_picture picture=\"haUs\"/>"),
            std::string::npos)
      << again;
  EXPECT_NE(again.find("<eye_brows movement=\"RB\" speed=\"0.8\"/>"), std::string::npos) << again;
  EXPECT_EQ(read(again).signs[0].nonManual, elements);
}

TEST(GesturalSigml, HamNoSysTextRoundTripsThroughGesturalSigml) {
  const char* const texts[] = {
      // The example of the HamNoSys4TeX documentation.
      "hamceeall,hamthumbopenmod,hamfingerstraightmod,hamextfingerul,hampalmdl,hamforehead,"
      "hamlrat,hamclose,hamparbegin,hammover,hamreplace,hampinchall,hamfingerstraightmod,"
      "hamparend",
      "hamsymmlr,hamflathand,hamthumboutmod,hamextfingeru,hampalml,hamchest,hamtouch,hammoveo,"
      "hamsmallmod,hamarcu,hamrepeatfromstart",
      "hamnondominant,hamfist,hamextfingero,hampalmd,hamlrbeside,hamshoulders,hamcircleo,"
      "hamclocku,hamclockfull,hamlargemod,hamfast",
      "hamparbegin,hamflathand,hamplus,hamfingertwo,hamthumbacrossmod,hamparend,hamparbegin,"
      "hamextfingeru,hampalmd,hamplus,hamextfingerr,hampalmr,hamparend,hamparbegin,"
      "hamindexfinger,hamfingertip,hamplus,hampalm,hamparend,hamtouch,hamchest,hamseqbegin,"
      "hammoved,hamnodding,hamseqend,hamrepeatfromstartseveral",
      "hampinchall,hamfingerbendmod,hamextfingeruo,hampalmul,hamneutralspace,hamparbegin,"
      "hammover,hamsmallmod,hamplus,hamnomotion,hamparend,hamfusionbegin,hammoveu,hamtwisting,"
      "hamfusionend,hamreplace,hamextfingeru,hampalmd",
      "hamfingertwo,hamindexfinger,hamfingerhookmod,hamextfingeril,hamorirelative,hampalmr,"
      "hamnose,hamlrat,hammoveo,hamwavy,hamsmallmod,hamslow,hamchin,hamtouch,hamfingerplay",
      "hamfingertwothree,hamthumbacrossmod,hamindexfinger,hamfingernail,hammiddlefinger,"
      "hamextfingerul,hampalmd,hamforehead,hamlrbeside,hamtouch",
      "hamflathand,hamextfingeru,hampalmd,hamchest,hamcircleo,hamdecreasing,hamsmallmod,"
      "hamrepeatcontinueseveral,hamincreasing",
  };
  for (const char* text : texts) {
    const hns::SigmlDocument document = fromText(text);
    const std::string xml = gestural(document);
    const hns::SigmlDocument back = read(xml);
    ASSERT_EQ(back.signs.size(), 1u) << xml;
    EXPECT_EQ(hns::formatTokens(back.signs[0].manual, hns::Encoding::Names), text) << xml;
    EXPECT_TRUE(back.signs[0].notes.empty()) << xml;
  }
}

TEST(GesturalSigml, HSigmlAndGesturalSigmlConvertIntoEachOther) {
  const std::string hns =
      "<sigml><hns_sign gloss=\"HOUSE\"><hamnosys_nonmanual><hnm_mouthpicture picture=\"haUs\"/>"
      "<hnm_eyebrows tag=\"RB\"/></hamnosys_nonmanual><hamnosys_manual><hamsymmlr/>"
      "<hamflathand/><hamextfingeru/><hampalmd/><hamforehead/><hamlrat/><hamclose/>"
      "<hammoved/><hamsmallmod/></hamnosys_manual></hns_sign></sigml>";
  const hns::SigmlDocument document = read(hns);
  const std::string xml = gestural(document);
  EXPECT_NE(xml.find("<hamgestural_sign gloss=\"HOUSE\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<sign_manual both_hands=\"true\" lr_symm=\"true\">"), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<location_bodyarm location=\"forehead\" side=\"right_at\" "
                     "contact=\"close\"/>"),
            std::string::npos)
      << xml;
  const hns::SigmlDocument back = read(xml);
  ASSERT_EQ(back.signs.size(), 1u);
  EXPECT_EQ(back.signs[0].form, hns::SigmlForm::Gestural);
  // And H-SiGML again: what was read first, written the same.
  EXPECT_EQ(hns::writeSigml(back), hns::writeSigml(document));
}

TEST(GesturalSigml, SeveralSignsAndCompounds) {
  const std::string manual = "<sign_manual>" + std::string(kIndexAtChest) + "</sign_manual>";
  const std::string xml =
      "<sigml><hamgestural_sign gloss=\"I\">" + manual +
      "</hamgestural_sign><hns_sign gloss=\"FLAT\"><hamnosys_manual><hamflathand/>"
      "<hamextfingeru/><hampalml/></hamnosys_manual></hns_sign>"
      "<hamgestural_sign gloss=\"I-I\"><sign_manual>" +
      manual + manual + "</sign_manual></hamgestural_sign></sigml>";
  const hns::SigmlDocument document = read(xml);
  ASSERT_EQ(document.signs.size(), 4u);
  EXPECT_EQ(document.signs[0].gloss, "I");
  EXPECT_EQ(document.signs[0].compoundPart, 0);
  EXPECT_EQ(document.signs[1].form, hns::SigmlForm::Hns);
  EXPECT_EQ(document.signs[2].gloss, "I-I");
  EXPECT_EQ(document.signs[2].compoundPart, 1);
  EXPECT_EQ(document.signs[3].compoundPart, 2);
  // The compound's parts are one sign again when written.
  const std::string written = gestural(document);
  std::size_t signs = 0;
  for (std::size_t at = written.find("<hamgestural_sign"); at != std::string::npos;
       at = written.find("<hamgestural_sign", at + 1)) {
    ++signs;
  }
  EXPECT_EQ(signs, 3u) << written;
  const hns::SigmlDocument back = read(written);
  ASSERT_EQ(back.signs.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(hns::formatTokens(back.signs[i].manual, hns::Encoding::Names),
              hns::formatTokens(document.signs[i].manual, hns::Encoding::Names));
    EXPECT_EQ(back.signs[i].compoundPart, document.signs[i].compoundPart);
  }
}

TEST(GesturalSigml, WhatHamNoSysCannotHoldIsNamedInTheNotes) {
  const hns::SigmlDocument document =
      read(sign("<sign_manual holdover=\"true\">" + std::string(kIndexAtChest) +
                "<directedmotion direction=\"o\" speed=\"1.2\"/></sign_manual>"));
  ASSERT_EQ(document.signs.size(), 1u);
  const auto& notes = document.signs[0].notes;
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[0].find("holdover=\"true\" is left out"), std::string::npos) << notes[0];
  EXPECT_NE(notes[1].find("<directedmotion> at offset"), std::string::npos) << notes[1];
  EXPECT_NE(notes[1].find("speed=\"1.2\""), std::string::npos) << notes[1];
  // The sign JSON carries them.
  hns::ManualSign manual;
  ASSERT_FALSE(hns::parseTokens(document.signs[0].manual, 0, manual));
  EXPECT_EQ(hns::signToJson(document.signs[0], manual)["notes"].size(), 2u);
}

TEST(GesturalSigml, ErrorsPointIntoTheXml) {
  struct Case {
    std::string xml, where, reason;
  };
  const std::string config =
      "<handconfig handshape=\"flat\"/><handconfig extfidir=\"u\" palmor=\"l\"/>";
  const Case cases[] = {
      {sign("<sign_manual><handconfig handshape=\"claw\"/></sign_manual>"),
       "<handconfig handshape=\"claw\"/>",
       "gestural SiGML: handshape=\"claw\" is not a hand shape (fist, flat, finger2, finger23, "
       "finger23spread, finger2345, pinch12, pinchall, pinch12open, cee12, ceeall, cee12open)"},
      {sign("<sign_manual>" + config + "<jump height=\"1\"/></sign_manual>"), "<jump",
       "gestural SiGML: <jump> is not a gestural SiGML movement"},
      {sign("<sign_manual>" + config + "<directedmotion direction=\"x\"/></sign_manual>"),
       "<directedmotion",
       "gestural SiGML: direction=\"x\" is not a direction (u, d, l, r, o, i and their "
       "combinations)"},
      {sign("<sign_manual><handconfig handshape=\"flat\"/><handconfig palmor=\"o\"/>"
            "</sign_manual>"),
       "<handconfig palmor",
       "gestural SiGML: the orientation needs an extended finger direction (extfidir)"},
      {sign("<sign_manual>" + config +
            "<nomotion/><handconfig handshape=\"fist\"/>"
            "</sign_manual>"),
       "<handconfig handshape=\"fist\"/>",
       "gestural SiGML: <handconfig> comes before the location and the movements (a new hand "
       "configuration later is <tgt_motion> with <changeposture/>)"},
      {sign("<sign_manual/>"), "<sign_manual/>",
       "gestural SiGML: the sign needs a <handconfig handshape=...>"},
      {sign("<sign_manual>" + config + "<rpt_motion><nomotion/></rpt_motion></sign_manual>"),
       "<rpt_motion>", "gestural SiGML: <rpt_motion> needs a repetition"},
      {"<sigml><hamgestural_sign><sign_manual/><sign_manual/></hamgestural_sign></sigml>",
       "<sign_manual/></ham", "gestural SiGML: <sign_manual> comes once per sign"},
      // No external entity is read: a DOCTYPE with an internal subset is refused.
      {"<!DOCTYPE sigml [<!ENTITY x SYSTEM \"file:///etc/passwd\">]><sigml>&x;</sigml>",
       "<!DOCTYPE", "SiGML: only a DOCTYPE without an internal subset is supported"},
  };
  for (const Case& c : cases) expectRefused(c.xml, c.where, c.reason);
}

TEST(GesturalSigml, NestingTooDeeplyNamesTheOffset) {
  std::string open, close;
  for (int i = 0; i < 70; ++i) {
    open += "<par_motion>";
    close = "</par_motion>" + close;
  }
  const std::string xml = sign("<sign_manual>" + open + close + "</sign_manual>");
  hns::SigmlDocument document;
  const auto error = hns::parseSigml(xml, document);
  ASSERT_TRUE(error);
  EXPECT_NE(error->reason.find("nested too deeply at offset " + std::to_string(error->offset)),
            std::string::npos)
      << error->reason;
  EXPECT_EQ(xml.substr(error->offset, 12), "<par_motion>");
}

TEST(GesturalSigml, WhatGesturalSigmlCannotHoldIsAnError) {
  // Alternatives have no gestural SiGML element.
  auto written = hns::writeGesturalSigml(
      fromText("hamflathand,hamextfingeru,hampalml,hamaltbegin,hammoveu,hammetaalt,hammoved,"
               "hamaltend"));
  ASSERT_FALSE(written);
  EXPECT_NE(written.error().message.find("gestural SiGML cannot hold a alternatives action"),
            std::string::npos)
      << written.error().message;
  // Nor two curves of one movement: an attribute holds one.
  written = hns::writeGesturalSigml(
      fromText("hamflathand,hamextfingeru,hampalml,hammoveu,hamarcu,hamarcl"));
  ASSERT_FALSE(written);
  EXPECT_NE(written.error().message.find("two values of curve for one <directedmotion>"),
            std::string::npos)
      << written.error().message;
  // Nor a side with a contact and no place: no location element holds it.
  written =
      hns::writeGesturalSigml(fromText("hamflathand,hamextfingeru,hampalml,hamlrat,hamclose"));
  ASSERT_FALSE(written);
  EXPECT_NE(written.error().message.find("a location without a place"), std::string::npos)
      << written.error().message;
}

// HamNoSys lets the palm follow the finger direction; a sign's first handconfig cannot leave it
// out (the reader needs palmor there), but a change may: what it leaves out stays as it was.
TEST(GesturalSigml, APalmLeftOutIsRefusedFirstAndWrittenOutInAChange) {
  auto written =
      hns::writeGesturalSigml(fromText("hamsymmpar,hamflathand,hamextfingeruo,hammoveo"));
  ASSERT_FALSE(written);
  EXPECT_NE(written.error().message.find("the palm left out"), std::string::npos)
      << written.error().message;
  const std::string text = "hamflathand,hamextfingeru,hampalml,hamchest,hamreplace,hamextfingeruo";
  const std::string xml = gestural(fromText(text));
  EXPECT_EQ(xml.find("palmor=\"\""), std::string::npos) << xml;
  EXPECT_EQ(names(xml),
            "hamflathand,hamextfingeru,hampalml,hamchest,hamreplace,hamextfingeruo,"
            "hampalml")
      << xml;
}
