// The hand constraint solver. Budgets (issue 3, DESIGN.md): one hand <= 2 us median, the
// partial-observation solve <= 5 us. Report the median of repetitions:
//   bench_constraints --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// Every iteration solves a fresh unnatural hand (random joint angles within the static limits),
// so the figures are for hands that need correcting, not for the cheap already-natural case.
#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/hand_constraint_solver.hpp"

namespace {

using namespace signwright;

constexpr std::size_t kInputs = 256;

std::vector<Posture> randomHands() {
  std::mt19937 rng(2024);
  std::vector<Posture> list(kInputs, Posture::neutral());
  for (Posture& posture : list) {
    for (Side side : {Side::Right, Side::Left}) {
      for (std::size_t j = 0; j < kHandDofCount; ++j) {
        const auto dof = static_cast<Dof>(index(handFirstDof(side)) + j);
        posture[dof] =
            std::uniform_real_distribution<float>(dofInfo(dof).min, dofInfo(dof).max)(rng);
      }
    }
  }
  return list;
}

// Copies the right hand of `from` into `to` (26 floats): the per-iteration reset.
void resetHand(Posture& to, const Posture& from) {
  const auto first = static_cast<std::ptrdiff_t>(index(handFirstDof(Side::Right)));
  std::copy_n(from.dofs.begin() + first, kHandDofCount, to.dofs.begin() + first);
}

void solveOneHand(benchmark::State& state, std::optional<Dof> active, bool explain) {
  const auto inputs = randomHands();
  Posture working = inputs[0];
  HandConstraintContext context;
  HandConstraintSolver job;
  job.dofs = working.dofs;
  job.side = Side::Right;
  job.active = active;
  job.context = explain ? &context : nullptr;
  std::size_t i = 0;
  for (auto _ : state) {
    resetHand(working, inputs[i++ % kInputs]);
    context.clear();
    const bool ok = job.Run();
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
}

void BM_SolveOneHand(benchmark::State& state) {
  solveOneHand(state, std::nullopt, false);
}
BENCHMARK(BM_SolveOneHand);

void BM_SolveOneHandActiveMiddleMcp(benchmark::State& state) {
  solveOneHand(state, Dof::rHand_middle_mcpFE, false);
}
BENCHMARK(BM_SolveOneHandActiveMiddleMcp);

void BM_SolveOneHandWithExplanation(benchmark::State& state) {
  solveOneHand(state, std::nullopt, true);
}
BENCHMARK(BM_SolveOneHandWithExplanation);

void BM_SolveNaturalHand(benchmark::State& state) {
  // The common case in playback: the hand is already natural and comes back unchanged.
  auto inputs = randomHands();
  for (Posture& posture : inputs) solvePosture(posture);
  Posture working = inputs[0];
  HandConstraintSolver job;
  job.dofs = working.dofs;
  job.side = Side::Right;
  std::size_t i = 0;
  for (auto _ : state) {
    resetHand(working, inputs[i++ % kInputs]);
    const bool ok = job.Run();
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SolveNaturalHand);

// An in-between of a contact shape (the thumb tip on the index tip, as O, F, flat-O): the fingers
// and the thumb of a natural hand moved by up to 10 degrees, so that the contact step has to
// bring the thumb tip back onto the finger tip (docs/constraints.md, "Contacts").
std::vector<Posture> thumbContactHands() {
  std::mt19937 rng(7);
  std::vector<Posture> inputs(kInputs, Posture::neutral());
  for (Posture& posture : inputs) {
    const float o[kThumbDofCount] = {2.17f, 20.34f, 7.07f, 20.72f, 4.35f, 63.14f};
    for (std::size_t j = 0; j < kThumbDofCount; ++j) {
      posture.thumb(Side::Right, static_cast<ThumbDof>(j)) =
          o[j] + std::uniform_real_distribution<float>(-10.0f, 10.0f)(rng);
    }
    for (Digit finger : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
      posture.finger(Side::Right, finger, FingerDof::McpFE) =
          50.0f + std::uniform_real_distribution<float>(-10.0f, 10.0f)(rng);
      posture.finger(Side::Right, finger, FingerDof::PipFE) =
          61.85f + std::uniform_real_distribution<float>(-10.0f, 10.0f)(rng);
    }
  }
  return inputs;
}

void solveWithThumbContact(benchmark::State& state, const std::vector<Posture>& inputs) {
  Posture working = inputs[0];
  HandConstraintSolver job;
  job.dofs = working.dofs;
  job.side = Side::Right;
  job.thumbContacts = thumbContactBit(Digit::Index);
  std::size_t i = 0;
  for (auto _ : state) {
    resetHand(working, inputs[i++ % inputs.size()]);
    const bool ok = job.Run();
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
}

void BM_SolveHandWithThumbContact(benchmark::State& state) {
  // Every such hand; the step runs in all of them. In about 40% the finger tip is out of the
  // natural thumb's reach, and the thumb takes the closest configuration (two descents).
  solveWithThumbContact(state, thumbContactHands());
}
BENCHMARK(BM_SolveHandWithThumbContact);

void BM_SolveHandWithReachableThumbContact(benchmark::State& state) {
  // The same hands, only those where the contact is restored (the thumb tip ends within 0.5 mm
  // of the index tip), as in the in-betweens of the default signs.
  std::vector<Posture> reachable;
  for (const Posture& input : thumbContactHands()) {
    Posture solved = input;
    solved.thumbContacts[sideIndex(Side::Right)] = thumbContactBit(Digit::Index);
    solvePosture(solved);
    std::array<glm::mat4, kCanonicalJointCount> world;
    fillComputedFields(solved, world);
    const glm::vec3 thumb(world[index(sideJoint(Side::Right, SideJoint::ThumbTip))][3]);
    const glm::vec3 finger(world[index(sideJoint(Side::Right, SideJoint::IndexTip))][3]);
    if (glm::length(thumb - finger) <= 0.0005f) reachable.push_back(input);
  }
  solveWithThumbContact(state, reachable);
}
BENCHMARK(BM_SolveHandWithReachableThumbContact);

void BM_SolvePostureBothHands(benchmark::State& state) {
  const auto inputs = randomHands();
  Posture working = inputs[0];
  std::size_t i = 0;
  for (auto _ : state) {
    working.dofs = inputs[i++ % kInputs].dofs;
    const bool ok = solvePosture(working);
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SolvePostureBothHands);

void BM_PartialObservationFiveFlexions(benchmark::State& state) {
  // A 5-sensor glove: one total flexion per digit, a new reading every iteration.
  std::mt19937 rng(9);
  std::vector<std::array<FlexionObservation, 5>> readings(kInputs);
  for (auto& reading : readings) {
    const float closure = std::uniform_real_distribution<float>(0.0f, 1.0f)(rng);
    reading = {FlexionObservation{Digit::Thumb, 110.0f * closure, 0.9f},
               FlexionObservation{Digit::Index, 256.0f * closure, 0.9f},
               FlexionObservation{Digit::Middle, 274.0f * closure, 0.9f},
               FlexionObservation{Digit::Ring, 268.0f * closure, 0.9f},
               FlexionObservation{Digit::Pinky, 272.0f * closure, 0.9f}};
  }
  const Posture prior = Posture::neutral();
  Posture working = prior;
  PartialObservationSolver job;
  job.dofs = working.dofs;
  job.side = Side::Right;
  std::size_t i = 0;
  for (auto _ : state) {
    resetHand(working, prior);
    job.flexions = readings[i++ % kInputs];
    const bool ok = job.Run();
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PartialObservationFiveFlexions);

void BM_PartialObservationEighteenSensors(benchmark::State& state) {
  // A CyberGlove-like 18-sensor set: MCP and PIP of each finger, thumb joints, abductions.
  std::mt19937 rng(10);
  const Dof observed[] = {
      Dof::rHand_index_mcpFE,  Dof::rHand_index_pipFE,  Dof::rHand_middle_mcpFE,
      Dof::rHand_middle_pipFE, Dof::rHand_ring_mcpFE,   Dof::rHand_ring_pipFE,
      Dof::rHand_pinky_mcpFE,  Dof::rHand_pinky_pipFE,  Dof::rHand_thumb_cmcFE,
      Dof::rHand_thumb_cmcAA,  Dof::rHand_thumb_mcpFE,  Dof::rHand_thumb_ipFE,
      Dof::rHand_index_mcpAA,  Dof::rHand_middle_mcpAA, Dof::rHand_ring_mcpAA,
      Dof::rHand_pinky_mcpAA,  Dof::rHand_thumb_mcpAA,  Dof::rHand_thumb_cmcTwist};
  std::vector<std::array<DofObservation, 18>> readings(kInputs);
  for (auto& reading : readings) {
    for (std::size_t s = 0; s < 18; ++s) {
      const DofInfo& info = dofInfo(observed[s]);
      reading[s] = {observed[s], std::uniform_real_distribution<float>(info.min, info.max)(rng),
                    0.8f};
    }
  }
  const Posture prior = Posture::neutral();
  Posture working = prior;
  PartialObservationSolver job;
  job.dofs = working.dofs;
  job.side = Side::Right;
  std::size_t i = 0;
  for (auto _ : state) {
    resetHand(working, prior);
    job.observations = readings[i++ % kInputs];
    const bool ok = job.Run();
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PartialObservationEighteenSensors);

}  // namespace

BENCHMARK_MAIN();
