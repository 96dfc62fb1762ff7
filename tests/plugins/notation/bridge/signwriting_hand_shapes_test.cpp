// Every SignWriting hand shape: the ISWA 2010 hand bases as finger states
// (plugins/notation/signwriting/data/iswa2010_hands.json) made into hands by the kernel's
// constraint solver, seeded when the lexicon has no hand configuration with a symbol's base; fills
// and rotations as palm facing and finger direction for either hand; and the ASL manual alphabet as
// SignPuddle writes it, seeded through the path `signwright notation seed --system signwriting`
// takes (the SignWriting reader, then the bridge's seeder with the lexicon's hand configurations).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "roundtrip_support.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/posture_json.hpp"
#include "signwright/notation/signwriting/hand_shapes.hpp"
#include "signwright/notation/signwriting/iswa2010.hpp"
#include "signwright/notation/signwriting/motion.hpp"

namespace signwright::signwriting::detail {
std::string_view iswa2010HandsJsonText();
}

namespace fs = std::filesystem;
using namespace signwright;

namespace {

std::size_t slot(Dof dof) {
  return index(dof) - index(handFirstDof(Side::Right));
}
float finger(const HandConfiguration& hand, Digit digit, FingerDof joint) {
  return hand[slot(fingerDof(Side::Right, digit, joint))];
}
float thumb(const HandConfiguration& hand, ThumbDof joint) {
  return hand[slot(thumbDof(Side::Right, joint))];
}

// Mean absolute difference over the 26 joint angles of a hand, degrees.
float meanJointDifference(const HandConfiguration& a, const HandConfiguration& b) {
  float sum = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(a[i] - b[i]);
  return sum / static_cast<float>(a.size());
}

const lexicon::LexiconContent& lexiconFile(const char* name) {
  static std::map<std::string, lexicon::LexiconContent> files;
  auto it = files.find(name);
  if (it == files.end()) {
    it = files
             .emplace(name, test::readLexiconFile(fs::path(SIGNWRIGHT_SOURCE_DIR) / "lexicon/data" /
                                                  name))
             .first;
  }
  return it->second;
}

// The default lexicon's hand configurations, as the seed finds them.
const notation::HandShapeCatalog& defaultCatalog() {
  static const notation::HandShapeCatalog catalog(
      lexiconFile("10-hand-configurations.json").handConfigurations);
  return catalog;
}

const lexicon::HandConfigurationEntry* configuration(const std::string& name) {
  for (const auto& entry : defaultCatalog().entries()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

struct Seeded {
  std::string error;
  nlohmann::ordered_json sign;
  Posture first;  // the first hold's posture, computed fields filled
};

// `signwright notation seed --system signwriting TEXT`: read, then seed with the catalog.
Seeded seed(const std::string& fsw, const notation::HandShapeCatalog& catalog) {
  Seeded result;
  auto description = signwriting::describe(fsw, catalog);
  if (!description) {
    result.error = "read: " + description.error().message;
    return result;
  }
  auto sign = notation::seedSign(*description, catalog);
  if (!sign) {
    result.error = "seed: " + sign.error().message;
    return result;
  }
  result.sign = std::move(*sign);
  PostureJsonOptions options;
  options.requireFormat = false;
  auto posture = postureFromJson(result.sign.at("parts").at(0).at("posture"), options);
  if (!posture) {
    result.error = "posture: " + posture.error().message;
    return result;
  }
  result.first = *posture;
  fillComputedFields(result.first);
  return result;
}

}  // namespace

TEST(IswaHandShapes, EveryHandBaseHasItsChartNameAndASolvedShape) {
  const auto shapes = signwriting::iswaHandShapes();
  ASSERT_EQ(shapes.size(), signwriting::kHandBaseCount);
  std::set<std::string> names, ids;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const auto& shape = shapes[i];
    EXPECT_EQ(shape.base, signwriting::kFirstHandBase + i);
    EXPECT_TRUE(shape.name.starts_with("Hand-")) << shape.name;
    EXPECT_TRUE(names.insert(shape.name).second) << "two bases are named " << shape.name;
    EXPECT_TRUE(ids.insert(shape.iswaId).second) << "two bases have the ID " << shape.iswaId;
    EXPECT_EQ(signwriting::iswaHandShape(shape.base), &shape);
    // A fixed point of the solver: playing the seeded hand changes nothing.
    HandConfiguration solved = shape.angles;
    ASSERT_TRUE(signwriting::solveHandShape(solved, shape.contacts));
    for (std::size_t j = 0; j < solved.size(); ++j) {
      EXPECT_NEAR(solved[j], shape.angles[j], 0.05f) << shape.name << " joint " << j;
    }
  }
  // The IDs of ISWA 2010 (@sutton-signwriting/core's key2symid): groups 1 (index) to 10 (thumb).
  EXPECT_EQ(signwriting::iswaHandShape(0x100)->iswaId, "01-01-001-01");
  EXPECT_EQ(signwriting::iswaHandShape(0x10e)->iswaId, "01-02-001-01");
  EXPECT_EQ(signwriting::iswaHandShape(0x1f7)->iswaId, "01-10-003-01");
  EXPECT_EQ(signwriting::iswaHandShape(0x204)->iswaId, "01-10-016-01");
  EXPECT_EQ(signwriting::iswaHandShape(0x100)->name, "Hand-Fist Index");
  EXPECT_EQ(signwriting::iswaHandShape(0x1f7)->name, "Hand-Fist Thumb Side Diagonal");
  EXPECT_EQ(signwriting::iswaHandShape(0xff), nullptr);
  EXPECT_EQ(signwriting::iswaHandShape(0x205), nullptr);
}

TEST(IswaHandShapes, FollowTheFingerStatesOfTheirNames) {
  using signwriting::iswaHandShape;
  // Hand-Fist Index: the index straight, the others closed.
  const HandConfiguration& one = iswaHandShape(0x100)->angles;
  EXPECT_LT(finger(one, Digit::Index, FingerDof::McpFE), 20.0f);
  EXPECT_LT(finger(one, Digit::Index, FingerDof::PipFE), 5.0f);
  for (Digit d : {Digit::Middle, Digit::Ring, Digit::Pinky}) {
    EXPECT_GT(finger(one, d, FingerDof::McpFE), 60.0f);
    EXPECT_GT(finger(one, d, FingerDof::PipFE), 80.0f);
  }
  // Hand-Flat Five Fingers Spread: all straight and spread, the thumb out.
  const HandConfiguration& five = iswaHandShape(0x14c)->angles;
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    EXPECT_LT(finger(five, d, FingerDof::McpFE), 5.0f);
    EXPECT_LT(finger(five, d, FingerDof::PipFE), 5.0f);
  }
  EXPECT_GT(finger(five, Digit::Index, FingerDof::McpAA), 5.0f);
  EXPECT_GT(finger(five, Digit::Pinky, FingerDof::McpAA), 10.0f);
  EXPECT_LT(thumb(five, ThumbDof::CmcFE), -10.0f);
  // Hand-Fist Index Bent (the X): the index hooked at its middle joints, not at its base.
  const HandConfiguration& hooked = iswaHandShape(0x106)->angles;
  EXPECT_LT(finger(hooked, Digit::Index, FingerDof::McpFE), 30.0f);
  EXPECT_GT(finger(hooked, Digit::Index, FingerDof::PipFE), 80.0f);
  // Hand-Fist Index Hinged: bent at its base, straight after it.
  const HandConfiguration& hinged = iswaHandShape(0x10b)->angles;
  EXPECT_GT(finger(hinged, Digit::Index, FingerDof::McpFE), 70.0f);
  EXPECT_LT(finger(hinged, Digit::Index, FingerDof::PipFE), 5.0f);
  // Hand-Circle (the O): the thumb tip on the index tip; Hand-Circle Index (the D) on the middle.
  EXPECT_EQ(iswaHandShape(0x176)->contacts, thumbContactBit(Digit::Index));
  EXPECT_EQ(iswaHandShape(0x101)->contacts, thumbContactBit(Digit::Middle));
  // Hand-Fist Index Middle Crossed (the R): the index over the middle finger.
  const HandConfiguration& crossed = iswaHandShape(0x11a)->angles;
  EXPECT_LT(finger(crossed, Digit::Index, FingerDof::McpAA), 0.0f);
  // Hand-Fist: every finger closed.
  const HandConfiguration& fist = iswaHandShape(0x203)->angles;
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    EXPECT_GT(finger(fist, d, FingerDof::McpFE), 60.0f);
  }
}

