#include "signwright/kernel/gesture.hpp"

#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "signwright/kernel/gesture_sampler.hpp"
#include "signwright/kernel/sign_document.hpp"

namespace signwright {
namespace {

Posture withDof(Dof dof, float value) {
  Posture posture = Posture::neutral();
  posture[dof] = value;
  return posture;
}

// The interpolation alone, without the hand constraint solver.
Posture sampleRaw(const GestureTrack& track, double time) {
  Posture posture = Posture::neutral();
  GestureSampleJob job{&track, time, &posture};
  job.applyConstraints = false;
  job.Run();
  return posture;
}

Gesture fourKeyGesture() {
  Gesture gesture;
  gesture.keyframes = {{0.0, withDof(Dof::rShoulder_swingA, 0)},
                       {1.5, withDof(Dof::rShoulder_swingA, 60)},
                       {2.8, withDof(Dof::rShoulder_swingA, 30)},
                       {4.2, withDof(Dof::rShoulder_swingA, 90)}};
  return gesture;
}

TEST(Gesture, NewGestureIsTwoNeutralPosturesTwoSecondsApart) {
  const Gesture gesture = Gesture::makeDefault();
  ASSERT_EQ(gesture.keyframes.size(), 2u);
  EXPECT_EQ(gesture.keyframes[0].time, 0.0);
  EXPECT_EQ(gesture.keyframes[1].time, 2.0);
  EXPECT_TRUE(gesture.keyframes[1].posture.sameValues(Posture::neutral()));
  EXPECT_TRUE(validateGesture(gesture).ok());
}

TEST(Gesture, TimesThatDoNotIncreaseNameBothKeyframes) {
  Gesture gesture = fourKeyGesture();
  gesture.keyframes[2].time = 1.5;
  const Status status = validateGesture(gesture);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message, "keyframes[2] (1.5 s) must come after keyframes[1] (1.5 s)");
  gesture.keyframes.clear();
  EXPECT_FALSE(validateGesture(gesture).ok());
}

TEST(GestureEdit, EveryEditIsUndoneByItsInverse) {
  const Gesture original = fourKeyGesture();
  const std::vector<GestureEdit> edits = {
      InsertKeyframe{{2.0, withDof(Dof::rForearm_bendA, 45)}},
      ReplaceKeyframe{1, withDof(Dof::head_nodA, 10)},
      DeleteKeyframe{2},
      MoveKeyframe{0, 3.5},  // passes its neighbours: the order follows
      ShiftKeyframes{2, 0.7},
      ScaleTime{1.5},
  };
  for (const GestureEdit& edit : edits) {
    Gesture gesture = original;
    auto inverse = applyEdit(gesture, edit);
    ASSERT_TRUE(inverse.ok()) << inverse.error().message;
    EXPECT_TRUE(validateGesture(gesture).ok());
    auto redo = applyEdit(gesture, *inverse);
    ASSERT_TRUE(redo.ok()) << redo.error().message;
    ASSERT_EQ(gesture.keyframes.size(), original.keyframes.size());
    for (std::size_t i = 0; i < gesture.keyframes.size(); ++i) {
      EXPECT_NEAR(gesture.keyframes[i].time, original.keyframes[i].time, 1e-12);
      EXPECT_TRUE(gesture.keyframes[i].posture.sameValues(original.keyframes[i].posture));
    }
  }
}

TEST(GestureEdit, MovedKeyframeTakesItsPlaceInTime) {
  Gesture gesture = fourKeyGesture();
  ASSERT_TRUE(applyEdit(gesture, MoveKeyframe{0, 3.5}).ok());
  EXPECT_EQ(gesture.keyframes[2].time, 3.5);
  EXPECT_EQ(gesture.keyframes[2].posture[Dof::rShoulder_swingA], 0);
}

TEST(GestureEdit, RefusedEditsLeaveTheGestureUnchanged) {
  const Gesture original = fourKeyGesture();
  Gesture gesture = original;
  EXPECT_EQ(applyEdit(gesture, InsertKeyframe{{1.5, Posture::neutral()}}).error().message,
            "insert: a keyframe already exists at 1.5 s");
  EXPECT_FALSE(applyEdit(gesture, ReplaceKeyframe{9, Posture::neutral()}).ok());
  EXPECT_FALSE(applyEdit(gesture, MoveKeyframe{1, 2.8}).ok());
  EXPECT_FALSE(applyEdit(gesture, ShiftKeyframes{2, -1.4}).ok()) << "would reach keyframe 1";
  EXPECT_FALSE(applyEdit(gesture, ScaleTime{0.0}).ok());
  Gesture single;
  single.keyframes = {{0.0, Posture::neutral()}};
  EXPECT_FALSE(applyEdit(single, DeleteKeyframe{0}).ok());
  ASSERT_EQ(gesture.keyframes.size(), original.keyframes.size());
  for (std::size_t i = 0; i < gesture.keyframes.size(); ++i)
    EXPECT_EQ(gesture.keyframes[i].time, original.keyframes[i].time);
}

TEST(PlaybackFrames, FourKeyframesAt24FpsGive101FramesOf97InBetweens) {
  Gesture gesture = fourKeyGesture();
  auto frames = playbackFrames(gesture, 24.0);
  ASSERT_EQ(frames.size(), 101u);
  std::size_t inBetweens = 0;
  for (const Frame& frame : frames) inBetweens += frame.isInBetween();
  EXPECT_EQ(inBetweens, 97u);
  EXPECT_EQ(frames[36].keyframe, 1);
  EXPECT_EQ(frames[67].keyframe, 2);
  EXPECT_EQ(frames[67].time, 2.8);
  EXPECT_EQ(frames[100].keyframe, 3);

  // The in-between shown at 3.12 s (frame 75, t = 3.125 s), edited and promoted.
  const auto it = std::find_if(frames.begin(), frames.end(),
                               [](const Frame& f) { return std::abs(f.time - 3.12) < 1.0 / 48; });
  ASSERT_NE(it, frames.end());
  ASSERT_TRUE(it->isInBetween());
  const double time = it->time;
  auto track = GestureTrack::build(gesture);
  ASSERT_TRUE(track.ok());
  Posture edited = sampleGesture(*track, time);
  const float before = edited[Dof::rShoulder_swingA];
  EXPECT_GT(before, 30.0f);
  EXPECT_LT(before, 90.0f);
  edited[Dof::rForearm_bendA] = 70;
  auto undo = promoteInBetween(gesture, time, edited);
  ASSERT_TRUE(undo.ok()) << undo.error().message;
  ASSERT_EQ(gesture.keyframes.size(), 5u);
  EXPECT_EQ(gesture.keyframes[3].time, time);
  frames = playbackFrames(gesture, 24.0);
  EXPECT_EQ(frames.size(), 101u);
  EXPECT_EQ(frames[75].keyframe, 3);
  // The other samples change accordingly: the bend now rises toward 3.125 s and falls after it.
  track = GestureTrack::build(gesture);
  ASSERT_TRUE(track.ok());
  EXPECT_FLOAT_EQ(sampleGesture(*track, time)[Dof::rForearm_bendA], 70.0f);
  const float rising = sampleGesture(*track, 3.0)[Dof::rForearm_bendA];
  const float falling = sampleGesture(*track, 3.6)[Dof::rForearm_bendA];
  EXPECT_GT(rising, 0.0f);
  EXPECT_LT(rising, 70.0f);
  EXPECT_GT(falling, 0.0f);
  EXPECT_LT(falling, 70.0f);
  // Undo restores four keyframes.
  ASSERT_TRUE(applyEdit(gesture, *undo).ok());
  EXPECT_EQ(gesture.keyframes.size(), 4u);
  EXPECT_FALSE(promoteInBetween(gesture, 9.0, edited).ok());
  EXPECT_FALSE(promoteInBetween(gesture, 1.5, edited).ok());
}

TEST(GestureSampler, KeysAreReproducedExactly) {
  const Gesture gesture = fourKeyGesture();
  for (Interpolation interpolation : {Interpolation::Smooth, Interpolation::Linear}) {
    Gesture g = gesture;
    g.interpolation = interpolation;
    auto track = GestureTrack::build(g);
    ASSERT_TRUE(track.ok());
    for (const Keyframe& keyframe : g.keyframes) {
      const Posture sample = sampleRaw(*track, keyframe.time);
      for (std::size_t d = 0; d < kDofCount; ++d) {
        if (d == index(Dof::orientation_x) || d == index(Dof::orientation_y) ||
            d == index(Dof::orientation_z))
          continue;
        EXPECT_NEAR(sample.dofs[d], keyframe.posture.dofs[d], 1e-4f);
      }
    }
    // Outside the range, the nearest end.
    EXPECT_EQ(sampleRaw(*track, -1.0)[Dof::rShoulder_swingA], 0.0f);
    EXPECT_EQ(sampleRaw(*track, 10.0)[Dof::rShoulder_swingA], 90.0f);
  }
}

TEST(GestureSampler, LinearIsProportional) {
  Gesture gesture = fourKeyGesture();
  gesture.interpolation = Interpolation::Linear;
  auto track = GestureTrack::build(gesture);
  ASSERT_TRUE(track.ok());
  EXPECT_NEAR(sampleGesture(*track, 0.75)[Dof::rShoulder_swingA], 30.0f, 1e-4f);
}

TEST(GestureSampler, SmoothNeverOvershootsAndIsContinuouslyDifferentiable) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> angle(-20.0f, 100.0f);
  std::uniform_real_distribution<double> gap(0.1, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Gesture gesture;
    double t = 0;
    for (int k = 0; k < 6; ++k) {
      // Some holds: repeat the previous value now and then.
      const float value = (k > 0 && trial % 3 == 0 && k % 2 == 0)
                              ? gesture.keyframes.back().posture[Dof::rHand_index_pipFE]
                              : angle(rng);
      gesture.keyframes.push_back({t, withDof(Dof::rHand_index_pipFE, value)});
      t += gap(rng);
    }
    auto track = GestureTrack::build(gesture);
    ASSERT_TRUE(track.ok());
    for (std::size_t k = 0; k + 1 < gesture.keyframes.size(); ++k) {
      const float a = gesture.keyframes[k].posture[Dof::rHand_index_pipFE];
      const float b = gesture.keyframes[k + 1].posture[Dof::rHand_index_pipFE];
      const double t0 = gesture.keyframes[k].time, t1 = gesture.keyframes[k + 1].time;
      for (int i = 1; i < 20; ++i) {
        const float v = sampleRaw(*track, t0 + (t1 - t0) * i / 20.0)[Dof::rHand_index_pipFE];
        ASSERT_GE(v, std::min(a, b) - 1e-3f);
        ASSERT_LE(v, std::max(a, b) + 1e-3f);
      }
      if (k + 1 < gesture.keyframes.size() - 1) {
        // Slopes on both sides of an interior key agree (C1).
        const double e = 1e-4;
        const double key = t1;
        const double left = (sampleRaw(*track, key)[Dof::rHand_index_pipFE] -
                             sampleRaw(*track, key - e)[Dof::rHand_index_pipFE]) /
                            e;
        const double right = (sampleRaw(*track, key + e)[Dof::rHand_index_pipFE] -
                              sampleRaw(*track, key)[Dof::rHand_index_pipFE]) /
                             e;
        ASSERT_NEAR(left, right, 2.0 + 0.02 * std::abs(left));
      }
    }
  }
}

