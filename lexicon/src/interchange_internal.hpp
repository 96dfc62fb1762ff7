#pragma once
// What the import reads from a lexicon document besides its content.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/lexicon/interchange.hpp"

namespace signwright::lexicon {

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