TEST(IswaHandShapes, ATableWithAProblemIsRefusedByItsPath) {
  const auto bundled = nlohmann::json::parse(signwriting::detail::iswa2010HandsJsonText());
  ASSERT_TRUE(signwriting::parseIswaHandShapes(bundled.dump()).ok());

  auto unknownState = bundled;
  unknownState["hands"][3]["ring"] = "wobbly";
  auto refused = signwriting::parseIswaHandShapes(unknownState.dump());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("hands[3].ring: \"wobbly\" is not a finger state"),
            std::string::npos)
      << refused.error().message;

  auto missingBase = bundled;
  missingBase["hands"].erase(5);
  refused = signwriting::parseIswaHandShapes(missingBase.dump());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("hands[5].base: expected S105, found \"S106\""),
            std::string::npos)
      << refused.error().message;

  auto unknownThumb = bundled;
  unknownThumb["hands"][0]["thumb"] = "sideways";
  unknownThumb["fingerStates"]["closed"].erase("pipFE");
  refused = signwriting::parseIswaHandShapes(unknownThumb.dump());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("hands[0].thumb: \"sideways\" is not a thumb state"),
            std::string::npos)
      << refused.error().message;
  EXPECT_NE(refused.error().message.find("fingerStates.closed.pipFE: expected a number"),
            std::string::npos)
      << refused.error().message;

  auto badId = bundled;
  badId["hands"][7]["iswaId"] = "1-1-8";
  refused = signwriting::parseIswaHandShapes(badId.dump());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("hands[7].iswaId: expected an ISWA 2010 hand symbol ID"),
            std::string::npos)
      << refused.error().message;

  auto fewer = bundled;
  fewer["hands"].erase(fewer["hands"].size() - 1);
  refused = signwriting::parseIswaHandShapes(fewer.dump());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("expected 261 hand bases, found 260"), std::string::npos)
      << refused.error().message;
}

