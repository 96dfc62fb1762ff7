// What Signwright writes, it reads back: every document a `signwright` command writes is read by
// every command that reads that kind of document, with the same meaning. One table of writers, one
// of readers per kind; each writer's output goes to each reader of its kind. Values exactly on the
// schema's limits and every entry exported from the default lexicon are among the documents.
// Rendering is a reader too: tests/ui/cli/round_trip_render_test.cpp (label render) feeds it the
// same documents.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "round_trip_documents.hpp"
#include "run_command.hpp"
#include "signwright/kernel/dof.hpp"
#include "signwright/kernel/gesture.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// The largest difference between two postures' DOFs (degrees or metres), and where.
std::pair<float, std::string> largestDifference(const Posture& a, const Posture& b) {
  float largest = 0.0f;
  std::string where = "none";
  for (std::size_t i = 0; i < kDofCount; ++i) {
    const float d = std::fabs(a.dofs[i] - b.dofs[i]);
    if (d > largest) {
      largest = d;
      where = std::string(dofInfo(static_cast<Dof>(i)).path);
    }
  }
  return {largest, where};
}

Posture postureOf(const std::string& text) {
  auto posture = parsePosture(text);
  if (!posture) ADD_FAILURE() << posture.error().message << "\n" << text.substr(0, 400);
  return posture ? *posture : Posture::neutral();
}

// ---- Readers, by kind ------------------------------------------------------------------------

struct Reader {
  std::string name;
  // Runs the reader on the document in `file`; fails the test (with the writer named by the
  // trace) when the reader refuses it or changes its meaning.
  std::function<void(RoundTripScratch&, const WrittenDocument&, const fs::path& file)> read;
};

void expectOk(const CommandResult& result, const std::string& reader) {
  EXPECT_EQ(result.exitCode, 0) << reader << " refused it:\n" << result.err;
}

std::vector<Reader> postureReaders() {
  return {
      {"posture fk --json",
       [](RoundTripScratch& s, const WrittenDocument& d, const fs::path& file) {
         const auto result = s.run({"posture", "fk", "--json", file.string()});
         expectOk(result, "posture fk");
         if (result.exitCode != 0) return;
         // Same meaning: the posture read back is the posture written, to the float.
         const auto [difference, where] =
             largestDifference(postureOf(d.text), postureOf(result.out));
         EXPECT_EQ(difference, 0.0f) << "posture fk changed " << where;
       }},
      {"posture solve",
       [](RoundTripScratch& s, const WrittenDocument& d, const fs::path& file) {
         const auto result = s.run({"posture", "solve", file.string()});
         expectOk(result, "posture solve");
         if (result.exitCode != 0 || !d.solved) return;
         // A posture the solver wrote is natural already: solving it again leaves it.
         const auto [difference, where] =
             largestDifference(postureOf(d.text), postureOf(result.out));
         EXPECT_LE(difference, 0.01f) << "solving again moved " << where;
       }},
      {"posture reach",
       [](RoundTripScratch& s, const WrittenDocument&, const fs::path& file) {
         expectOk(s.run({"posture", "reach", file.string(), "--palm", "-0.03,0.72,0.17"}),
                  "posture reach");
       }},
      {"notation transcribe",
       [](RoundTripScratch& s, const WrittenDocument&, const fs::path& file) {
         for (const char* system : {"stokoe", "hamnosys", "signwriting"}) {
           const auto result = s.run({"notation", "transcribe", "--system", system, file.string()});
           expectOk(result, std::string("notation transcribe --system ") + system);
         }
       }},
  };
}

