#pragma once
// Notation -> posture -> notation through the real parts: the system's reader, the seeder (hand
// shapes from the lexicon, arms by inverse kinematics), sign flattening, forward kinematics, the
// describer and the system's writer.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "signwright/lexicon/interchange.hpp"
#include "signwright/notation/bridge/phonology.hpp"

namespace signwright::test {

struct NotationCodec {
  std::string system;
  std::function<Result<notation::SignDescription>(std::string_view,
                                                  const notation::HandShapeCatalog&)>
      describe;
  std::function<Result<std::string>(const notation::SignDescription&)> write;
};
std::vector<NotationCodec> notationCodecs();

struct RoundTrip {
  std::string gloss;
  std::string original;
  std::string transcribed;
  std::string failure;  // empty when hand shape and location survived
};

RoundTrip roundTrip(const NotationCodec& codec, const notation::HandShapeCatalog& catalog,
                    const std::string& gloss, const std::string& text);

lexicon::LexiconContent readLexiconFile(const std::filesystem::path& path);

}  // namespace signwright::test
