// The reviewed data files of kernel/data that the code read from constants before: the bundled
// files hold exactly the numbers the code used, and a damaged file is refused naming the place.
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <string>

#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/sentence.hpp"

namespace signwright {
namespace {

using Json = nlohmann::ordered_json;

// The constants canonical_body.cpp held (Drillis & Contini 1966; Buchholz, Armstrong & Goldstein
// 1992; design estimates), written as the code wrote them.
TEST(ReviewedData, TheCanonicalBodyHasTheProportionsTheCodeUsed) {
  const CanonicalBodyProportions& p = canonicalBodyProportions();
  EXPECT_EQ(p.bodyCentreHeight, 0.550f);
  EXPECT_EQ(p.hipHeight, 0.530f);
  EXPECT_EQ(p.kneeHeight, 0.285f);
  EXPECT_EQ(p.ankleHeight, 0.039f);
  EXPECT_EQ(p.footLength, 0.152f);
  EXPECT_EQ(p.shoulderHeight, 0.818f);
  EXPECT_EQ(p.chinHeight, 0.870f);
  EXPECT_EQ(p.eyeHeight, 0.936f);
  EXPECT_EQ(p.navelHeight, 0.600f);
  EXPECT_EQ(p.upperArmLength, 0.186f);
  EXPECT_EQ(p.forearmLength, 0.146f);
  EXPECT_EQ(p.handLength, 0.108f);
  EXPECT_EQ(p.shoulderWidth, 0.259f);
  EXPECT_EQ(p.hipJointHalfSpacing, 0.050f);
  EXPECT_EQ(p.glenohumeralInset, 0.0195f);
  EXPECT_EQ(p.atlasHeight, 0.895f);
  EXPECT_EQ(p.eyeForward, 0.045f);
  EXPECT_EQ(p.eyeHalfSpacing, 0.0185f);
  EXPECT_EQ(p.chestFront, 0.070f);
  using Triple = std::array<float, 3>;
  EXPECT_EQ(p.thumbSegments, (Triple{0.251f, 0.196f, 0.158f}));
  EXPECT_EQ(p.fingerSegments[0], (Triple{0.265f, 0.143f, 0.097f}));
  EXPECT_EQ(p.fingerSegments[1], (Triple{0.277f, 0.170f, 0.108f}));
  EXPECT_EQ(p.fingerSegments[2], (Triple{0.259f, 0.165f, 0.107f}));
  EXPECT_EQ(p.fingerSegments[3], (Triple{0.206f, 0.117f, 0.093f}));
  EXPECT_EQ(p.mcpPositions[0], (Triple{0.000f, -0.430f, 0.160f}));
  EXPECT_EQ(p.mcpPositions[1], (Triple{0.000f, -0.445f, 0.050f}));
  EXPECT_EQ(p.mcpPositions[2], (Triple{0.005f, -0.425f, -0.060f}));
  EXPECT_EQ(p.mcpPositions[3], (Triple{0.012f, -0.385f, -0.160f}));
  EXPECT_EQ(p.thumbCmcPosition, (Triple{0.030f, -0.100f, 0.110f}));
  EXPECT_EQ(p.palmCenterPosition, (Triple{0.000f, -0.230f, 0.000f}));
}

// The defaults sentence.hpp held; "review with signers".
TEST(ReviewedData, TheSentenceDefaultsAreTheOnesTheCodeUsed) {
  const EpenthesisModel model;
  EXPECT_EQ(model.baseSeconds, 0.08);
  EXPECT_EQ(model.speedMetresPerSecond, 0.9);
  EXPECT_EQ(model.minimumSeconds, 0.12);
  EXPECT_EQ(model.maximumSeconds, 0.6);
  const SentenceOptions options;
  EXPECT_EQ(options.assimilationDegree, 0.5);
  EXPECT_EQ(options.epenthesis.baseSeconds, 0.08);
}

struct Damage {
  const char* name;
  std::function<void(Json&)> edit;
  const char* message;
};

// Each damaged copy of the bundled file is refused with the message of its damage.
template <typename T, std::size_t N>
void expectRefused(Result<T> (*read)(std::string_view), std::string_view bundled,
                   const Damage (&damages)[N]) {
  for (const Damage& damage : damages) {
    Json document = Json::parse(bundled);
    damage.edit(document);
    const auto result = read(document.dump());
    ASSERT_FALSE(result.ok()) << damage.name;
    EXPECT_NE(result.error().message.find(damage.message), std::string::npos)
        << damage.name << ": " << result.error().message;
  }
}

TEST(ReviewedData, DamagedFilesAreRefusedNamingThePlace) {
  const Damage bodies[] = {
      {"OutOfRange", [](Json& d) { d["heightFractions"]["hip"] = 1.5; },
       "heightFractions.hip: 1.5 is outside (0, 1]"},
      {"Missing", [](Json& d) { d["phalanges"].erase("ring"); }, "phalanges.ring: missing"},
      {"MissingGroup", [](Json& d) { d.erase("designFractions"); }, "designFractions: missing"},
      {"NotThree",
       [](Json& d) {
         d["handPositions"]["thumbCMC"] = Json::array({0, 1});
       },
       "handPositions.thumbCMC: expected 3 numbers, found 2"},
      {"UnknownKey", [](Json& d) { d["designFractions"]["eyeBackward"] = 0.1; },
       "designFractions.eyeBackward: unknown field"},
      {"UnknownSource", [](Json& d) { d["phalanges"]["source"] = "folklore"; },
       "phalanges.source: \"folklore\" is not in \"sources\""},
  };
  expectRefused(parseCanonicalBodyProportions, bundledCanonicalBodyJson(), bodies);
  const Damage sentences[] = {
      {"Order", [](Json& d) { d["epenthesis"]["minimumSeconds"] = 0.7; },
       "epenthesis: expected minimumSeconds <= maximumSeconds"},
      {"NoSpeed", [](Json& d) { d["epenthesis"]["speedMetresPerSecond"] = 0; },
       "epenthesis.speedMetresPerSecond: 0 is outside (0, 100]"},
      {"Format", [](Json& d) { d["format"] = "signwright.sentencedefaults/2"; },
       "format: expected \"signwright.sentencedefaults/1\""},
      {"Type", [](Json& d) { d["assimilation"]["degree"] = "half"; },
       "assimilation.degree: expected a number, found a string"},
  };
  expectRefused(parseSentenceDefaults, bundledSentenceDefaultsJson(), sentences);
  EXPECT_FALSE(parseSentenceDefaults("{").ok());
}

}  // namespace
}  // namespace signwright