// The figure: of all ISWA 2010 hand symbols (every base with every fill and rotation it has), how
// many seed, with the default lexicon's hand configurations (its codes first, the ISWA table for
// the rest).
TEST(SignWritingHandShapes, EveryHandSymbolSeeds) {
  std::size_t symbols = 0, seeded = 0, fromLexicon = 0;
  std::set<std::uint16_t> basesFromLexicon;
  for (const signwriting::SymbolKey& key : signwriting::iswa2010Keys()) {
    if (key.base < signwriting::kFirstHandBase || key.base > signwriting::kLastHandBase) continue;
    ++symbols;
    const std::string fsw = "M524x524S" + signwriting::keyText(key).substr(1) + "500x500";
    const Seeded result = seed(fsw, defaultCatalog());
    if (!result.error.empty()) {
      ADD_FAILURE() << fsw << ": " << result.error;
      continue;
    }
    ++seeded;
    if (defaultCatalog().byCode("signwriting", signwriting::keyText(key))) {
      ++fromLexicon;
      basesFromLexicon.insert(key.base);
    }
  }
  std::printf(
      "hand symbols: %zu of %zu seed (%zu bases): %zu by a lexicon code (%zu bases), %zu "
      "from the ISWA 2010 table\n",
      seeded, symbols, signwriting::kHandBaseCount, fromLexicon, basesFromLexicon.size(),
      seeded - fromLexicon);
  EXPECT_GT(symbols, 20000u);
  EXPECT_EQ(seeded, symbols);
}

