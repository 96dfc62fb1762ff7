#pragma once
// The documents of the round-trip contract (round_trip_test.cpp): every kind a `signwright`
// command writes, made by the real commands in a scratch folder with a copy of the default
// lexicon.
#include <filesystem>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace signwright::test {

// A scratch folder: the user lexicon (XDG_DATA_HOME) inside it and a copy of the default lexicon
// that the commands use (--db).
class RoundTripScratch {
 public:
  RoundTripScratch();
  ~RoundTripScratch();
  RoundTripScratch(const RoundTripScratch&) = delete;
  RoundTripScratch& operator=(const RoundTripScratch&) = delete;

  const std::filesystem::path& directory() const { return directory_; }
  const std::string& lexicon() const { return lexicon_; }
  // `signwright --db LEXICON ARGS...`
  CommandResult run(const std::vector<std::string>& args, const std::string& input = "") const;
  CommandResult runWith(const std::string& lexicon, const std::vector<std::string>& args,
                        const std::string& input = "") const;
  std::filesystem::path save(const std::string& name, const std::string& text) const;
  // A path in the folder that does not exist yet.
  std::filesystem::path fresh(const std::string& name);

 private:
  std::filesystem::path directory_;
  std::string lexicon_;
  int fresh_ = 0;
};

// The example gesture of docs/formats.md: an inline posture, and one built from names of the
// default lexicon.
inline constexpr const char* kExampleGestureWithNames = R"({
  "format": "signwright.gesture/1",
  "name": "wave",
  "interpolation": "smooth",
  "keyframes": [
    {"time": 0.0, "posture": {"rShoulder": {"raiseA": 40}}},
    {"time": 0.5, "use": {"posture": "right-neutral-space", "rHandShape": "5",
                          "set": {"rHand.wristAA": 15}}}
  ]
})";

struct WrittenDocument {
  std::string kind;  // posture, gesture, sign, lexicon, calibration, stokoe, hamnosys, signwriting
  std::string writer;  // the command (and entry) it came from
  std::string text;
  bool solved = false;  // the writer solved its hands (the constraint solver already ran)
};

// Runs every writer: posture solve (of a posture on its limits), posture reach, posture fk,
// gesture sample and promote, capture (gesture, posture, hand shape), calibrate, notation seed,
// transcribe and convert, lexicon export and every entry it exported. Fails the test (and leaves
// the writer out) when a writer fails.
std::vector<WrittenDocument> writeEveryDocument(RoundTripScratch& scratch);

// Postures with every DOF at its lower, or at its upper, limit as the schema prints it
// (`posture schema --json`).
std::vector<WrittenDocument> postureDocumentsOnTheLimits(const RoundTripScratch& scratch);

}  // namespace signwright::test
