// SignWriting movement, contact and face symbols as the SignWriting reader puts them into the
// bridge's description: what each kind of symbol becomes, and what the note says is not seeded.
#include <gtest/gtest.h>

#include <string>

#include "signwright/notation/signwriting/motion.hpp"

using namespace signwright;
using notation::MovementKind;

namespace {

// A B hand (Hand-Flat, the lexicon has no hand configurations here: the table's shape) at the chin
// of a head, then `symbol` beside it.
notation::SignDescription describeWith(const std::string& symbol) {
  const std::string fsw = "M540x560S2ff00482x483S15a00488x509" + symbol + "500x535";
  auto description = signwriting::describe(fsw, notation::HandShapeCatalog());
  EXPECT_TRUE(description.ok()) << fsw << ": " << description.error().message;
  return description.ok() ? *description : notation::SignDescription{};
}

bool noted(const notation::SignDescription& description, const std::string& text) {
  for (const std::string& note : description.notes) {
    if (note.find(text) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST(SignWritingMovement, ContactSymbolsTouchTheLocationAndSayWhatKind) {
  const auto touch = describeWith("S20500");
  EXPECT_TRUE(touch.dominant.contact);
  EXPECT_TRUE(touch.notes.empty() || !noted(touch, "contact"));
  for (const char* key : {"S20800", "S20b00", "S20e00", "S21100"}) {
    const auto other = describeWith(key);
    EXPECT_TRUE(other.dominant.contact) << key;
    EXPECT_TRUE(noted(other, std::string("contact ") + key)) << key;
  }
  EXPECT_TRUE(noted(describeWith("S20e00"), "(brush) is seeded as one touch"));
  EXPECT_TRUE(noted(describeWith("S20600"), "(touch, repeated)"));
  EXPECT_TRUE(noted(describeWith("S21200"), "(rub, repeated)"));
}

TEST(SignWritingMovement, StraightArrowsHaveTheLengthOfTheirSize) {
  const float lengths[] = {0.15f, 0.20f, 0.25f, 0.30f};
  for (int size = 0; size < 4; ++size) {
    const std::string wall = "S22" + std::string(1, "abcd"[size]) + "00";
    const auto description = describeWith(wall);
    ASSERT_EQ(description.movements.size(), 1u) << wall;
    EXPECT_EQ(description.movements[0].kind, MovementKind::Straight);
    EXPECT_FLOAT_EQ(description.movements[0].size, lengths[size]) << wall;
    EXPECT_GT(description.movements[0].direction.y, 0.99f) << wall;  // rotation 0: up
  }
  // Triple arrows, wall and floor plane: straight, the floor one away from the signer.
  const auto triple = describeWith("S23400");
  ASSERT_EQ(triple.movements.size(), 1u);
  EXPECT_EQ(triple.movements[0].kind, MovementKind::Straight);
  const auto floor = describeWith("S26f00");
  ASSERT_EQ(floor.movements.size(), 1u);
  EXPECT_GT(floor.movements[0].direction.z, 0.99f);
}

TEST(SignWritingMovement, WristMovementsTurnTheWristInPlace) {
  for (const char* key : {"S22e00", "S26900", "S2a200", "S2df00"}) {
    const auto description = describeWith(key);
    ASSERT_EQ(description.movements.size(), 1u) << key;
    EXPECT_EQ(description.movements[0].kind, MovementKind::Wrist) << key;
    EXPECT_EQ(description.movements[0].repetitions, 1) << key;
  }
  const auto shaking = describeWith("S2a500");
  ASSERT_EQ(shaking.movements.size(), 1u);
  EXPECT_EQ(shaking.movements[0].kind, MovementKind::Wrist);
  EXPECT_EQ(shaking.movements[0].repetitions, 2);
  // Wrist circles: small circles in their plane.
  const auto wall = describeWith("S2ed00");
  ASSERT_EQ(wall.movements.size(), 1u);
  EXPECT_EQ(wall.movements[0].kind, MovementKind::Circular);
  EXPECT_GT(wall.movements[0].direction.z, 0.99f);
  EXPECT_FLOAT_EQ(wall.movements[0].size, 0.05f);
  const auto floor = describeWith("S2ef00");
  ASSERT_EQ(floor.movements.size(), 1u);
  EXPECT_GT(floor.movements[0].direction.y, 0.99f);
}

TEST(SignWritingMovement, WhatIsNotSeededIsNamedInTheNote) {
  // A quarter curve and a finger flick: no movement, the note names them.
  const auto curve = describeWith("S28800");
  EXPECT_TRUE(curve.movements.empty());
  EXPECT_TRUE(noted(curve, "movement symbols not seeded: S28800"));
  const auto flick = describeWith("S21b00");
  EXPECT_TRUE(noted(flick, "movement symbols not seeded: S21b00"));
  // A face symbol the bridge's non-manual table does not list (mouth closed neutral) goes into the
  // note; raised eyebrows fill the non-manual part instead.
  const auto face = describeWith("S33b00");
  EXPECT_TRUE(noted(face, "head and face symbols not seeded: S33b00"));
  const auto brows = describeWith("S30a00");
  EXPECT_FALSE(noted(brows, "head and face"));
  ASSERT_EQ(brows.nonManual.size(), 1u);
  EXPECT_EQ(brows.nonManual[0].feature, "browsRaised");
  EXPECT_FALSE(noted(describeWith("S20500"), "head and face"));
}

// A sign written with the left hand only is seeded as its mirror image on the right hand: the left
// hand's side-on palm faces the midline (-x for it), the mirrored right hand's the midline too
// (+x), and a left hand drawn left of the head at the ear is the right hand at the right ear.
TEST(SignWritingMovement, ALeftHandOnlyIsSeededAsItsMirrorImage) {
  auto description =
      signwriting::describe("M540x560S2ff00482x483S1e618450x483", notation::HandShapeCatalog());
  ASSERT_TRUE(description.ok()) << description.error().message;
  EXPECT_FALSE(description->nonDominant);
  ASSERT_TRUE(description->dominant.palmNormal);
  EXPECT_GT(description->dominant.palmNormal->x, 0.99f);
  EXPECT_GT(description->dominant.fingerDirection->y, 0.99f);
  EXPECT_EQ(description->dominant.location, notation::BodyLocation::Ear);
  EXPECT_TRUE(noted(*description, "written with the left hand only"));
  // Written with both hands, the left one keeps its own side.
  auto both = signwriting::describe("M560x560S2ff00482x483S1e610512x483S1e618450x483",
                                    notation::HandShapeCatalog());
  ASSERT_TRUE(both.ok()) << both.error().message;
  ASSERT_TRUE(both->nonDominant);
  EXPECT_LT(both->nonDominant->palmNormal->x, -0.99f);
  EXPECT_EQ(both->nonDominant->location, notation::BodyLocation::Ear);
  EXPECT_EQ(both->dominant.location, notation::BodyLocation::Ear);
}
