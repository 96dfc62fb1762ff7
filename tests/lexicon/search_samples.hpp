#pragma once
// The lexicon the search suites search (search_test.cpp on SQLite, search_backends.cpp on both
// backends), and the answers as short texts. `Store` is a Lexicon or a LexiconStore.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lexicon_test_support.hpp"

namespace signwright::lexicon::test {

template <typename Store>
void addSearchSign(Store& lexicon, const std::string& gloss, std::vector<SignWord> words,
                   std::vector<Notation> notations = {}, const std::string& language = "ase") {
  SignEntry sign = sampleSign(gloss);
  sign.language = language;
  sign.document["language"] = language;
  sign.words = std::move(words);
  sign.notations = std::move(notations);
  auto id = lexicon.add(sign);
  ASSERT_TRUE(id) << gloss << ": " << (id ? "" : id.error().message);
}

// Two sign languages, two postures, the hands 5 and B, and EASY, SIMPLE, HARD, SIGN, SIGN-NAME
// (ase) and LEICHT (gsg) with keywords, related words and a SignWriting code.
template <typename Store>
void addSearchSamples(Store& lexicon) {
  ASSERT_TRUE(lexicon.addSignLanguage({"ase", "American Sign Language"}));
  ASSERT_TRUE(lexicon.addSignLanguage({"gsg", "German Sign Language"}));
  ASSERT_TRUE(lexicon.add(samplePosture("neutral", 0, 0)));
  ASSERT_TRUE(lexicon.add(samplePosture("chest", 20, 90)));
  HandConfigurationEntry five = sampleHand("5");
  five.notations = {{"signwriting", "S14c20"}, {"stokoe", "5"}};
  ASSERT_TRUE(lexicon.add(five));
  ASSERT_TRUE(lexicon.add(sampleHand("B")));
  addSearchSign(lexicon, "EASY",
                {{"easy", WordRelation::Keyword, 1.0},
                 {"simple", WordRelation::Keyword, 0.6},
                 {"hard", WordRelation::Antonym, 0.7}},
                {{"signwriting", "M518x529S14c20481x471S14c28501x485"}});
  addSearchSign(lexicon, "SIMPLE",
                {{"simple", WordRelation::Keyword, 1.0}, {"plain", WordRelation::Keyword, 0.5}});
  addSearchSign(lexicon, "HARD",
                {{"hard", WordRelation::Keyword, 1.0},
                 {"difficult", WordRelation::Keyword, 0.9},
                 {"easy", WordRelation::Antonym, 0.7}});
  addSearchSign(lexicon, "SIGN",
                {{"sign", WordRelation::Keyword, 1.0}, {"signature", WordRelation::Related, 0.4}});
  addSearchSign(lexicon, "SIGN-NAME", {{"signature", WordRelation::Keyword, 0.9}});
  addSearchSign(lexicon, "LEICHT", {{"easy", WordRelation::Keyword, 1.0}}, {}, "gsg");
}

template <typename Store>
std::vector<std::string> searchGlosses(Store& lexicon, const std::string& query,
                                       const SearchOptions& options = {}) {
  auto hits = lexicon.search(query, options);
  EXPECT_TRUE(hits) << hits.error().message;
  std::vector<std::string> list;
  if (hits) {
    for (const SearchHit& hit : *hits) list.push_back(hit.gloss);
  }
  return list;
}

// "text>entry" per candidate ("simple>" when several entries carry the text).
template <typename Store>
std::vector<std::string> completionTexts(Store& lexicon, const std::string& prefix,
                                         const CompletionOptions& options = {}) {
  auto candidates = lexicon.complete(prefix, options);
  EXPECT_TRUE(candidates) << candidates.error().message;
  std::vector<std::string> list;
  if (candidates) {
    for (const Completion& c : *candidates) list.push_back(c.text + ">" + c.entryName);
  }
  return list;
}

}  // namespace signwright::lexicon::test
