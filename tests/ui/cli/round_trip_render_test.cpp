// `signwright render` as a reader of the round trip (round_trip_test.cpp has the other readers):
// each writer of postures, gestures and signs has its output drawn, one exported entry of each
// kind included. Drawing takes about a second a document, so the exported entries are represented
// by one of each kind here; the readers without OpenGL take all of them.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "round_trip_documents.hpp"
#include "run_command.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

TEST(RoundTripRender, RenderReadsEveryWriterOfPosturesGesturesAndSigns) {
  RoundTripScratch scratch;
  const std::vector<WrittenDocument> documents = writeEveryDocument(scratch);
  std::set<std::string> exportedKinds;
  int drawn = 0;
  for (std::size_t i = 0; i < documents.size(); ++i) {
    const WrittenDocument& document = documents[i];
    if (document.kind != "posture" && document.kind != "gesture" && document.kind != "sign")
      continue;
    const bool exported = document.writer.rfind("lexicon export", 0) == 0;
    if (exported && !exportedKinds.insert(document.kind).second) continue;
    SCOPED_TRACE("written by " + document.writer);
    const fs::path file = scratch.save("render-" + std::to_string(i) + ".json", document.text);
    std::vector<std::string> args = {
        "render", file.string(),
        "--size", "64x48",
        "--out",  (scratch.directory() / ("image-" + std::to_string(i) + ".png")).string(),
        "--json"};
    if (document.kind != "posture") args.insert(args.end(), {"--time", "0.2"});
    const auto result = scratch.run(args);
    EXPECT_EQ(result.exitCode, 0) << result.err;
    if (result.exitCode == 0) {
      EXPECT_EQ(Json::parse(result.out)["images"].size(), 1u);
      ++drawn;
    }
  }
  EXPECT_EQ(exportedKinds.size(), 3u) << "an exported posture, gesture and sign";
  EXPECT_GE(drawn, 12);
}

}  // namespace
}  // namespace signwright::test
