// Full-text search and autocomplete on a real SQLite lexicon: the full-text index's own check and
// the writing candidates (search and autocomplete on both backends are search_backends.cpp).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <map>
#include <random>
#include <tuple>

#include "lexicon_test_support.hpp"
#include "search_samples.hpp"

namespace signwright::lexicon::test {
namespace {

class LexiconSearch : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = dir_ / "lexicon.sqlite";
    lexicon_.emplace(createLexicon(path_));
    addSearchSamples(*lexicon_);
  }

  std::vector<std::string> writing(const std::string& typed, const std::string& language = "ase") {
    SignCandidateOptions options;
    options.language = language;
    auto found = lexicon_->signCandidates(typed, options);
    EXPECT_TRUE(found) << found.error().message;
    std::vector<std::string> list;
    static const char* const kSources[] = {"", "gloss", "keyword", "related", "notation"};
    if (found) {
      for (const SignCandidate& c : *found) {
        list.push_back(c.gloss + " " + kSources[static_cast<int>(c.source)] +
                       (c.exact ? "=" : " ") + c.text +
                       (c.uses > 0 ? " *" + std::to_string(c.uses) : ""));
      }
    }
    return list;
  }

  TempDir dir_;
  std::filesystem::path path_;
  std::optional<Lexicon> lexicon_;
};

// Search and autocomplete on both backends: search_backends.cpp. Here what only the SQLite
// lexicon has: its full-text index's own check, writing candidates.

// Each change of a sign takes its old terms out of the full-text index and puts the new ones in.
TEST_F(LexiconSearch, TheFullTextIndexFollowsEveryChangeOfASign) {
  EXPECT_EQ(fullTextIndexProblem(path_), "");
  auto hard = **lexicon_->sign("HARD", "ase");
  hard.words = {{"tough", WordRelation::Keyword, 1.0}, {"rigid", WordRelation::Related, 0.5}};
  hard.notations = {{"stokoe", "X"}, {"signwriting", "M518x529S20500490x490"}};
  ASSERT_TRUE(lexicon_->update(hard));
  EXPECT_EQ(searchGlosses(*lexicon_, "tough"), (std::vector<std::string>{"HARD"}));
  EXPECT_EQ(searchGlosses(*lexicon_, "S20500"), (std::vector<std::string>{"HARD"}))
      << "a symbol of its new code";
  EXPECT_TRUE(searchGlosses(*lexicon_, "difficult").empty())
      << "its old keyword is gone from the index";
  EXPECT_EQ(fullTextIndexProblem(path_), "");

  ASSERT_TRUE(lexicon_->remove(EntryKind::Sign, hard.id));
  EXPECT_TRUE(searchGlosses(*lexicon_, "tough").empty());
  EXPECT_EQ(fullTextIndexProblem(path_), "");

  LexiconContent content;  // replace by import, with a new sign beside it
  auto easy = **lexicon_->sign("EASY", "ase");
  easy.words = {{"effortless", WordRelation::Keyword, 1.0}};
  content.signs = {easy, sampleSign("CALM")};
  ImportOptions replace;
  replace.replace = true;
  ASSERT_TRUE(lexicon_->importContent(content, replace));
  EXPECT_EQ(searchGlosses(*lexicon_, "effortless"), (std::vector<std::string>{"EASY"}));
  EXPECT_EQ(searchGlosses(*lexicon_, "calm"), (std::vector<std::string>{"CALM"}));
  EXPECT_EQ(fullTextIndexProblem(path_), "");
}

