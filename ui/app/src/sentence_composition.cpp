#include "signwright/app/sentence_composition.hpp"

#include <sstream>

namespace signwright::app {

std::vector<std::string> sentenceGlosses(const std::vector<std::string>& texts) {
  std::vector<std::string> glosses;
  for (const std::string& text : texts) {
    std::istringstream words(text);
    std::string word;
    while (words >> word) glosses.push_back(word);
  }
  return glosses;
}

Result<SignTimeline> signTimeline(const LexiconResolver& names, const std::string& gloss,
                                  const std::string& language) {
  auto document = names.sign(gloss, language);
  if (!document) {
    return Error{"no sign " + gloss + " in " + language + " (try 'signwright lexicon search')"};
  }
  auto timeline = flattenSign(*document, &names);
  if (!timeline) {
    std::istringstream lines(timeline.error().message);
    std::string line, message;
    while (std::getline(lines, line))
      message += (message.empty() ? "" : "\n") + gloss + ": " + line;
    return Error{message};
  }
  return timeline;
}

Result<SentenceTimeline> composeSentence(const LexiconResolver& names,
                                         const std::vector<std::string>& glosses,
                                         const std::string& language,
                                         const SentenceOptions& options) {
  std::vector<SignTimeline> signs;
  signs.reserve(glosses.size());
  for (const std::string& gloss : glosses) {
    auto timeline = signTimeline(names, gloss, language);
    if (!timeline) return timeline.error();
    signs.push_back(std::move(timeline).value());
  }
  return signwright::composeSentence(signs, options);
}

}  // namespace signwright::app
