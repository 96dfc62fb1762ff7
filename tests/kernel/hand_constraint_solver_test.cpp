// The hand constraint solver: one test per constraint, the behaviour the issue asks for (middle-MCP
// sweep, index-DIP edit, switched-off groups, partial observation) and property tests over random
// hands (every enabled constraint holds, idempotence, continuity, nearest point, determinism).
#include "signwright/kernel/hand_constraint_solver.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "signwright/kernel/posture_json.hpp"

namespace signwright {
namespace {

constexpr float kTolerance = 1e-3f;  // degrees; the solver is exact to float rounding

Dof finger(Digit digit, FingerDof joint, Side side = Side::Right) {
  return fingerDof(side, digit, joint);
}
Dof thumb(ThumbDof joint, Side side = Side::Right) {
  return thumbDof(side, joint);
}
std::uint32_t only(std::initializer_list<ConstraintGroup> groups) {
  std::uint32_t mask = 0;
  for (ConstraintGroup group : groups) mask |= constraintBit(group);
  return mask;
}

struct Solved {
  Posture posture;
  HandConstraintContext context;
};

// Runs the job on the right hand of `posture`.
Solved solve(Posture posture, std::uint32_t groups = kDefaultConstraintGroups,
             std::optional<Dof> active = {}, const HandConstraintOptions& options = {}) {
  Solved result{posture, {}};
  HandConstraintSolver job;
  job.dofs = result.posture.dofs;
  job.side = Side::Right;
  job.enabledGroups = groups;
  job.active = active;
  job.options = &options;
  job.context = &result.context;
  EXPECT_TRUE(job.Run());
  return result;
}

const ConstraintAdjustment* adjustmentOf(const HandConstraintContext& context, Dof dof) {
  for (const ConstraintAdjustment& adjustment : context.adjustments()) {
    if (adjustment.dof == dof) return &adjustment;
  }
  return nullptr;
}

// ---- An independent check of every constraint, from the published numbers ---------------------

struct Checker {
  std::uint32_t groups = kDefaultConstraintGroups;
  std::optional<Dof> active;
  HandConstraintOptions options;

  bool on(ConstraintGroup group) const { return (groups & constraintBit(group)) != 0; }