TEST(GestureSampler, HoldsStayStillAndEaseInAndOut) {
  Gesture gesture;
  gesture.keyframes = {{0.0, withDof(Dof::rForearm_bendA, 0)},
                       {1.0, withDof(Dof::rForearm_bendA, 90)},
                       {1.5, withDof(Dof::rForearm_bendA, 90)},
                       {2.5, withDof(Dof::rForearm_bendA, 10)}};
  auto track = GestureTrack::build(gesture);
  ASSERT_TRUE(track.ok());
  for (double t = 1.0; t <= 1.5; t += 0.05)
    EXPECT_NEAR(sampleGesture(*track, t)[Dof::rForearm_bendA], 90.0f, 1e-3f);
  // Ease: near the hold the speed goes to zero.
  const float justBefore = sampleGesture(*track, 0.99)[Dof::rForearm_bendA];
  EXPECT_GT(justBefore, 89.9f);
}

TEST(GestureSampler, BodyOrientationTurnsTheShortWayAsAQuaternion) {
  Posture a = Posture::neutral();
  Posture b = Posture::neutral();
  a.setOrientation({0, 170, 0});
  b.setOrientation({0, -170, 0});
  Gesture gesture;
  gesture.keyframes = {{0.0, a}, {1.0, b}};
  auto track = GestureTrack::build(gesture);
  ASSERT_TRUE(track.ok());
  const glm::vec3 middle = sampleGesture(*track, 0.5).orientation();
  EXPECT_NEAR(std::abs(middle.y), 180.0f, 1e-2f) << "through 180, not through 0";
  b.setOrientation({0, 90, 0});
  gesture.keyframes = {{0.0, Posture::neutral()}, {1.0, b}};
  track = GestureTrack::build(gesture);
  const glm::vec3 halfway = sampleGesture(*track, 0.5).orientation();
  EXPECT_NEAR(halfway.y, 45.0f, 1e-3f);
  EXPECT_NEAR(halfway.x, 0.0f, 1e-3f);
  EXPECT_NEAR(halfway.z, 0.0f, 1e-3f);
}

