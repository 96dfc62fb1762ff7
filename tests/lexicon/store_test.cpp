// Create, read, update and delete of every kind of entry, on real database files.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "lexicon_test_support.hpp"

namespace signwright::lexicon::test {
namespace {

// Opens the file with plain SQLite to look at what the store wrote.
std::int64_t pragma(const std::filesystem::path& path, const std::string& name) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, ("PRAGMA " + name).c_str(), -1, &stmt, nullptr);
  std::int64_t value = -1;
  if (sqlite3_step(stmt) == SQLITE_ROW) value = sqlite3_column_int64(stmt, 0);
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return value;
}

class LexiconStore : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = dir_ / "lexicon.sqlite";
    auto lexicon = Lexicon::create(path_);
    ASSERT_TRUE(lexicon) << lexicon.error().message;
    lexicon_.emplace(std::move(lexicon).value());
    ASSERT_TRUE(lexicon_->addSignLanguage({"ase", "American Sign Language"}));
    ASSERT_TRUE(lexicon_->add(samplePosture("neutral", 0, 0)));
    ASSERT_TRUE(lexicon_->add(samplePosture("chest", 20, 90)));
    ASSERT_TRUE(lexicon_->add(sampleHand("B")));
  }
  Lexicon reopen() {
    lexicon_.reset();
    auto lexicon = Lexicon::open(path_);
    EXPECT_TRUE(lexicon) << lexicon.error().message;
    return std::move(lexicon).value();
  }

  TempDir dir_;
  std::filesystem::path path_;
  std::optional<Lexicon> lexicon_;
};

TEST_F(LexiconStore, NewFileIsAWalLexiconOfTheCurrentSchema) {
  EXPECT_EQ(lexicon_->schemaVersion(), kSchemaVersion);
  EXPECT_EQ(pragma(path_, "application_id"), kApplicationId);
  EXPECT_EQ(pragma(path_, "user_version"), kSchemaVersion);
  sqlite3* db = nullptr;
  sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &stmt, nullptr);
  ASSERT_EQ(sqlite3_step(stmt), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0)), "wal");
  sqlite3_finalize(stmt);
  sqlite3_close(db);
}

TEST_F(LexiconStore, CreateRefusesAnExistingFile) {
  const auto again = Lexicon::create(path_);
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().message.find("already exists"), std::string::npos);
}

TEST_F(LexiconStore, HandConfigurationCreateReadUpdateDelete) {
  auto found = lexicon_->handConfiguration("B");
  ASSERT_TRUE(found && *found);
  HandConfigurationEntry hand = **found;
  EXPECT_FLOAT_EQ(hand.angles[0], 25.0f);  // thumb cmcFE
  ASSERT_EQ(hand.notations.size(), 2u);
  EXPECT_EQ(hand.notations[0], (Notation{"signwriting", "S15f20"}));
  EXPECT_EQ(hand.info.review, Review::Approximation);

  hand.name = "flat-B";
  hand.angles[0] = 0.0f;
  hand.notations = {{"stokoe", "B"}};
  hand.icon = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 1, 2, 3};
  ASSERT_TRUE(lexicon_->update(hand));
  Lexicon reopened = reopen();
  auto old = reopened.handConfiguration("B");
  ASSERT_TRUE(old);
  EXPECT_FALSE(*old) << "renamed";
  auto updated = reopened.handConfiguration("flat-B");
  ASSERT_TRUE(updated && *updated);
  EXPECT_EQ((*updated)->angles[0], 0.0f);
  EXPECT_EQ((*updated)->notations, (std::vector<Notation>{{"stokoe", "B"}}));
  EXPECT_EQ((*updated)->icon, hand.icon);

  ASSERT_TRUE(reopened.remove(EntryKind::HandConfiguration, hand.id));
  EXPECT_FALSE(*reopened.handConfiguration("flat-B"));
  EXPECT_FALSE(reopened.remove(EntryKind::HandConfiguration, hand.id)) << "already gone";
  auto candidates = reopened.complete("flat");
  ASSERT_TRUE(candidates);
  EXPECT_TRUE(candidates->empty()) << "its autocomplete candidates went with it";
}

TEST_F(LexiconStore, DuplicateNamesAreRefused) {
  const auto again = lexicon_->add(sampleHand("B"));
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().message, "hand configuration \"B\" already exists");
  HandConfigurationEntry other = sampleHand("C");
  ASSERT_TRUE(lexicon_->add(other));
  auto c = *lexicon_->handConfiguration("C");
  c->name = "B";
  EXPECT_FALSE(lexicon_->update(*c)) << "renaming onto another entry";
}