  // Every violated constraint, as text (empty: natural).
  std::vector<std::string> violations(const Posture& p, Side side = Side::Right) const {
    std::vector<std::string> out;
    auto expect = [&out](bool ok, const std::string& what) {
      if (!ok) out.push_back(what);
    };
    const HandConstraintTables& tables = handConstraintTables();
    const Digit fingers[] = {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky};
    auto v = [&](Dof dof) { return p[dof]; };
    if (on(ConstraintGroup::StaticLimits)) {
      for (std::size_t j = 0; j < kHandDofCount; ++j) {
        const auto dof = static_cast<Dof>(index(handFirstDof(side)) + j);
        expect(v(dof) >= dofInfo(dof).min - kTolerance && v(dof) <= dofInfo(dof).max + kTolerance,
               dofDisplayPath(dof) + " outside its static range");
      }
    }
    for (Digit d : fingers) {
      const float m = v(fingerDof(side, d, FingerDof::McpFE)),
                  pip = v(fingerDof(side, d, FingerDof::PipFE)),
                  dip = v(fingerDof(side, d, FingerDof::DipFE));
      if (on(ConstraintGroup::IntraFinger)) {
        expect(std::abs(dip - 2.0f / 3.0f * pip) <= kTolerance,
               std::string(digitName(d)) + " DIP != 2/3 PIP");
      }
      if (on(ConstraintGroup::McpPipCoupling)) {
        expect(std::abs(m - options.mcpPipK * pip) <= kTolerance,
               std::string(digitName(d)) + " MCP != k PIP");
      }
    }
    const float I = v(fingerDof(side, Digit::Index, FingerDof::McpFE));
    const float M = v(fingerDof(side, Digit::Middle, FingerDof::McpFE));
    const float R = v(fingerDof(side, Digit::Ring, FingerDof::McpFE));
    const float P = v(fingerDof(side, Digit::Pinky, FingerDof::McpFE));
    if (on(ConstraintGroup::InterFinger)) {
      // Section 2.2.4 item 4 with every dmin read as a max.
      expect(I <= M + 25 + kTolerance && I >= M - 54 - kTolerance,
             "index MCP outside its dynamic limits");
      expect(M <= I + 54 + kTolerance && M <= R + 20 + kTolerance,
             "middle MCP above its dynamic maximum");
      expect(M >= I - 25 - kTolerance && M >= R - 45 - kTolerance,
             "middle MCP below its dynamic minimum");
      expect(R <= M + 45 + kTolerance && R <= P + 48 + kTolerance,
             "ring MCP above its dynamic maximum");
      expect(R >= M - 20 - kTolerance && R >= P - 44 - kTolerance,
             "ring MCP below its dynamic minimum");
      expect(P <= R + 44 + kTolerance && P >= R - 48 - kTolerance,
             "pinky MCP outside its dynamic limits");
    }
    if (on(ConstraintGroup::InfluenceFactors) && active) {
      for (std::size_t a = 0; a < 4; ++a) {
        const bool bendsMcp = *active == fingerDof(side, fingers[a], FingerDof::McpFE) ||
                              (on(ConstraintGroup::McpPipCoupling) &&
                               *active == fingerDof(side, fingers[a], FingerDof::PipFE));
        if (!bendsMcp) continue;
        const float activeMcp = v(fingerDof(side, fingers[a], FingerDof::McpFE));
        for (std::size_t q = 0; q < 4; ++q) {
          if (q == a) continue;
          const float passive = v(fingerDof(side, fingers[q], FingerDof::McpFE));
          expect(
              std::abs(passive - activeMcp) <= tables.influenceFactor(a, q, activeMcp) + kTolerance,
              std::string(digitName(fingers[q])) + " outside the influence of the active " +
                  std::string(digitName(fingers[a])));
        }
      }
    }
    if (on(ConstraintGroup::Abduction)) {
      expect(std::abs(v(fingerDof(side, Digit::Middle, FingerDof::McpAA))) <= 3 + kTolerance,
             "middle abducted");
      expect(v(fingerDof(side, Digit::Pinky, FingerDof::McpAA)) -
                     v(fingerDof(side, Digit::Ring, FingerDof::McpAA)) <=
                 20 + kTolerance,
             "ring does not follow the pinky");
      for (Digit d : fingers) {
        const Dof aa = fingerDof(side, d, FingerDof::McpAA);
        const Dof fe = fingerDof(side, d, FingerDof::McpFE);
        const float scale = std::clamp(1.0f - v(fe) / dofInfo(fe).max, 0.0f, 1.0f);
        const float lo = on(ConstraintGroup::StaticLimits) ? dofInfo(aa).min : -360.0f;
        const float hi = on(ConstraintGroup::StaticLimits) ? dofInfo(aa).max : 360.0f;
        expect(v(aa) >= scale * lo - kTolerance && v(aa) <= scale * hi + kTolerance,
               std::string(digitName(d)) + " abduction does not converge with flexion");
      }
    }
    if (on(ConstraintGroup::Thumb)) {
      const float cmcFE = v(thumbDof(side, ThumbDof::CmcFE)),
                  mcpFE = v(thumbDof(side, ThumbDof::McpFE));
      const float cmcAA = v(thumbDof(side, ThumbDof::CmcAA)),
                  mcpAA = v(thumbDof(side, ThumbDof::McpAA));
      expect(cmcFE >= 2.0f * (mcpFE - 30.0f) - kTolerance, "thumb cmcFE < 2 (mcpFE - 30)");
      const float mcpLo = on(ConstraintGroup::StaticLimits) ? -4.35f : -360.0f;
      const float mcpHi = on(ConstraintGroup::StaticLimits) ? 4.35f : 360.0f;
      expect(std::abs(mcpAA - std::clamp(cmcAA * 5.0f / 7.0f, mcpLo, mcpHi)) <= kTolerance,
             "thumb mcpAA does not follow cmcAA = 7/5 mcpAA");
      if (options.thumbWeakA) {
        const float ipLo = on(ConstraintGroup::StaticLimits) ? -15.0f : -360.0f;
        const float ipHi = on(ConstraintGroup::StaticLimits) ? 85.0f : 360.0f;
        expect(std::abs(v(thumbDof(side, ThumbDof::IpFE)) -
                        std::clamp(*options.thumbWeakA * mcpAA, ipLo, ipHi)) <= kTolerance,
               "thumb ipFE != a mcpAA");
      }
    }
    return out;
  }
};

std::vector<std::string> violationsOf(const Posture& posture,
                                      std::uint32_t groups = kDefaultConstraintGroups,
                                      std::optional<Dof> active = {},
                                      const HandConstraintOptions& options = {}) {
  return Checker{groups, active, options}.violations(posture);
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// A random right hand within the static limits (arms and the left hand neutral).
Posture randomHand(std::mt19937& rng) {
  Posture posture = Posture::neutral();
  for (std::size_t j = 0; j < kHandDofCount; ++j) {
    const auto dof = static_cast<Dof>(index(handFirstDof(Side::Right)) + j);
    std::uniform_real_distribution<float> value(dofInfo(dof).min, dofInfo(dof).max);
    posture[dof] = value(rng);
  }
  return posture;
}

std::optional<Dof> randomActive(std::mt19937& rng) {
  std::uniform_int_distribution<int> pick(-4, static_cast<int>(kHandDofCount) - 1);
  const int j = pick(rng);
  if (j < 0) return std::nullopt;
  return static_cast<Dof>(index(handFirstDof(Side::Right)) + static_cast<std::size_t>(j));
}

std::uint32_t randomGroups(std::mt19937& rng) {
  std::uniform_int_distribution<std::uint32_t> mask(0, kAllConstraintGroups);
  return mask(rng);
}

HandConfiguration hand(const Posture& posture) {
  return handConfiguration(posture, Side::Right);
}

// ---- Tables ----

TEST(HandConstraintTables, BundledTablesParseAndEveryEntryNamesAKnownSource) {
  const auto parsed = parseHandConstraintTables(bundledHandConstraintsJson());
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  const HandConstraintTables& t = *parsed;
  for (std::string_view key :
       {std::string_view(t.intraSource), std::string_view(t.mcpPipSource),
        std::string_view(t.middleSource), std::string_view(t.ringPinkySource),
        std::string_view(t.convergenceSource), std::string_view(t.cmcFlexionSource),
        std::string_view(t.cmcAbductionSource), std::string_view(t.ipWeakSource)}) {
    EXPECT_FALSE(t.sourceTextOf(key).empty()) << key;
  }
  for (std::size_t f = 0; f < kFingerCount; ++f) {
    for (std::size_t l = 0; l < 2; ++l) {
      EXPECT_FALSE(t.sourceTextOf(t.lineSource[f][l]).empty()) << f << l;
    }
    for (std::size_t s = 0; s < kInfluenceSubrangeCount; ++s) {
      EXPECT_FALSE(t.sourceTextOf(t.influenceSource[f][s]).empty());
    }
  }
  EXPECT_TRUE(t.influenceValuesAreEstimates) << "the influence factors are Signwright's estimates";
  EXPECT_FALSE(t.sourceTextOf("chao1989").empty()) << "static limits cite the DOF schema's sources";
}

TEST(HandConstraintTables, PublishedConstantsAreTheOnesOfTheSource) {
  const HandConstraintTables& t = handConstraintTables();
  EXPECT_FLOAT_EQ(t.dipPerPip, 2.0f / 3.0f);
  EXPECT_FLOAT_EQ(t.mcpPipKMax, 0.5f);
  EXPECT_FLOAT_EQ(t.mcpPipKDefault, 0.5f);
  EXPECT_FLOAT_EQ(t.cmcFlexionRatio, 2.0f);
  EXPECT_FLOAT_EQ(t.cmcFlexionMcpOffset, 30.0f);
  EXPECT_FLOAT_EQ(t.cmcAbductionRatio, 1.4f);
  // The eight dmax/dmin lines reduce to one window per neighbouring pair, each stated twice.
  EXPECT_EQ(t.pairLower[0], -25.0f);  // middle - index >= -25: dmax(index) and dmin(middle)
  EXPECT_EQ(t.pairUpper[0], 54.0f);   // middle - index <= 54: dmin(index) and dmax(middle)
  EXPECT_EQ(t.pairLower[1],
            -20.0f);  // ring - middle: dmax(middle) = ring + 20, dmin(ring) = middle - 20
  EXPECT_EQ(t.pairUpper[1], 45.0f);
  EXPECT_EQ(t.pairLower[2],
            -48.0f);  // pinky - ring: dmax(ring) = pinky + 48, dmin(pinky) = ring - 48
  EXPECT_EQ(t.pairUpper[2], 44.0f);
  EXPECT_EQ(t.influence[0][2][1], 20.0f) << "the example of section 4.4.2: index (high) on middle";
  EXPECT_EQ(t.influence[0][2][2], 35.0f) << "the example of section 4.4.2: index (high) on ring";
}

std::string bundledWith(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json document = nlohmann::json::parse(bundledHandConstraintsJson());
  edit(document);
  return document.dump();
}

TEST(HandConstraintTables, ReadsEveryDminLineAsAMaximum) {
  // Without the index's dmax line, the bound middle >= index - 25 comes only from the middle's
  // dmin line, which the source prints with min. Read as a max it still bounds the pair; read as a
  // min (never above smin) it would bound nothing.
  const auto parsed = parseHandConstraintTables(bundledWith([](nlohmann::json& d) {
    auto& lines = d["interFinger"]["lines"];
    lines.erase(lines.begin());  // dmax(index)
  }));
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_EQ(parsed->pairLower[0], -25.0f);
  EXPECT_NE(parsed->lineRule[1][1].find("dmin(middle) = max(index - 25, ring - 45, smin)"),
            std::string::npos)
      << parsed->lineRule[1][1];
}

struct BadTable {
  const char* name;
  std::function<void(nlohmann::json&)> edit;
  const char* message;
};

class HandConstraintTablesRejects : public ::testing::TestWithParam<BadTable> {};

TEST_P(HandConstraintTablesRejects, NamingThePath) {
  const auto parsed = parseHandConstraintTables(bundledWith(GetParam().edit));
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().message.find(GetParam().message), std::string::npos)
      << parsed.error().message;
}

INSTANTIATE_TEST_SUITE_P(
    Tables, HandConstraintTablesRejects,
    ::testing::Values(
        BadTable{
            "NotANeighbour",
            [](nlohmann::json& d) { d["interFinger"]["lines"][0]["terms"][0]["finger"] = "ring"; },
            "interFinger.lines[0].terms[0].finger: the ring is not a neighbour of the index"},
        BadTable{"UnknownField",
                 [](nlohmann::json& d) { d["abduction"]["middle"]["tolerence"] = 3; },
                 "abduction.middle.tolerence: unknown field"},
        BadTable{"UnknownSource",
                 [](nlohmann::json& d) { d["intraFinger"]["source"] = "folklore"; },
                 "intraFinger.source: \"folklore\" is not in \"sources\""},
        BadTable{"BadFraction", [](nlohmann::json& d) { d["intraFinger"]["dipPerPip"] = "2/x"; },
                 "intraFinger.dipPerPip: \"2/x\" is not a number or a fraction"},
        BadTable{"InfluenceWeakensAsTheFingerBends",
                 [](nlohmann::json& d) { d["influenceFactors"]["rows"][2]["middle"] = 50; },
                 "the index's factor on the middle grows from the middle to the high subrange"},
        BadTable{"FartherFingerInfluencedMore",
                 [](nlohmann::json& d) { d["influenceFactors"]["rows"][0]["pinky"] = 40; },
                 "the index influences the farther pinky more than the middle in the low subrange"},
        BadTable{"MissingRow",
                 [](nlohmann::json& d) {
                   auto& rows = d["influenceFactors"]["rows"];
                   rows.erase(rows.begin() + 4);
                 },
                 "no row for the middle in the middle subrange"},
        BadTable{"EqualFlexionExcluded",
                 [](nlohmann::json& d) { d["interFinger"]["lines"][0]["terms"][0]["offset"] = -5; },
                 "the limits between the index and the middle exclude equal flexion"},
        BadTable{"KOutOfOrder", [](nlohmann::json& d) { d["mcpPipCoupling"]["kDefault"] = 0.9; },
                 "mcpPipCoupling: expected kMin <= kDefault <= kMax"},
        BadTable{"WrongFormat",
                 [](nlohmann::json& d) { d["format"] = "signwright.handconstraints/9"; },
                 "format: expected \"signwright.handconstraints/1\""}),
    [](const ::testing::TestParamInfo<BadTable>& test) { return test.param.name; });

TEST(HandConstraintTables, InfluenceFactorBlendsAcrossSubrangeBoundaries) {
  const HandConstraintTables& t = handConstraintTables();
  // Index on middle: 45 (low), 30 (middle), 20 (high); boundaries 30 and 60, blended over 10.
  EXPECT_EQ(t.influenceFactor(0, 1, 0.0f), 45.0f);
  EXPECT_EQ(t.influenceFactor(0, 1, 24.9f), 45.0f);
  EXPECT_FLOAT_EQ(t.influenceFactor(0, 1, 30.0f), 37.5f);
  EXPECT_EQ(t.influenceFactor(0, 1, 45.0f), 30.0f);
  EXPECT_FLOAT_EQ(t.influenceFactor(0, 1, 60.0f), 25.0f);
  EXPECT_EQ(t.influenceFactor(0, 1, 83.0f), 20.0f);
  EXPECT_EQ(t.subrangeOf(10.0f), InfluenceSubrange::Low);
  EXPECT_EQ(t.subrangeOf(45.0f), InfluenceSubrange::Middle);
  EXPECT_EQ(t.subrangeOf(75.0f), InfluenceSubrange::High);
  for (float angle = -30.0f; angle < 90.0f; angle += 0.25f) {
    EXPECT_LE(std::abs(t.influenceFactor(0, 1, angle + 0.25f) - t.influenceFactor(0, 1, angle)),
              0.4f)
        << angle;
  }
}

// ---- Static limits ----

TEST(StaticLimits, ClampEveryHandJointToItsRange) {
  Posture posture = Posture::neutral();
  posture[finger(Digit::Index, FingerDof::McpFE)] = -40;
  posture[finger(Digit::Middle, FingerDof::PipFE)] = 130;
  posture[finger(Digit::Pinky, FingerDof::McpTwist)] = 30;
  posture[thumb(ThumbDof::IpFE)] = 95;
  const auto result = solve(posture, only({ConstraintGroup::StaticLimits}));
  EXPECT_EQ(result.posture[finger(Digit::Index, FingerDof::McpFE)], -22);
  EXPECT_EQ(result.posture[finger(Digit::Middle, FingerDof::PipFE)], 103);
  EXPECT_EQ(result.posture[finger(Digit::Pinky, FingerDof::McpTwist)], 10);
  EXPECT_EQ(result.posture[thumb(ThumbDof::IpFE)], 85);
  const auto* adjustment = adjustmentOf(result.context, finger(Digit::Middle, FingerDof::PipFE));
  ASSERT_NE(adjustment, nullptr);
  EXPECT_EQ(adjustment->group, ConstraintGroup::StaticLimits);
  EXPECT_EQ(adjustment->before, 130);
  EXPECT_EQ(adjustment->after, 103);
  EXPECT_EQ(adjustment->rule, "rHand.middle.pipFE within [-11, 103]");
  EXPECT_EQ(adjustment->source, "chao1989");
  EXPECT_EQ(result.context.adjustments().size(), 4u);
}

TEST(StaticLimits, SolvePostureKeepsArmsWristsAndHeadInRange) {
  Posture posture = Posture::neutral();
  posture[Dof::rForearm_bendA] = 170;
  posture[Dof::lHand_wristFE] = -95;
  posture[Dof::head_turnA] = 75;
  HandConstraintContext context;
  ASSERT_TRUE(solvePosture(posture, {}, {}, &context));
  EXPECT_EQ(posture[Dof::rForearm_bendA], 150);
  EXPECT_EQ(posture[Dof::lHand_wristFE], -70);
  EXPECT_EQ(posture[Dof::head_turnA], 60);
  const auto* adjustment = adjustmentOf(context, Dof::rForearm_bendA);
  ASSERT_NE(adjustment, nullptr);
  EXPECT_EQ(adjustment->group, ConstraintGroup::StaticLimits);
}

TEST(StaticLimits, SwitchedOffTheyAllowAHyperextendedFinger) {
  Posture posture = Posture::neutral();
  posture.constraintsOff = constraintBit(ConstraintGroup::StaticLimits);
  posture[finger(Digit::Index, FingerDof::PipFE)] = -30;  // a hyperextended PIP some sign needs
  posture[finger(Digit::Index, FingerDof::DipFE)] = -20;
  HandConstraintContext context;
  ASSERT_TRUE(solvePosture(posture, {}, finger(Digit::Index, FingerDof::PipFE), &context));
  EXPECT_EQ(posture[finger(Digit::Index, FingerDof::PipFE)], -30);
  EXPECT_FLOAT_EQ(posture[finger(Digit::Index, FingerDof::DipFE)], -20)
      << "the two-thirds rule still holds";
  for (const auto& adjustment : context.adjustments()) {
    EXPECT_NE(adjustment.group, ConstraintGroup::StaticLimits);
  }
}

// ---- Intra-finger: the principle of two-thirds ----

TEST(IntraFinger, ProjectsPipAndDipToTheNearestTwoThirdsPair) {
  Posture posture = Posture::neutral();
  posture[finger(Digit::Ring, FingerDof::PipFE)] = 90;
  posture[finger(Digit::Ring, FingerDof::DipFE)] = 0;
  const auto result =
      solve(posture, only({ConstraintGroup::StaticLimits, ConstraintGroup::IntraFinger}));
  // Nearest point of the line DIP = 2/3 PIP to (90, 0): PIP = 9 * 90 / 13.
  EXPECT_NEAR(result.posture[finger(Digit::Ring, FingerDof::PipFE)], 9.0f * 90.0f / 13.0f, 1e-4f);
  EXPECT_NEAR(result.posture[finger(Digit::Ring, FingerDof::DipFE)], 6.0f * 90.0f / 13.0f, 1e-4f);
  EXPECT_EQ(adjustmentOf(result.context, finger(Digit::Ring, FingerDof::DipFE))->group,
            ConstraintGroup::IntraFinger);
}

TEST(IntraFinger, BendingTheIndexDipMakesItsPipFollowBothWays) {
  // Figure 4.13b of the reference: bending the index DIP bends its PIP.
  Posture posture = Posture::neutral();
  posture[finger(Digit::Index, FingerDof::DipFE)] = 40;
  auto result = solve(posture, kDefaultConstraintGroups, finger(Digit::Index, FingerDof::DipFE));
  EXPECT_EQ(result.posture[finger(Digit::Index, FingerDof::DipFE)], 40);
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Index, FingerDof::PipFE)], 60);
  const auto* pip = adjustmentOf(result.context, finger(Digit::Index, FingerDof::PipFE));
  ASSERT_NE(pip, nullptr);
  EXPECT_EQ(pip->group, ConstraintGroup::IntraFinger);
  EXPECT_EQ(pip->rule, "dipFE = 2/3 pipFE");

  // Straightening the DIP straightens the PIP ("and vice versa").
  result.posture[finger(Digit::Index, FingerDof::DipFE)] = 10;
  result = solve(result.posture, kDefaultConstraintGroups, finger(Digit::Index, FingerDof::DipFE));
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Index, FingerDof::PipFE)], 15);

  // A DIP beyond what the PIP can follow stops where the PIP reaches its limit.
  result.posture[finger(Digit::Index, FingerDof::DipFE)] = 73;
  result = solve(result.posture, kDefaultConstraintGroups, finger(Digit::Index, FingerDof::DipFE));
  EXPECT_EQ(result.posture[finger(Digit::Index, FingerDof::PipFE)], 101);
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Index, FingerDof::DipFE)], 101.0f * 2.0f / 3.0f);
}

