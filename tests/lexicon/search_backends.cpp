// Full-text search and autocomplete on both backends (the SQLite lexicon and the shared one on
// PostgreSQL): what is found, in which order, and how choosing a candidate changes the order.
#include <algorithm>

#include "backend_fixture.hpp"
#include "search_samples.hpp"

namespace signwright::lexicon::test {
namespace {

class LexiconSearchBackends : public BackendTest {
 protected:
  void SetUp() override {
    BackendTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    addSearchSamples(*lexicon_);
  }
};

TEST_P(LexiconSearchBackends, FindsByGlossKeywordRelatedWordAndNotation) {
  EXPECT_EQ(searchGlosses(*lexicon_, "plain"), (std::vector<std::string>{"SIMPLE"}));
  EXPECT_EQ(searchGlosses(*lexicon_, "difficult"), (std::vector<std::string>{"HARD"}));
  const auto signature = searchGlosses(*lexicon_, "signature");
  EXPECT_EQ(signature, (std::vector<std::string>{"SIGN-NAME", "SIGN"}))
      << "a keyword outranks a related word";
  EXPECT_EQ(searchGlosses(*lexicon_, "S14c20"), (std::vector<std::string>{"EASY"}))
      << "a SignWriting symbol inside the sign";
  EXPECT_EQ(searchGlosses(*lexicon_, "diff*"), (std::vector<std::string>{"HARD"}))
      << "a prefix with *";
  EXPECT_TRUE(searchGlosses(*lexicon_, "nothing-like-this").empty());
}

TEST_P(LexiconSearchBackends, RanksTheGlossAndHeavierWordsFirst) {
  // SIMPLE is glossed "simple" and has it as a full keyword; EASY has it at weight 0.6.
  EXPECT_EQ(searchGlosses(*lexicon_, "simple"), (std::vector<std::string>{"SIMPLE", "EASY"}));
  // HARD: gloss and keyword; EASY only has it as an antonym.
  EXPECT_EQ(searchGlosses(*lexicon_, "hard"), (std::vector<std::string>{"HARD", "EASY"}));
  auto hits = *lexicon_->search("simple");
  EXPECT_GT(hits[0].score, hits[1].score);
}

TEST_P(LexiconSearchBackends, FiltersBySignLanguageAndLimits) {
  SearchOptions gsg;
  gsg.language = "gsg";
  EXPECT_EQ(searchGlosses(*lexicon_, "easy", gsg), (std::vector<std::string>{"LEICHT"}));
  SearchOptions one;
  one.limit = 1;
  EXPECT_EQ(searchGlosses(*lexicon_, "easy", one).size(), 1u);
  EXPECT_FALSE(lexicon_->search("  * ")) << "no words";
}

TEST_P(LexiconSearchBackends, ChoosingASignRaisesItsSearchScore) {
  const double before = (*lexicon_->search("signature"))[1].score;
  auto candidates = *lexicon_->complete("sign");
  const auto sign = std::find_if(candidates.begin(), candidates.end(),
                                 [](const Completion& c) { return c.entryName == "SIGN"; });
  ASSERT_NE(sign, candidates.end());
  ASSERT_TRUE(lexicon_->choose(sign->id));
  const auto hits = *lexicon_->search("signature");
  const auto after =
      std::find_if(hits.begin(), hits.end(), [](const SearchHit& h) { return h.gloss == "SIGN"; });
  ASSERT_NE(after, hits.end());
  EXPECT_GT(after->score, before);
}

TEST_P(LexiconSearchBackends, CompletesGlossesKeywordsAndNotationCodesByPrefix) {
  // Ranked by weight: glosses and full keywords (1.0), the keyword "signature" (0.9), then the
  // keyword "simple", which SIMPLE (1.0) and EASY (0.6) share: one candidate of both, weighing
  // their mean and leading to no single sign.
  EXPECT_EQ(completionTexts(*lexicon_, "si"),
            (std::vector<std::string>{"SIMPLE>SIMPLE", "SIGN>SIGN", "sign>SIGN",
                                      "SIGN-NAME>SIGN-NAME", "signature>SIGN-NAME", "simple>"}));
  const Completion simple = (*lexicon_->complete("si")).back();
  EXPECT_EQ(simple.source, CompletionSource::Keyword);
  EXPECT_EQ(simple.entries, 2);
  EXPECT_EQ(simple.entryId, 0);
  EXPECT_DOUBLE_EQ(simple.weight, 0.8);
  const Completion hard = (*lexicon_->complete("difficult")).front();
  EXPECT_EQ(hard.entries, 1);
  EXPECT_EQ(hard.entryId, (*lexicon_->sign("HARD", "ase"))->id);
  EXPECT_EQ(completionTexts(*lexicon_, "SIM"), completionTexts(*lexicon_, "sim"))
      << "case does not matter";
  EXPECT_EQ(completionTexts(*lexicon_, "S14c"), (std::vector<std::string>{"S14c20>5"}));
  EXPECT_EQ(completionTexts(*lexicon_, "M518"),
            (std::vector<std::string>{"M518x529S14c20481x471S14c28501x485>EASY"}));
  EXPECT_EQ(completionTexts(*lexicon_, "d"), (std::vector<std::string>{"difficult>HARD"}));
  EXPECT_TRUE(completionTexts(*lexicon_, "zz").empty());
  EXPECT_FALSE(lexicon_->complete(""));
}

TEST_P(LexiconSearchBackends, CompletionFiltersByKindLanguageAndLimit) {
  CompletionOptions hands;
  hands.kind = EntryKind::HandConfiguration;
  EXPECT_EQ(completionTexts(*lexicon_, "5", hands), (std::vector<std::string>{"5>5", "5>5"}))
      << "name and Stokoe code";
  CompletionOptions gsg;
  gsg.language = "gsg";
  EXPECT_EQ(completionTexts(*lexicon_, "e", gsg), (std::vector<std::string>{"easy>LEICHT"}));
  CompletionOptions two;
  two.limit = 2;
  EXPECT_EQ(completionTexts(*lexicon_, "s", two).size(), 2u);
}

TEST_P(LexiconSearchBackends, ChoosingACandidateRanksItHigherAndIsRemembered) {
  auto candidates = *lexicon_->complete("sim");
  ASSERT_EQ(candidates.back().text, "simple");
  const std::int64_t simple = candidates.back().id;
  ASSERT_TRUE(lexicon_->choose(simple));
  auto after = *lexicon_->complete("sim");
  EXPECT_EQ(after.front().id, simple) << "0.8 + 1 use ranks above 1.0";
  EXPECT_EQ(after.front().uses, 1);
  EXPECT_DOUBLE_EQ(after.front().score, 1.8);
  // The short-prefix indexes see the same ranking.
  EXPECT_EQ((*lexicon_->complete("s")).front().id, simple);
  EXPECT_EQ((*lexicon_->complete("si")).front().id, simple);

  auto reopened = reopen();
  ASSERT_TRUE(reopened);
  EXPECT_EQ((*reopened->complete("simp")).front().id, simple) << "stored, not kept in memory";
  EXPECT_EQ((*reopened->sign("EASY", "ase"))->uses, 0) << "the text leads to two signs";
  EXPECT_EQ((*reopened->sign("SIMPLE", "ase"))->uses, 0);
  EXPECT_FALSE(reopened->choose(987654)) << "no such candidate";
}

// A text several entries carry is one candidate; it follows the entries as they come and go.
TEST_P(LexiconSearchBackends, ASharedTextIsOneCandidateThatFollowsItsEntries) {
  auto simpleCandidate = [this]() -> std::optional<Completion> {
    const std::vector<Completion> candidates = lexicon_->complete("simple").value();
    const auto keyword =
        std::find_if(candidates.begin(), candidates.end(),
                     [](const Completion& c) { return c.source == CompletionSource::Keyword; });
    if (keyword == candidates.end()) return std::nullopt;
    return *keyword;
  };
  ASSERT_TRUE(lexicon_->choose(simpleCandidate()->id));
  addSearchSign(*lexicon_, "PLAIN", {{"simple", WordRelation::Keyword, 0.2}});
  EXPECT_EQ(simpleCandidate()->entries, 3);
  EXPECT_DOUBLE_EQ(simpleCandidate()->weight, 0.6) << "(1.0 + 0.6 + 0.2) / 3";
  EXPECT_EQ(simpleCandidate()->uses, 1);

  ASSERT_TRUE(lexicon_->remove(EntryKind::Sign, (*lexicon_->sign("SIMPLE", "ase"))->id));
  auto easy = **lexicon_->sign("EASY", "ase");
  easy.words.erase(std::remove_if(easy.words.begin(), easy.words.end(),
                                  [](const SignWord& w) { return w.word == "simple"; }),
                   easy.words.end());
  ASSERT_TRUE(lexicon_->update(easy));
  const auto left = simpleCandidate();
  ASSERT_TRUE(left);
  EXPECT_EQ(left->entries, 1);
  EXPECT_EQ(left->entryId, (*lexicon_->sign("PLAIN", "ase"))->id);
  EXPECT_EQ(left->entryName, "PLAIN");
  EXPECT_NEAR(left->weight, 0.2, 1e-12);
  EXPECT_EQ(left->uses, 1) << "learnt while an entry carried it";
  ASSERT_TRUE(lexicon_->choose(left->id));
  EXPECT_EQ((*lexicon_->sign("PLAIN", "ase"))->uses, 1) << "now it leads to PLAIN alone";

  ASSERT_TRUE(lexicon_->remove(EntryKind::Sign, (*lexicon_->sign("PLAIN", "ase"))->id));
  EXPECT_FALSE(simpleCandidate()) << "gone with its last entry";
}

SIGNWRIGHT_BOTH_BACKENDS(LexiconSearchBackends);

}  // namespace
}  // namespace signwright::lexicon::test
