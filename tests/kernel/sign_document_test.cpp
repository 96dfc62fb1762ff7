#include "signwright/kernel/sign_document.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "signwright/kernel/sentence.hpp"

namespace signwright {
namespace {

using Json = nlohmann::ordered_json;

Posture withDof(Dof dof, float value) {
  Posture posture = Posture::neutral();
  posture[dof] = value;
  return posture;
}

class MapResolver : public LexiconResolver {
 public:
  std::map<std::string, Posture, std::less<>> postures;
  std::map<std::string, HandConfiguration, std::less<>> hands;
  std::map<std::string, Gesture, std::less<>> gestures;
  std::map<std::string, SignDocument, std::less<>> signs;
  std::optional<Posture> posture(std::string_view name) const override {
    auto it = postures.find(name);
    return it == postures.end() ? std::nullopt : std::optional<Posture>(it->second);
  }
  std::optional<HandConfiguration> handConfiguration(std::string_view name) const override {
    auto it = hands.find(name);
    return it == hands.end() ? std::nullopt : std::optional<HandConfiguration>(it->second);
  }
  ThumbContacts handContacts(std::string_view) const override { return 0; }
  std::optional<PostureOverrides> facialSignal(std::string_view name) const override {
    if (name != "happy") return std::nullopt;
    PostureOverrides o;
    o.fields.emplace_back(Field::head_facialID, 4);
    o.dofs.emplace_back(Dof::head_facialDegree, 1.0f);
    return o;
  }
  std::optional<Gesture> gesture(std::string_view name) const override {
    auto it = gestures.find(name);
    return it == gestures.end() ? std::nullopt : std::optional<Gesture>(it->second);
  }
  std::optional<SignDocument> sign(std::string_view gloss,
                                   std::string_view language) const override {
    auto it = signs.find(std::string(gloss) + "/" + std::string(language));
    return it == signs.end() ? std::nullopt : std::optional<SignDocument>(it->second);
  }
  void addSign(const std::string& text) {
    auto sign = parseSign(text);
    ASSERT_TRUE(sign.ok()) << sign.error().message;
    signs[sign->gloss + "/" + sign->language] = *sign;
  }
};

MapResolver makeResolver() {
  MapResolver r;
  r.postures["chest"] = withDof(Dof::rShoulder_swingA, 30);
  r.postures["chest"][Dof::rForearm_bendA] = 100;
  r.postures["chin"] = r.postures["chest"];
  r.postures["chin"][Dof::rForearm_bendA] = 130;
  r.postures["side"] = withDof(Dof::rShoulder_raiseA, 40);
  HandConfiguration fist{};
  for (std::size_t f = 0; f < 4; ++f) {
    fist[kThumbDofCount + f * kFingerDofCount + 0] = 85;
    fist[kThumbDofCount + f * kFingerDofCount + 3] = 95;
  }
  r.hands["S"] = fist;
  return r;
}

constexpr const char* kWe =
    R"({"format": "signwright.sign/1", "gloss": "WE", "language": "ase", "parts": [
  {"kind": "hold", "duration": 0.2, "use": {"posture": "chest"}},
  {"kind": "movement", "label": "arc", "keyframes": [{"time": 0.4, "use": {"posture": "side"}}]},
  {"kind": "hold", "duration": 0.2, "use": {"posture": "side"}}]})";

TEST(SignDocument, ParsesEveryPartKindAndWritesItBack) {
  auto sign = parseSign(
      R"({"format": "signwright.sign/1", "gloss": "TEST", "language": "ase", "allowsMetathesis": true,
    "keywords": [{"word": "test", "weight": 1}],
    "parts": [
      {"kind": "hold", "label": "start", "duration": 0.2, "use": {"posture": "chest", "rHandShape": "S"}},
      {"kind": "movement", "keyframes": [{"time": 0.3, "posture": {"rForearm": {"bendA": 20}}}]},
      {"kind": "part", "role": "handShape", "keyframes": [{"time": 0.2, "use": {"rHandShape": "S"}}]},
      {"kind": "gesture", "ref": "wave", "transition": 0.3},
      {"kind": "sign", "ref": "WE"},
      {"kind": "insert", "time": 0.1, "use": {"posture": "chin"}},
      {"kind": "modify", "from": 0, "to": 0.5, "add": {"head.nodA": 5}}]})");
  ASSERT_TRUE(sign.ok()) << sign.error().message;
  EXPECT_EQ(sign->parts.size(), 7u);
  EXPECT_TRUE(sign->allowsMetathesis);
  EXPECT_TRUE(sign->metadata.contains("keywords"));
  const std::string text = signToJson(*sign).dump();
  auto back = parseSign(text);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(signToJson(*back).dump(), text);
}