TEST(IntraFinger, BendingThePipMakesTheDipFollow) {
  Posture posture = Posture::neutral();
  posture[finger(Digit::Pinky, FingerDof::PipFE)] = 75;
  const auto result =
      solve(posture, kDefaultConstraintGroups, finger(Digit::Pinky, FingerDof::PipFE));
  EXPECT_EQ(result.posture[finger(Digit::Pinky, FingerDof::PipFE)], 75);
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Pinky, FingerDof::DipFE)], 50);
}

// ---- MCP = k PIP ----

TEST(McpPipCoupling, AppliesOnlyWhenEnabled) {
  Posture posture = Posture::neutral();
  posture[finger(Digit::Middle, FingerDof::PipFE)] = 80;
  auto result = solve(posture, kDefaultConstraintGroups, finger(Digit::Middle, FingerDof::PipFE));
  EXPECT_EQ(result.posture[finger(Digit::Middle, FingerDof::McpFE)], 0) << "off by default";

  HandConstraintOptions options;
  options.mcpPipCoupling = true;
  options.mcpPipK = 0.5f;
  const std::uint32_t groups = enabledConstraintGroups(posture, options);
  EXPECT_TRUE(groups & constraintBit(ConstraintGroup::McpPipCoupling));
  result = solve(posture, groups, finger(Digit::Middle, FingerDof::PipFE), options);
  EXPECT_EQ(result.posture[finger(Digit::Middle, FingerDof::PipFE)], 80);
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Middle, FingerDof::McpFE)], 40);
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Middle, FingerDof::DipFE)], 160.0f / 3.0f);
  const auto* mcp = adjustmentOf(result.context, finger(Digit::Middle, FingerDof::McpFE));
  ASSERT_NE(mcp, nullptr);
  EXPECT_EQ(mcp->group, ConstraintGroup::McpPipCoupling);

  // k = 0.25, and editing the MCP moves the PIP and the DIP.
  options.mcpPipK = 0.25f;
  posture = Posture::neutral();
  posture[finger(Digit::Index, FingerDof::McpFE)] = 20;
  result = solve(posture, groups, finger(Digit::Index, FingerDof::McpFE), options);
  EXPECT_EQ(result.posture[finger(Digit::Index, FingerDof::McpFE)], 20);
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Index, FingerDof::PipFE)], 80);
  EXPECT_TRUE(violationsOf(result.posture, groups, finger(Digit::Index, FingerDof::McpFE), options)
                  .empty());
}

