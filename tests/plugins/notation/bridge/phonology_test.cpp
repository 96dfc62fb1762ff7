// The phonological description: body locations round trip through arm inverse kinematics and
// forward kinematics, directions, and the hand shape catalog.
#include <gtest/gtest.h>

#include <filesystem>

#include <glm/geometric.hpp>

#include "roundtrip_support.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace fs = std::filesystem;
using namespace signwright;
using notation::BodyLocation;

namespace {
notation::HandShapeCatalog fixtureCatalog() {
  return notation::HandShapeCatalog(
      test::readLexiconFile(fs::path(SIGNWRIGHT_SOURCE_DIR) /
                            "tests/plugins/notation/fixtures/notation_lexicon.json")
          .handConfigurations);
}
}  // namespace

TEST(BodyLocations, SeededPosturesAreFoundAtTheirLocationAgain) {
  const auto catalog = fixtureCatalog();
  for (std::size_t i = 1; i <= notation::kBodyLocationCount; ++i) {
    const auto location = static_cast<BodyLocation>(i);
    for (bool contact : {false, true}) {
      if (contact && location == BodyLocation::Neutral) continue;
      notation::SignDescription description;
      description.system = "stokoe";
      description.dominant.handShapeCode = "B";
      description.dominant.location = location;
      description.dominant.contact = contact;
      description.dominant.palmNormal = glm::vec3(0, 0, -1);
      description.dominant.fingerDirection = glm::vec3(0, 1, 0);
      auto sign = notation::seedSign(description, catalog);
      ASSERT_TRUE(sign.ok()) << sign.error().message;
      auto keys = notation::signKeys(*sign, nullptr);
      ASSERT_TRUE(keys.ok()) << keys.error().message;
      const auto back = notation::describeMotion(*keys, catalog, "stokoe");
      EXPECT_EQ(back.dominant.location, location)
          << notation::locationName(location) << " contact " << contact;
      EXPECT_EQ(back.dominant.contact, contact) << notation::locationName(location);
      EXPECT_EQ(back.dominant.handShapeCode, "B");
    }
  }
}

TEST(BodyLocations, HaveNamesBothWays) {
  for (std::size_t i = 1; i <= notation::kBodyLocationCount; ++i) {
    const auto location = static_cast<BodyLocation>(i);
    EXPECT_EQ(notation::parseLocation(notation::locationName(location)), location);
  }
  EXPECT_FALSE(notation::parseLocation("elbowpit"));
}

TEST(Directions, ReadHamNoSysLetters) {
  EXPECT_EQ(*notation::directionVector("u"), glm::vec3(0, 1, 0));
  EXPECT_EQ(*notation::directionVector("r"), glm::vec3(-1, 0, 0));  // the signer's right is -x
  EXPECT_EQ(*notation::directionVector("r", Side::Left), glm::vec3(1, 0, 0));
  EXPECT_NEAR(glm::length(*notation::directionVector("uo") - glm::normalize(glm::vec3(0, 1, 1))),
              0.0f, 1e-6f);
  EXPECT_FALSE(notation::directionVector("ud"));
  EXPECT_FALSE(notation::directionVector("x"));
}

TEST(HandShapeCatalog, FindsByCodeAndByNearestAngles) {
  const auto catalog = fixtureCatalog();
  ASSERT_EQ(catalog.entries().size(), 5u);
  EXPECT_EQ(catalog.byCode("stokoe", "A")->name, "A");
  EXPECT_EQ(catalog.byCode("signwriting", "S14c31")->name, "B");  // the base decides
  EXPECT_EQ(catalog.byCode("hamnosys", "\xEE\x80\x85\xEE\x80\x8C")->name, "5");
  EXPECT_EQ(catalog.byCode("stokoe", "Q"), nullptr);
  auto fist = catalog.byCode("stokoe", "A")->angles;
  fist[5] += 5.0f;  // a little off
  EXPECT_EQ(catalog.nearest(fist, "hamnosys")->name, "A");
}

TEST(Seeding, RefusesAHandShapeTheLexiconDoesNotHave) {
  notation::SignDescription description;
  description.system = "stokoe";
  description.dominant.handShapeCode = "W";
  const auto sign = notation::seedSign(description, fixtureCatalog());
  ASSERT_FALSE(sign.ok());
  EXPECT_EQ(sign.error().message,
            "hand shape 'W': no hand configuration of the lexicon has this stokoe code");
}

TEST(Seeding, MakesHoldMovementHoldWithTheNotationAlongside) {
  notation::SignDescription description;
  description.system = "hamnosys";
  description.text = "example";
  description.dominant.handShapeCode = "\xEE\x80\x81";
  description.dominant.location = BodyLocation::Chest;
  description.movements.push_back({notation::MovementKind::Straight, glm::vec3(0, 0, 1), 0.15f, 1});
  auto sign = notation::seedSign(description, fixtureCatalog(), "TEST");
  ASSERT_TRUE(sign.ok()) << sign.error().message;
  EXPECT_EQ((*sign)["format"], "signwright.sign/1");
  EXPECT_EQ((*sign)["gloss"], "TEST");
  EXPECT_EQ((*sign)["notations"]["hamnosys"], "example");
  ASSERT_EQ((*sign)["parts"].size(), 3u);
  EXPECT_EQ((*sign)["parts"][0]["kind"], "hold");
  EXPECT_EQ((*sign)["parts"][1]["kind"], "movement");
  auto keys = notation::signKeys(*sign, nullptr);
  ASSERT_TRUE(keys.ok()) << keys.error().message;
  Posture first = keys->front().posture, last = keys->back().posture;
  fillComputedFields(first);
  fillComputedFields(last);
  const glm::vec3 path = last.computed.palmCenter[0] - first.computed.palmCenter[0];
  EXPECT_GT(path.z, 0.1f);  // the hand moved out, away from the body
  const auto described = notation::describeMotion(*keys, fixtureCatalog(), "hamnosys");
  ASSERT_EQ(described.movements.size(), 1u);
  EXPECT_GT(described.movements[0].direction.z, 0.9f);
}