TEST(SignDocument, StructuralErrorsNameTheirPart) {
  auto sign =
      parseSign(R"({"format": "signwright.sign/1", "gloss": "X", "language": "ASL", "parts": [
      {"kind": "hold", "duration": 0, "use": {"posture": "chest"}},
      {"kind": "wiggle"},
      {"kind": "movement", "keyframes": [{"time": 0.5, "posture": {}}, {"time": 0.2, "posture": {}}]},
      {"kind": "part", "role": "elbowShape", "keyframes": [{"time": 0.1, "posture": {}}]},
      {"kind": "sign"},
      {"kind": "modify", "from": 0.5, "to": 0.1, "set": {"rHand.index.zzz": 1}}]})");
  ASSERT_FALSE(sign.ok());
  const std::string& m = sign.error().message;
  for (const char* expected :
       {"language: expected an ISO 639-3 code", "parts[0].duration: a hold lasts more than 0 s",
        "parts[1].kind: \"wiggle\" is not",
        "parts[2].keyframes[1] (0.2 s) must come after keyframes[0] (0.5 s)",
        "parts[3].role: expected handShape", "parts[4].ref: expected the gloss of a sign",
        "parts[5]: \"to\" comes before \"from\"",
        "parts[5].set.rHand.index.zzz: unknown DOF or field"}) {
    EXPECT_NE(m.find(expected), std::string::npos) << expected << "\n" << m;
  }
}

TEST(FlattenSign, HoldsAndMovementsBecomeOneTimelineOfSegments) {
  MapResolver resolver = makeResolver();
  auto sign = parseSign(kWe);
  ASSERT_TRUE(sign.ok());
  auto timeline = flattenSign(*sign, &resolver);
  ASSERT_TRUE(timeline.ok()) << timeline.error().message;
  ASSERT_EQ(timeline->keys.size(), 4u);
  EXPECT_DOUBLE_EQ(timeline->keys[1].time, 0.2);
  EXPECT_DOUBLE_EQ(timeline->keys[2].time, 0.6);
  EXPECT_DOUBLE_EQ(timeline->duration(), 0.8);
  ASSERT_EQ(timeline->segments.size(), 3u);
  EXPECT_EQ(timeline->segments[0].type, SegmentType::Hold);
  EXPECT_EQ(timeline->segments[1].type, SegmentType::Movement);
  EXPECT_EQ(timeline->segments[2].type, SegmentType::Hold);
  EXPECT_EQ(timeline->keys[2].source, "WE parts[1] movement 'arc'");
  EXPECT_EQ(timeline->parts.size(), 3u);
}

TEST(FlattenSign, ReportsThePartThatBreaksTheMovementHoldRules) {
  MapResolver resolver = makeResolver();
  auto sign =
      parseSign(R"({"format": "signwright.sign/1", "gloss": "BAD", "language": "ase", "parts": [
      {"kind": "hold", "duration": 0.2, "use": {"posture": "chest"}},
      {"kind": "movement", "label": "still", "keyframes": [{"time": 0.3, "use": {"posture": "chest"}}]},
      {"kind": "hold", "duration": 0.2, "use": {"posture": "side"}},
      {"kind": "movement", "keyframes": [{"time": 0, "use": {"posture": "chin"}}]},
      {"kind": "hold", "duration": 0.1, "use": {"posture": "nowhere"}}]})");
  ASSERT_TRUE(sign.ok()) << sign.error().message;
  auto timeline = flattenSign(*sign, &resolver);
  ASSERT_FALSE(timeline.ok());
  const std::string& m = timeline.error().message;
  EXPECT_NE(m.find("parts[1] (movement 'still').keyframes[0]: equals the posture before it"),
            std::string::npos)
      << m;
  EXPECT_NE(
      m.find("parts[2] (hold): holds a posture other than the one the previous part ended with"),
      std::string::npos)
      << m;
  EXPECT_NE(
      m.find("parts[3] (movement).keyframes[0].time: a movement starts from the previous posture"),
      std::string::npos)
      << m;
  EXPECT_NE(m.find("parts[4].use.posture: no posture named \"nowhere\""), std::string::npos) << m;
}