TEST_F(LexiconSearch, WritingCandidatesComeByGlossWordsAndNotationsAndFollowEveryChange) {
  using List = std::vector<std::string>;
  // SIMPLE by its gloss; EASY by its keyword "simple", a text two signs carry.
  EXPECT_EQ(writing("simple"), (List{"SIMPLE gloss=SIMPLE", "EASY keyword simple"}));
  // EASY by its antonym "hard", a related word.
  EXPECT_EQ(writing("HARD"), (List{"HARD gloss=HARD", "EASY related hard"}));
  EXPECT_EQ(writing("signa"), (List{"SIGN-NAME keyword signature", "SIGN related signature"}));
  EXPECT_EQ(writing("m518x529"), (List{"EASY notation M518x529S14c20481x471S14c28501x485"}));
  EXPECT_EQ(writing("leicht", "gsg"), (List{"LEICHT gloss=LEICHT"}));
  EXPECT_TRUE(writing("leicht").empty());
  // Related words are not autocomplete texts.
  EXPECT_EQ(completionTexts(*lexicon_, "signa"), (List{"signature>SIGN-NAME"}));

  // Picks rank within a source, never across.
  auto sign = **lexicon_->sign("SIGN", "ase");
  auto name = **lexicon_->sign("SIGN-NAME", "ase");
  EXPECT_EQ(writing("sig"), (List{"SIGN gloss SIGN", "SIGN-NAME gloss SIGN-NAME"}));
  ASSERT_TRUE(lexicon_->addSignUses({{name.id, 2}}));
  EXPECT_EQ(writing("sig"), (List{"SIGN-NAME gloss SIGN-NAME *2", "SIGN gloss SIGN"}));
  ASSERT_TRUE(lexicon_->addSignUses({{sign.id, 3}}));
  EXPECT_EQ(writing("signa"),
            (List{"SIGN-NAME keyword signature *2", "SIGN related signature *3"}));
  EXPECT_FALSE(lexicon_->addSignUses({{sign.id, 1}, {987654, 1}}));
  EXPECT_EQ(writing("sig")[0], "SIGN gloss SIGN *3") << "a failed call adds nothing";

  // A picked sign's new words are found with its picks; its old ones are gone.
  sign.words = {{"autograph", WordRelation::Keyword, 1.0}, {"mark", WordRelation::Related, 0.5}};
  ASSERT_TRUE(lexicon_->update(sign));
  EXPECT_EQ(writing("auto"), (List{"SIGN keyword autograph *3"}));
  EXPECT_EQ(writing("mar"), (List{"SIGN related mark *3"}));
  EXPECT_EQ(writing("signa"), (List{"SIGN-NAME keyword signature *2"}));
  auto hard = **lexicon_->sign("HARD", "ase");
  hard.words = {{"tough", WordRelation::Keyword, 1.0}};
  ASSERT_TRUE(lexicon_->update(hard));
  EXPECT_EQ(writing("tou"), (List{"HARD keyword tough"}));
  EXPECT_TRUE(writing("difficult").empty());
  ASSERT_TRUE(lexicon_->remove(EntryKind::Sign, hard.id));
  ASSERT_TRUE(lexicon_->remove(EntryKind::Sign, sign.id));
  EXPECT_TRUE(writing("tou").empty());
  EXPECT_TRUE(writing("auto").empty());
  EXPECT_EQ(writing("HARD"), (List{"EASY related hard"}));
}