TEST_F(LexiconStore, PostureKeepsItsValuesCentresAndLocationClasses) {
  auto chest = lexicon_->posture("chest");
  ASSERT_TRUE(chest && *chest);
  const PostureEntry& entry = **chest;
  EXPECT_FLOAT_EQ(entry.posture[Dof::rForearm_bendA], 90.0f);
  EXPECT_EQ(entry.posture[Field::ID], entry.id);
  ASSERT_TRUE(entry.posture.computed.valid);
  // The forearm bent forward at the side: the palm is ahead of the chest at mid height.
  const SideLocation& right = entry.locations.side(Side::Right);
  EXPECT_EQ(right.hand.height, HeightClass::Mid);
  EXPECT_EQ(right.hand.depth, DepthClass::Mid);
  EXPECT_EQ(right.hand.across, AcrossClass::Close);
  EXPECT_EQ(right.elbowHeight, HeightClass::Low);
  EXPECT_EQ(entry.locations, classifyLocations(entry.posture.computed));

  PostureEntry raised = entry;
  raised.posture[Dof::rShoulder_swingA] = 90.0f;  // arm straight forward at shoulder height
  raised.posture[Dof::rForearm_bendA] = 0.0f;
  ASSERT_TRUE(lexicon_->update(raised));
  const PostureEntry again = **lexicon_->posture("chest");
  EXPECT_EQ(again.locations.side(Side::Right).hand.depth, DepthClass::Far);
  EXPECT_EQ(again.locations.side(Side::Right).elbowHeight, HeightClass::High);
  auto far = lexicon_->findPostures([] {
    LocationQuery query;
    query.side(Side::Right).depth = DepthClass::Far;
    return query;
  }());
  ASSERT_TRUE(far);
  EXPECT_EQ(far->count, 1) << "the location counts follow the update";

  ASSERT_TRUE(lexicon_->remove(EntryKind::Posture, entry.id));
  EXPECT_FALSE(*lexicon_->posture("chest"));
  EXPECT_EQ(lexicon_->stats()->postures, 1);
}

TEST_F(LexiconStore, FacialSignalCreateReadUpdateDelete) {
  FacialSignalEntry surprise;
  surprise.name = "surprise";
  surprise.expression = FacialExpression::Surprise;
  surprise.degree = 0.8f;
  surprise.rEyeId = 3;
  surprise.lEyeId = 3;
  surprise.mouthId = 2;
  surprise.head = {{Dof::head_nodA, -5.0f}};
  auto id = lexicon_->add(surprise);
  ASSERT_TRUE(id) << id.error().message;
  auto found = *lexicon_->facialSignal("surprise");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->expression, FacialExpression::Surprise);
  EXPECT_FLOAT_EQ(found->degree, 0.8f);
  EXPECT_EQ(found->mouthId, 2);
  ASSERT_EQ(found->head.size(), 1u);
  EXPECT_EQ(found->head[0].first, Dof::head_nodA);
  Posture posture = Posture::neutral();
  found->applyTo(posture);
  EXPECT_EQ(posture[Field::head_facialID], 6);
  EXPECT_FLOAT_EQ(posture[Dof::head_facialDegree], 0.8f);

  found->expression.reset();
  ASSERT_TRUE(lexicon_->update(*found));
  EXPECT_FALSE((*lexicon_->facialSignal("surprise"))->expression);
  ASSERT_TRUE(lexicon_->remove(EntryKind::FacialSignal, found->id));
  EXPECT_FALSE(*lexicon_->facialSignal("surprise"));
}

TEST_F(LexiconStore, GestureIsCheckedAgainstTheNamesItUses) {
  GestureEntry lift;
  lift.name = "lift";
  lift.document = {{"format", "signwright.gesture/1"},
                   {"name", "lift"},
                   {"keyframes",
                    {{{"time", 0.0}, {"use", {{"posture", "neutral"}}}},
                     {{"time", 0.5}, {"use", {{"posture", "chest"}, {"rHandShape", "B"}}}}}}};
  ASSERT_TRUE(lexicon_->add(lift));
  auto found = *lexicon_->gesture("lift");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->document["keyframes"].size(), 2u);

  found->document["keyframes"][1]["use"]["posture"] = "nowhere";
  const Status bad = lexicon_->update(*found);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("no posture named \"nowhere\""), std::string::npos)
      << bad.error().message;
  EXPECT_EQ((*lexicon_->gesture("lift"))->document["keyframes"][1]["use"]["posture"], "chest")
      << "unchanged";
  ASSERT_TRUE(lexicon_->remove(EntryKind::Gesture, found->id));
  EXPECT_FALSE(*lexicon_->gesture("lift"));
}