TEST(FlattenSign, NestedSignsGesturesInsertsAndModificationsRememberTheirSource) {
  MapResolver resolver = makeResolver();
  resolver.addSign(kWe);
  Gesture wave;
  wave.keyframes = {{0.0, withDof(Dof::rHand_wristAA, 15)},
                    {0.3, withDof(Dof::rHand_wristAA, -15)}};
  resolver.gestures["wave"] = wave;
  auto sign =
      parseSign(R"({"format": "signwright.sign/1", "gloss": "WE-WAVE", "language": "ase", "parts": [
      {"kind": "sign", "ref": "WE"},
      {"kind": "gesture", "ref": "wave", "transition": 0.3},
      {"kind": "insert", "time": 0.1, "use": {"posture": "chest", "facial": "happy"}},
      {"kind": "modify", "from": 0.0, "to": 0.2, "add": {"head.nodA": 10}}]})");
  ASSERT_TRUE(sign.ok()) << sign.error().message;
  auto timeline = flattenSign(*sign, &resolver);
  ASSERT_TRUE(timeline.ok()) << timeline.error().message;
  // WE: 4 keys (0, 0.2, 0.6, 0.8); insert at 0.1; wave after a 0.3 s transition: 1.1 and 1.4.
  ASSERT_EQ(timeline->keys.size(), 7u);
  EXPECT_DOUBLE_EQ(timeline->keys[1].time, 0.1);
  EXPECT_EQ(timeline->keys[1].posture[Field::head_facialID], 4);
  EXPECT_EQ(timeline->keys[1].source, "WE-WAVE parts[2] insert");
  EXPECT_EQ(timeline->keys[3].source, "WE-WAVE > WE parts[1] movement 'arc'");
  EXPECT_NEAR(timeline->keys[5].time, 1.1, 1e-12);
  EXPECT_NEAR(timeline->keys.back().time, 1.4, 1e-12);
  EXPECT_EQ(timeline->keys[5].source, "WE-WAVE parts[1] gesture");
  // The modification touched the keys between 0 and 0.2 s only.
  EXPECT_EQ(timeline->keys[0].posture[Dof::head_nodA], 10);
  EXPECT_EQ(timeline->keys[2].posture[Dof::head_nodA], 10);
  EXPECT_EQ(timeline->keys[3].posture[Dof::head_nodA], 0);
  // The composition tree lists the nested sign's parts one level deeper.
  bool nested = false;
  for (const PartSpan& span : timeline->parts)
    nested |= span.depth == 1 && span.path == "parts[0] > parts[1]";
  EXPECT_TRUE(nested);
}

TEST(FlattenSign, ASignThatIncludesItselfIsRefused) {
  MapResolver resolver = makeResolver();
  resolver.addSign(R"({"format": "signwright.sign/1", "gloss": "LOOP", "language": "ase", "parts": [
      {"kind": "hold", "duration": 0.2, "use": {"posture": "chest"}}, {"kind": "sign", "ref": "LOOP"}]})");
  auto timeline = flattenSign(resolver.signs["LOOP/ase"], &resolver);
  ASSERT_FALSE(timeline.ok());
  EXPECT_NE(timeline.error().message.find("parts[1].ref: sign LOOP includes itself"),
            std::string::npos)
      << timeline.error().message;
}