std::vector<Reader> gestureReaders() {
  return {
      {"gesture frames --json",
       [](RoundTripScratch& s, const WrittenDocument& d, const fs::path& file) {
         const auto result = s.run({"gesture", "frames", "--json", file.string()});
         expectOk(result, "gesture frames");
         if (result.exitCode != 0) return;
         const auto frames = Json::parse(result.out);
         EXPECT_EQ(frames["keyframes"], Json::parse(d.text)["keyframes"].size());
       }},
      {"gesture sample",
       [](RoundTripScratch& s, const WrittenDocument& d, const fs::path& file) {
         // At the last keyframe's time; the sample is a posture document.
         const auto keyframes = Json::parse(d.text)["keyframes"];
         const double end = keyframes.back()["time"].get<double>();
         const auto result =
             s.run({"gesture", "sample", file.string(), "--time", std::to_string(end)});
         expectOk(result, "gesture sample");
         if (result.exitCode == 0) {
           EXPECT_TRUE(parsePosture(result.out).ok()) << result.out;
         }
       }},
      {"gesture promote",
       [](RoundTripScratch& s, const WrittenDocument& d, const fs::path& file) {
         const auto keyframes = Json::parse(d.text)["keyframes"];
         if (keyframes.size() < 2) return;
         const double middle =
             (keyframes[0]["time"].get<double>() + keyframes[1]["time"].get<double>()) / 2.0;
         const auto result =
             s.run({"gesture", "promote", file.string(), "--time", std::to_string(middle)});
         expectOk(result, "gesture promote");
         if (result.exitCode != 0) return;
         const auto promoted = Json::parse(result.out);
         EXPECT_EQ(promoted["keyframes"].size(), keyframes.size() + 1);
         // What the entry carried along (a note, a source) is kept.
         for (const char* key : {"note", "source", "approximation"}) {
           if (Json::parse(d.text).contains(key)) {
             EXPECT_TRUE(promoted.contains(key)) << key << " lost";
           }
         }
       }},
  };
}

std::vector<Reader> signReaders() {
  return {
      {"notation transcribe",
       [](RoundTripScratch& s, const WrittenDocument&, const fs::path& file) {
         for (const char* system : {"stokoe", "hamnosys", "signwriting"}) {
           const auto result = s.run({"notation", "transcribe", "--system", system, file.string()});
           expectOk(result, std::string("notation transcribe --system ") + system);
           EXPECT_NE(result.out.find_first_not_of(" \n"), std::string::npos)
               << system << ": no notation";
         }
       }}};
}

std::vector<Reader> lexiconReaders() {
  return {
      {"lexicon import", [](RoundTripScratch& s, const WrittenDocument& d, const fs::path& file) {
         const std::string fresh = s.fresh("imported.sqlite").string();
         ASSERT_EQ(s.runWith(fresh, {"lexicon", "init", "--empty"}).exitCode, 0);
         expectOk(s.runWith(fresh, {"lexicon", "import", file.string()}), "lexicon import");
         if (d.writer != "lexicon export") return;
         // Same meaning: the imported lexicon exports the same document.
         const auto again = s.runWith(fresh, {"lexicon", "export"});
         ASSERT_EQ(again.exitCode, 0) << again.err;
         EXPECT_EQ(again.out, d.text) << "the export of the import differs";
       }}};
}

std::vector<Reader> calibrationReaders() {
  return {{"capture --calibration",
           [](RoundTripScratch& s, const WrittenDocument&, const fs::path& file) {
             const auto result = s.run({"capture", "--device", "sim:5dt", "--seconds", "0.3",
                                        "--calibration", file.string(), "--json"});
             expectOk(result, "capture --calibration");
             if (result.exitCode != 0) return;
             EXPECT_EQ(Json::parse(result.out)["calibration"], file.string());
           }}};
}

