#pragma once
// What the import reads from a lexicon document besides its content, and what the readers of a
// document's value (interchange_read.cpp) and of its text (interchange_stream.cpp) share.

#include <cstddef>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/json_reader.hpp"
#include "signwright/lexicon/interchange.hpp"

namespace signwright::lexicon {

// The top-level lists, in the order their problems are reported.
inline constexpr std::string_view kLists[] = {"signLanguages", "handConfigurations", "postures",
                                              "facialSignals", "gestures",           "signs"};

// The members of a sign entry that are the lexicon's, not its document's.
inline constexpr std::string_view kSignMetadata[] = {
    "notations", "keywords", "related", "relatedSigns", "note", "source", "approximation", "id"};

// The list named `key`, an index into kLists.
std::optional<std::size_t> listIndex(std::string_view key);

// Calls `use(entries, origins)` with list `list` of `content` and the origins of its entries.
template <typename Use>
void withList(std::size_t list, LexiconContent& content, Use use) {
  auto& origins = content.origins;
  switch (list) {
    case 0:
      return use(content.signLanguages, origins.signLanguages);
    case 1:
      return use(content.handConfigurations, origins.handConfigurations);
    case 2:
      return use(content.postures, origins.postures);
    case 3:
      return use(content.facialSignals, origins.facialSignals);
    case 4:
      return use(content.gestures, origins.gestures);
    default:
      return use(content.signs, origins.signs);
  }
}

// Reads entry `index` of the top-level list `list` into `content`. `owned` is the entry itself when
// it may be taken apart: the sign and gesture documents are then moved out of it, not copied.
void readEntry(std::size_t list, const nlohmann::ordered_json& value, nlohmann::ordered_json* owned,
               std::size_t index, JsonProblems& problems, LexiconContent& content);

// The document's own fields: format, description and source (the lists aside), and no others.
void checkDocumentFields(const nlohmann::ordered_json& document, JsonProblems& problems);

// readLexiconText that also gives the text of each sign entry, in the order of content.signs
// (views into `text`; empty for an entry whose text is not known). `signTexts` stays empty when
// the document was read by the slower parser that tells where it is not JSON.
Result<LexiconContent> readLexiconText(std::string_view text, std::string& problems,
                                       std::vector<std::string_view>* signTexts);

// The document of a sign entry written as JSON (the entry's text, which must be valid JSON)
// without the lexicon's own members, and without white space: what the entry's `document`
// dumps to, but with its strings and numbers as written. Nothing when that cannot be told from
// the text alone (a member given twice, a key written with an escape).
std::optional<std::string> signDocumentText(std::string_view entry);

}  // namespace signwright::lexicon