// Signs S1..S`depth`, each made of S(k-1) `uses` times; S0 is a hold, a movement and a hold of
// `hold` seconds each (a short sign by default, so that the counts come before the duration). S8
// with eight uses flattens to about 8^8 keyframes.
void addDoublingSigns(MapResolver& resolver, int depth, int uses, double hold = 0.001) {
  const std::string h = std::to_string(hold);
  resolver.addSign(R"({"format": "signwright.sign/1", "gloss": "S0", "language": "ase", "parts": [
      {"kind": "hold", "duration": )" +
                   h + R"(, "use": {"posture": "chest"}},
      {"kind": "movement", "keyframes": [{"time": 0.01, "use": {"posture": "side"}}]},
      {"kind": "hold", "duration": )" +
                   h + R"(, "use": {"posture": "side"}}]})");
  for (int k = 1; k <= depth; ++k) {
    std::string parts;
    for (int u = 0; u < uses; ++u)
      parts += std::string(u == 0 ? "" : ", ") + R"({"kind": "sign", "ref": "S)" +
               std::to_string(k - 1) + R"(", "transition": 0.01})";
    resolver.addSign(R"({"format": "signwright.sign/1", "gloss": "S)" + std::to_string(k) +
                     R"(", "language": "ase", "parts": [)" + parts + "]}");
  }
}

TEST(FlattenSign, ASignThatExpandsBeyondTheLimitsIsRefusedQuicklyNamingTheSignAndTheLimit) {
  MapResolver resolver = makeResolver();
  addDoublingSigns(resolver, 8, 8);
  const auto start = std::chrono::steady_clock::now();
  auto timeline = flattenSign(resolver.signs["S8/ase"], &resolver);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(timeline.ok());
  const std::string& message = timeline.error().message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one problem, not one per copy: " << message;
  EXPECT_EQ(message.rfind("parts: the sign S8 (ase) flattens to more than 10000 ", 0), 0u)
      << message;
  EXPECT_NE(message.find("(the limit of a sign, nested signs included)"), std::string::npos);
  EXPECT_LT(seconds, 5.0) << "stopped at the limit, not after expanding 8^8 keyframes";
  // Below the limits the same composition flattens whole: 8^3 copies of S0.
  auto small = flattenSign(resolver.signs["S3/ase"], &resolver);
  ASSERT_TRUE(small.ok()) << small.error().message;
  EXPECT_GE(small->keys.size(), 512u * 2);
  // Each limit on its own: keyframes, parts, duration.
  FlattenOptions few;
  few.maxKeys = 100;
  auto keys = flattenSign(resolver.signs["S3/ase"], &resolver, few);
  ASSERT_FALSE(keys.ok());
  EXPECT_NE(keys.error().message.find("flattens to more than 100 keyframes"), std::string::npos)
      << keys.error().message;
  few = {};
  few.maxParts = 50;
  auto parts = flattenSign(resolver.signs["S3/ase"], &resolver, few);
  ASSERT_FALSE(parts.ok());
  EXPECT_NE(parts.error().message.find("flattens to more than 50 parts"), std::string::npos)
      << parts.error().message;
}

TEST(FlattenSign, ASignLongerThanTenMinutesIsRefused) {
  MapResolver resolver = makeResolver();
  addDoublingSigns(resolver, 2, 8, 30.0);  // 64 copies of a 60 s sign
  auto timeline = flattenSign(resolver.signs["S2/ase"], &resolver);
  ASSERT_FALSE(timeline.ok());
  EXPECT_EQ(timeline.error().message,
            "parts: the sign S2 (ase) lasts longer than 600 s (the limit of a sign, nested signs "
            "included)");
  EXPECT_TRUE(flattenSign(resolver.signs["S1/ase"], &resolver).ok()) << "8 minutes pass";
}

// ---- Sentences ------------------------------------------------------------------------------

std::vector<SignTimeline> threeSigns(MapResolver& resolver) {
  resolver.addSign(kWe);
  resolver.addSign(
      R"({"format": "signwright.sign/1", "gloss": "LEARN", "language": "ase", "parts": [
      {"kind": "hold", "duration": 0.15, "use": {"posture": "chest", "rHandShape": "S"}},
      {"kind": "movement", "keyframes": [{"time": 0.4, "use": {"posture": "chin", "rHandShape": "S"}}]},
      {"kind": "hold", "duration": 0.2, "use": {"posture": "chin", "rHandShape": "S"}}]})");
  resolver.addSign(
      R"({"format": "signwright.sign/1", "gloss": "ENGLISH", "language": "ase", "allowsMetathesis": true, "parts": [
      {"kind": "hold", "duration": 0.1, "use": {"posture": "side"}},
      {"kind": "movement", "keyframes": [{"time": 0.3, "use": {"posture": "chin"}}]},
      {"kind": "hold", "duration": 0.1, "use": {"posture": "chin"}}]})");
  std::vector<SignTimeline> signs;
  for (const char* gloss : {"WE", "LEARN", "ENGLISH"}) {
    auto timeline = flattenSign(resolver.signs[std::string(gloss) + "/ase"], &resolver);
    EXPECT_TRUE(timeline.ok()) << timeline.error().message;
    signs.push_back(*timeline);
  }
  return signs;
}