// ---- Inter-finger dynamic MCP limits, one case per published term ----

struct InterFingerCase {
  const char* name;
  Digit active;
  std::array<float, 4> mcp;  // index, middle, ring, pinky before the solve
  Digit passive;
  float expected;
  const char* rule;
};

class InterFingerLimit : public ::testing::TestWithParam<InterFingerCase> {};

TEST_P(InterFingerLimit, HoldsThePassiveFingerAtThePublishedLimit) {
  const InterFingerCase& c = GetParam();
  Posture posture = Posture::neutral();
  const Digit digits[] = {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky};
  for (std::size_t f = 0; f < 4; ++f) posture[finger(digits[f], FingerDof::McpFE)] = c.mcp[f];
  const std::uint32_t groups = only({ConstraintGroup::StaticLimits, ConstraintGroup::InterFinger});
  const Dof active = finger(c.active, FingerDof::McpFE);
  const auto result = solve(posture, groups, active);
  EXPECT_EQ(result.posture[active], posture[active]) << "the active finger keeps its flexion";
  EXPECT_NEAR(result.posture[finger(c.passive, FingerDof::McpFE)], c.expected, 1e-4f);
  EXPECT_TRUE(violationsOf(result.posture, groups, active).empty());
  const auto* adjustment = adjustmentOf(result.context, finger(c.passive, FingerDof::McpFE));
  ASSERT_NE(adjustment, nullptr);
  EXPECT_EQ(adjustment->group, ConstraintGroup::InterFinger);
  EXPECT_EQ(adjustment->rule, c.rule);
}

INSTANTIATE_TEST_SUITE_P(
    PublishedLines, InterFingerLimit,
    ::testing::Values(
        InterFingerCase{"IndexMaxIsMiddlePlus25",
                        Digit::Middle,
                        {80, 10, 10, 10},
                        Digit::Index,
                        35,
                        "dmax(index) = min(middle + 25, smax)"},
        InterFingerCase{"IndexMinIsMiddleMinus54",
                        Digit::Middle,
                        {0, 90, 80, 60},
                        Digit::Index,
                        36,
                        "dmin(index) = max(middle - 54, smin)"},
        InterFingerCase{"MiddleMaxIsIndexPlus54",
                        Digit::Index,
                        {0, 80, 60, 40},
                        Digit::Middle,
                        54,
                        "dmax(middle) = min(index + 54, ring + 20, smax)"},
        InterFingerCase{"MiddleMaxIsRingPlus20",
                        Digit::Ring,
                        {40, 60, 10, 10},
                        Digit::Middle,
                        30,
                        "dmax(middle) = min(index + 54, ring + 20, smax)"},
        // The two dmin lines the source prints with min: read as max they pull the finger up.
        InterFingerCase{"MiddleMinIsIndexMinus25",
                        Digit::Index,
                        {80, 20, 20, 20},
                        Digit::Middle,
                        55,
                        "dmin(middle) = max(index - 25, ring - 45, smin)"},
        InterFingerCase{"MiddleMinIsRingMinus45",
                        Digit::Ring,
                        {0, 0, 80, 80},
                        Digit::Middle,
                        35,
                        "dmin(middle) = max(index - 25, ring - 45, smin)"},
        InterFingerCase{"RingMaxIsMiddlePlus45",
                        Digit::Middle,
                        {0, 0, 80, 80},
                        Digit::Ring,
                        45,
                        "dmax(ring) = min(middle + 45, pinky + 48, smax)"},
        InterFingerCase{"RingMaxIsPinkyPlus48",
                        Digit::Pinky,
                        {70, 70, 70, 0},
                        Digit::Ring,
                        48,
                        "dmax(ring) = min(middle + 45, pinky + 48, smax)"},
        InterFingerCase{"RingMinIsMiddleMinus20",
                        Digit::Middle,
                        {90, 90, 0, 0},
                        Digit::Ring,
                        70,
                        "dmin(ring) = max(middle - 20, pinky - 44, smin)"},
        InterFingerCase{"RingMinIsPinkyMinus44",
                        Digit::Pinky,
                        {0, 0, 0, 90},
                        Digit::Ring,
                        46,
                        "dmin(ring) = max(middle - 20, pinky - 44, smin)"},
        InterFingerCase{"PinkyMaxIsRingPlus44",
                        Digit::Ring,
                        {0, 0, 0, 80},
                        Digit::Pinky,
                        44,
                        "dmax(pinky) = min(ring + 44, smax)"},
        InterFingerCase{"PinkyMinIsRingMinus48",
                        Digit::Ring,
                        {60, 80, 88, 0},
                        Digit::Pinky,
                        40,
                        "dmin(pinky) = max(ring - 48, smin)"}),
    [](const ::testing::TestParamInfo<InterFingerCase>& test) { return test.param.name; });

TEST(InterFinger, WithoutAnActiveFingerTheNeighboursShareTheCorrection) {
  Posture posture = Posture::neutral();
  posture[finger(Digit::Index, FingerDof::McpFE)] = 80;  // index - middle = 80 > 25
  const auto result =
      solve(posture, only({ConstraintGroup::StaticLimits, ConstraintGroup::InterFinger}));
  // The nearest hand with middle = index - 25 and ring = middle - 20 (both limits bind): the
  // index, middle and ring share the correction: (i - 80) + (i - 25) + (i - 45) = 0.
  EXPECT_NEAR(result.posture[finger(Digit::Index, FingerDof::McpFE)], 50.0f, 1e-4f);
  EXPECT_NEAR(result.posture[finger(Digit::Middle, FingerDof::McpFE)], 25.0f, 1e-4f);
  EXPECT_NEAR(result.posture[finger(Digit::Ring, FingerDof::McpFE)], 5.0f, 1e-4f);
  EXPECT_EQ(result.posture[finger(Digit::Pinky, FingerDof::McpFE)], 0.0f);
}

// ---- Influence factors ----

TEST(InfluenceFactors, IndexInTheHighSubrangeHoldsMiddleAndRingWithin20And35) {
  Posture posture = Posture::neutral();
  posture[finger(Digit::Index, FingerDof::McpFE)] = 80;
  const std::uint32_t groups =
      only({ConstraintGroup::StaticLimits, ConstraintGroup::InfluenceFactors});
  const auto result = solve(posture, groups, finger(Digit::Index, FingerDof::McpFE));
  EXPECT_EQ(result.posture[finger(Digit::Index, FingerDof::McpFE)], 80);
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Middle, FingerDof::McpFE)], 60);  // 80 - 20
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Ring, FingerDof::McpFE)], 45);    // 80 - 35
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Pinky, FingerDof::McpFE)], 30);   // 80 - 50
  const auto* middle = adjustmentOf(result.context, finger(Digit::Middle, FingerDof::McpFE));
  ASSERT_NE(middle, nullptr);
  EXPECT_EQ(middle->group, ConstraintGroup::InfluenceFactors);
  EXPECT_EQ(middle->rule, "|middle.mcpFE - index.mcpFE| <= 20 (index active, high subrange)");
  EXPECT_EQ(middle->source, "estimate");
}