TEST(SignWritingHandShapes, AHandTheLexiconHasNoCodeForSeedsFromTheIswaTable) {
  // Hand-Fist Index Thumb Hook (base 1e6): no hand configuration of the default lexicon has it.
  ASSERT_EQ(defaultCatalog().byCode("signwriting", "S1e620"), nullptr);
  const Seeded result = seed("M524x524S1e620500x500", defaultCatalog());
  ASSERT_TRUE(result.error.empty()) << result.error;
  const HandConfiguration seededHand = handConfiguration(result.first, Side::Right);
  EXPECT_LT(meanJointDifference(seededHand, signwriting::iswaHandShape(0x1e6)->angles), 0.01f);
  EXPECT_NE(result.sign.at("note").get<std::string>().find("S1e6 Hand-Fist Index Thumb Hook"),
            std::string::npos)
      << result.sign.at("note");
  // Without the table's shape the seed refuses it, as it refuses any code it cannot place.
  notation::SignDescription description =
      *signwriting::describe("M524x524S1e620500x500", defaultCatalog());
  description.dominant.ownShape.reset();
  EXPECT_FALSE(notation::seedSign(description, defaultCatalog()).ok());
  // The lexicon's codes come first: S14c (the 5 hand) seeds the lexicon's 5.
  const Seeded five = seed("M524x524S14c20500x500", defaultCatalog());
  ASSERT_TRUE(five.error.empty()) << five.error;
  EXPECT_LT(
      meanJointDifference(handConfiguration(five.first, Side::Right), configuration("5")->angles),
      0.01f);
  EXPECT_FALSE(five.sign.contains("note") && five.sign.at("note").get<std::string>().find(
                                                 "from the notation") != std::string::npos);
}

namespace {
struct Facing {
  std::string fsw;
  Side side;
  glm::vec3 palm, fingers;  // body frame: +x the signer's left, +y up, +z forward
};
}  // namespace

// Fill: palm toward the signer (0), side on (1), away (2) with the hand in the wall plane; up
// (3), side on (4), down (5) with the hand in the floor plane. Rotation: counterclockwise in steps
// of 45 degrees as the signer sees it, fingers up (wall) or forward (floor) at 0; 8-f the left
// hand, mirrored. The hand is one the lexicon has no code for (Hand-Fist Index Thumb Hook), so
// its shape comes from the ISWA table; a left hand is written beside a right one.
TEST(SignWritingHandShapes, FillAndRotationGivePalmAndFingersForEitherHand) {
  const std::vector<Facing> cases{
      {"M524x524S1e600500x500", Side::Right, {0, 0, -1}, {0, 1, 0}},
      {"M524x524S1e620500x500", Side::Right, {0, 0, 1}, {0, 1, 0}},
      {"M524x524S1e612500x500", Side::Right, {0, -1, 0}, {1, 0, 0}},
      {"M524x524S1e611500x500", Side::Right, {0.7071f, -0.7071f, 0}, {0.7071f, 0.7071f, 0}},
      {"M524x524S1e630500x500", Side::Right, {0, 1, 0}, {0, 0, 1}},
      {"M524x524S1e650500x500", Side::Right, {0, -1, 0}, {0, 0, 1}},
      {"M524x524S1e642500x500", Side::Right, {0, 0, -1}, {1, 0, 0}},
      {"M548x524S14c20525x500S1e608476x500", Side::Left, {0, 0, -1}, {0, 1, 0}},
      {"M548x524S14c20525x500S1e61a476x500", Side::Left, {0, -1, 0}, {-1, 0, 0}},
      {"M548x524S14c20525x500S1e618476x500", Side::Left, {-1, 0, 0}, {0, 1, 0}},
      {"M548x524S14c20525x500S1e65f476x500", Side::Left, {0, -1, 0}, {0.7071f, 0, 0.7071f}},
  };
  for (const Facing& c : cases) {
    // What the symbol says: exactly the palm and fingers of its fill and rotation.
    auto description = signwriting::describe(c.fsw, defaultCatalog());
    ASSERT_TRUE(description.ok()) << c.fsw << ": " << description.error().message;
    const notation::HandDescription& hand =
        c.side == Side::Right ? description->dominant : *description->nonDominant;
    EXPECT_LT(glm::length(*hand.palmNormal - glm::normalize(c.palm)), 1e-4f) << c.fsw;
    EXPECT_LT(glm::length(*hand.fingerDirection - glm::normalize(c.fingers)), 1e-4f) << c.fsw;
    // What the seed makes of it: the table's hand, turned so by the arm's inverse kinematics
    // within the 60 degrees the default signs' notations are checked to (sign_notation_test.cpp;
    // the arm does not reach every orientation exactly in neutral space).
    const Seeded result = seed(c.fsw, defaultCatalog());
    ASSERT_TRUE(result.error.empty()) << c.fsw << ": " << result.error;
    const std::size_t s = sideIndex(c.side);
    EXPECT_LT(meanJointDifference(handConfiguration(result.first, c.side),
                                  signwriting::iswaHandShape(0x1e6)->angles),
              0.01f)
        << c.fsw;
    const glm::vec3 palm = result.first.computed.palmOrientation[s];
    const glm::vec3 fingers = result.first.computed.palmDirection[s];
    EXPECT_GT(glm::dot(palm, glm::normalize(c.palm)), 0.5f)
        << c.fsw << ": palm (" << palm.x << ", " << palm.y << ", " << palm.z << ")";
    EXPECT_GT(glm::dot(fingers, glm::normalize(c.fingers)), 0.5f)
        << c.fsw << ": fingers (" << fingers.x << ", " << fingers.y << ", " << fingers.z << ")";
  }
}