bool hasStep(const SentenceTimeline& t, const std::string& process) {
  return std::any_of(t.steps.begin(), t.steps.end(),
                     [&](const ProcessStep& s) { return s.process == process; });
}

TEST(Sentence, EveryProcessCanBeSwitchedOff) {
  MapResolver resolver = makeResolver();
  const auto signs = threeSigns(resolver);
  SentenceOptions off;
  off.movementEpenthesis = off.holdDeletion = off.assimilation = off.metathesis = false;
  auto plain = composeSentence(signs, off);
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_TRUE(plain->steps.empty());
  EXPECT_EQ(plain->keys.size(), 4u + 4u + 4u);
  // Signs abut one frame apart.
  EXPECT_NEAR(plain->spans[1].end - plain->spans[1].start, 1.0 / 24.0, 1e-9);
}

TEST(Sentence, EpenthesisDurationGrowsWithTheDistanceTheHandsTravel) {
  MapResolver resolver = makeResolver();
  auto signs = threeSigns(resolver);
  SentenceOptions options;
  options.holdDeletion = options.assimilation = options.metathesis = false;
  auto result = composeSentence(signs, options);
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->spans.size(), 5u);
  EXPECT_EQ(result->spans[1].kind, SentenceSpan::Kind::Transition);
  EXPECT_EQ(result->spans[1].label, "WE -> LEARN");
  const double far = result->spans[1].end - result->spans[1].start;  // side -> chest
  // A sign that starts exactly where the previous ended gets the minimum.
  std::vector<SignTimeline> same = {signs[0], signs[0]};
  same[1].keys = {signs[0].keys.back(), signs[0].keys.back()};
  same[1].keys[1].time = 0.2;
  auto near = composeSentence(same, options);
  ASSERT_TRUE(near.ok());
  const double close = near->spans[1].end - near->spans[1].start;
  EXPECT_NEAR(close, options.epenthesis.minimumSeconds, 1e-9);
  EXPECT_GT(far, close);
  EXPECT_TRUE(hasStep(*result, "movement epenthesis"));
  // Tempo 2 halves every duration.
  options.tempo = 2.0;
  auto fast = composeSentence(signs, options);
  ASSERT_TRUE(fast.ok());
  EXPECT_NEAR(fast->duration(), result->duration() / 2.0, 1e-9);
}

TEST(Sentence, HoldDeletionDropsHoldsBetweenMovements) {
  MapResolver resolver = makeResolver();
  const auto signs = threeSigns(resolver);
  SentenceOptions options;
  options.assimilation = options.metathesis = false;
  auto result = composeSentence(signs, options);
  ASSERT_TRUE(result.ok());
  // Two borders: final holds of WE and LEARN, initial holds of LEARN and ENGLISH.
  int deletions = 0;
  for (const ProcessStep& step : result->steps) deletions += step.process == "hold deletion";
  EXPECT_EQ(deletions, 4);
  EXPECT_EQ(result->keys.size(), 12u - 4u);
}

