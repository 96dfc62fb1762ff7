// A damaged lexicon and a lexicon in a folder that cannot be written (issue 27, items 6 and 7),
// through the real executable on real files.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;

std::uint32_t bigEndian(const std::string& bytes, std::size_t at, int size) {
  std::uint32_t value = 0;
  for (int i = 0; i < size; ++i)
    value = value << 8 | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return value;
}

struct ZeroedPage {
  std::uint32_t page = 0;
  std::int64_t firstRowid = 0;  // the first row that page held
  std::string gloss;            // that row's gloss
};

// Zeroes one leaf page of the `sign` table's b-tree (the one in the middle of its leaves) in a
// lexicon at rest, the way a bad sector or a torn copy does, and says which sign was on it.
ZeroedPage zeroLeafOfSignTable(const fs::path& path) {
  ZeroedPage zeroed;
  std::uint32_t root = 0;
  {
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    sqlite3_stmt* query = nullptr;
    sqlite3_prepare_v2(db, "SELECT rootpage FROM sqlite_schema WHERE name = 'sign'", -1, &query,
                       nullptr);
    if (sqlite3_step(query) == SQLITE_ROW)
      root = static_cast<std::uint32_t>(sqlite3_column_int(query, 0));
    sqlite3_finalize(query);
    sqlite3_close(db);
  }
  for (const char* side : {"-wal", "-shm"}) fs::remove(path.string() + side);
  std::string bytes = readFileBytes(path);
  const std::uint32_t pageSize = bigEndian(bytes, 16, 2) == 1 ? 65536 : bigEndian(bytes, 16, 2);
  auto pageAt = [&](std::uint32_t page) { return static_cast<std::size_t>(page - 1) * pageSize; };
  std::uint32_t page = root;
  for (int depth = 0; depth < 16; ++depth) {
    const std::size_t at = pageAt(page) + (page == 1 ? 100 : 0);
    const auto type = static_cast<unsigned char>(bytes[at]);
    if (type == 0x0d) break;  // a leaf of a table b-tree
    if (type != 0x05) {
      ADD_FAILURE() << "page " << page << " is not a table b-tree page";
      return zeroed;
    }
    const std::uint32_t cells = bigEndian(bytes, at + 3, 2);
    const std::size_t cell = pageAt(page) + bigEndian(bytes, at + 12 + 2 * (cells / 2), 2);
    page = bigEndian(bytes, cell, 4);  // the left child of the middle cell
  }
  // The first cell of the leaf: payload size, rowid (varints), then the record.
  const std::size_t leaf = pageAt(page);
  std::size_t cell = leaf + bigEndian(bytes, leaf + 8, 2);
  auto varint = [&](std::size_t& at) {
    std::int64_t value = 0;
    for (int i = 0; i < 9; ++i) {
      const auto byte = static_cast<unsigned char>(bytes[at++]);
      if (i == 8) return value << 8 | byte;
      value = value << 7 | (byte & 0x7f);
      if ((byte & 0x80) == 0) break;
    }
    return value;
  };
  varint(cell);
  zeroed.firstRowid = varint(cell);
  zeroed.page = page;
  {
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* query = nullptr;
    sqlite3_prepare_v2(db, "SELECT gloss FROM sign WHERE id = ?1", -1, &query, nullptr);
    sqlite3_bind_int64(query, 1, zeroed.firstRowid);
    if (sqlite3_step(query) == SQLITE_ROW)
      zeroed.gloss = reinterpret_cast<const char*>(sqlite3_column_text(query, 0));
    sqlite3_finalize(query);
    sqlite3_close(db);
  }
  for (const char* side : {"-wal", "-shm"}) fs::remove(path.string() + side);
  bytes = readFileBytes(path);
  std::fill(bytes.begin() + static_cast<std::ptrdiff_t>(leaf),
            bytes.begin() + static_cast<std::ptrdiff_t>(leaf + pageSize), '\0');
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return zeroed;
}

class LexiconFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "signwright-cli-damage-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    db_ = dir_ / "lexicon.sqlite";
    const CommandResult made = runSignwright({"--db", db_.string(), "lexicon", "init"});
    ASSERT_EQ(made.exitCode, 0) << made.err;
  }
  void TearDown() override {
    ::chmod(dir_.c_str(), 0700);
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  CommandResult run(std::vector<std::string> args, const std::string& input = "") {
    args.insert(args.begin(), {"--db", db_.string()});
    return runSignwright(args, input);
  }
  std::vector<std::string> folderEntries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
  fs::path db_;
};