namespace {
// The ASL manual alphabet and digits as SignPuddle writes them (the signwriting.org fingerspelling
// keyboards, as transcribed in sign-language-processing/signwriting,
// signwriting/fingerspelling/data/ase.json; the first variant of each). J and Z move.
struct Letter {
  const char* letter;
  const char* fsw;
};
constexpr Letter kAslLetters[] = {
    {"A", "M507x507S1f720487x492"}, {"B", "M507x507S14720493x485"}, {"C", "M508x507S16d20491x487"},
    {"D", "M508x507S10120492x477"}, {"E", "M507x507S14a20492x492"}, {"F", "M513x507S1ce20491x477"},
    {"G", "M507x507S1f000478x492"}, {"H", "M507x507S11502477x492"}, {"I", "M513x507S19220492x488"},
    {"K", "M507x507S14220478x477"}, {"L", "M508x507S1dc20484x477"}, {"M", "M507x507S18d20487x482"},
    {"N", "M507x507S11920486x481"}, {"O", "M508x507S17620492x491"}, {"P", "M510x509S14251479x485"},
    {"Q", "M511x509S1f051481x486"}, {"R", "M507x507S11a20492x477"}, {"S", "M507x507S20320492x492"},
    {"T", "M508x507S1fb20493x488"}, {"U", "M507x507S11520492x477"}, {"V", "M508x507S10f20493x477"},
    {"W", "M509x507S18720491x478"}, {"X", "M508x507S10620487x481"}, {"Y", "M514x507S19a20486x487"},
    {"1", "M508x515S10020493x485"}, {"2", "M508x515S10e20493x485"}, {"3", "M512x515S11e20485x485"},
    {"4", "M511x516S14420492x485"}, {"5", "M512x516S14c20487x485"}, {"6", "M509x515S18720492x486"},
    {"7", "M511x514S1a520493x486"}, {"8", "M511x514S1bb20492x486"}, {"9", "M511x515S1ce20493x485"},
    {"0", "M508x508S17620493x492"},
};

// The hand configuration the lexicon's sign #<letter> of ASL starts with.
std::string letterShape(const std::string& letter) {
  for (const auto& sign : lexiconFile("60-asl-manual-alphabet.json").signs) {
    if (sign.gloss != "#" + letter) continue;
    return sign.document.at("parts").at(0).at("use").value("rHandShape", "");
  }
  return {};
}
}  // namespace