std::vector<Reader> notationReaders(const std::string& system) {
  return {
      {"notation validate, parse, seed",
       [system](RoundTripScratch& s, const WrittenDocument& d, const fs::path&) {
         expectOk(s.run({"notation", "validate", "--system", system, "-"}, d.text),
                  "notation validate");
         expectOk(s.run({"notation", "parse", "--system", system, "--json", "-"}, d.text),
                  "notation parse");
         const auto seeded = s.run({"notation", "seed", "--system", system, "-"}, d.text);
         expectOk(seeded, "notation seed");
       }},
      {"notation convert (there and back)",
       [system](RoundTripScratch& s, const WrittenDocument& d, const fs::path&) {
         // Each encoding the system has, and back to the one the text was in: the same text.
         std::vector<std::string> encodings;
         if (system == "hamnosys") encodings = {"names", "unicode", "sigml"};
         if (system == "signwriting") encodings = {"swu", "fsw"};
         if (encodings.empty()) return;
         const auto parsed =
             s.run({"notation", "parse", "--system", system, "--json", "-"}, d.text);
         ASSERT_EQ(parsed.exitCode, 0) << parsed.err;
         const Json document = Json::parse(parsed.out);
         const std::string original = document["encoding"];
         // Plain HamNoSys has no place for a SiGML sign's gloss and non-manual part: the
         // conversion says it leaves them out, and only SiGML keeps them.
         bool onlySigml = false;
         if (system == "hamnosys") {
           for (const Json& sign : document["signs"])
             onlySigml = onlySigml || !sign.value("gloss", std::string()).empty() ||
                         !sign.value("nonManual", Json()).is_null();
         }
         for (const std::string& encoding : encodings) {
           if (onlySigml && encoding != "sigml") {
             const auto lossy =
                 s.run({"notation", "convert", "--system", system, "--to", encoding, "-"}, d.text);
             expectOk(lossy, "notation convert --to " + encoding);
             EXPECT_NE(lossy.err.find("left out"), std::string::npos) << lossy.err;
             EXPECT_NE(lossy.err.find("signs[0].gloss"), std::string::npos) << lossy.err;
             EXPECT_NE(lossy.err.find("signs[0].nonManual"), std::string::npos) << lossy.err;
             continue;
           }
           const auto there =
               s.run({"notation", "convert", "--system", system, "--to", encoding, "-"}, d.text);
           expectOk(there, "notation convert --to " + encoding);
           EXPECT_EQ(there.err.find("left out"), std::string::npos)
               << "a conversion that keeps everything says it left something out: " << there.err;
           const auto back =
               s.run({"notation", "convert", "--system", system, "--to", original, "-"}, there.out);
           expectOk(back, "notation convert back to " + original);
           std::string expected = d.text;
           while (!expected.empty() && expected.back() == '\n') expected.pop_back();
           std::string got = back.out;
           while (!got.empty() && got.back() == '\n') got.pop_back();
           EXPECT_EQ(got, expected) << "by way of " << encoding;
         }
       }}};
}

std::map<std::string, std::vector<Reader>> readersByKind() {
  return {{"posture", postureReaders()},
          {"gesture", gestureReaders()},
          {"sign", signReaders()},
          {"lexicon", lexiconReaders()},
          {"calibration", calibrationReaders()},
          {"stokoe", notationReaders("stokoe")},
          {"hamnosys", notationReaders("hamnosys")},
          {"signwriting", notationReaders("signwriting")}};
}

// ---- The table -------------------------------------------------------------------------------

TEST(RoundTrip, EveryWrittenDocumentIsReadByEveryReaderOfItsKind) {
  RoundTripScratch scratch;
  const std::vector<WrittenDocument> documents = writeEveryDocument(scratch);
  const auto readers = readersByKind();
  std::map<std::string, int> perKind;
  for (std::size_t i = 0; i < documents.size(); ++i) {
    const WrittenDocument& document = documents[i];
    SCOPED_TRACE("written by " + document.writer + " (" + document.kind + ")");
    const auto found = readers.find(document.kind);
    ASSERT_NE(found, readers.end()) << "no readers listed for " << document.kind;
    const fs::path file = scratch.save("document-" + std::to_string(i) + ".json", document.text);
    for (const Reader& reader : found->second) {
      SCOPED_TRACE("read by " + reader.name);
      reader.read(scratch, document, file);
    }
    ++perKind[document.kind];
  }
  // Every kind has writers in the table, the exported entries among them.
  for (const auto& [kind, readerList] : readers) {
    EXPECT_GT(perKind[kind], 0) << "no writer of " << kind << " in the table";
  }
  EXPECT_GE(perKind["sign"], 28) << "every default sign as exported";
  EXPECT_GE(perKind["posture"], 69) << "every default posture as exported";
}

// Documents no command reads yet are still JSON, so that other programs can.
TEST(RoundTrip, ReportsWithoutAReaderAreJson) {
  RoundTripScratch scratch;
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"gesture", "frames", "--json", "-"},
                                             {"sentence", "WE LEARN ENGLISH", "--json"},
                                             {"sign", "show", "LEARN", "--json"},
                                             {"lexicon", "stats", "--json"}}) {
    const auto result = scratch.run(args, args[0] == "gesture" ? kExampleGestureWithNames : "");
    ASSERT_EQ(result.exitCode, 0) << args[0] << ": " << result.err;
    EXPECT_FALSE(Json::parse(result.out, nullptr, false).is_discarded()) << args[0];
  }
}

}  // namespace
}  // namespace signwright::test
