// `signwright --db postgresql://...`: the lexicon commands on a shared lexicon of a real
// PostgreSQL server (tests/support/postgres_server.hpp), a save over a changed revision refused
// with exit status 1 and who changed it, the history, and a password never taken from argv.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "postgres_server.hpp"
#include "run_command.hpp"

namespace signwright::test {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kLexicon = R"({"format": "signwright.lexicon/1",
  "signLanguages": [{"code": "ase", "name": "American Sign Language"}],
  "postures": [{"name": "neutral", "posture": {}},
               {"name": "chest", "posture": {"rShoulder": {"swingA": 20}, "rForearm": {"bendA": 90}}}],
  "signs": [{"format": "signwright.sign/1", "gloss": "HELLO", "language": "ase",
             "parts": [{"kind": "hold", "duration": 0.2, "use": {"posture": "chest"}}],
             "keywords": ["hello", {"word": "hi", "weight": 0.8}]}]})";

std::string changedHello(const std::string& keyword) {
  Json document = Json::parse(kLexicon);
  document.erase("postures");
  document["signs"][0]["keywords"] = Json::array({keyword});
  return document.dump();
}

class SharedLexiconCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    server_ = PostgresServer::shared(why);
    if (server_ == nullptr) GTEST_SKIP() << "no PostgreSQL server: " << why;
    uri_ = server_->uri(server_->createDatabase());
  }
  CommandResult run(std::vector<std::string> args, const std::string& input = "") {
    args.insert(args.begin(), {"--db", uri_});
    return runSignwright(args, input);
  }
  PostgresServer* server_ = nullptr;
  std::string uri_;
};

TEST_F(SharedLexiconCommands, ImportSearchCompleteAndStats) {
  const auto imported = run({"lexicon", "import", "-"}, kLexicon);
  ASSERT_EQ(imported.exitCode, 0) << imported.err;
  EXPECT_NE(imported.out.find("1 signs"), std::string::npos) << imported.out;
  const auto again = run({"lexicon", "import", "-"}, kLexicon);
  EXPECT_EQ(again.exitCode, 2) << "all or nothing: every entry exists";
  EXPECT_NE(again.err.find("already exists in the lexicon"), std::string::npos) << again.err;
  const auto found = run({"lexicon", "search", "hi"});
  ASSERT_EQ(found.exitCode, 0) << found.err;
  EXPECT_NE(found.out.find("HELLO (ase)"), std::string::npos) << found.out;
  const auto completed = run({"lexicon", "complete", "he", "--json"});
  ASSERT_EQ(completed.exitCode, 0) << completed.err;
  EXPECT_EQ(Json::parse(completed.out)["candidates"][0]["entry"], "HELLO");
  const auto stats = run({"lexicon", "stats", "--json"});
  ASSERT_EQ(stats.exitCode, 0) << stats.err;
  EXPECT_EQ(Json::parse(stats.out)["signs"], 1);
  EXPECT_EQ(Json::parse(stats.out)["postures"], 2);
}

TEST_F(SharedLexiconCommands, ASaveOverAChangedRevisionExitsOneWithWhoChangedIt) {
  ASSERT_EQ(run({"lexicon", "import", "-"}, kLexicon).exitCode, 0);
  const auto first =
      run({"lexicon", "save", "-", "--revision", "1", "--json"}, changedHello("hey"));
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_EQ(Json::parse(first.out)["revision"], 2);
  const auto stale = run({"lexicon", "save", "-", "--revision", "1"}, changedHello("howdy"));
  EXPECT_EQ(stale.exitCode, 1);
  EXPECT_NE(stale.err.find("signwright: lexicon save: "), std::string::npos) << stale.err;
  EXPECT_NE(stale.err.find("sign HELLO (ase) was changed by signwright at "), std::string::npos)
      << stale.err;
  EXPECT_NE(stale.err.find("nothing was written"), std::string::npos) << stale.err;
  const auto search = run({"lexicon", "search", "howdy"});
  EXPECT_NE(search.out.find("0 signs"), std::string::npos) << search.out;
  const auto history = run({"lexicon", "history", "HELLO", "--json"});
  ASSERT_EQ(history.exitCode, 0) << history.err;
  const Json events = Json::parse(history.out)["history"];
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0]["action"], "added");
  EXPECT_EQ(events[1]["action"], "changed");
  EXPECT_EQ(events[1]["revision"], 2);
  EXPECT_EQ(events[1]["by"], "signwright");
  EXPECT_EQ(run({"lexicon", "save", "-"}, changedHello("x")).exitCode, 2) << "no --revision";
}

TEST_F(SharedLexiconCommands, APasswordOnTheCommandLineIsRefusedAndNeverPrinted) {
  const auto refused = runSignwright(
      {"--db", "postgresql://alice:s3cret@/lexicon?host=/nowhere", "lexicon", "stats"});
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_EQ(refused.err.find("s3cret"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("the URI holds a password"), std::string::npos) << refused.err;
  // A command that needs a lexicon file says so; nothing named after the URI is made.
  const auto sign = run({"sign", "show", "HELLO"});
  EXPECT_EQ(sign.exitCode, 1);
  EXPECT_NE(sign.err.find("this needs a lexicon file"), std::string::npos) << sign.err;
  const auto history =
      runSignwright({"--db", defaultLexiconCopy("shared"), "lexicon", "history", "EASY"});
  EXPECT_EQ(history.exitCode, 1);
  EXPECT_NE(history.err.find("a SQLite lexicon keeps no revisions"), std::string::npos)
      << history.err;
}

}  // namespace
}  // namespace signwright::test