TEST(GestureSampler, EveryInBetweenHandIsNatural) {
  // Two keyframes whose fingers break the two-thirds rule in opposite ways: every sample between
  // them still has DIP = 2/3 PIP, and the switched-off groups of a keyframe stay off.
  Posture a = Posture::neutral();
  a[Dof::rHand_index_pipFE] = 90;
  a[Dof::rHand_index_dipFE] = 0;
  Posture b = Posture::neutral();
  b[Dof::rHand_index_pipFE] = 0;
  b[Dof::rHand_index_dipFE] = 60;
  Gesture gesture;
  gesture.keyframes = {{0.0, a}, {1.0, b}};
  auto track = GestureTrack::build(gesture);
  ASSERT_TRUE(track.ok());
  for (double t = 0.05; t < 1.0; t += 0.1) {
    const Posture sample = sampleGesture(*track, t);
    EXPECT_NEAR(sample[Dof::rHand_index_dipFE], sample[Dof::rHand_index_pipFE] * 2.0f / 3.0f, 0.5f)
        << t;
  }
  gesture.keyframes[0].posture.constraintsOff = constraintBit(ConstraintGroup::IntraFinger);
  track = GestureTrack::build(gesture);
  Posture raw = Posture::neutral();
  GestureSampleJob job{&*track, 0.0, &raw};
  ASSERT_TRUE(job.Run());
  EXPECT_EQ(raw[Dof::rHand_index_dipFE], 0.0f) << "the keyframe switched the two-thirds rule off";
  job.applyConstraints = false;
  job.time = 0.5;
  ASSERT_TRUE(job.Run());
}

