// The load test of the shared lexicon: 8 writers, each its own connection and login role, save
// 1,000 times at once over the same few signs, each save based on the revision it last read.
// Every acknowledged save must be in the lexicon's audit log with its writer and revision, every
// refused save must have been told who changed the sign, and no revision may be lost or doubled.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "lexicon_test_support.hpp"
#include "postgres_server.hpp"
#include "signwright/lexicon/lexicon_store.hpp"

namespace signwright::lexicon::test {
namespace {

constexpr int kWriters = 8;
constexpr int kSaves = 1000;
constexpr int kSigns = 4;

TEST(SharedLexiconLoad, EightWritersSaveAThousandTimesEachAndNothingIsLost) {
  std::string why;
  auto* server = signwright::test::PostgresServer::shared(why);
  if (server == nullptr) GTEST_SKIP() << "no PostgreSQL server: " << why;
  const std::string database = server->createDatabase();
  {
    auto owner = openSharedLexicon(server->uri(database));
    ASSERT_TRUE(owner) << owner.error().message;
    auto& lexicon = **owner;
    ASSERT_TRUE(lexicon.addSignLanguage({"ase", "American Sign Language"}));
    ASSERT_TRUE(lexicon.add(samplePosture("neutral", 0, 0)));
    ASSERT_TRUE(lexicon.add(samplePosture("chest", 20, 90)));
    ASSERT_TRUE(lexicon.add(sampleHand("B")));
    for (int s = 0; s < kSigns; ++s)
      ASSERT_TRUE(lexicon.add(sampleSign("SIGN-" + std::to_string(s))));
  }
  std::string roles;
  for (int w = 0; w < kWriters; ++w) {
    roles += "CREATE ROLE writer" + std::to_string(w) + " LOGIN IN ROLE signwright_editor;";
  }
  server->execute(database, roles);

  struct Outcome {
    std::map<std::pair<int, std::int64_t>, int> acknowledged;  // (sign, revision) -> writer
    int refused = 0;
    std::vector<std::string> problems;
  } outcome;
  std::mutex mutex;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> writers;
  for (int w = 0; w < kWriters; ++w) {
    writers.emplace_back([&, w] {
      auto opened = openSharedLexicon(server->uri(database, "writer" + std::to_string(w)));
      if (!opened) {
        std::lock_guard lock(mutex);
        outcome.problems.push_back(opened.error().message);
        return;
      }
      auto& lexicon = **opened;
      for (int i = 0; i < kSaves; ++i) {
        const int s = (w + i) % kSigns;
        const std::string gloss = "SIGN-" + std::to_string(s);
        auto sign = lexicon.sign(gloss, "ase");
        auto revision = lexicon.signRevision(gloss, "ase");
        if (!sign || !*sign || !revision || !*revision) {
          std::lock_guard lock(mutex);
          outcome.problems.push_back("cannot read " + gloss);
          continue;
        }
        SignEntry entry = **sign;
        entry.words = {
            {"w" + std::to_string(w) + "s" + std::to_string(i), WordRelation::Keyword, 1.0}};
        auto saved = lexicon.saveSign(entry, (*revision)->revision);
        std::lock_guard lock(mutex);
        if (saved) {
          if (!outcome.acknowledged.emplace(std::pair(s, saved->revision), w).second)
            outcome.problems.push_back(gloss + ": revision " + std::to_string(saved->revision) +
                                       " acknowledged twice");
        } else if (saved.error().message.find(" was changed by writer") != std::string::npos) {
          ++outcome.refused;
        } else {
          outcome.problems.push_back(saved.error().message);
        }
      }
    });
  }
  for (std::thread& t : writers) t.join();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(outcome.problems.empty()) << outcome.problems.front();
  const int acknowledged = static_cast<int>(outcome.acknowledged.size());
  EXPECT_EQ(acknowledged + outcome.refused, kWriters * kSaves);
  EXPECT_GT(acknowledged, 0);

  auto reader = openSharedLexicon(server->uri(database), {.readOnly = true});
  ASSERT_TRUE(reader) << reader.error().message;
  int logged = 0;
  for (int s = 0; s < kSigns; ++s) {
    const std::string gloss = "SIGN-" + std::to_string(s);
    const auto events = (*reader)->signHistory(gloss, "ase").value();
    std::int64_t expected = 1;
    for (const HistoryEvent& event : events) {
      EXPECT_EQ(event.revision, expected++) << gloss << ": revisions follow each other";
      if (event.action != "changed") continue;
      ++logged;
      const auto it = outcome.acknowledged.find({s, event.revision});
      ASSERT_NE(it, outcome.acknowledged.end())
          << gloss << " revision " << event.revision << " was written but never acknowledged";
      EXPECT_EQ(event.by, "writer" + std::to_string(it->second));
    }
    // The last acknowledged save of each sign is what the sign holds.
    const auto last = std::prev(outcome.acknowledged.lower_bound({s + 1, 0}));
    if (last->first.first == s) {
      EXPECT_EQ((*reader)->signRevision(gloss, "ase").value()->revision, last->first.second);
      EXPECT_EQ((*reader)->sign(gloss, "ase").value()->words.front().word.substr(0, 2),
                "w" + std::to_string(last->second));
    }
  }
  EXPECT_EQ(logged, acknowledged) << "every acknowledged save, and nothing else, is in the log";
  std::cout << kWriters << " writers x " << kSaves << " saves: " << acknowledged
            << " acknowledged, " << outcome.refused << " refused as conflicts, in " << seconds
            << " s (" << static_cast<int>(kWriters * kSaves / seconds) << " saves/s)\n";
}

}  // namespace
}  // namespace signwright::lexicon::test