TEST(InfluenceFactors, ExtendingTheActiveFingerPullsThePassiveOnesBack) {
  Posture posture = Posture::neutral();
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    posture[finger(d, FingerDof::McpFE)] = 80;
  }
  posture[finger(Digit::Middle, FingerDof::McpFE)] = 0;  // the user straightens the middle finger
  const std::uint32_t groups =
      only({ConstraintGroup::StaticLimits, ConstraintGroup::InfluenceFactors});
  const auto result = solve(posture, groups, finger(Digit::Middle, FingerDof::McpFE));
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Index, FingerDof::McpFE)],
                  45);  // low subrange factors
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Ring, FingerDof::McpFE)], 35);
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Pinky, FingerDof::McpFE)], 55);
}

TEST(InfluenceFactors, OnlyAnActiveFingerExertsInfluence) {
  Posture posture = Posture::neutral();
  posture[finger(Digit::Index, FingerDof::McpFE)] = 80;
  posture[finger(Digit::Middle, FingerDof::McpFE)] = 56;
  posture[finger(Digit::Ring, FingerDof::McpFE)] = 40;
  posture[finger(Digit::Pinky, FingerDof::McpFE)] = 20;
  posture[thumb(ThumbDof::McpFE)] = 24;  // a natural thumb
  posture[thumb(ThumbDof::CmcFE)] = -12;
  const auto projected = solve(posture);
  EXPECT_EQ(hand(projected.posture), hand(posture))
      << "a feasible hand without an active finger stays";
  const auto moved =
      solve(posture, kDefaultConstraintGroups, finger(Digit::Index, FingerDof::McpFE));
  EXPECT_FLOAT_EQ(moved.posture[finger(Digit::Middle, FingerDof::McpFE)], 60);
}

TEST(MiddleFingerSweep, IndexRingAndLessThePinkyFollow) {
  // Figure 4.13a of the reference: bending the middle MCP from 0 to 90 degrees with the other
  // fingers straight makes index and ring follow, and the pinky to a lesser degree.
  const Dof middle = finger(Digit::Middle, FingerDof::McpFE);
  HandConfiguration previous =
      hand(solve(Posture::neutral(), kDefaultConstraintGroups, middle).posture);
  float previousIndex = 0, previousRing = 0, previousPinky = 0;
  for (int angle = 0; angle <= 90; ++angle) {
    Posture posture = Posture::neutral();
    posture[middle] = static_cast<float>(angle);
    const auto result = solve(posture, kDefaultConstraintGroups, middle);
    const Posture& p = result.posture;
    ASSERT_EQ(p[middle], static_cast<float>(angle));
    EXPECT_TRUE(violationsOf(p, kDefaultConstraintGroups, middle).empty())
        << angle << "\n"
        << joined(violationsOf(p, kDefaultConstraintGroups, middle));
    const float index = p[finger(Digit::Index, FingerDof::McpFE)];
    const float ring = p[finger(Digit::Ring, FingerDof::McpFE)];
    const float pinky = p[finger(Digit::Pinky, FingerDof::McpFE)];
    EXPECT_GE(index, previousIndex) << angle;
    EXPECT_GE(ring, previousRing) << angle;
    EXPECT_GE(pinky, previousPinky) << angle;
    EXPECT_LE(pinky, ring) << angle;
    EXPECT_LE(pinky, index) << angle;
    // Continuity: one degree more never moves a passive finger by more than a few degrees.
    const HandConfiguration now = hand(p);
    for (std::size_t j = 0; j < kHandDofCount; ++j) {
      EXPECT_LE(std::abs(now[j] - previous[j]), 3.0f) << angle << " " << j;
    }
    previous = now;
    previousIndex = index;
    previousRing = ring;
    previousPinky = pinky;
    if (angle <= 10) {
      EXPECT_EQ(index + ring + pinky, 0.0f) << "a slight bend moves nothing else";
    }
  }
  EXPECT_GT(previousIndex, 45.0f);
  EXPECT_GT(previousRing, 60.0f);
  EXPECT_GT(previousPinky, 20.0f);
  EXPECT_LT(previousPinky, previousRing - 10.0f);
  EXPECT_LT(previousPinky, previousIndex);
}

// ---- Abduction ----

TEST(Abduction, MiddleFingerStaysNearlyStraight) {
  Posture posture = Posture::neutral();
  posture[finger(Digit::Middle, FingerDof::McpAA)] = 10;
  const auto result = solve(posture);
  EXPECT_EQ(result.posture[finger(Digit::Middle, FingerDof::McpAA)], 3);
  const auto* adjustment = adjustmentOf(result.context, finger(Digit::Middle, FingerDof::McpAA));
  ASSERT_NE(adjustment, nullptr);
  EXPECT_EQ(adjustment->group, ConstraintGroup::Abduction);
  EXPECT_EQ(adjustment->rule, "|middle.mcpAA| <= tolerance");
}

TEST(Abduction, RingFollowsAFarAbductedPinky) {
  Posture posture = Posture::neutral();
  posture[finger(Digit::Pinky, FingerDof::McpAA)] = 30;
  const auto result =
      solve(posture, kDefaultConstraintGroups, finger(Digit::Pinky, FingerDof::McpAA));
  EXPECT_EQ(result.posture[finger(Digit::Pinky, FingerDof::McpAA)], 30);
  EXPECT_FLOAT_EQ(result.posture[finger(Digit::Ring, FingerDof::McpAA)], 10);
  EXPECT_EQ(adjustmentOf(result.context, finger(Digit::Ring, FingerDof::McpAA))->rule,
            "pinky.mcpAA - ring.mcpAA <= maxGap");
  // A pinky abducted only a little leaves the ring where it is.
  posture[finger(Digit::Pinky, FingerDof::McpAA)] = 15;
  EXPECT_EQ(solve(posture, kDefaultConstraintGroups, finger(Digit::Pinky, FingerDof::McpAA))
                .posture[finger(Digit::Ring, FingerDof::McpAA)],
            0);
}

TEST(Abduction, FingersConvergeAsTheFistCloses) {
  const Dof aa = finger(Digit::Index, FingerDof::McpAA),
            fe = finger(Digit::Index, FingerDof::McpFE);
  Posture posture = Posture::neutral();
  posture[aa] = 20;
  EXPECT_EQ(solve(posture).posture[aa], 20) << "straight: the static range";
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    posture[finger(d, FingerDof::McpFE)] = 41.5f;
  }
  auto result = solve(posture);
  EXPECT_NEAR(result.posture[aa], 12.5f, 1e-4f) << "half flexed: half the static maximum of 25";
  EXPECT_EQ(adjustmentOf(result.context, aa)->rule,
            "mcpAA limits = static limits * clamp(1 - mcpFE / smax(mcpFE), minimumScale, 1)");
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    posture[finger(d, FingerDof::McpFE)] = 83;
  }
  result = solve(posture);
  EXPECT_EQ(result.posture[fe], 83);
  EXPECT_EQ(result.posture[aa], 0) << "a closed fist: the fingers converge";
}

// ---- Thumb ----

TEST(Thumb, CmcFlexionIsAtLeastTwiceTheMcpFlexionLessThirty) {
  Posture posture = Posture::neutral();
  posture[thumb(ThumbDof::McpFE)] = 40;
  auto result = solve(posture, kDefaultConstraintGroups, thumb(ThumbDof::McpFE));
  EXPECT_EQ(result.posture[thumb(ThumbDof::McpFE)], 40);
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::CmcFE)], 20);
  EXPECT_EQ(adjustmentOf(result.context, thumb(ThumbDof::CmcFE))->rule, "cmcFE >= 2 (mcpFE - 30)");
  // Editing the CMC moves the MCP.
  result.posture[thumb(ThumbDof::CmcFE)] = -10;
  result = solve(result.posture, kDefaultConstraintGroups, thumb(ThumbDof::CmcFE));
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::McpFE)], 25);
  // A bound, not the source's equality (docs/constraints.md): the neutral thumb, straight and
  // alongside the index, is natural and stays; a less flexed MCP is free.
  result = solve(Posture::neutral());
  EXPECT_EQ(result.posture[thumb(ThumbDof::McpFE)], 0);
  EXPECT_EQ(result.posture[thumb(ThumbDof::CmcFE)], 0);
  posture = Posture::neutral();
  posture[thumb(ThumbDof::McpFE)] = 10;
  posture[thumb(ThumbDof::CmcFE)] = 15;
  EXPECT_EQ(hand(solve(posture).posture), hand(posture));
  // A thumb MCP flexed past the line without its CMC goes to the nearest point of the line:
  // minimise (m - 50)^2 + (2m - 60 - 0)^2 -> m = 34, c = 8.
  posture[thumb(ThumbDof::McpFE)] = 50;
  posture[thumb(ThumbDof::CmcFE)] = 0;
  result = solve(posture);
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::McpFE)], 34);
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::CmcFE)], 8);
}