constexpr const char* kOnePosture =
    R"({"format": "signwright.lexicon/1", "postures": [{"name": "damage-test", "posture": {}}]})";

// Before: `lexicon import` exited 0 and wrote into the damaged file, `complete --choose` changed
// it, `stats` exited 0 and `search` exited 2.
TEST_F(LexiconFiles, ADamagedLexiconIsNeverWrittenAndReadsSayItIsDamaged) {
  const ZeroedPage zeroed = zeroLeafOfSignTable(db_);
  ASSERT_NE(zeroed.page, 0u);
  ASSERT_FALSE(zeroed.gloss.empty());
  const std::string before = readFileBytes(db_);

  const CommandResult imported = run({"lexicon", "import", "-"}, kOnePosture);
  EXPECT_EQ(imported.exitCode, 1) << imported.out << imported.err;
  EXPECT_NE(imported.err.find(db_.string() + ": the lexicon is damaged ("), std::string::npos)
      << imported.err;
  EXPECT_NE(imported.err.find("nothing was written"), std::string::npos) << imported.err;
  EXPECT_NE(imported.err.find("signwright lexicon repair"), std::string::npos) << imported.err;

  const CommandResult chosen = run({"lexicon", "complete", "a", "--choose", "1"});
  EXPECT_EQ(chosen.exitCode, 1) << chosen.out << chosen.err;
  EXPECT_NE(chosen.err.find("the lexicon is damaged"), std::string::npos) << chosen.err;
  EXPECT_EQ(readFileBytes(db_), before) << "a command wrote into the damaged lexicon";

  const CommandResult stats = run({"lexicon", "stats"});
  EXPECT_EQ(stats.exitCode, 1) << stats.out << stats.err;
  EXPECT_NE(stats.err.find("the lexicon is damaged"), std::string::npos) << stats.err;

  // A read that meets the damaged page says so (exit 1, not bad input).
  const CommandResult searched = run({"lexicon", "search", zeroed.gloss});
  EXPECT_EQ(searched.exitCode, 1) << searched.out << searched.err;
  EXPECT_NE(searched.err.find("the lexicon is damaged"), std::string::npos) << searched.err;

  const CommandResult checked = run({"lexicon", "check"});
  EXPECT_EQ(checked.exitCode, 1) << checked.out << checked.err;
  EXPECT_FALSE(checked.out.empty()) << "what the check found";
  EXPECT_NE(checked.err.find("found by SQLite's integrity check"), std::string::npos)
      << checked.err;
  EXPECT_EQ(readFileBytes(db_), before) << "a read changed the damaged lexicon";
}

int signCount(const CommandResult& statsJson) {
  const auto at = statsJson.out.find("\"signs\": ");
  return at == std::string::npos ? -1 : std::stoi(statsJson.out.substr(at + 9));
}

TEST_F(LexiconFiles, RepairCopiesWhatCanBeReadIntoANewLexiconAndLeavesTheOriginal) {
  const CommandResult intact = run({"lexicon", "stats", "--json"});
  ASSERT_EQ(intact.exitCode, 0) << intact.err;
  const int signs = signCount(intact);
  const ZeroedPage zeroed = zeroLeafOfSignTable(db_);
  ASSERT_FALSE(zeroed.gloss.empty());
  const std::string before = readFileBytes(db_);
  const fs::path repaired = dir_ / "repaired.sqlite";

  const CommandResult repair = run({"lexicon", "repair", repaired.string(), "--json"});
  ASSERT_EQ(repair.exitCode, 0) << repair.out << repair.err;
  EXPECT_EQ(readFileBytes(db_), before) << "repair changed the damaged lexicon";
  const auto lost = repair.out.find("\"lost\"");
  ASSERT_NE(lost, std::string::npos) << repair.out;
  const int lostSigns = std::stoi(repair.out.substr(repair.out.find("\"signs\": ", lost) + 9));
  EXPECT_GE(lostSigns, 1) << repair.out;
  EXPECT_LT(lostSigns, signs / 2) << "one page holds a few signs only: " << repair.out;

  auto inRepaired = [&](std::vector<std::string> args) {
    args.insert(args.begin(), {"--db", repaired.string()});
    return runSignwright(args);
  };
  const CommandResult checked = inRepaired({"lexicon", "check"});
  EXPECT_EQ(checked.exitCode, 0) << checked.out << checked.err;
  const CommandResult stats = inRepaired({"lexicon", "stats", "--json"});
  ASSERT_EQ(stats.exitCode, 0) << stats.err;
  EXPECT_EQ(signCount(stats), signs - lostSigns) << stats.out;
  // Every entry of the new lexicon reads (an export reads them all); the ones on the damaged page
  // are not there.
  const CommandResult exported = inRepaired({"lexicon", "export", "-"});
  EXPECT_EQ(exported.exitCode, 0) << exported.err;
  const CommandResult gone = inRepaired({"sign", "show", zeroed.gloss});
  EXPECT_NE(gone.exitCode, 0) << gone.out;
  // The new lexicon takes writes; a second repair never overwrites it.
  const CommandResult imported =
      runSignwright({"--db", repaired.string(), "lexicon", "import", "-"}, kOnePosture);
  EXPECT_EQ(imported.exitCode, 0) << imported.err;
  const CommandResult again = run({"lexicon", "repair", repaired.string()});
  EXPECT_EQ(again.exitCode, 1) << again.err;
  EXPECT_NE(again.err.find("already exists"), std::string::npos) << again.err;
}

