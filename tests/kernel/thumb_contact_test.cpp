// The hand constraint solver's thumb contacts (docs/constraints.md, "Contacts") on many disturbed
// hands: the step never leaves the thumb farther from the contact, keeps the thumb rules, is
// idempotent, and reaches the contact wherever the thumb can (the lexicon's default shapes are
// checked in tests/lexicon/default_hand_shapes_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/hand_constraint_solver.hpp"
#include "thumb_gap.hpp"

namespace signwright::test {
namespace {

// The largest distance from the thumb tip to a contacted finger tip, metres.
float gap(const Posture& posture, Side side, unsigned fingers) {
  float largest = 0.0f;
  for (std::size_t f = 0; f < 4; ++f) {
    if ((fingers >> f) & 1u)
      largest = std::max(largest, thumbTipGap(posture, side, static_cast<Digit>(f + 1)));
  }
  return largest;
}

// O-like hands (the thumb tip on the index tip) whose thumb and fingers moved by up to `spread`
// degrees, as BM_SolveHandWithThumbContact makes them.
std::vector<Posture> disturbedHands(unsigned seed, std::size_t count, float spread, Side side) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> offset(-spread, spread);
  std::vector<Posture> hands(count, Posture::neutral());
  const float o[kThumbDofCount] = {2.17f, 20.34f, 7.07f, 20.72f, 4.35f, 63.14f};
  for (Posture& posture : hands) {
    for (std::size_t j = 0; j < kThumbDofCount; ++j)
      posture.thumb(side, static_cast<ThumbDof>(j)) = o[j] + offset(rng);
    for (Digit finger : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
      posture.finger(side, finger, FingerDof::McpFE) = 50.0f + offset(rng);
      posture.finger(side, finger, FingerDof::PipFE) = 61.85f + offset(rng);
    }
  }
  return hands;
}

struct Case {
  const char* name;
  unsigned seed;
  float spread;
  Side side;
  unsigned fingers;
  std::optional<float> thumbWeakA;
  int reachedBefore;  // hands within 0.5 mm with the finite-difference descent this replaced
};

// Test names and failure messages show the case by its name, not its bytes.
void PrintTo(const Case& c, std::ostream* out) {
  *out << c.name;
}

class ThumbContactStep : public ::testing::TestWithParam<Case> {};

TEST_P(ThumbContactStep, CloserNaturalIdempotent) {
  const Case& c = GetParam();
  HandConstraintOptions options;
  options.thumbWeakA = c.thumbWeakA;
  int reached = 0, moved = 0;
  const auto hands = disturbedHands(c.seed, 200, c.spread, c.side);
  for (std::size_t i = 0; i < hands.size(); ++i) {
    SCOPED_TRACE(i);
    HandConstraintSolver job;
    job.side = c.side;
    job.options = &options;
    Posture plain = hands[i];  // solved without the contact
    job.dofs = plain.dofs;
    ASSERT_TRUE(job.Run());
    Posture solved = hands[i];
    job.dofs = solved.dofs;
    job.thumbContacts = static_cast<signwright::ThumbContacts>(c.fingers);
    ASSERT_TRUE(job.Run());
    const float before = gap(plain, c.side, c.fingers), after = gap(solved, c.side, c.fingers);
    EXPECT_LE(after, before + 1e-6f) << "the contact step never moves the thumb away";
    // Only the thumb moves, and only as far as the thumb rules allow: solving without the
    // contact changes nothing.
    for (std::size_t j = 0; j < kDofCount; ++j) {
      const bool thumb =
          j >= index(handFirstDof(c.side)) && j < index(handFirstDof(c.side)) + kThumbDofCount;
      if (!thumb) {
        EXPECT_EQ(solved.dofs[j], plain.dofs[j]) << "DOF " << j;
      }
    }
    Posture again = solved;
    job.dofs = again.dofs;
    job.thumbContacts = 0;
    job.Run();
    EXPECT_EQ(again.dofs, solved.dofs) << "the thumb rules hold after the contact step";
    again = solved;
    job.thumbContacts = static_cast<signwright::ThumbContacts>(c.fingers);
    job.Run();
    EXPECT_EQ(again.dofs, solved.dofs) << "solving twice changes nothing";
    reached += after <= 0.0005f;
    moved += solved.dofs != plain.dofs;
  }
  std::printf("%-22s contact within 0.5 mm in %d of %zu hands, thumb moved in %d\n", c.name,
              reached, hands.size(), moved);
  // The rest are out of the natural thumb's reach (their closest thumbs are on joint limits).
  EXPECT_GE(reached, c.reachedBefore);
}

INSTANTIATE_TEST_SUITE_P(
    DisturbedHands, ThumbContactStep,
    ::testing::Values(Case{"index, 10 degrees", 7, 10.0f, Side::Right, 1u, std::nullopt, 121},
                      Case{"index, 20, left hand", 11, 20.0f, Side::Left, 1u, std::nullopt, 119},
                      Case{"middle, 20", 12, 20.0f, Side::Right, 2u, std::nullopt, 51},
                      Case{"index, weak a = 2", 16, 15.0f, Side::Right, 1u, 2.0f, 54}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::to_string(param.index); });

}  // namespace
}  // namespace signwright::test