TEST(Thumb, McpAbductionFollowsTheCmcUntilItsLimit) {
  Posture posture = Posture::neutral();
  posture[thumb(ThumbDof::CmcAA)] = 3.5f;
  auto result = solve(posture, kDefaultConstraintGroups, thumb(ThumbDof::CmcAA));
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::McpAA)], 2.5f);  // cmcAA = 7/5 mcpAA
  EXPECT_EQ(adjustmentOf(result.context, thumb(ThumbDof::McpAA))->rule, "cmcAA = 7/5 mcpAA");
  posture[thumb(ThumbDof::CmcAA)] = 35;
  result = solve(posture, kDefaultConstraintGroups, thumb(ThumbDof::CmcAA));
  EXPECT_EQ(result.posture[thumb(ThumbDof::CmcAA)], 35) << "the thumb still opposes";
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::McpAA)], 4.35f) << "the MCP stops at its limit";
  // Editing the MCP moves the CMC, and only as far as needed at the MCP's limit.
  posture = Posture::neutral();
  posture[thumb(ThumbDof::McpAA)] = 2;
  result = solve(posture, kDefaultConstraintGroups, thumb(ThumbDof::McpAA));
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::CmcAA)], 2.8f);
  posture[thumb(ThumbDof::CmcAA)] = 30;
  posture[thumb(ThumbDof::McpAA)] = 4.35f;
  result = solve(posture, kDefaultConstraintGroups, thumb(ThumbDof::McpAA));
  EXPECT_EQ(result.posture[thumb(ThumbDof::CmcAA)], 30);
}

TEST(Thumb, WeakIpConstraintAppliesOnlyWhenAIsGiven) {
  Posture posture = Posture::neutral();
  posture[thumb(ThumbDof::CmcAA)] = 2.8f;
  posture[thumb(ThumbDof::McpAA)] = 2;
  posture[thumb(ThumbDof::IpFE)] = 50;
  EXPECT_EQ(solve(posture).posture[thumb(ThumbDof::IpFE)], 50);
  HandConstraintOptions options;
  options.thumbWeakA = 10.0f;
  auto result = solve(posture, kDefaultConstraintGroups, {}, options);
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::IpFE)], 20);
  EXPECT_EQ(adjustmentOf(result.context, thumb(ThumbDof::IpFE))->rule, "ipFE = a mcpAA");
  // Editing the IP moves the abduction it follows.
  posture[thumb(ThumbDof::IpFE)] = 30;
  result = solve(posture, kDefaultConstraintGroups, thumb(ThumbDof::IpFE), options);
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::McpAA)], 3);
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::CmcAA)], 4.2f);
  EXPECT_FLOAT_EQ(result.posture[thumb(ThumbDof::IpFE)], 30);
}

// ---- Groups switched off ----

TEST(ConstraintGroups, EachSwitchedOffGroupIsLeftAlone) {
  struct Case {
    ConstraintGroup group;
    Dof dof;
    float value;
    std::optional<Dof> active;
  };
  const Case cases[] = {
      {ConstraintGroup::StaticLimits, finger(Digit::Ring, FingerDof::McpTwist), 20, {}},
      {ConstraintGroup::IntraFinger, finger(Digit::Index, FingerDof::DipFE), 30, {}},
      {ConstraintGroup::InterFinger, finger(Digit::Index, FingerDof::McpFE), 60, {}},
      {ConstraintGroup::InfluenceFactors, finger(Digit::Middle, FingerDof::McpFE), 50,
       finger(Digit::Index, FingerDof::McpFE)},
      {ConstraintGroup::Abduction, finger(Digit::Middle, FingerDof::McpAA), 10, {}},
      {ConstraintGroup::Thumb, thumb(ThumbDof::McpAA), 3, {}},
  };
  for (const Case& c : cases) {
    Posture posture = Posture::neutral();
    posture[thumb(ThumbDof::McpFE)] = 24;  // the neutral thumb's natural position
    posture[thumb(ThumbDof::CmcFE)] = -12;
    posture[c.dof] = c.value;
    if (c.group == ConstraintGroup::InfluenceFactors) {
      // Within the inter-finger limits, outside the influence of the straight index (45).
      posture[finger(Digit::Ring, FingerDof::McpFE)] = 40;
      posture[finger(Digit::Pinky, FingerDof::McpFE)] = 20;
    }
    const auto enabled = solve(posture, kDefaultConstraintGroups, c.active);
    const auto* adjustment = adjustmentOf(enabled.context, c.dof);
    ASSERT_NE(adjustment, nullptr) << constraintGroupName(c.group);
    EXPECT_EQ(adjustment->group, c.group) << constraintGroupName(c.group);

    posture.constraintsOff = constraintBit(c.group);
    const std::uint32_t groups = enabledConstraintGroups(posture, {});
    const auto disabled = solve(posture, groups, c.active);
    EXPECT_EQ(disabled.posture[c.dof], c.value) << constraintGroupName(c.group);
    for (const auto& a : disabled.context.adjustments()) {
      EXPECT_NE(a.group, c.group) << constraintGroupName(c.group);
    }
  }
}

TEST(ConstraintGroups, ThePostureRecordsWhichGroupsWereOff) {
  Posture posture = Posture::neutral();
  posture.constraintsOff =
      constraintBit(ConstraintGroup::InterFinger) | constraintBit(ConstraintGroup::Thumb);
  posture[finger(Digit::Index, FingerDof::McpFE)] = 80;
  ASSERT_TRUE(solvePosture(posture));
  EXPECT_EQ(posture.constraintsOff,
            constraintBit(ConstraintGroup::InterFinger) | constraintBit(ConstraintGroup::Thumb));
  EXPECT_EQ(posture[finger(Digit::Index, FingerDof::McpFE)], 80);
  const auto document = postureToJson(posture, {.includeComputed = false});
  EXPECT_EQ(document["constraintsOff"], nlohmann::ordered_json({"interFinger", "thumb"}));
}

// ---- The job ----

HandConstraintSolver validJob(Posture& posture) {
  HandConstraintSolver job;
  job.dofs = posture.dofs;
  job.side = Side::Left;
  return job;
}

TEST(HandConstraintSolverValidate, AcceptsACompleteJob) {
  Posture posture = Posture::neutral();
  EXPECT_TRUE(validJob(posture).Validate());
}

TEST(HandConstraintSolverValidate, RejectsTooFewDofs) {
  Posture posture = Posture::neutral();
  auto job = validJob(posture);
  job.dofs = std::span<float>(posture.dofs).first(kDofCount - 1);
  EXPECT_FALSE(job.Validate());
  EXPECT_FALSE(job.Run());
}

TEST(HandConstraintSolverValidate, RejectsAMissingSide) {
  Posture posture = Posture::neutral();
  auto job = validJob(posture);
  job.side = Side{};
  EXPECT_FALSE(job.Validate());
}

TEST(HandConstraintSolverValidate, RejectsUnknownGroupBits) {
  Posture posture = Posture::neutral();
  auto job = validJob(posture);
  job.enabledGroups = kAllConstraintGroups | (1u << kConstraintGroupCount);
  EXPECT_FALSE(job.Validate());
}

TEST(HandConstraintSolverValidate, RejectsAnActiveDofOfAnotherPart) {
  Posture posture = Posture::neutral();
  auto job = validJob(posture);
  job.active = Dof::rHand_index_mcpFE;  // the job solves the left hand
  EXPECT_FALSE(job.Validate());
  job.active = Dof::lHand_wristFE;
  EXPECT_FALSE(job.Validate());
  job.active = Dof::lHand_index_mcpFE;
  EXPECT_TRUE(job.Validate());
}

TEST(HandConstraintSolverValidate, RejectsBadWeights) {
  Posture posture = Posture::neutral();
  auto job = validJob(posture);
  std::array<float, kHandDofCount> weights;
  weights.fill(1.0f);
  job.weights = std::span<const float>(weights).first(3);
  EXPECT_FALSE(job.Validate());
  job.weights = weights;
  EXPECT_TRUE(job.Validate());
  weights[5] = 0.0f;
  EXPECT_FALSE(job.Validate());
  weights[5] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(job.Validate());
}

