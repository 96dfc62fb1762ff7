// Notation -> posture -> notation keeps hand shape and location: for every sign of the test
// fixture and of the default lexicon (lexicon/data; the rate per system is printed and recorded
// as a test property). All of them must survive.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "roundtrip_support.hpp"

namespace fs = std::filesystem;
using namespace signwright;

namespace {

struct Rate {
  std::size_t kept = 0, total = 0;
  std::vector<test::RoundTrip> failures;
};

Rate rateOf(const test::NotationCodec& codec, const lexicon::LexiconContent& content) {
  const notation::HandShapeCatalog catalog(content.handConfigurations);
  Rate rate;
  for (const auto& sign : content.signs) {
    for (const auto& notation : sign.notations) {
      if (notation.system != codec.system) continue;
      ++rate.total;
      auto trip = test::roundTrip(codec, catalog, sign.gloss, notation.code);
      if (trip.failure.empty()) {
        ++rate.kept;
      } else {
        rate.failures.push_back(std::move(trip));
      }
    }
  }
  return rate;
}

}  // namespace

TEST(NotationRoundTrip, KeepsHandShapeAndLocationOfEveryFixtureSign) {
  const auto content = test::readLexiconFile(
      fs::path(SIGNWRIGHT_SOURCE_DIR) / "tests/plugins/notation/fixtures/notation_lexicon.json");
  ASSERT_EQ(content.signs.size(), 5u);
  for (const auto& codec : test::notationCodecs()) {
    const Rate rate = rateOf(codec, content);
    EXPECT_EQ(rate.total, 5u) << codec.system;
    for (const auto& failure : rate.failures) {
      ADD_FAILURE() << codec.system << " " << failure.gloss << ": " << failure.original << " -> "
                    << failure.transcribed << ": " << failure.failure;
    }
  }
}

TEST(NotationRoundTrip, ReportsTheRateOverTheDefaultLexicon) {
  const fs::path data = fs::path(SIGNWRIGHT_SOURCE_DIR) / "lexicon/data";
  lexicon::LexiconContent content;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(data, error)) {
    if (entry.path().extension() == ".json") content.append(test::readLexiconFile(entry.path()));
  }
  if (content.signs.empty()) GTEST_SKIP() << "lexicon/data holds no signs yet";
  for (const auto& codec : test::notationCodecs()) {
    const Rate rate = rateOf(codec, content);
    const double percent =
        rate.total ? 100.0 * static_cast<double>(rate.kept) / static_cast<double>(rate.total) : 0.0;
    std::cout << "round trip " << codec.system << ": " << rate.kept << " of " << rate.total
              << " signs keep hand shape and location (" << percent << "%)\n";
    for (const auto& failure : rate.failures) {
      std::cout << "  " << failure.gloss << ": " << failure.original << " -> "
                << failure.transcribed << ": " << failure.failure << '\n';
    }
    ::testing::Test::RecordProperty("rate_" + codec.system,
                                    std::to_string(rate.kept) + "/" + std::to_string(rate.total));
    EXPECT_GT(rate.total, 0u) << codec.system
                              << ": no sign of the default lexicon is written in it";
    // Every default sign round-trips today; a change to the data, a parser or the bridge that
    // loses one should say so rather than lower the printed rate.
    EXPECT_EQ(rate.kept, rate.total) << codec.system << ": see the failures printed above";
  }
}

// Every location class each system can write, near and touching, with a plain hand: the bridge
// must place the hand there and find it there again.
TEST(NotationRoundTrip, KeepsEveryLocationClass) {
  const fs::path data = fs::path(SIGNWRIGHT_SOURCE_DIR) / "lexicon/data";
  lexicon::LexiconContent content;
  content.append(test::readLexiconFile(data / "10-hand-configurations.json"));
  const notation::HandShapeCatalog catalog(content.handConfigurations);
  std::vector<std::pair<std::string, std::string>> texts;  // system, text
  for (const char* place : {"hamneutralspace", "hamheadtop", "hamforehead", "hameyes", "hamnose",
                            "hamear", "hamcheek", "hamlips", "hamchin", "hamneck", "hamshouldertop",
                            "hamchest", "hamstomach", "hambelowstomach"}) {
    for (const char* contact : {"", ",hamtouch"}) {
      texts.emplace_back("hamnosys",
                         std::string("hamflathand,hamextfingeru,hampalml,") + place + contact);
    }
  }
  for (const char* tab : {"", "u", "m", "l", "c", "k", "["}) {
    texts.emplace_back("stokoe", std::string(tab) + "/B</)");
    if (*tab) texts.emplace_back("stokoe", std::string(tab) + "/B</x");
  }
  // SignWriting: the flat hand drawn where each location is relative to a head at 482x483.
  const std::pair<int, int> offsets[] = {{0, -30}, {0, -14}, {6, -6}, {0, 0},  {26, 0},
                                         {20, 6},  {0, 10},  {0, 20}, {0, 31}, {32, 42},
                                         {4, 52},  {4, 70},  {4, 86}};
  for (const auto& [dx, dy] : offsets) {
    const std::string at = std::to_string(488 + dx) + "x" + std::to_string(489 + dy);
    texts.emplace_back("signwriting", "AS15a10M560x600S2ff00482x483S15a10" + at);
  }
  for (const auto& codec : test::notationCodecs()) {
    for (const auto& [system, text] : texts) {
      if (system != codec.system) continue;
      const auto trip = test::roundTrip(codec, catalog, "PLACE", text);
      EXPECT_TRUE(trip.failure.empty())
          << text << " -> " << trip.transcribed << ": " << trip.failure;
    }
  }
}