// Picked signs rank by uses both when few share the prefix (ranked after reading) and when many do
// (read in rank order): the same order as sorting all of them.
TEST_F(LexiconSearch, PickedSignsRankByUsesWhetherFewOrManyShareThePrefix) {
  LexiconContent content;
  for (int i = 0; i < 400; ++i) content.signs.push_back(sampleSign("WORD-" + std::to_string(i)));
  ASSERT_TRUE(lexicon_->importContent(content));
  std::vector<std::pair<std::int64_t, std::int64_t>> uses;
  std::vector<std::tuple<std::int64_t, std::string>> expected;  // (-uses, gloss)
  for (int i = 0; i < 400; ++i) {
    const std::string gloss = "WORD-" + std::to_string(i);
    auto sign = lexicon_->sign(gloss, "ase");
    ASSERT_TRUE(sign && *sign);
    const std::int64_t count = 1 + (i * 37) % 11;
    uses.emplace_back((*sign)->id, count);
    expected.emplace_back(-count, gloss);
  }
  ASSERT_TRUE(lexicon_->addSignUses(uses));
  auto ranked = [&](const std::string& prefix) {
    std::vector<std::tuple<std::int64_t, std::string>> matching;
    for (const auto& e : expected) {
      std::string folded = std::get<1>(e);
      std::transform(folded.begin(), folded.end(), folded.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (folded.rfind(prefix, 0) == 0) matching.push_back(e);
    }
    std::sort(matching.begin(), matching.end(), [&](const auto& a, const auto& b) {
      std::string fa = std::get<1>(a), fb = std::get<1>(b);
      for (auto* f : {&fa, &fb}) {
        std::transform(f->begin(), f->end(), f->begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      }
      // The gloss that is the prefix first.
      return std::make_tuple(fa != prefix, std::get<0>(a), fa) <
             std::make_tuple(fb != prefix, std::get<0>(b), fb);
    });
    std::vector<std::string> list;
    for (std::size_t i = 0; i < std::min<std::size_t>(9, matching.size()); ++i) {
      const std::string& gloss = std::get<1>(matching[i]);
      const bool exact = gloss.size() == prefix.size();
      list.push_back(gloss + " gloss" + (exact ? "=" : " ") + gloss + " *" +
                     std::to_string(-std::get<0>(matching[i])));
    }
    return list;
  };
  EXPECT_EQ(writing("word-"), ranked("word-")) << "400 share it";
  EXPECT_EQ(writing("word-1"), ranked("word-1")) << "111 share it";
  EXPECT_EQ(writing("word-39"), ranked("word-39"));
}

TEST_F(LexiconSearch, ReplacingASignKeepsWhatWasLearnt) {
  auto candidates = *lexicon_->complete("plain");
  ASSERT_EQ(candidates.size(), 1u);
  ASSERT_TRUE(lexicon_->choose(candidates[0].id));
  auto simple = **lexicon_->sign("SIMPLE", "ase");
  simple.words.push_back({"basic", WordRelation::Keyword, 0.7});
  ASSERT_TRUE(lexicon_->update(simple));
  auto again = *lexicon_->complete("plain");
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].uses, 1);
  EXPECT_EQ(completionTexts(*lexicon_, "bas"), (std::vector<std::string>{"basic>SIMPLE"}));
}

// Every query path (one character, two, longer) ranks like a plain sort of all candidates.
TEST(LexiconCompletion, MatchesABruteForceRankingOnGeneratedWords) {
  TempDir dir;
  Lexicon lexicon = createLexicon(dir / "lexicon.sqlite");
  LexiconContent content;
  content.signLanguages = {{"ase", ""}};
  content.postures = {samplePosture("neutral", 0, 0), samplePosture("chest", 20, 90)};
  content.handConfigurations = {sampleHand("B")};
  std::mt19937 rng(3);
  const char* syllables[] = {"ka", "ke", "ki", "sa", "se", "so", "ta", "to", "na", "ni"};
  struct Candidate {
    std::string text;
    double weight;
  };
  std::map<std::string, std::pair<double, int>> carried;  // word -> weight sum, signs
  for (int i = 0; i < 300; ++i) {
    std::string word;
    for (int s = 0; s < 3; ++s) word += syllables[rng() % 10];
    const std::string gloss = "G" + std::to_string(i);
    SignEntry sign = sampleSign(gloss);
    const double weight = 0.05 + 0.9 * static_cast<double>(rng() % 1000) / 1000.0;
    sign.words = {{word, WordRelation::Keyword, weight}};
    content.signs.push_back(std::move(sign));
    carried[word].first += weight;
    carried[word].second += 1;
  }
  std::vector<Candidate> expected;  // one per distinct word, at the mean weight
  for (const auto& [word, sum] : carried) expected.push_back({word, sum.first / sum.second});
  ASSERT_LT(expected.size(), 300u) << "some words are shared";
  ASSERT_TRUE(lexicon.importContent(content));
  for (const std::string prefix : {"k", "ka", "kak", "kake", "sos", "t"}) {
    std::vector<double> want;
    for (const Candidate& c : expected) {
      if (c.text.rfind(prefix, 0) == 0) want.push_back(c.weight);
    }
    std::sort(want.rbegin(), want.rend());
    if (want.size() > 10) want.resize(10);
    auto got = lexicon.complete(prefix);
    ASSERT_TRUE(got);
    std::vector<double> scores;
    for (const Completion& c : *got) {
      EXPECT_EQ(c.text.rfind(prefix, 0), 0u) << c.text;
      scores.push_back(c.score);
    }
    ASSERT_EQ(scores.size(), want.size()) << prefix;
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(scores[i], want[i], 1e-9) << prefix;
  }
}

}  // namespace
}  // namespace signwright::lexicon::test