TEST(GestureSampler, IntegerFieldsStep) {
  Posture happy = Posture::neutral();
  happy[Field::head_facialID] = 4;
  Gesture gesture;
  gesture.keyframes = {{0.0, Posture::neutral()}, {1.0, happy}};
  auto track = GestureTrack::build(gesture);
  ASSERT_TRUE(track.ok());
  EXPECT_EQ(sampleGesture(*track, 0.99)[Field::head_facialID], 0);
  EXPECT_EQ(sampleGesture(*track, 1.0)[Field::head_facialID], 4);
}

class MapResolver : public LexiconResolver {
 public:
  std::map<std::string, Posture, std::less<>> postures;
  std::map<std::string, HandConfiguration, std::less<>> hands;
  std::optional<Posture> posture(std::string_view name) const override {
    auto it = postures.find(name);
    return it == postures.end() ? std::nullopt : std::optional<Posture>(it->second);
  }
  std::optional<HandConfiguration> handConfiguration(std::string_view name) const override {
    auto it = hands.find(name);
    return it == hands.end() ? std::nullopt : std::optional<HandConfiguration>(it->second);
  }
  ThumbContacts handContacts(std::string_view) const override { return 0; }
  std::optional<PostureOverrides> facialSignal(std::string_view) const override {
    return std::nullopt;
  }
  std::optional<Gesture> gesture(std::string_view) const override { return std::nullopt; }
  std::optional<SignDocument> sign(std::string_view, std::string_view) const override {
    return std::nullopt;
  }
};