TEST(HandConstraintSolverValidate, RejectsMissingTablesOrOptions) {
  Posture posture = Posture::neutral();
  auto job = validJob(posture);
  job.tables = nullptr;
  EXPECT_FALSE(job.Validate());
  job = validJob(posture);
  job.options = nullptr;
  EXPECT_FALSE(job.Validate());
}

TEST(HandConstraintSolverValidate, RejectsAKOutsideTheTable) {
  Posture posture = Posture::neutral();
  auto job = validJob(posture);
  HandConstraintOptions options;
  options.mcpPipK = 0.6f;
  job.options = &options;
  EXPECT_FALSE(job.Validate());
  options.mcpPipK = -0.1f;
  EXPECT_FALSE(job.Validate());
}

TEST(HandConstraintSolverValidate, RejectsANegativeThumbA) {
  Posture posture = Posture::neutral();
  auto job = validJob(posture);
  HandConstraintOptions options;
  options.thumbWeakA = -1.0f;
  job.options = &options;
  EXPECT_FALSE(job.Validate());
}

TEST(HandConstraintSolverValidate, RejectsANonFiniteJointAndLeavesTheHandAlone) {
  Posture posture = Posture::neutral();
  posture[Dof::lHand_ring_pipFE] = std::numeric_limits<float>::infinity();
  posture[Dof::lHand_index_mcpFE] = 80;
  auto job = validJob(posture);
  EXPECT_FALSE(job.Run());
  EXPECT_EQ(posture[Dof::lHand_index_mcpFE], 80);
}

TEST(HandConstraintContext, KeepsAFixedNumberOfRecordsAndCountsTheRest) {
  HandConstraintContext context;
  for (std::size_t i = 0; i < HandConstraintContext::kCapacity + 7; ++i) context.record({});
  EXPECT_EQ(context.adjustments().size(), HandConstraintContext::kCapacity);
  EXPECT_EQ(context.dropped(), 7u);
  context.clear();
  EXPECT_TRUE(context.adjustments().empty());
}

TEST(HandConstraintSolver, SolvesTheLeftHandLikeItsMirror) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    Posture right = randomHand(rng);
    Posture left = mirrored(right);
    const auto active = randomActive(rng);
    solvePosture(right, {}, active);
    std::optional<Dof> mirroredActive;
    if (active) {
      mirroredActive = static_cast<Dof>(index(*active) - index(handFirstDof(Side::Right)) +
                                        index(handFirstDof(Side::Left)));
    }
    solvePosture(left, {}, mirroredActive);
    EXPECT_EQ(handConfiguration(left, Side::Left), handConfiguration(right, Side::Right));
  }
}

// ---- Properties over random hands ----

TEST(HandConstraintProperties, EveryEnabledConstraintHoldsAfterASolve) {
  std::mt19937 rng(20240601);
  for (int trial = 0; trial < 3000; ++trial) {
    Posture posture = randomHand(rng);
    const std::uint32_t groups = trial < 1000 ? kDefaultConstraintGroups : randomGroups(rng);
    HandConstraintOptions options;
    options.mcpPipK = std::uniform_real_distribution<float>(0.0f, 0.5f)(rng);
    if (trial % 3 == 0) {
      options.thumbWeakA = std::uniform_real_distribution<float>(0.0f, 20.0f)(rng);
    }
    auto active = randomActive(rng);
    const auto result = solve(posture, groups, active, options);
    // Contradictory groups (possible only with some switched off) are reported instead.
    if (result.context.relaxedGroups() != 0) continue;
    const auto violations = violationsOf(result.posture, groups, active, options);
    EXPECT_TRUE(violations.empty()) << "trial " << trial << " groups " << groups << "\n"
                                    << joined(violations);
    // The active joint keeps its value where any value of its range has a natural completion.
    if (active && (groups & constraintBit(ConstraintGroup::McpPipCoupling)) == 0) {
      const std::size_t j = index(*active) - index(handFirstDof(Side::Right));
      const bool alwaysFeasible =
          j >= kThumbDofCount && ((j - kThumbDofCount) % kFingerDofCount == 0 ||
                                  (j - kThumbDofCount) % kFingerDofCount == 2 ||
                                  (j - kThumbDofCount) % kFingerDofCount == 3);
      if (alwaysFeasible) {
        EXPECT_EQ(result.posture[*active], posture[*active]) << dofDisplayPath(*active);
      }
    }
    for (const auto& adjustment : result.context.adjustments()) {
      EXPECT_TRUE(groups & constraintBit(adjustment.group))
          << "a switched-off group adjusted " << dofDisplayPath(adjustment.dof);
      EXPECT_FALSE(adjustment.rule.empty());
    }
  }
}

TEST(HandConstraintProperties, SolvingTwiceChangesNothing) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3000; ++trial) {
    const Posture posture = randomHand(rng);
    const std::uint32_t groups = trial % 2 == 0 ? kDefaultConstraintGroups : randomGroups(rng);
    HandConstraintOptions options;
    options.mcpPipK = std::uniform_real_distribution<float>(0.0f, 0.5f)(rng);
    const auto active = randomActive(rng);
    const auto once = solve(posture, groups, active, options);
    const auto twice = solve(once.posture, groups, active, options);
    EXPECT_EQ(hand(twice.posture), hand(once.posture))
        << "trial " << trial << " groups " << groups << " active "
        << (active ? dofDisplayPath(*active) : "none");
    EXPECT_TRUE(twice.context.adjustments().empty()) << "trial " << trial;
  }
}

TEST(HandConstraintProperties, SmallChangesGiveSmallCorrections) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> nudge(-0.01f, 0.01f);
  for (int trial = 0; trial < 2000; ++trial) {
    const Posture posture = randomHand(rng);
    Posture nudged = posture;
    for (std::size_t j = 0; j < kHandDofCount; ++j) {
      const auto dof = static_cast<Dof>(index(handFirstDof(Side::Right)) + j);
      nudged[dof] = std::clamp(posture[dof] + nudge(rng), dofInfo(dof).min, dofInfo(dof).max);
    }
    // The one discontinuity of the solver (documented): editing the thumb MCP abduction at its
    // limit, where any larger CMC abduction is consistent. Not drawn here.
    auto active = randomActive(rng);
    if (active == thumb(ThumbDof::McpAA)) active.reset();
    const auto a = solve(posture, kDefaultConstraintGroups, active);
    const auto b = solve(nudged, kDefaultConstraintGroups, active);
    float change = 0.0f;
    for (std::size_t j = 0; j < kHandDofCount; ++j) {
      change = std::max(change, std::abs(hand(a.posture)[j] - hand(b.posture)[j]));
    }
    // 0.01 degrees in, at most a few times that out (plus the feasibility tolerance).
    EXPECT_LE(change, 0.05f) << "trial " << trial;
  }
}

TEST(HandConstraintProperties, ProjectionIsTheNearestFeasibleHand) {
  // With the convex groups (static limits, two-thirds, inter-finger limits, thumb flexion) the
  // result is at least as close to the input as any other natural hand.
  const std::uint32_t groups = only(
      {ConstraintGroup::StaticLimits, ConstraintGroup::IntraFinger, ConstraintGroup::InterFinger});
  const Checker checker{groups, {}, {}};
  std::mt19937 rng(3);
  std::normal_distribution<float> step(0.0f, 3.0f);
  for (int trial = 0; trial < 300; ++trial) {
    const Posture input = randomHand(rng);
    const auto solved = solve(input, groups);
    const HandConfiguration x = hand(input), s = hand(solved.posture);
    double best = 0.0;
    for (std::size_t j = 0; j < kHandDofCount; ++j) {
      best += double(x[j] - s[j]) * double(x[j] - s[j]);
    }
    for (int candidate = 0; candidate < 40; ++candidate) {
      Posture other = solved.posture;
      for (std::size_t j = 0; j < kHandDofCount; ++j) {
        other.dofs[index(handFirstDof(Side::Right)) + j] += step(rng);
      }
      other = solve(other, groups).posture;  // some other natural hand near the solution
      ASSERT_TRUE(checker.violations(other).empty());
      const HandConfiguration c = hand(other);
      double distance = 0.0;
      for (std::size_t j = 0; j < kHandDofCount; ++j) {
        distance += double(x[j] - c[j]) * double(x[j] - c[j]);
      }
      EXPECT_LE(best, distance + 1e-3) << "trial " << trial;
    }
  }
}

