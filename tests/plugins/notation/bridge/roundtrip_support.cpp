#include "roundtrip_support.hpp"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "signwright/notation/hamnosys/motion.hpp"
#include "signwright/notation/signwriting/motion.hpp"
#include "signwright/notation/stokoe/motion.hpp"

namespace signwright::test {

std::vector<NotationCodec> notationCodecs() {
  return {
      {"stokoe",
       [](std::string_view t, const notation::HandShapeCatalog& c) {
         return stokoe::describe(t, c);
       },
       [](const notation::SignDescription& d) { return stokoe::write(d); }},
      {"hamnosys",
       [](std::string_view t, const notation::HandShapeCatalog& c) {
         return hamnosys::describe(t, c);
       },
       [](const notation::SignDescription& d) {
         return hamnosys::write(d, hamnosys::Encoding::Unicode);
       }},
      {"signwriting",
       [](std::string_view t, const notation::HandShapeCatalog& c) {
         return signwriting::describe(t, c);
       },
       [](const notation::SignDescription& d) {
         return signwriting::write(d, signwriting::Encoding::Fsw);
       }},
  };
}

RoundTrip roundTrip(const NotationCodec& codec, const notation::HandShapeCatalog& catalog,
                    const std::string& gloss, const std::string& text) {
  RoundTrip result{gloss, text, "", ""};
  auto before = codec.describe(text, catalog);
  if (!before) {
    result.failure = "read: " + before.error().message;
    return result;
  }
  auto sign = notation::seedSign(*before, catalog, gloss);
  if (!sign) {
    result.failure = "seed: " + sign.error().message;
    return result;
  }
  auto keys = notation::signKeys(*sign, nullptr);
  if (!keys) {
    result.failure = "flatten: " + keys.error().message;
    return result;
  }
  const notation::SignDescription described =
      notation::describeMotion(*keys, catalog, codec.system);
  auto written = codec.write(described);
  if (!written) {
    result.failure = "write: " + written.error().message;
    return result;
  }
  result.transcribed = *written;
  auto after = codec.describe(*written, catalog);
  if (!after) {
    result.failure = "read back: " + after.error().message;
    return result;
  }
  const auto* shapeBefore = catalog.byCode(codec.system, before->dominant.handShapeCode);
  const auto* shapeAfter = catalog.byCode(codec.system, after->dominant.handShapeCode);
  // A hand shape survives as its own configuration or as one with the same joint angles (a letter's
  // configuration that repeats another shape: the ASL 2 is the V hand, written S10e and S10f).
  const bool sameShape = shapeBefore && shapeAfter &&
                         (shapeBefore == shapeAfter || shapeBefore->angles == shapeAfter->angles);
  if (!sameShape) {
    result.failure = "hand shape " + before->dominant.handShapeCode + " came back as " +
                     after->dominant.handShapeCode;
  } else if (before->dominant.location != after->dominant.location) {
    result.failure = "location " + std::string(notation::locationName(before->dominant.location)) +
                     " came back as " +
                     std::string(notation::locationName(after->dominant.location));
    // The seed's note says when the arm could not reach the location: the usual cause.
    if (sign->contains("note")) result.failure += " (" + sign->at("note").get<std::string>() + ")";
  }
  return result;
}

lexicon::LexiconContent readLexiconFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  auto content = lexicon::parseLexiconDocument(text.str());
  EXPECT_TRUE(content.ok()) << path << ": " << (content.ok() ? "" : content.error().message);
  return content.ok() ? std::move(content).value() : lexicon::LexiconContent{};
}

}  // namespace signwright::test
