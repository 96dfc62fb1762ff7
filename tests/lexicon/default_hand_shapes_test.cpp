// The hand shapes of the default lexicon (lexicon/data/10-hand-configurations.json, built into the
// real SQLite default lexicon) are what plays: every shape and the neutral hand is a fixed point of
// the hand constraint solver, each declared thumb contact holds after solving, and in every played
// frame (24 fps, through the gesture sampler as playback uses it) of every default sign while a
// contact shape is the hand's shape.
//
// The figures of lexicon/data/README.md ("Stored shapes are what plays") are printed by
//   build/bin/lexicon_tests --gtest_filter='DefaultHandShapes.*'
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "default_lexicon_suite.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/gesture_sampler.hpp"
#include "signwright/kernel/hand_constraint_solver.hpp"
#include "signwright/kernel/sign_document.hpp"
#include "signwright/lexicon/lexicon.hpp"
#include "thumb_gap.hpp"

namespace signwright::lexicon::test {
namespace {

constexpr float kFixedPointDegrees = 0.5f;
constexpr float kContactMetres = 0.003f;

// The shapes whose thumb tip touches a finger tip, and that finger (the real names of the data).
const std::map<std::string, Digit>& contactShapes() {
  static const std::map<std::string, Digit> shapes = {
      {"F", Digit::Index},      {"O", Digit::Index},  {"baby-O", Digit::Index},
      {"flat-O", Digit::Index}, {"8", Digit::Middle}, {"D", Digit::Middle},
      {"7", Digit::Ring}};
  return shapes;
}

using signwright::test::thumbTipGap;

std::string jointName(Dof dof) {
  return std::string(dofInfo(dof).path);
}

class DefaultHandShapes : public DefaultLexiconSuite {};

// The largest change (degrees) solving makes to a hand; every joint beyond the limit is reported.
float largestChange(const std::string& name, const Posture& before, bool reportFailures) {
  Posture after = before;
  EXPECT_TRUE(solvePosture(after));
  float largest = 0.0f;
  for (Side side : {Side::Right, Side::Left}) {
    const std::size_t first = index(handFirstDof(side));
    for (std::size_t j = first; j < first + kHandDofCount; ++j) {
      const float change = std::abs(after.dofs[j] - before.dofs[j]);
      largest = std::max(largest, change);
      if (reportFailures) {
        EXPECT_LE(change, kFixedPointDegrees)
            << name << ": solving moves " << jointName(static_cast<Dof>(j)) << " from "
            << before.dofs[j] << " to " << after.dofs[j];
      }
    }
  }
  return largest;
}

TEST_F(DefaultHandShapes, EveryShapeAndTheNeutralHandIsASolverFixedPoint) {
  ASSERT_GE(content_->handConfigurations.size(), 40u);
  std::printf("largest change the solver makes to each default hand configuration (degrees):\n");
  std::printf("  neutral %.3f\n", largestChange("neutral", Posture::neutral(), true));
  for (const HandConfigurationEntry& hand : content_->handConfigurations) {
    // Both hands, as a bare set of angles (`signwright posture solve`) and as played (with the
    // shape's contacts).
    Posture bare = Posture::neutral();
    applyHandConfiguration(bare, Side::Right, hand.angles);
    applyHandConfiguration(bare, Side::Left, hand.angles);
    const float bareChange = largestChange(hand.name, bare, true);
    Posture played = bare;
    played.thumbContacts = {hand.contacts, hand.contacts};
    const float playedChange = largestChange(hand.name + " (with its contacts)", played, true);
    std::printf("  %-8s %.3f\n", hand.name.c_str(), std::max(bareChange, playedChange));
  }
}

TEST_F(DefaultHandShapes, DeclaredContactsHoldAfterSolving) {
  for (const auto& [name, finger] : contactShapes()) {
    SCOPED_TRACE(name);
    auto hand = *lexicon_->handConfiguration(name);
    ASSERT_TRUE(hand) << "no hand configuration named " << name;
    EXPECT_EQ(hand->contacts, thumbContactBit(finger))
        << name << " must declare its thumb tip on the " << digitName(finger) << " tip";
    Posture posture = Posture::neutral();
    applyHandConfiguration(posture, Side::Right, hand->angles);
    applyHandConfiguration(posture, Side::Left, hand->angles);
    posture.thumbContacts = {hand->contacts, hand->contacts};
    EXPECT_LE(thumbTipGap(posture, Side::Right, finger), kContactMetres) << "the stored shape";
    Posture solved = posture;
    ASSERT_TRUE(solvePosture(solved));
    for (Side side : {Side::Right, Side::Left}) {
      EXPECT_LE(thumbTipGap(solved, side, finger), kContactMetres)
          << "solved, side " << sideIndex(side);
    }
    // A disturbed thumb and finger (as an edit or an in-between would leave them): the solve
    // brings the thumb tip back onto the finger tip, and the result is natural.
    Posture disturbed = posture;
    disturbed.thumb(Side::Right, ThumbDof::IpFE) -= 12.0f;
    disturbed.thumb(Side::Right, ThumbDof::CmcAA) -= 6.0f;
    disturbed.finger(Side::Right, finger, FingerDof::PipFE) -= 10.0f;
    ASSERT_TRUE(solvePosture(disturbed));
    EXPECT_LE(thumbTipGap(disturbed, Side::Right, finger), kContactMetres)
        << "disturbed, then solved";
    Posture again = disturbed;
    solvePosture(again);
    EXPECT_EQ(again.dofs, disturbed.dofs) << "solving a solved hand changes nothing";
  }
}

// The contact shape a key's hand has (its angles equal a contact shape's), or "".
std::string contactShapeOf(const Posture& posture, Side side,
                           const std::map<std::string, HandConfiguration>& shapes) {
  const HandConfiguration hand = handConfiguration(posture, side);
  for (const auto& [name, angles] : shapes) {
    bool same = true;
    for (std::size_t j = 0; j < kHandDofCount; ++j)
      same = same && std::abs(hand[j] - angles[j]) <= 1e-3f;
    if (same) return name;
  }
  return "";
}

TEST_F(DefaultHandShapes, ContactsHoldInEveryPlayedFrameOfTheDefaultSigns) {
  std::map<std::string, HandConfiguration> shapes;
  for (const auto& [name, finger] : contactShapes()) {
    auto hand = *lexicon_->handConfiguration(name);
    ASSERT_TRUE(hand) << name;
    shapes[name] = hand->angles;
  }
  auto resolver = lexicon_->resolver();
  std::printf(
      "largest thumb contact gap in any played frame (24 fps and keys) where the shape is "
      "held (mm):\n");
  int signsWithContacts = 0;
  for (const SignEntry& entry : content_->signs) {
    SignJsonOptions options;
    options.requireFormat = false;
    auto document = signFromJson(entry.document, options);
    ASSERT_TRUE(document) << document.error().message;
    auto timeline = flattenSign(*document, resolver.get());
    ASSERT_TRUE(timeline) << timeline.error().message;
    const Gesture gesture = timeline->toGesture();
    auto track = GestureTrack::build(gesture);
    ASSERT_TRUE(track) << track.error().message;
    // The frames playback shows: 24 per second from the start, the keys themselves and the end.
    std::vector<double> times;
    for (double t = track->startTime(); t < track->endTime(); t += 1.0 / 24.0) times.push_back(t);
    for (const Keyframe& key : gesture.keyframes) times.push_back(key.time);
    std::map<std::string, float> largest;  // "shape (hand)" -> mm
    int frames = 0;
    for (double t : times) {
      Posture frame = Posture::neutral();
      GestureSampleJob job{&*track, t, &frame};
      ASSERT_TRUE(job.Run());
      // The segment the frame is in: the shape is held when both of its keys have it.
      const auto keyTimes = track->times();
      std::size_t k = static_cast<std::size_t>(
          std::upper_bound(keyTimes.begin(), keyTimes.end(), t) - keyTimes.begin());
      k = k == 0 ? 0 : k - 1;
      const std::size_t next = std::min(k + 1, keyTimes.size() - 1);
      const bool atKey = std::abs(keyTimes[k] - t) < 1e-9;
      for (Side side : {Side::Right, Side::Left}) {
        const std::string shape = contactShapeOf(gesture.keyframes[k].posture, side, shapes);
        if (shape.empty()) continue;
        if (!atKey && contactShapeOf(gesture.keyframes[next].posture, side, shapes) != shape)
          continue;  // a transition to another shape: the contact need not hold
        const Digit finger = contactShapes().at(shape);
        const float g = thumbTipGap(frame, side, finger);
        ++frames;
        const std::string label = shape + (side == Side::Right ? " (right)" : " (left)");
        largest[label] = std::max(largest[label], g * 1000.0f);
        EXPECT_LE(g, kContactMetres)
            << entry.gloss << " at " << t << " s: " << shape << " "
            << (side == Side::Right ? "right" : "left") << " hand, thumb tip " << g * 1000.0f
            << " mm from the " << digitName(finger) << " tip";
      }
    }
    if (largest.empty()) continue;
    ++signsWithContacts;
    for (const auto& [label, mm] : largest)
      std::printf("  %-10s %-16s %.2f (%d frames)\n", entry.gloss.c_str(), label.c_str(), mm,
                  frames);
  }
  EXPECT_GE(signsWithContacts, 6) << "LEARN, NO, FAMILY, HOME, EAT, MORE, WE-LEARN use them";
}

// O and 8 are in no default sign: their contacts are played here between shapes that share them
// (the thumb moves freely only between shapes that do not), through the sampler as playback uses
// it: every frame of a there-and-back between the two shapes keeps the thumb tip on the finger.
TEST_F(DefaultHandShapes, ContactsHoldBetweenShapesThatShareThem) {
  const std::pair<const char*, const char*> pairs[] = {
      {"O", "flat-O"}, {"O", "baby-O"}, {"O", "F"}, {"F", "flat-O"}, {"8", "D"}};
  std::printf("largest thumb contact gap between two shapes with the same contact (mm):\n");
  for (const auto& [first, second] : pairs) {
    SCOPED_TRACE(std::string(first) + " - " + second);
    const Digit finger = contactShapes().at(first);
    ASSERT_EQ(finger, contactShapes().at(second));
    Gesture gesture;
    for (int k = 0; k < 3; ++k) {
      auto hand = *lexicon_->handConfiguration(k == 1 ? second : first);
      ASSERT_TRUE(hand);
      Keyframe key;
      key.time = 0.5 * k;
      applyHandConfiguration(key.posture, Side::Right, hand->angles);
      applyHandConfiguration(key.posture, Side::Left, hand->angles);
      key.posture.thumbContacts = {hand->contacts, hand->contacts};
      gesture.keyframes.push_back(key);
    }
    auto track = GestureTrack::build(gesture);
    ASSERT_TRUE(track) << track.error().message;
    float largest = 0.0f;
    for (double t = 0.0; t <= 1.0 + 1e-9; t += 1.0 / 24.0) {
      Posture frame = Posture::neutral();
      GestureSampleJob job{&*track, t, &frame};
      ASSERT_TRUE(job.Run());
      for (Side side : {Side::Right, Side::Left}) {
        const float g = thumbTipGap(frame, side, finger);
        largest = std::max(largest, g * 1000.0f);
        EXPECT_LE(g, kContactMetres) << "at " << t << " s, side " << sideIndex(side);
      }
    }
    std::printf("  %-6s - %-6s %.2f\n", first, second, largest);
  }
}

}  // namespace
}  // namespace signwright::lexicon::test