TEST_F(LexiconFiles, CheckSaysAnIntactLexiconIsIntact) {
  const CommandResult checked = run({"lexicon", "check", "--json"});
  ASSERT_EQ(checked.exitCode, 0) << checked.err;
  EXPECT_NE(checked.out.find("\"intact\": true"), std::string::npos) << checked.out;
  const CommandResult imported = run({"lexicon", "import", "-"}, kOnePosture);
  EXPECT_EQ(imported.exitCode, 0) << imported.err;
}

// Reading leaves the folder as it was: before, every read left lexicon.sqlite-wal and -shm.
TEST_F(LexiconFiles, ReadsLeaveNoSideFilesBehind) {
  const std::vector<std::string> before = folderEntries();
  ASSERT_EQ(before, std::vector<std::string>{"lexicon.sqlite"});
  for (const std::vector<std::string>& args : {std::vector<std::string>{"lexicon", "stats"},
                                               {"lexicon", "search", "hello"},
                                               {"lexicon", "export", "-"}}) {
    const CommandResult result = run(args);
    EXPECT_EQ(result.exitCode, 0) << args[1] << ": " << result.err;
    EXPECT_EQ(folderEntries(), before) << "after lexicon " << args[1];
  }
}

// A lexicon whose folder cannot be written (an installed one, a read-only mount) is read without
// the side files a WAL reader would make. As root, permissions do not stop writes, so the folder
// is then mounted read-only in a mount namespace of the command's own (unshare).
TEST_F(LexiconFiles, ALexiconInAReadOnlyFolderCanBeRead) {
  const std::string exe = SIGNWRIGHT_EXECUTABLE;
  auto runReadOnly = [&](const std::string& args) {
    std::string command;
    if (::geteuid() == 0) {
      command =
          "unshare -rm sh -c 'mount --bind -o ro \"$0\" \"$0\" && exec \"$1\" --db "
          "\"$0/lexicon.sqlite\" " +
          args + "' '" + dir_.string() + "' '" + exe + "' 2>&1";
    } else {
      command = "'" + exe + "' --db '" + db_.string() + "' " + args + " 2>&1";
    }
    std::string output;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return std::pair<int, std::string>{-1, ""};
    char buffer[4096];
    while (std::size_t got = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, got);
    const int status = ::pclose(pipe);
    return std::pair<int, std::string>{WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
  };
  if (::geteuid() == 0) {
    const auto probe = runReadOnly("lexicon check");
    if (probe.second.find("unshare:") != std::string::npos ||
        probe.second.find("mount:") != std::string::npos) {
      GTEST_SKIP() << "running as root without user and mount namespaces: " << probe.second;
    }
  } else {
    ASSERT_EQ(::chmod(dir_.c_str(), 0555), 0);
  }
  const auto stats = runReadOnly("lexicon stats --json");
  EXPECT_EQ(stats.first, 0) << stats.second;
  EXPECT_NE(stats.second.find("\"signs\""), std::string::npos) << stats.second;
  const auto search = runReadOnly("lexicon search hello");
  EXPECT_EQ(search.first, 0) << search.second;
  // A write is refused with SQLite's reason, and nothing is left behind.
  const auto chosen = runReadOnly("lexicon complete a --choose 1");
  EXPECT_EQ(chosen.first, 1) << chosen.second;
  ::chmod(dir_.c_str(), 0700);
  EXPECT_EQ(folderEntries(), std::vector<std::string>{"lexicon.sqlite"});
}

}  // namespace
}  // namespace signwright::test
