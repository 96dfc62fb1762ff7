// Lexicon interchange documents (signwright.lexicon/1) as `lexicon import` reads them, before
// anything is written: bytes and structured inputs (fuzz_generate.hpp).
#include <cstdint>

#include "fuzz_generate.hpp"
#include "signwright/kernel/json_reader.hpp"
#include "signwright/lexicon/interchange.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string seed = R"({"format": "signwright.lexicon/1",
    "signLanguages": [{"code": "bsl", "name": "British Sign Language"}],
    "handConfigurations": [{"name": "flat", "hand": {"index": {"mcpFE": 0}},
      "notations": {"stokoe": "B"}}],
    "signs": [{"format": "signwright.sign/1", "gloss": "A", "language": "bsl",
      "parts": [{"kind": "hold", "use": {"posture": "neutral"}, "duration": 0.2}],
      "notations": {"hamnosys": "\ue001"}, "keywords": ["a"]}]})";
  const std::string text = signwright::fuzz::structuredDocument(data, size, seed);
  // As Lexicon::importText: the limits of every document first, then the streaming reader.
  if (auto problem = signwright::jsonLimitProblem(text, {.maxBytes = 0})) {
    signwright::fuzz::checkProblems(*problem);
    return 0;
  }
  std::string problems;
  auto content = signwright::lexicon::readLexiconText(text, problems);
  if (!content) {
    signwright::fuzz::checkProblems(content.error().message);
    return 0;
  }
  if (!problems.empty()) signwright::fuzz::checkProblems(problems);
  return 0;
}
