// Damaged files: the check before the first write, and the checks `lexicon check` runs.

#include <sqlite3.h>
#include <sys/stat.h>

#include <map>
#include <mutex>
#include <utility>

#include "store_internal.hpp"

namespace signwright::lexicon {

namespace {

// What SQLite says about a file: each row of the check until `limit`, without the single "ok".
// SQLite's check may stop at damage it cannot step over; what it found until then is kept, with
// the reason it stopped.
std::vector<std::string> runCheck(sql::Database& db, const std::string& pragma) {
  std::vector<std::string> problems;
  try {
    sql::Statement check = db.prepare(pragma);
    while (check.step()) {
      std::string line = check.text(0);
      if (line.rfind("*** in database", 0) != 0) problems.push_back(std::move(line));
    }
  } catch (const sql::SqliteError& error) {
    if (error.code() != SQLITE_CORRUPT && error.code() != SQLITE_NOTADB) throw;
    problems.push_back(std::string("the check stopped: ") + error.what());
  }
  if (problems.size() == 1 && problems.front() == "ok") problems.clear();
  return problems;
}

// The verdicts of quick_check for this process, by file (device and inode, so that two spellings
// of a path are one file). A file changes only through SQLite after it was found intact, so the
// verdict holds for the life of the process.
class Verdicts {
 public:
  std::optional<std::vector<std::string>> find(const std::filesystem::path& path) {
    const auto key = keyOf(path);
    if (!key) return std::nullopt;
    const std::scoped_lock lock(mutex_);
    const auto found = verdicts_.find(*key);
    if (found == verdicts_.end()) return std::nullopt;
    return found->second;
  }
  void keep(const std::filesystem::path& path, std::vector<std::string> problems) {
    const auto key = keyOf(path);
    if (!key) return;
    const std::scoped_lock lock(mutex_);
    verdicts_[*key] = std::move(problems);
  }

 private:
  using Key = std::pair<dev_t, ino_t>;
  static std::optional<Key> keyOf(const std::filesystem::path& path) {
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0) return std::nullopt;
    return Key{status.st_dev, status.st_ino};
  }
  std::mutex mutex_;
  std::map<Key, std::vector<std::string>> verdicts_;
};

Verdicts& verdicts() {
  static Verdicts instance;
  return instance;
}

std::vector<std::string> quickCheckOnce(Lexicon::Impl& impl) {
  if (auto known = verdicts().find(impl.path)) return *known;
  std::vector<std::string> problems = runCheck(impl.db, "PRAGMA quick_check(100)");
  verdicts().keep(impl.path, problems);
  return problems;
}

std::string firstLines(const std::vector<std::string>& problems) {
  std::string text;
  for (std::size_t i = 0; i < problems.size() && i < 3; ++i)
    text += (i == 0 ? "" : "; ") + problems[i];
  if (problems.size() > 3) text += "; and " + std::to_string(problems.size() - 3) + " more";
  return text;
}

}  // namespace

std::string damagedMessage(const std::filesystem::path& path, const std::string& what) {
  return path.string() + ": the lexicon is damaged (" + what +
         "); 'signwright lexicon check' lists the damage, 'signwright lexicon repair NEW' copies "
         "what can still be read into a new lexicon";
}

Status Lexicon::Impl::requireWritable() {
  if (readOnly) return Error{path.string() + ": opened read-only"};
  try {
    const std::vector<std::string> problems = quickCheckOnce(*this);
    if (!problems.empty()) {
      return Error{damagedMessage(path, firstLines(problems)) + "; nothing was written"};
    }
  } catch (const sql::SqliteError& error) {
    return Error{describe(error) + "; nothing was written"};
  }
  return {};
}

Status Lexicon::checkWritable() {
  return impl_->requireWritable();
}

Result<std::vector<std::string>> Lexicon::quickCheck() {
  return guarded(*impl_,
                 [&]() -> Result<std::vector<std::string>> { return quickCheckOnce(*impl_); });
}

Result<std::vector<std::string>> Lexicon::integrityCheck(int limit) {
  return guarded(*impl_, [&]() -> Result<std::vector<std::string>> {
    return runCheck(impl_->db, "PRAGMA integrity_check(" + std::to_string(limit) + ")");
  });
}

}  // namespace signwright::lexicon
