// Posture documents (signwright.posture/1): bytes and structured inputs (fuzz_generate.hpp).
#include <cstdint>

#include "fuzz_generate.hpp"
#include "signwright/kernel/posture_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace signwright;
  static const std::string seed = postureToJson(Posture::neutral()).dump(1);
  fuzz::readAndWriteAgain(
      fuzz::structuredDocument(data, size, seed),
      [](const std::string& text) { return parsePosture(text); },
      [](const Posture& posture) { return postureToJson(posture).dump(); }, "posture");
  return 0;
}