TEST(GestureJson, RoundTripAndNamedPostures) {
  MapResolver resolver;
  resolver.postures["chest"] = withDof(Dof::rShoulder_swingA, 30);
  HandConfiguration fist{};
  fist[6 + 3] = 90;  // index PIP
  resolver.hands["S"] = fist;
  GestureJsonOptions options;
  options.resolver = &resolver;
  auto gesture =
      parseGesture(R"({"format": "signwright.gesture/1", "name": "tap", "interpolation": "linear",
      "keyframes": [{"time": 0, "posture": {"rForearm": {"bendA": 20}}},
                    {"time": 0.5, "use": {"posture": "chest", "lHandShape": "S", "set": {"head.nodA": 5}}}]})",
                   options);
  ASSERT_TRUE(gesture.ok()) << gesture.error().message;
  EXPECT_EQ(gesture->name, "tap");
  EXPECT_EQ(gesture->interpolation, Interpolation::Linear);
  const Posture& second = gesture->keyframes[1].posture;
  EXPECT_EQ(second[Dof::rShoulder_swingA], 30);
  EXPECT_EQ(second[Dof::lHand_index_pipFE], 90)
      << "a right-hand configuration applied to the left hand";
  EXPECT_EQ(second[Dof::head_nodA], 5);
  const auto text = gestureToJson(*gesture).dump();
  auto back = parseGesture(text);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->keyframes.size(), 2u);
  EXPECT_TRUE(back->keyframes[1].posture.sameValues(second));
  EXPECT_EQ(gestureToJson(*back).dump(), text);
}

TEST(GestureJson, ErrorsNameTheirPath) {
  auto result = parseGesture(R"({"format": "signwright.gesture/1", "keyframes": [
      {"time": 1, "posture": {"rHand": {"index": {"pipFE": 170}}}},
      {"time": 0.5, "posture": {}},
      {"time": 2, "use": {"posture": "nowhere"}},
      {"posture": {}}]})");
  ASSERT_FALSE(result.ok());
  const std::string& message = result.error().message;
  EXPECT_NE(message.find("keyframes[0].posture.rHand.index.pipFE: 170 is outside [-12, 101]"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("keyframes[2].use: names need a lexicon to resolve them"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("keyframes[3].time: expected a number of seconds in [0, 3600]"),
            std::string::npos)
      << message;
  auto order = parseGesture(R"({"format": "signwright.gesture/1", "keyframes": [
      {"time": 1, "posture": {}}, {"time": 0.5, "posture": {}}]})");
  ASSERT_FALSE(order.ok());
  EXPECT_EQ(order.error().message, "keyframes[1] (0.5 s) must come after keyframes[0] (1 s)");
  MapResolver empty;
  GestureJsonOptions options;
  options.resolver = &empty;
  auto unknown = parseGesture(
      R"({"format": "signwright.gesture/1", "keyframes": [{"time": 0, "use": {"posture": "x", "rHandShape": "Q"}}]})",
      options);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().message,
            "keyframes[0].use.posture: no posture named \"x\"\nkeyframes[0].use.rHandShape: no "
            "hand configuration named \"Q\"");
}

}  // namespace
}  // namespace signwright