TEST_F(LexiconStore, SignCreateReadUpdateDeleteWithWordsNotationsAndLinks) {
  SignEntry easy = sampleSign("EASY");
  easy.notations = {{"stokoe", "B B"}};
  easy.words = {{"easy", WordRelation::Keyword, 1.0},
                {"simple", WordRelation::Keyword, 0.8},
                {"hard", WordRelation::Antonym, 0.7}};
  SignEntry hard = sampleSign("HARD");
  ASSERT_TRUE(lexicon_->add(hard));
  easy.links = {{"HARD", "ase", LinkRelation::Antonym}};
  auto id = lexicon_->add(easy);
  ASSERT_TRUE(id) << id.error().message;

  Lexicon reopened = reopen();
  auto found = *reopened.sign("EASY", "ase");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->id, *id);
  EXPECT_EQ(found->words, easy.words);
  EXPECT_EQ(found->notations, easy.notations);
  EXPECT_EQ(found->links, easy.links);
  EXPECT_EQ(found->document["parts"].size(), 2u);

  found->words = {{"effortless", WordRelation::Synonym, 0.9}};
  found->links.clear();
  ASSERT_TRUE(reopened.update(*found));
  auto updated = *reopened.sign(*id);
  ASSERT_TRUE(updated);
  EXPECT_EQ(updated->words, found->words);
  EXPECT_TRUE(updated->links.empty());
  EXPECT_TRUE(reopened.search("simple")->empty()) << "the old keyword no longer finds it";
  EXPECT_EQ(reopened.search("effortless")->size(), 1u);

  // Deleting HARD removes the links that pointed at it.
  auto again = *reopened.sign(*id);
  again->links = {{"HARD", "ase", LinkRelation::Antonym}};
  ASSERT_TRUE(reopened.update(*again));
  const auto hardId = (*reopened.sign("HARD", "ase"))->id;
  ASSERT_TRUE(reopened.remove(EntryKind::Sign, hardId));
  EXPECT_TRUE((*reopened.sign(*id))->links.empty());
  ASSERT_TRUE(reopened.remove(EntryKind::Sign, *id));
  EXPECT_FALSE(*reopened.sign("EASY", "ase"));
  EXPECT_TRUE(reopened.search("effortless")->empty());
  EXPECT_TRUE(reopened.complete("eas")->empty());
}

TEST_F(LexiconStore, SignsOfSeveralSignLanguagesLiveTogether) {
  ASSERT_TRUE(lexicon_->add(sampleSign("HOUSE")));
  SignEntry bsl = sampleSign("HOUSE");
  bsl.language = "bfi";
  bsl.document["language"] = "bfi";
  const auto unknown = lexicon_->add(bsl);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("\"bfi\" is not in the lexicon"), std::string::npos);
  ASSERT_TRUE(lexicon_->addSignLanguage({"bfi", "British Sign Language"}));
  ASSERT_TRUE(lexicon_->add(bsl));
  EXPECT_FALSE(lexicon_->add(sampleSign("HOUSE"))) << "one HOUSE per sign language";
  const Stats stats = *lexicon_->stats();
  EXPECT_EQ(stats.signs, 2);
  EXPECT_EQ(stats.signLanguages, 2);
  SearchOptions bslOnly;
  bslOnly.language = "bfi";
  auto hits = lexicon_->search("house", bslOnly);
  ASSERT_TRUE(hits);
  ASSERT_EQ(hits->size(), 1u);
  EXPECT_EQ((*hits)[0].language, "bfi");
}

TEST_F(LexiconStore, SignMustFlattenWithTheNamesItUses) {
  SignEntry broken = sampleSign("BROKEN", "chest", "no-such-hand");
  const auto added = lexicon_->add(broken);
  ASSERT_FALSE(added);
  EXPECT_NE(added.error().message.find("no hand configuration named \"no-such-hand\""),
            std::string::npos)
      << added.error().message;
  SignEntry mismatch = sampleSign("EASY");
  mismatch.gloss = "HARD";
  EXPECT_FALSE(lexicon_->add(mismatch)) << "the document's gloss is the entry's";
  EXPECT_EQ(lexicon_->stats()->signs, 0);
}

