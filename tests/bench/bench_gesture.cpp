// Gesture sampling and sentence composition. Budgets (issue 6): sampling including the hand
// constraint solver <= 4 us per posture; flattening a 10-sign sentence <= 1 ms.
#include <map>
#include <random>

#include <benchmark/benchmark.h>

#include "signwright/kernel/gesture_sampler.hpp"
#include "signwright/kernel/sentence.hpp"
#include "signwright/kernel/sign_document.hpp"

namespace {

using namespace signwright;

Posture randomPosture(std::mt19937& rng) {
  Posture posture = Posture::neutral();
  for (std::size_t i = 0; i < kDofCount; ++i) {
    const DofInfo& info = dofTable()[i];
    if (info.unit != Unit::Degree) continue;
    std::uniform_real_distribution<float> value(info.min * 0.5f, info.max * 0.5f);
    posture.dofs[i] = value(rng);
  }
  return posture;
}

Gesture randomGesture(std::size_t keys) {
  std::mt19937 rng(42);
  Gesture gesture;
  for (std::size_t k = 0; k < keys; ++k)
    gesture.keyframes.push_back({0.4 * static_cast<double>(k), randomPosture(rng)});
  return gesture;
}

void BM_SampleGesture(benchmark::State& state) {
  auto track = GestureTrack::build(randomGesture(8));
  Posture out = Posture::neutral();
  GestureSampleJob job{&*track, 0.0, &out};
  double t = 0.0;
  for (auto _ : state) {
    job.time = t;
    job.Run();
    benchmark::DoNotOptimize(out.dofs.data());
    t += 1.0 / 24.0;
    if (t > track->endTime()) t = 0.0;
  }
}
BENCHMARK(BM_SampleGesture);

// Ten signs of five parts each (hold, movement, hold, movement, hold) resolved through a resolver,
// flattened and composed with every phonological process on.
class BenchResolver : public LexiconResolver {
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

void BM_FlattenTenSignSentence(benchmark::State& state) {
  std::mt19937 rng(7);
  BenchResolver resolver;
  std::vector<SignDocument> documents;
  for (int p = 0; p < 30; ++p) resolver.postures["p" + std::to_string(p)] = randomPosture(rng);
  for (int h = 0; h < 10; ++h) {
    HandConfiguration shape{};
    for (float& angle : shape) angle = std::uniform_real_distribution<float>(0.0f, 40.0f)(rng);
    resolver.hands["h" + std::to_string(h)] = shape;
  }
  for (int s = 0; s < 10; ++s) {
    const std::string a = "p" + std::to_string(s * 3), b = "p" + std::to_string(s * 3 + 1),
                      c = "p" + std::to_string(s * 3 + 2);
    const std::string hand = "h" + std::to_string(s);
    const std::string text = R"({"format": "signwright.sign/1", "gloss": "S)" + std::to_string(s) +
                             R"(", "language": "ase", "parts": [
      {"kind": "hold", "duration": 0.15, "use": {"posture": ")" +
                             a + R"(", "rHandShape": ")" + hand + R"("}},
      {"kind": "movement", "keyframes": [{"time": 0.3, "use": {"posture": ")" +
                             b + R"(", "rHandShape": ")" + hand + R"("}}]},
      {"kind": "hold", "duration": 0.1, "use": {"posture": ")" +
                             b + R"(", "rHandShape": ")" + hand + R"("}},
      {"kind": "movement", "keyframes": [{"time": 0.3, "use": {"posture": ")" +
                             c + R"(", "rHandShape": ")" + hand + R"("}}]},
      {"kind": "hold", "duration": 0.15, "use": {"posture": ")" +
                             c + R"(", "rHandShape": ")" + hand + R"("}}]})";
    documents.push_back(*parseSign(text));
  }
  for (auto _ : state) {
    std::vector<SignTimeline> signs;
    signs.reserve(documents.size());
    for (const SignDocument& document : documents)
      signs.push_back(*flattenSign(document, &resolver));
    auto sentence = composeSentence(signs);
    benchmark::DoNotOptimize(sentence.ok());
  }
}
BENCHMARK(BM_FlattenTenSignSentence)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
