// Files that are not lexicons this build can use are refused with a clear message and left byte
// for byte as they were (same size, same checksum, no files left beside them).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include "lexicon_test_support.hpp"

namespace signwright::lexicon::test {
namespace {

namespace fs = std::filesystem;

void sqlite(const fs::path& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << (error ? error : "");
  sqlite3_close(db);
}

class LexiconRefusal : public ::testing::Test {
 protected:
  // Opens `path` in every way a user might and expects each to be refused with `expected` in the
  // message, leaving the file exactly as it was.
  void expectRefused(const fs::path& path, const std::string& expected) {
    const std::uint64_t before = checksum(path);
    const auto size = fs::file_size(path);
    for (int mode = 0; mode < 4; ++mode) {
      OpenOptions options;
      options.create = mode == 1;
      options.readOnly = mode == 2;
      options.verifyIntegrity = mode == 3;
      const auto lexicon = Lexicon::open(path, options);
      ASSERT_FALSE(lexicon) << "mode " << mode;
      EXPECT_NE(lexicon.error().message.find(expected), std::string::npos)
          << "mode " << mode << ": " << lexicon.error().message;
      EXPECT_EQ(lexicon.error().message.rfind(path.string() + ": ", 0), 0u) << "names the file";
    }
    EXPECT_FALSE(Lexicon::create(path)) << "never overwritten";
    EXPECT_EQ(fs::file_size(path), size);
    EXPECT_EQ(checksum(path), before);
    for (const char* suffix : {"-wal", "-shm", "-journal"}) {
      EXPECT_FALSE(fs::exists(path.string() + suffix)) << suffix;
    }
  }

  // A real lexicon with some content, closed.
  fs::path makeLexicon(const std::string& name) {
    const fs::path path = dir_ / name;
    Lexicon lexicon = createLexicon(path);
    EXPECT_TRUE(lexicon.addSignLanguage({"ase", "American Sign Language"}));
    LexiconContent content;
    for (int i = 0; i < 200; ++i)
      content.postures.push_back(samplePosture("p" + std::to_string(i), float(i % 90), 45));
    EXPECT_TRUE(lexicon.importContent(content));
    return path;
  }

  TempDir dir_;
};

TEST_F(LexiconRefusal, TextFileIsNotALexicon) {
  const fs::path path = dir_ / "notes.sqlite";
  writeBytes(path, "These are my notes, not a database.\n");
  expectRefused(path, "is not a lexicon (not an SQLite database");
}

TEST_F(LexiconRefusal, EmptyFileIsNotALexicon) {
  const fs::path path = dir_ / "empty.sqlite";
  writeBytes(path, "");
  expectRefused(path, "is an empty file, not a lexicon");
}

TEST_F(LexiconRefusal, OtherSqliteDatabaseIsNotALexicon) {
  const fs::path path = dir_ / "other.sqlite";
  sqlite(path, "CREATE TABLE recipes (name TEXT); INSERT INTO recipes VALUES ('bread');");
  expectRefused(path, "is an SQLite database but not a Signwright lexicon");
  const fs::path app = dir_ / "app.sqlite";
  sqlite(app, "PRAGMA application_id = 305419896; CREATE TABLE t (x);");
  expectRefused(app, "is the database of another application (application_id 0x12345678");
}

TEST_F(LexiconRefusal, LexiconFromANewerSchemaIsRefused) {
  const fs::path path = makeLexicon("newer.sqlite");
  sqlite(path, "PRAGMA user_version = 99");
  expectRefused(
      path,
      "was written by a newer Signwright (lexicon schema version 99, this build reads up to " +
          std::to_string(kSchemaVersion) + ")");
}

TEST_F(LexiconRefusal, LexiconWithoutItsTablesIsRefused) {
  const fs::path path = dir_ / "hollow.sqlite";
  sqlite(path,
         "PRAGMA application_id = 1398230104; PRAGMA user_version = 2; CREATE TABLE sign (id);");
  expectRefused(path, "is not a lexicon of schema version 2 (missing tables: sign_language");
}

TEST_F(LexiconRefusal, CorruptSchemaPageIsRefused) {
  const fs::path path = makeLexicon("corrupt.sqlite");
  std::string bytes = readBytes(path);
  // Page 1 after the 100-byte header holds the schema table's b-tree: scramble it.
  for (std::size_t i = 100; i < 1000; ++i) bytes[i] = static_cast<char>((i * 131) & 0xff);
  writeBytes(path, bytes);
  expectRefused(path, "is corrupt");
}

TEST_F(LexiconRefusal, TruncatedLexiconIsRefused) {
  const fs::path path = makeLexicon("truncated.sqlite");
  std::string bytes = readBytes(path);
  bytes.resize(bytes.size() / 2);
  writeBytes(path, bytes);
  expectRefused(path, "is corrupt (truncated");
}

TEST_F(LexiconRefusal, DamagedDataPagesAreFoundByTheIntegrityCheck) {
  const fs::path path = makeLexicon("damaged.sqlite");
  std::string bytes = readBytes(path);
  const std::size_t page = 4096;
  ASSERT_GT(bytes.size(), 6 * page);
  for (std::size_t i = 3 * page; i < 5 * page; ++i) bytes[i] = static_cast<char>(0xA5);
  writeBytes(path, bytes);
  const std::uint64_t before = checksum(path);
  OpenOptions options;
  options.verifyIntegrity = true;
  const auto lexicon = Lexicon::open(path, options);
  ASSERT_FALSE(lexicon);
  EXPECT_NE(lexicon.error().message.find("is corrupt"), std::string::npos)
      << lexicon.error().message;
  EXPECT_EQ(checksum(path), before);
}

TEST_F(LexiconRefusal, MissingFileIsNotCreatedUnlessAsked) {
  const fs::path path = dir_ / "missing.sqlite";
  const auto lexicon = Lexicon::open(path);
  ASSERT_FALSE(lexicon);
  EXPECT_NE(lexicon.error().message.find("no lexicon here"), std::string::npos);
  EXPECT_FALSE(fs::exists(path));
  OpenOptions create;
  create.create = true;
  EXPECT_TRUE(Lexicon::open(path, create));
  EXPECT_TRUE(fs::exists(path));
}

}  // namespace
}  // namespace signwright::lexicon::test
