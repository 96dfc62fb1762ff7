// Text documents (signwright.text/1): bytes and structured inputs (fuzz_generate.hpp).
#include <cstdint>

#include "fuzz_generate.hpp"
#include "signwright/kernel/text_document.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace signwright;
  static const std::string seed = R"({"format": "signwright.text/1", "language": "ase",
    "paragraphs": [{"sentences": [{"tokens": [{"sign": "HELLO"}, {"sign": "NAME"},
    {"fingerspell": "BOB"}]}, {"tokens": [{"sign": "WE"}, {"sign": "LEARN"}],
    "borders": [{"holdDeletion": false}]}]}]})";
  fuzz::readAndWriteAgain(
      fuzz::structuredDocument(data, size, seed),
      [](const std::string& text) { return parseText(text); },
      [](const TextDocument& document) { return textToJson(document).dump(); }, "text");
  return 0;
}
