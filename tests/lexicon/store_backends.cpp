// The same entries on both backends: an import is all or nothing, what is imported exports as
// the SQLite lexicon exports it, links follow their signs, and calibrations are kept.
#include "backend_fixture.hpp"

namespace signwright::lexicon::test {
namespace {

class StoreBackends : public BackendTest {
 protected:
  static LexiconContent content() {
    LexiconContent c;
    c.signLanguages = {{"ase", "American Sign Language"}};
    c.postures = {samplePosture("neutral", 0, 0), samplePosture("chest", 20, 90)};
    c.handConfigurations = {sampleHand("B")};
    SignEntry hello = sampleSign("HELLO");
    hello.words = {{"hello", WordRelation::Keyword, 1.0}, {"hi", WordRelation::Synonym, 0.5}};
    hello.notations = {{"stokoe", "B"}};
    hello.links = {{"BYE", "ase", LinkRelation::Antonym}};
    hello.info.description = "a greeting";
    c.signs = {hello, sampleSign("BYE")};
    return c;
  }
};

TEST_P(StoreBackends, AnImportIsAllOrNothingAndExportsAsTheSqliteLexiconDoes) {
  LexiconContent broken = content();
  broken.signs.push_back(sampleSign("LOST", "nowhere"));
  auto refused = lexicon_->importContent(broken);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("no posture named \"nowhere\""), std::string::npos)
      << refused.error().message;
  const Stats none = lexicon_->stats().value();
  EXPECT_EQ(none.signs + none.postures + none.handConfigurations + none.signLanguages, 0)
      << "nothing of the import was written";

  auto report = lexicon_->importContent(content());
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_EQ(report->added.signs, 2);
  EXPECT_EQ(report->added.postures, 2);
  EXPECT_FALSE(lexicon_->importContent(content())) << "every entry exists";
  ImportOptions replace;
  replace.replace = true;
  auto replaced = lexicon_->importContent(content(), replace);
  ASSERT_TRUE(replaced) << replaced.error().message;
  EXPECT_EQ(replaced->replaced.signs, 2);

  Lexicon reference = createLexicon(dir_ / "reference.sqlite");
  ASSERT_TRUE(reference.importContent(content()));
  const auto mine = lexicon_->exportContent().value();
  const auto theirs = reference.exportContent().value();
  EXPECT_EQ(writeLexiconDocument(mine).dump(1), writeLexiconDocument(theirs).dump(1));
  const auto hello = lexicon_->sign("HELLO", "ase").value();
  ASSERT_TRUE(hello);
  EXPECT_EQ(hello->links, content().signs[0].links);
  EXPECT_EQ(hello->words, content().signs[0].words);
  EXPECT_EQ(hello->info.description, "a greeting");
  EXPECT_EQ(lexicon_->names(EntryKind::Sign).value(),
            (std::vector<std::string>{"BYE (ase)", "HELLO (ase)"}));
}

TEST_P(StoreBackends, ALinkGoesWithItsSignAndARenameKeepsTheEntry) {
  ASSERT_TRUE(lexicon_->importContent(content()));
  const SignEntry bye = *lexicon_->sign("BYE", "ase").value();
  ASSERT_TRUE(lexicon_->remove(EntryKind::Sign, bye.id));
  EXPECT_TRUE(lexicon_->sign("HELLO", "ase").value()->links.empty());
  EXPECT_FALSE(lexicon_->remove(EntryKind::Sign, bye.id)) << "gone already";

  PostureEntry chest = *lexicon_->posture("chest").value();
  chest.name = "chest-front";
  ASSERT_TRUE(lexicon_->update(chest));
  EXPECT_FALSE(lexicon_->posture("chest").value());
  EXPECT_EQ(lexicon_->posture("chest-front").value()->id, chest.id);
  PostureEntry other = *lexicon_->posture("neutral").value();
  other.name = "chest-front";
  EXPECT_FALSE(lexicon_->update(other)) << "the name is taken";
  EXPECT_FALSE(lexicon_->add(samplePosture("neutral", 0, 0))) << "a duplicate name";
}

TEST_P(StoreBackends, KeepsOneCalibrationPerUserAndDevice) {
  CalibrationRecord record{"ana", "5dt:0", {{"gain", 1.5}}, ""};
  ASSERT_TRUE(lexicon_->saveCalibration(record));
  record.profile = {{"gain", 2.0}};
  ASSERT_TRUE(lexicon_->saveCalibration(record));
  ASSERT_TRUE(lexicon_->saveCalibration({"ben", "5dt:0", {{"gain", 1.0}}, ""}));
  const auto loaded = lexicon_->loadCalibration("ana", "5dt:0").value();
  ASSERT_TRUE(loaded);
  EXPECT_EQ(loaded->profile["gain"], 2.0);
  EXPECT_FALSE(loaded->updated.empty());
  EXPECT_EQ(lexicon_->listCalibrations().value().size(), 2u);
  EXPECT_EQ(lexicon_->listCalibrations("ben").value().size(), 1u);
  EXPECT_FALSE(lexicon_->loadCalibration("ana", "other").value());
  EXPECT_FALSE(lexicon_->saveCalibration({"", "5dt:0", {}, ""}));
}

SIGNWRIGHT_BOTH_BACKENDS(StoreBackends);

}  // namespace
}  // namespace signwright::lexicon::test
