// Sign documents (signwright.sign/1), read and flattened: bytes and structured inputs
// (fuzz_generate.hpp). The resolver answers the document itself for every sign it names: under
// the gloss asked for (a sign that uses another one uses itself: refused), or, for inputs of odd
// length, under a gloss of its own, so that a sign using another one twice expands to 2^16
// copies 16 levels deep (stopped by the flattening limits).
#include <cstdint>

#include "fuzz_generate.hpp"
#include "signwright/kernel/sign_document.hpp"

namespace {

using namespace signwright;

// Every sign named is `self` under the name asked for; postures and shapes are unknown.
class SelfResolver : public LexiconResolver {
 public:
  SelfResolver(const SignDocument& self, bool expand) : self_(self), expand_(expand) {}
  std::optional<Posture> posture(std::string_view name) const override {
    if (name == "neutral") return Posture::neutral();
    return std::nullopt;
  }
  std::optional<HandConfiguration> handConfiguration(std::string_view) const override {
    return std::nullopt;
  }
  ThumbContacts handContacts(std::string_view) const override { return 0; }
  std::optional<PostureOverrides> facialSignal(std::string_view) const override {
    return std::nullopt;
  }
  std::optional<Gesture> gesture(std::string_view) const override { return Gesture::makeDefault(); }
  std::optional<SignDocument> sign(std::string_view gloss,
                                   std::string_view language) const override {
    SignDocument named = self_;
    named.gloss = std::string(gloss) + (expand_ ? "'" : "");
    named.language = std::string(language);
    return named;
  }

 private:
  const SignDocument& self_;
  bool expand_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string seed = R"({"format": "signwright.sign/1", "gloss": "TWICE",
    "language": "bsl", "parts": [
      {"kind": "hold", "use": {"posture": "neutral"}, "duration": 0.2},
      {"kind": "sign", "ref": "OTHER"}, {"kind": "sign", "ref": "OTHER"},
      {"kind": "gesture", "ref": "wave", "transition": 0.1}]})";
  const auto sign = fuzz::readAndWriteAgain(
      fuzz::structuredDocument(data, size, seed),
      [](const std::string& text) { return parseSign(text); },
      [](const SignDocument& read) { return signToJson(read).dump(); }, "sign");
  if (!sign) return 0;
  const SelfResolver resolver(*sign, size % 2 == 1);
  const FlattenOptions limits;
  auto timeline = flattenSign(*sign, &resolver, limits);
  if (!timeline) {
    fuzz::checkProblems(timeline.error().message);
    return 0;
  }
  if (timeline->keys.size() > limits.maxKeys || timeline->parts.size() > limits.maxParts + 1 ||
      timeline->duration() > limits.maxDuration)
    fuzz::failed("sign", "flattened beyond the limits");
  return 0;
}
