#include "round_trip_documents.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <nlohmann/json.hpp>

namespace signwright::test {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

RoundTripScratch::RoundTripScratch() {
  std::string pattern = (fs::temp_directory_path() / "signwright-round-trip-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  directory_ = pattern;
  ::setenv("XDG_DATA_HOME", (directory_ / "data").c_str(), 1);
  lexicon_ = (directory_ / "lexicon.sqlite").string();
  fs::copy_file(SIGNWRIGHT_BINARY_DIR "/share/signwright/default-lexicon.sqlite", lexicon_);
}

RoundTripScratch::~RoundTripScratch() {
  ::unsetenv("XDG_DATA_HOME");
  std::error_code ec;
  fs::remove_all(directory_, ec);
}

CommandResult RoundTripScratch::run(const std::vector<std::string>& args,
                                    const std::string& input) const {
  return runWith(lexicon_, args, input);
}

CommandResult RoundTripScratch::runWith(const std::string& lexicon,
                                        const std::vector<std::string>& args,
                                        const std::string& input) const {
  std::vector<std::string> all{"--db", lexicon};
  all.insert(all.end(), args.begin(), args.end());
  return runSignwright(all, input);
}

fs::path RoundTripScratch::save(const std::string& name, const std::string& text) const {
  const fs::path path = directory_ / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

fs::path RoundTripScratch::fresh(const std::string& name) {
  return directory_ / (std::to_string(++fresh_) + "-" + name);
}

std::vector<WrittenDocument> postureDocumentsOnTheLimits(const RoundTripScratch& scratch) {
  const auto schema = scratch.run({"posture", "schema", "--json"});
  EXPECT_EQ(schema.exitCode, 0) << schema.err;
  std::vector<WrittenDocument> documents;
  if (schema.exitCode != 0) return documents;
  const Json dofs = Json::parse(schema.out)["dofs"];
  for (const char* limit : {"min", "max"}) {
    // Set by path: "rHand.index.pipFE" or "center[1]".
    Json document{{"format", "signwright.posture/1"}};
    for (const Json& dof : dofs) {
      std::string path = dof["path"];
      Json* node = &document;
      std::size_t start = 0;
      for (std::size_t dot = path.find('.'); dot != std::string::npos;
           start = dot + 1, dot = path.find('.', start)) {
        node = &(*node)[path.substr(start, dot - start)];
      }
      const std::string leaf = path.substr(start);
      const auto bracket = leaf.find('[');
      if (bracket == std::string::npos) {
        (*node)[leaf] = dof[limit];
      } else {
        Json& array = (*node)[leaf.substr(0, bracket)];
        if (!array.is_array()) array = Json::array({0, 0, 0});
        array[std::stoul(leaf.substr(bracket + 1))] = dof[limit];
      }
    }
    documents.push_back({"posture", std::string("every DOF at its ") + limit, document.dump(2)});
  }
  return documents;
}

std::vector<WrittenDocument> writeEveryDocument(RoundTripScratch& scratch) {
  std::vector<WrittenDocument> documents;
  auto add = [&](const std::string& kind, const std::string& writer, const CommandResult& result,
                 bool solved = false) {
    EXPECT_EQ(result.exitCode, 0) << writer << " failed:\n" << result.err;
    if (result.exitCode == 0) documents.push_back({kind, writer, result.out, solved});
  };

  // Postures: on the schema's limits, and what each writer of postures makes of them.
  for (const WrittenDocument& onLimits : postureDocumentsOnTheLimits(scratch)) {
    documents.push_back(onLimits);
    add("posture", "posture solve (" + onLimits.writer + ")",
        scratch.run({"posture", "solve", "-"}, onLimits.text), true);
  }
  add("posture", "posture solve (thumb mcpAA on its limit)",
      scratch.run({"posture", "solve", "-"},
                  R"({"format":"signwright.posture/1","rHand":{"thumb":{"mcpAA":4.35}}})"),
      true);
  add("posture", "posture reach (no input: the neutral posture)",
      scratch.run({"posture", "reach", "--palm", "-0.03,0.72,0.17"}));
  add("posture", "posture fk --json",
      scratch.run({"posture", "fk", "--json", "-"},
                  R"({"format":"signwright.posture/1","rForearm":{"bendA":90}})"));

  // Gestures, and the postures sampled from them.
  const fs::path gesture = scratch.save("names.gesture.json", kExampleGestureWithNames);
  add("posture", "gesture sample",
      scratch.run({"gesture", "sample", gesture.string(), "--time", "0.25"}), true);
  add("gesture", "gesture promote",
      scratch.run({"gesture", "promote", gesture.string(), "--time", "0.25", "--set",
                   "rHand.index.pipFE=40"}));

  // A glove: a gesture, a posture and a hand shape (a lexicon document), and a calibration.
  add("gesture", "capture", scratch.run({"capture", "--device", "sim:5dt", "--seconds", "0.4"}),
      true);
  add("posture", "capture --as posture",
      scratch.run({"capture", "--device", "sim:5dt", "--seconds", "0.3", "--as", "posture"}), true);
  add("lexicon", "capture --as handshape",
      scratch.run({"capture", "--device", "sim:5dt", "--seconds", "0.3", "--as", "handshape"}));
  {
    const fs::path calibration = scratch.fresh("calibration.json");
    const auto result = scratch.run({"calibrate", "--device", "sim:5dt", "--hold", "0.2",
                                     "--no-save", "--out", calibration.string()});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    std::ifstream file(calibration);
    std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (result.exitCode == 0) documents.push_back({"calibration", "calibrate --out", text});
  }

  // Notations: seeded signs, transcriptions and conversions.
  const std::vector<std::pair<std::string, std::string>> texts = {
      {"stokoe", "l/Bt/x"},
      {"hamnosys", "hamflathand,hamextfingeru,hampalml,hamchest,hamtouch"},
      {"signwriting", "M518x529S14c20481x471S27106503x489"}};
  for (const auto& [system, text] : texts) {
    add("sign", "notation seed --system " + system,
        scratch.run({"notation", "seed", "--system", system, "--gloss", "SEEDED", "-"}, text));
  }
  add("hamnosys", "notation convert --to unicode",
      scratch.run({"notation", "convert", "--system", "hamnosys", "--to", "unicode", "-"},
                  texts[1].second));
  add("hamnosys", "notation convert --to sigml",
      scratch.run({"notation", "convert", "--system", "hamnosys", "--to", "sigml", "-"},
                  texts[1].second));
  add("hamnosys", "notation convert --to sigml (a non-manual part and a gloss)",
      scratch.run({"notation", "convert", "--system", "hamnosys", "--to", "sigml", "-"},
                  R"(<sigml><hns_sign gloss="A"><hamnosys_nonmanual><hnm_eyebrows tag="RB"/>)"
                  R"(</hamnosys_nonmanual><hamnosys_manual><hamflathand/><hamextfingeru/>)"
                  R"(<hampalml/></hamnosys_manual></hns_sign></sigml>)"));
  add("signwriting", "notation convert --to swu",
      scratch.run({"notation", "convert", "--system", "signwriting", "--to", "swu", "-"},
                  texts[2].second));

  // The lexicon as exported, and every entry of it taken out on its own.
  const auto exported = scratch.run({"lexicon", "export"});
  add("lexicon", "lexicon export", exported);
  if (exported.exitCode == 0) {
    const Json lexicon = Json::parse(exported.out);
    for (const Json& sign : lexicon["signs"]) {
      documents.push_back(
          {"sign", "lexicon export: sign " + sign["gloss"].get<std::string>(), sign.dump(2)});
    }
    for (const Json& entry : lexicon["gestures"]) {
      documents.push_back({"gesture", "lexicon export: gesture " + entry["name"].get<std::string>(),
                           entry.dump(2)});
    }
    for (const Json& entry : lexicon["postures"]) {
      documents.push_back({"posture", "lexicon export: posture " + entry["name"].get<std::string>(),
                           entry["posture"].dump(2)});
    }
  }

  // Transcriptions of a sign of the lexicon, in each system.
  const fs::path learn = scratch.save("learn.sign.json", [&] {
    if (exported.exitCode != 0) return std::string("{}");
    const Json lexicon = Json::parse(exported.out);
    for (const Json& sign : lexicon["signs"])
      if (sign["gloss"] == "LEARN") return sign.dump(2);
    return std::string("{}");
  }());
  for (const auto& [system, text] : texts) {
    add(system, "notation transcribe --system " + system + " (LEARN)",
        scratch.run({"notation", "transcribe", "--system", system, learn.string()}));
  }
  return documents;
}

}  // namespace signwright::test
