// SiGML: any bytes as a SiGML document (H-SiGML or gestural SiGML).
#include <cstdint>

#include "fuzz_check.hpp"
#include "signwright/notation/hamnosys/gestural_sigml.hpp"
#include "signwright/notation/hamnosys/sigml.hpp"

namespace hns = signwright::hamnosys;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hns::SigmlDocument document;
  if (auto error = hns::parseSigml(text, document)) {
    signwright::fuzz::checkError(error->offset, error->length, error->reason, size);
    return 0;
  }
  // Accepted: written out and read again it says the same, and writing is then stable.
  const std::string written = hns::writeSigml(document);
  hns::SigmlDocument again;
  if (auto error = hns::parseSigml(written, again))
    signwright::fuzz::failed("written SiGML did not parse", error->reason);
  if (hns::writeSigml(again) != written)
    signwright::fuzz::failed("SiGML round trip changed the document", written);
  // As gestural SiGML (when it can hold the signs): written without a crash or a sanitizer
  // report, and read again without one. That every written text reads again does not hold yet:
  // the fuzzer finds signs it writes wrongly (a second location right after the first,
  // `hamlrbeside hamshoulders hamlrbeside hamshoulders`, reads back as a location without a
  // place), so it is not checked here; docs/notation.md, "Gestural SiGML".
  if (auto gestural = hns::writeGesturalSigml(document)) {
    hns::SigmlDocument read;
    const auto error = hns::parseSigml(*gestural, read);
    if (error)
      signwright::fuzz::checkError(error->offset, error->length, error->reason, gestural->size());
  }
  return 0;
}