TEST(Sentence, AssimilationAnticipatesTheNextHandShape) {
  MapResolver resolver = makeResolver();
  const auto signs = threeSigns(resolver);
  SentenceOptions options;
  options.holdDeletion = options.metathesis = false;
  auto result = composeSentence(signs, options);
  ASSERT_TRUE(result.ok());
  // WE ends with an open hand; LEARN starts with a fist: WE's last posture is halfway.
  const SentenceKey& weEnd = result->keys[3];
  EXPECT_EQ(weEnd.sign, 0);
  EXPECT_NEAR(weEnd.posture[Dof::rHand_index_mcpFE], 85.0f * 0.5f, 1e-3f);
  EXPECT_TRUE(hasStep(*result, "assimilation"));
  // Only the articulators asked for.
  options.assimilated = {Articulator::LeftHandShape};
  auto left = composeSentence(signs, options);
  ASSERT_TRUE(left.ok());
  EXPECT_EQ(left->keys[3].posture[Dof::rHand_index_mcpFE], 0.0f);
}

TEST(Sentence, MetathesisReversesASignThatAllowsIt) {
  MapResolver resolver = makeResolver();
  const auto signs = threeSigns(resolver);
  SentenceOptions options;
  options.holdDeletion = options.assimilation = false;
  // LEARN ends at the chin; ENGLISH normally starts at the side and ends at the chin: reversed, it
  // starts at the chin.
  auto result = composeSentence(signs, options);
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(hasStep(*result, "metathesis"));
  const SentenceKey& englishStart = result->keys[8];
  EXPECT_EQ(englishStart.sign, 2);
  EXPECT_TRUE(samePosture(englishStart.posture, resolver.postures["chin"]));
  options.metathesis = false;
  auto plain = composeSentence(signs, options);
  EXPECT_TRUE(samePosture(plain->keys[8].posture, resolver.postures["side"]));
}