TEST(HandConstraintProperties, TheSameInputAlwaysGivesTheSameOutput) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    const Posture posture = randomHand(rng);
    const auto active = randomActive(rng);
    const auto first = solve(posture, kDefaultConstraintGroups, active);
    const auto second = solve(posture, kDefaultConstraintGroups, active);
    EXPECT_EQ(hand(first.posture), hand(second.posture));
    ASSERT_EQ(first.context.adjustments().size(), second.context.adjustments().size());
  }
}

// ---- Partial observation ----

Posture observe(std::span<const FlexionObservation> flexions,
                std::span<const DofObservation> observations = {},
                Posture prior = Posture::neutral(),
                std::uint32_t groups = kDefaultConstraintGroups) {
  PartialObservationSolver job;
  job.dofs = prior.dofs;
  job.side = Side::Right;
  job.flexions = flexions;
  job.observations = observations;
  job.enabledGroups = groups;
  EXPECT_TRUE(job.Run());
  return prior;
}

TEST(PartialObservation, FiveTotalFlexionsOfAFistGiveANaturalFist) {
  // A 5-sensor glove on a closed fist reads about the total flexions of Table 2.1.
  const FlexionObservation fist[] = {{Digit::Thumb, 90},
                                     {Digit::Index, 256},
                                     {Digit::Middle, 274},
                                     {Digit::Ring, 268},
                                     {Digit::Pinky, 272}};
  const Posture p = observe(fist);
  EXPECT_TRUE(violationsOf(p).empty()) << joined(violationsOf(p));
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    EXPECT_GE(p[finger(d, FingerDof::McpFE)], 75.0f) << digitName(d);
    EXPECT_GE(p[finger(d, FingerDof::PipFE)], 95.0f) << digitName(d);
    EXPECT_NEAR(p[finger(d, FingerDof::DipFE)], 2.0f / 3.0f * p[finger(d, FingerDof::PipFE)],
                kTolerance);
    EXPECT_NEAR(p[finger(d, FingerDof::McpAA)], 0.0f, 2.0f) << "converged";
  }
  EXPECT_GT(p[thumb(ThumbDof::McpFE)] + p[thumb(ThumbDof::IpFE)], 80.0f);
}

TEST(PartialObservation, FiveTotalFlexionsOfAHalfClosedHandShareTheFlexionNaturally) {
  const FlexionObservation half[] = {{Digit::Thumb, 40},
                                     {Digit::Index, 130},
                                     {Digit::Middle, 130},
                                     {Digit::Ring, 130},
                                     {Digit::Pinky, 130}};
  const Posture p = observe(half);
  EXPECT_TRUE(violationsOf(p).empty()) << joined(violationsOf(p));
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    const float m = p[finger(d, FingerDof::McpFE)], pip = p[finger(d, FingerDof::PipFE)],
                dip = p[finger(d, FingerDof::DipFE)];
    EXPECT_NEAR(m + pip + dip, 130.0f, 0.01f) << digitName(d);
    // MCP : PIP : DIP = 1/2 : 1 : 2/3 (k = 1/2 and the two-thirds rule): PIP = 130 / (13/6) = 60.
    EXPECT_NEAR(pip, 60.0f, 0.01f) << digitName(d);
    EXPECT_NEAR(m, 30.0f, 0.01f) << digitName(d);
  }
  EXPECT_NEAR(p[thumb(ThumbDof::McpFE)] + p[thumb(ThumbDof::IpFE)], 40.0f, 0.01f);
}

TEST(PartialObservation, AnOpenHandStaysOpen) {
  const FlexionObservation open[] = {
      {Digit::Index, 0}, {Digit::Middle, 0}, {Digit::Ring, 0}, {Digit::Pinky, 0}};
  const Posture p = observe(open);
  for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
    for (FingerDof j : {FingerDof::McpFE, FingerDof::PipFE, FingerDof::DipFE}) {
      EXPECT_EQ(p[finger(d, j)], 0.0f);
    }
  }
}

TEST(PartialObservation, AnUnobservedDipFollowsTheObservedPip) {
  // A glove with fewer sensors than joints (18 of 22): no DIP sensors.
  const DofObservation sensors[] = {{finger(Digit::Index, FingerDof::McpFE), 30},
                                    {finger(Digit::Index, FingerDof::PipFE), 60},
                                    {finger(Digit::Middle, FingerDof::McpFE), 35},
                                    {finger(Digit::Middle, FingerDof::PipFE), 66},
                                    {thumb(ThumbDof::McpFE), 35},
                                    {thumb(ThumbDof::CmcAA), 20}};
  const Posture p = observe({}, sensors);
  EXPECT_FLOAT_EQ(p[finger(Digit::Index, FingerDof::PipFE)], 60)
      << "an observed joint that fits stays";
  EXPECT_FLOAT_EQ(p[finger(Digit::Index, FingerDof::DipFE)], 40);
  EXPECT_FLOAT_EQ(p[finger(Digit::Middle, FingerDof::DipFE)], 44);
  EXPECT_FLOAT_EQ(p[thumb(ThumbDof::CmcFE)], 10) << "the thumb CMC through cmcFE = 2 (mcpFE - 30)";
  EXPECT_FLOAT_EQ(p[thumb(ThumbDof::McpAA)], 4.35f) << "the thumb MCP follows the CMC to its limit";
  EXPECT_TRUE(violationsOf(p).empty()) << joined(violationsOf(p));
}

TEST(PartialObservation, ConfidenceBlendsWithThePrior) {
  Posture prior = Posture::neutral();
  prior[finger(Digit::Ring, FingerDof::PipFE)] = 30;
  prior[finger(Digit::Ring, FingerDof::DipFE)] = 20;
  const DofObservation ignored[] = {{finger(Digit::Ring, FingerDof::PipFE), 90, 0.0f}};
  EXPECT_EQ(observe({}, ignored, prior)[finger(Digit::Ring, FingerDof::PipFE)], 30);
  const DofObservation half[] = {{finger(Digit::Ring, FingerDof::PipFE), 90, 0.5f}};
  const Posture p = observe({}, half, prior);
  EXPECT_FLOAT_EQ(p[finger(Digit::Ring, FingerDof::PipFE)], 60);
  EXPECT_FLOAT_EQ(p[finger(Digit::Ring, FingerDof::DipFE)], 40);
}

TEST(PartialObservation, ObservedJointsOutweighThePriorWhenTheyConflict) {
  // The observed index MCP is far from the unobserved (prior) middle MCP: the prior gives way.
  const DofObservation sensors[] = {{finger(Digit::Index, FingerDof::McpFE), 80}};
  const Posture p = observe({}, sensors);
  EXPECT_GT(p[finger(Digit::Index, FingerDof::McpFE)], 79.0f);
  EXPECT_NEAR(p[finger(Digit::Middle, FingerDof::McpFE)],
              p[finger(Digit::Index, FingerDof::McpFE)] - 25.0f, kTolerance);
}

TEST(PartialObservationSolverValidate, RejectsBadObservations) {
  Posture posture = Posture::neutral();
  PartialObservationSolver job;
  job.dofs = posture.dofs;
  job.side = Side::Right;
  EXPECT_TRUE(job.Validate());
  const DofObservation otherHand[] = {{Dof::lHand_index_pipFE, 10}};
  job.observations = otherHand;
  EXPECT_FALSE(job.Validate());
  const DofObservation badConfidence[] = {{Dof::rHand_index_pipFE, 10, 1.5f}};
  job.observations = badConfidence;
  EXPECT_FALSE(job.Validate());
  const DofObservation notFinite[] = {
      {Dof::rHand_index_pipFE, std::numeric_limits<float>::quiet_NaN()}};
  job.observations = notFinite;
  EXPECT_FALSE(job.Validate());
  job.observations = {};
  const FlexionObservation twice[] = {{Digit::Ring, 10}, {Digit::Ring, 20}};
  job.flexions = twice;
  EXPECT_FALSE(job.Validate());
  const FlexionObservation badDigit[] = {{static_cast<Digit>(9), 10}};
  job.flexions = badDigit;
  EXPECT_FALSE(job.Validate());
  job.flexions = {};
  job.side = Side{};
  EXPECT_FALSE(job.Validate());
  EXPECT_FALSE(job.Run());
}

}  // namespace
}  // namespace signwright
