#pragma once
// Sentences from the lexicon: the signs a person names by gloss, each flattened from the lexicon
// into a timeline, joined by the kernel's sentence composition (transitions, hold deletion,
// assimilation, metathesis: kernel/sentence.hpp). The command line's `sentence` and `sign show`
// use it, and so will the editor's writing panel.

#include <string>
#include <vector>

#include "signwright/kernel/posture_reference.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/kernel/sentence.hpp"
#include "signwright/kernel/sign_document.hpp"

namespace signwright::app {

// The glosses of sentence texts ("WE LEARN ENGLISH"): their words, split on white space.
std::vector<std::string> sentenceGlosses(const std::vector<std::string>& texts);

// The sign `gloss` of `language` (ISO 639-3) from `names`, flattened into a timeline. The error's
// lines each begin with the gloss, or say the lexicon has no such sign.
Result<SignTimeline> signTimeline(const LexiconResolver& names, const std::string& gloss,
                                  const std::string& language);

// The sentence of `glosses`: each sign's timeline (signTimeline), joined with `options`.
Result<SentenceTimeline> composeSentence(const LexiconResolver& names,
                                         const std::vector<std::string>& glosses,
                                         const std::string& language,
                                         const SentenceOptions& options);

}  // namespace signwright::app