// A sign's notations and words are stored in its row: what tables once refused is refused before
// anything is written, for a new sign and for an update.
TEST_F(LexiconStore, SignListsAreCheckedBeforeTheyAreStored) {
  SignEntry twice = sampleSign("TWICE");
  twice.notations = {{"stokoe", "B"}, {"stokoe", "5"}};
  twice.words = {{"again", WordRelation::Keyword, 1.0},
                 {"Again", WordRelation::Keyword, 0.5},
                 {"again", WordRelation::Synonym, 0.5},
                 {"heavy", WordRelation::Related, 1.5},
                 {"caf\xc3", WordRelation::Keyword, 0.5}};
  const auto added = lexicon_->add(twice);
  ASSERT_FALSE(added);
  const std::string& message = added.error().message;
  for (const char* expected : {"sign \"TWICE\": notations[1]: a second code in \"stokoe\"",
                               "sign \"TWICE\": words[1]: \"Again\" is listed twice as keyword",
                               "sign \"TWICE\": words[3]: the weight must be in (0, 1]",
                               "sign \"TWICE\": words[4]: \"caf\xc3\" is not valid UTF-8"}) {
    EXPECT_NE(message.find(expected), std::string::npos) << "missing: " << expected << "\n"
                                                         << message;
  }
  EXPECT_EQ(message.find("words[2]"), std::string::npos) << "a synonym may be a keyword too";
  EXPECT_EQ(lexicon_->stats()->signs, 0);

  SignEntry fine = sampleSign("FINE");
  fine.words = {{"fine", WordRelation::Keyword, 1.0}};
  const auto id = lexicon_->add(fine);
  ASSERT_TRUE(id) << id.error().message;
  fine.id = *id;
  fine.words.push_back({"", WordRelation::Keyword, 0.5});
  const Status updated = lexicon_->update(fine);
  ASSERT_FALSE(updated);
  EXPECT_NE(updated.error().message.find("words[1]: the word must not be empty"), std::string::npos)
      << updated.error().message;
  EXPECT_EQ((*lexicon_->sign(*id))->words.size(), 1u) << "the stored sign is as it was";
}

// An entry whose stored JSON does not read back (changed behind the lexicon's back) is an error,
// and reading it leaves no read transaction open: what another connection writes afterwards is
// seen.
TEST_F(LexiconStore, AnEntryThatDoesNotReadBackIsAnErrorAndHoldsNothingOpen) {
  const auto id = lexicon_->add(sampleSign("EASY"));
  ASSERT_TRUE(id) << id.error().message;
  auto write = [&](const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
    sqlite3_busy_timeout(db, 5000);
    const int done = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
    sqlite3_close(db);
    ASSERT_EQ(done, SQLITE_OK) << sql;
  };
  std::string words26 = "\"x\"";
  for (int i = 1; i < 26; ++i) words26 += ",\"x\"";
  struct Case {
    std::string corrupt;
    std::function<Status()> read;
  };
  auto status = [](const auto& result) -> Status {
    if (!result) return result.error();
    return {};
  };
  const std::vector<Case> cases = {
      {"UPDATE sign SET document = '[not json' WHERE gloss = 'EASY'",
       [&] { return status(lexicon_->sign(*id)); }},
      {"UPDATE sign SET words = '[not json' WHERE gloss = 'EASY'",
       [&] { return status(lexicon_->sign(*id)); }},
      {"UPDATE sign SET notations = '[not json' WHERE gloss = 'EASY'",
       [&] { return status(lexicon_->sign(*id)); }},
      {"UPDATE posture SET document = '[not json' WHERE name = 'chest'",
       [&] { return status(lexicon_->posture("chest")); }},
      // (the angles must be a JSON array of 26: words instead of numbers)
      {"UPDATE hand_configuration SET angles = '[" + words26 + "]' WHERE name = 'B'",
       [&] { return status(lexicon_->handConfiguration("B")); }},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE(cases[k].corrupt);
    ASSERT_NO_FATAL_FAILURE(write(cases[k].corrupt));
    const Status read = cases[k].read();
    ASSERT_FALSE(read);
    EXPECT_NE(read.error().message.find("does not read back"), std::string::npos)
        << read.error().message;
    const std::int64_t languages = lexicon_->stats()->signLanguages;
    const std::string code = std::string("zz") + static_cast<char>('a' + k);
    ASSERT_NO_FATAL_FAILURE(
        write("INSERT INTO sign_language (code, name) VALUES ('" + code + "', '')"));
    EXPECT_EQ(lexicon_->stats()->signLanguages, languages + 1) << "a new snapshot";
  }
}

TEST_F(LexiconStore, StatsCountEveryKind) {
  ASSERT_TRUE(lexicon_->add(sampleSign("EASY")));
  const Stats stats = *lexicon_->stats();
  EXPECT_EQ(stats.handConfigurations, 1);
  EXPECT_EQ(stats.postures, 2);
  EXPECT_EQ(stats.facialSignals, 0);
  EXPECT_EQ(stats.gestures, 0);
  EXPECT_EQ(stats.signs, 1);
  EXPECT_EQ(stats.signLanguages, 1);
}

TEST_F(LexiconStore, ReadOnlyLexiconRefusesChanges) {
  lexicon_.reset();
  OpenOptions options;
  options.readOnly = true;
  auto lexicon = Lexicon::open(path_, options);
  ASSERT_TRUE(lexicon) << lexicon.error().message;
  EXPECT_TRUE(*lexicon->handConfiguration("B"));
  EXPECT_FALSE(lexicon->add(sampleHand("C")));
}

}  // namespace
}  // namespace signwright::lexicon::test