// The goal: every static letter, written as SignPuddle writes it, seeds that letter's hand shape
// (mean difference over the hand's 26 joint angles at most 10 degrees). The lexicon's codes come
// first, so this is the lexicon's letter; the ISWA table alone (an empty lexicon) is printed
// beside it, as a check of the table against the lexicon's hand shapes.
TEST(ManualAlphabet, EveryStaticAslLetterAsSignPuddleWritesItSeedsThatLetter) {
  const notation::HandShapeCatalog none;
  float worstTable = 0.0f;
  for (const Letter& l : kAslLetters) {
    const std::string shapeName = letterShape(l.letter);
    ASSERT_FALSE(shapeName.empty()) << "#" << l.letter;
    EXPECT_EQ(shapeName, l.letter) << "the letter's hand configuration is named by it";
    const auto* shape = configuration(shapeName);
    ASSERT_NE(shape, nullptr) << shapeName;
    const Seeded result = seed(l.fsw, defaultCatalog());
    ASSERT_TRUE(result.error.empty()) << l.letter << " " << l.fsw << ": " << result.error;
    const float difference =
        meanJointDifference(handConfiguration(result.first, Side::Right), shape->angles);
    EXPECT_LE(difference, 10.0f) << l.letter << " " << l.fsw;
    const Seeded table = seed(l.fsw, none);
    ASSERT_TRUE(table.error.empty()) << l.letter << ": " << table.error;
    const float tableDifference =
        meanJointDifference(handConfiguration(table.first, Side::Right), shape->angles);
    // The table reads the chart's names: M and N, which SignPuddle writes with hinged fingers
    // (S18d, S119), are the furthest from the lexicon's M and N, whose fingers fold over the thumb.
    EXPECT_LE(tableDifference, 20.0f) << l.letter << " " << l.fsw;
    worstTable = std::max(worstTable, tableDifference);
    std::printf("%s %s: %.2f degrees from the lexicon's %s (the ISWA table alone: %.2f)\n",
                l.letter, l.fsw, difference, shapeName.c_str(), tableDifference);
  }
  std::printf("largest difference of the ISWA table alone: %.2f degrees\n", worstTable);
}

// The issue's case: G seeds the G hand (index and thumb straight and parallel), not a bent index.
TEST(ManualAlphabet, GSeedsIndexAndThumbStraight) {
  const Seeded result = seed("M507x507S1f000478x492", defaultCatalog());
  ASSERT_TRUE(result.error.empty()) << result.error;
  const HandConfiguration hand = handConfiguration(result.first, Side::Right);
  EXPECT_LT(finger(hand, Digit::Index, FingerDof::McpFE), 30.0f);
  EXPECT_LT(finger(hand, Digit::Index, FingerDof::PipFE), 10.0f);
  EXPECT_LT(thumb(hand, ThumbDof::IpFE), 20.0f);
  EXPECT_LT(meanJointDifference(hand, configuration("G")->angles), 0.01f);
}

// The table against the lexicon: each default hand configuration's SignWriting base, taken from the
// table alone, against the configuration itself (the lexicon's shapes were made by hand, the table
// from the chart's names: where they differ much, one of them reads the symbol wrong).
TEST(IswaHandShapes, AgreeWithTheLexiconsShapesOfTheirBase) {
  float worst = 0.0f;
  std::string worstName;
  for (const auto& entry : defaultCatalog().entries()) {
    const std::string code = notation::HandShapeCatalog::codeOf(entry, "signwriting");
    const auto base = static_cast<std::uint16_t>(std::stoul(code.substr(1, 3), nullptr, 16));
    const float difference =
        meanJointDifference(signwriting::iswaHandShape(base)->angles, entry.angles);
    std::printf("%-8s %s %-45s %.2f\n", entry.name.c_str(), code.c_str(),
                signwriting::iswaHandShape(base)->name.c_str(), difference);
    // M and N (Hand-Hinge Index Middle Ring Conjoined, Hand-Fist Index Middle Conjoined Hinged,
    // as SignPuddle writes them) are the furthest: the chart's fingers are hinged, the lexicon's
    // fold over the thumb. Every other shape is within 11 degrees.
    EXPECT_LE(difference, 20.0f) << entry.name << " " << code;
    if (difference > worst) {
      worst = difference;
      worstName = entry.name;
    }
  }
  std::printf("largest difference: %.2f degrees (%s)\n", worst, worstName.c_str());
}
