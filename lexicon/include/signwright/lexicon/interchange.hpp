#pragma once
// The lexicon interchange document, "signwright.lexicon/1": a whole lexicon (or part of one) as
// JSON text that people can review and share. docs/lexicon.md describes every field.
//
// Reading checks each entry on its own (types, ranges, names, the embedded posture, gesture and
// sign documents' formats); Lexicon::importDocument then checks the references between entries
// and against the database. Problems name their JSON path ("signs[3].keywords[0].weight: ...").

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/result.hpp"
#include "signwright/lexicon/entries.hpp"

namespace signwright::lexicon {

inline constexpr std::string_view kLexiconFormat = "signwright.lexicon/1";

struct LexiconContent {
  std::vector<SignLanguage> signLanguages;
  std::vector<HandConfigurationEntry> handConfigurations;
  std::vector<PostureEntry> postures;
  std::vector<FacialSignalEntry> facialSignals;
  std::vector<GestureEntry> gestures;
  std::vector<SignEntry> signs;

  // Where each entry stood in the document it was read from, for messages ("signs[7]"). Empty
  // when the content was built in code: then an entry's path is its index.
  struct Origins {
    std::vector<std::size_t> signLanguages, handConfigurations, postures, facialSignals, gestures,
        signs;
  } origins;

  // Appends `other` (and its origins, when both have them).
  void append(LexiconContent&& other);
};

// Reads a document; each problem is appended to `problems` (one per line). An entry whose name
// (or gloss and language) could not be read is left out; the others are returned even when some
// of their fields had problems, so that their names and references can be checked too and every
// problem reported at once. The content is only fit to use when `problems` stays empty.
LexiconContent readLexiconDocument(const nlohmann::ordered_json& document, std::string& problems);
// The same for a document the caller gives up: the sign and gesture documents are moved out of it
// instead of copied.
LexiconContent readLexiconDocument(nlohmann::ordered_json&& document, std::string& problems);
// The same for JSON text, read while it is parsed (the document is never held as one JSON value,
// which took most of the time and memory of reading a large one). Fails only when the text is not
// JSON; the problems and the content are then as readLexiconDocument gives them.
Result<LexiconContent> readLexiconText(std::string_view text, std::string& problems);
// All or nothing: the content, or every problem.
Result<LexiconContent> parseLexiconDocument(std::string_view text);

nlohmann::ordered_json writeLexiconDocument(const LexiconContent& content);

// Parts of the document, for tools that handle single entries (the editor's copy and paste).
nlohmann::ordered_json handConfigurationToJson(const HandConfigurationEntry& entry);
nlohmann::ordered_json postureEntryToJson(const PostureEntry& entry);
nlohmann::ordered_json facialSignalToJson(const FacialSignalEntry& entry);
nlohmann::ordered_json gestureEntryToJson(const GestureEntry& entry);
nlohmann::ordered_json signEntryToJson(const SignEntry& entry);

// A hand configuration as the hand part of a posture document ({"thumb": {...}, "index": ...}),
// only the angles that differ from zero.
nlohmann::ordered_json handAnglesToJson(const HandConfiguration& angles);

}  // namespace signwright::lexicon