TEST(Sentence, BorderEditsChangeOnlyTheSentence) {
  MapResolver resolver = makeResolver();
  const auto signs = threeSigns(resolver);
  SentenceOptions options;
  options.holdDeletion = options.assimilation = options.metathesis = false;
  BorderEdit duration{0, BorderEdit::Action::SetTransitionDuration, 0.5, {}, {}};
  BorderEdit drop{1, BorderEdit::Action::DeleteLeftEnd, 0.0, {}, {}};
  BorderEdit nod{1, BorderEdit::Action::ModifyRightStart, 0.0, {}, {}};
  nod.overrides.dofs.emplace_back(Dof::head_nodA, 12.0f);
  options.borderEdits = {duration, drop, nod};
  auto result = composeSentence(signs, options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_NEAR(result->spans[1].end - result->spans[1].start, 0.5, 1e-9);
  EXPECT_EQ(result->keys.size(), 11u);
  EXPECT_EQ(result->keys[7].sign, 2);
  EXPECT_EQ(result->keys[7].posture[Dof::head_nodA], 12.0f);
  // The stored signs are untouched.
  EXPECT_EQ(signs[2].keys[0].posture[Dof::head_nodA], 0.0f);
  EXPECT_EQ(signs[1].keys.size(), 4u);
  options.borderEdits = {{5, BorderEdit::Action::DeleteLeftEnd, 0.0, {}, {}}};
  EXPECT_FALSE(composeSentence(signs, options).ok());
}

int stepsAt(const SentenceTimeline& t, const std::string& process, std::size_t border) {
  return static_cast<int>(std::count_if(t.steps.begin(), t.steps.end(), [&](const ProcessStep& s) {
    return s.process == process && s.border == border;
  }));
}

TEST(Sentence, HoldDeletionSwitchedOffAtOneBorderKeepsItsHolds) {
  MapResolver resolver = makeResolver();
  const auto signs = threeSigns(resolver);
  SentenceOptions options;
  options.assimilation = options.metathesis = false;
  options.borderProcesses = {{.border = 0, .holdDeletion = false}};
  auto result = composeSentence(signs, options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(stepsAt(*result, "hold deletion", 0), 0);
  EXPECT_EQ(stepsAt(*result, "hold deletion", 1), 2);
  // WE keeps its final hold and LEARN its initial one; LEARN's final and ENGLISH's initial go.
  std::array<int, 3> keysOf{};
  for (const SentenceKey& key : result->keys) ++keysOf.at(static_cast<std::size_t>(key.sign));
  EXPECT_EQ(keysOf, (std::array<int, 3>{4, 3, 3}));
  const SentenceKey& weEnd = result->keys[3];
  EXPECT_EQ(weEnd.sign, 0);
  EXPECT_TRUE(samePosture(weEnd.posture, result->keys[2].posture));
  // Movement epenthesis off at a border: no transition movement there, so no holds dropped
  // either, while the other border keeps both.
  options.borderProcesses = {{.border = 1, .movementEpenthesis = false}};
  auto abutting = composeSentence(signs, options);
  ASSERT_TRUE(abutting.ok()) << abutting.error().message;
  EXPECT_EQ(stepsAt(*abutting, "hold deletion", 0), 2);
  EXPECT_EQ(stepsAt(*abutting, "hold deletion", 1), 0);
  EXPECT_EQ(stepsAt(*abutting, "movement epenthesis", 0), 1);
  EXPECT_EQ(stepsAt(*abutting, "movement epenthesis", 1), 0);
  EXPECT_NEAR(abutting->spans[3].end - abutting->spans[3].start, options.abuttingGapSeconds, 1e-9);
  // A process off for the whole sentence stays off at a border that switches it on.
  options.holdDeletion = false;
  options.borderProcesses = {{.border = 0, .holdDeletion = true}};
  auto none = composeSentence(signs, options);
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(hasStep(*none, "hold deletion"));
  EXPECT_FALSE(options.processesAt(0).holdDeletion);
  EXPECT_TRUE(options.processesAt(1).movementEpenthesis);
}

TEST(Sentence, MetathesisAndAssimilationSwitchPerBorder) {
  MapResolver resolver = makeResolver();
  const auto signs = threeSigns(resolver);
  SentenceOptions options;
  options.holdDeletion = false;
  auto both = composeSentence(signs, options);
  ASSERT_TRUE(both.ok());
  EXPECT_EQ(stepsAt(*both, "metathesis", 1), 1);  // ENGLISH after LEARN
  EXPECT_GT(stepsAt(*both, "assimilation", 0), 0);
  // Metathesis of sign 2 belongs to border 1.
  options.borderProcesses = {{.border = 1, .metathesis = false},
                             {.border = 0, .assimilation = false}};
  auto result = composeSentence(signs, options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_FALSE(hasStep(*result, "metathesis"));
  EXPECT_TRUE(samePosture(result->keys[8].posture, resolver.postures["side"]));
  EXPECT_EQ(stepsAt(*result, "assimilation", 0), 0);
  EXPECT_EQ(stepsAt(*result, "assimilation", 1), stepsAt(*both, "assimilation", 1));
  // WE's last posture keeps its open hand.
  EXPECT_EQ(result->keys[3].posture[Dof::rHand_index_mcpFE], 0.0f);
}

BorderEdit inBetween(std::size_t border, double fraction, const Posture& posture) {
  BorderEdit edit;
  edit.border = border;
  edit.action = BorderEdit::Action::InsertInBetween;
  edit.value = fraction;
  edit.posture = posture;
  return edit;
}

TEST(Sentence, AnInBetweenIsAKeyOfItsTransition) {
  MapResolver resolver = makeResolver();
  const auto signs = threeSigns(resolver);
  SentenceOptions options;
  options.holdDeletion = options.assimilation = options.metathesis = false;
  auto plain = composeSentence(signs, options);
  ASSERT_TRUE(plain.ok());
  const Posture nod = withDof(Dof::head_nodA, 10.0f);
  options.borderEdits = {inBetween(0, 0.5, nod)};
  auto result = composeSentence(signs, options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->keys.size(), plain->keys.size() + 1);
  const SentenceKey& key = result->keys[4];
  EXPECT_EQ(key.source, "in-between 0.5 of WE -> LEARN");
  EXPECT_EQ(key.sign, 0);
  EXPECT_EQ(key.posture[Dof::head_nodA], 10.0f);
  const SentenceSpan& transition = result->spans[1];
  ASSERT_EQ(transition.kind, SentenceSpan::Kind::Transition);
  EXPECT_NEAR(key.time, (transition.start + transition.end) / 2.0, 1e-12);
  EXPECT_EQ(stepsAt(*result, "in-between", 0), 1);
  for (std::size_t k = 1; k < result->keys.size(); ++k)
    EXPECT_GT(result->keys[k].time, result->keys[k - 1].time) << k;
  // Two in-betweens given in any order play in the order of their fractions, within the
  // duration a border edit sets.
  const Posture turn = withDof(Dof::head_turnA, 20.0f);
  options.borderEdits = {inBetween(1, 0.75, turn),
                         inBetween(1, 0.25, nod),
                         {1, BorderEdit::Action::SetTransitionDuration, 0.4, {}, {}}};
  auto two = composeSentence(signs, options);
  ASSERT_TRUE(two.ok()) << two.error().message;
  const SentenceSpan& second = two->spans[3];
  EXPECT_NEAR(second.end - second.start, 0.4, 1e-12);
  const SentenceKey& first = two->keys[8];
  const SentenceKey& then = two->keys[9];
  EXPECT_EQ(first.sign, 1);
  EXPECT_NEAR(first.time, second.start + 0.1, 1e-12);
  EXPECT_EQ(first.posture[Dof::head_nodA], 10.0f);
  EXPECT_NEAR(then.time, second.start + 0.3, 1e-12);
  EXPECT_EQ(then.posture[Dof::head_turnA], 20.0f);
  EXPECT_EQ(two->keys[10].sign, 2);
}

TEST(Sentence, AnInBetweenLengthensTheEpenthesisByItsDetour) {
  MapResolver resolver = makeResolver();
  const auto signs = threeSigns(resolver);
  SentenceOptions options;
  options.holdDeletion = options.assimilation = options.metathesis = false;
  options.epenthesis.maximumSeconds = 10.0;
  auto plain = composeSentence(signs, options);
  ASSERT_TRUE(plain.ok());
  // WE ends at the side and LEARN starts at the chest: passing the chin is a detour.
  options.borderEdits = {inBetween(0, 0.5, resolver.postures["chin"])};
  auto detour = composeSentence(signs, options);
  ASSERT_TRUE(detour.ok());
  EXPECT_GT(detour->spans[1].end - detour->spans[1].start,
            plain->spans[1].end - plain->spans[1].start + 1e-3);
  // Without epenthesis the in-between goes into the abutting gap, which it does not lengthen.
  options.borderProcesses = {{.border = 0, .movementEpenthesis = false}};
  auto abutting = composeSentence(signs, options);
  ASSERT_TRUE(abutting.ok()) << abutting.error().message;
  EXPECT_NEAR(abutting->spans[1].end - abutting->spans[1].start, options.abuttingGapSeconds, 1e-12);
  EXPECT_NEAR(abutting->keys[4].time, abutting->spans[1].start + options.abuttingGapSeconds / 2,
              1e-12);
  options.abuttingGapSeconds = 0.0;
  auto none = composeSentence(signs, options);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("border 0: the transition lasts 0 s"), std::string::npos)
      << none.error().message;
}

TEST(Sentence, BadInBetweensAndBorderProcessesAreRefused) {
  MapResolver resolver = makeResolver();
  const auto signs = threeSigns(resolver);
  auto refused = [&signs](const SentenceOptions& options, const std::string& why) {
    auto result = composeSentence(signs, options);
    ASSERT_FALSE(result.ok()) << why;
    EXPECT_NE(result.error().message.find(why), std::string::npos) << result.error().message;
  };
  const Posture neutral = Posture::neutral();
  for (double fraction : {0.0, 1.0, 1.5, -0.25, std::nan("")}) {
    SentenceOptions options;
    options.borderEdits = {inBetween(0, fraction, neutral)};
    refused(options, "sentence: border 0: an in-between lies inside its transition");
  }
  SentenceOptions twice;
  twice.borderEdits = {inBetween(1, 0.5, neutral), inBetween(1, 0.5, neutral)};
  refused(twice, "sentence: border 1: two in-betweens at 0.5 of the transition");
  SentenceOptions far;
  far.borderEdits = {inBetween(2, 0.5, neutral)};
  refused(far, "sentence: border 2 does not exist (3 signs have 2 borders)");
  SentenceOptions processes;
  processes.borderProcesses = {{.border = 7}};
  refused(processes, "sentence: border 7 does not exist");
  processes.borderProcesses = {{.border = 1, .holdDeletion = false}, {.border = 1}};
  refused(processes, "sentence: border 1: its processes are given more than once");
}

}  // namespace
}  // namespace signwright
