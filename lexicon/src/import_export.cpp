// Import (validate everything, then apply everything in one transaction) and export.

#include <algorithm>
#include <atomic>
#include <exception>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <thread>
#include <unordered_map>

#include "database_resolver.hpp"
#include "document_checks.hpp"
#include "import_plan.hpp"
#include "interchange_internal.hpp"
#include "signwright/kernel/json_reader.hpp"
#include "signwright/lexicon/lexicon.hpp"
#include "store_internal.hpp"
#include "store_writes.hpp"

namespace signwright::lexicon {

using Json = nlohmann::ordered_json;

namespace {

// The page cache an import may grow to (KiB). The default (2 MiB) is far smaller than the indexes
// a large import writes at random places (posture locations, completion texts): once it is full,
// SQLite spills dirty pages to the WAL and reads them back, about half the time of writing
// 1,000,000 postures. SQLite takes pages as it needs them, so a small import uses no more memory
// than before.
constexpr std::int64_t kImportCacheKiB = 256 * 1024;

// Grows the connection's page cache for one import and restores it afterwards.
class ImportCache {
 public:
  explicit ImportCache(sql::Database& db) : db_(db), before_(db.scalar("PRAGMA cache_size")) {
    db_.exec("PRAGMA cache_size = -" + std::to_string(kImportCacheKiB));
  }
  ~ImportCache() {
    try {
      db_.exec("PRAGMA cache_size = " + std::to_string(before_));
    } catch (const sql::SqliteError&) {
      // Keeping the larger cache is harmless.
    }
  }
  ImportCache(const ImportCache&) = delete;
  ImportCache& operator=(const ImportCache&) = delete;

 private:
  sql::Database& db_;
  std::int64_t before_;
};

// The autocomplete indexes ordered by score within a first character or two: a row lands at a
// random place in each. A large import drops them and builds them again after writing (CREATE
// INDEX sorts the keys once), inside the import's transaction, so a failed import still changes
// nothing. completion_by_text stays: new candidates meet the existing ones through it, and they
// are written in its order, which is also the order of the writing candidates' index of each
// source (completion_<source>_text).
constexpr std::string_view kDeferredIndexes[] = {"completion_by_first", "completion_by_first_two"};
// Below this many new candidates, or below a quarter of the rows already there, updating the
// indexes row by row costs less than building them again.
constexpr std::int64_t kDeferIndexesFrom = 10000;

// The trigger that copies the texts of a sign inserted with uses > 0 into sign_pick. An import
// never writes uses (a new sign has none), so the trigger does nothing for its signs; but a table
// with a row trigger makes SQLite copy the rows of a multi-row INSERT into a temporary table
// before writing them, and run the trigger's program for every row: writing the sign rows took
// 44% more instructions (callgrind, 20,000 signs). A large import drops it and creates it again
// from its own definition after writing, in the import's transaction.
constexpr std::string_view kDeferredTriggers[] = {"sign_picks_added"};
// From this many new signs (dropping and creating a trigger makes every prepared statement of
// the connection prepare again).
constexpr std::size_t kDeferTriggersFrom = 1000;

class DeferredSchema {
 public:
  DeferredSchema(sql::Database& db, std::int64_t newCandidates, std::size_t newSigns) : db_(db) {
    if (newSigns >= kDeferTriggersFrom) defer("trigger", "sign", kDeferredTriggers, triggers_);
    if (newCandidates < kDeferIndexesFrom) return;
    if (newCandidates * 4 < db_.scalar("SELECT count(*) FROM completion")) return;
    defer("index", "completion", kDeferredIndexes, indexes_);
  }
  // Builds the dropped indexes again from their own definitions, sorting with a helper thread, and
  // creates the dropped triggers again.
  void rebuild() {
    for (const auto& [name, sql] : triggers_) db_.exec(sql);
    triggers_.clear();
    if (indexes_.empty()) return;
    const std::int64_t threads = db_.scalar("PRAGMA threads");
    db_.exec("PRAGMA threads = 2");
    for (const auto& [name, sql] : indexes_) db_.exec(sql);
    indexes_.clear();
    db_.exec("PRAGMA threads = " + std::to_string(threads));
  }

 private:
  using Definitions = std::vector<std::pair<std::string, std::string>>;

  // Drops the `type` objects of `table` named in `names` (those the lexicon has), keeping their
  // definitions in `dropped`.
  template <std::size_t N>
  void defer(std::string_view type, std::string_view table, const std::string_view (&names)[N],
             Definitions& dropped) {
    sql::Statement list = db_.prepare(
        "SELECT name, sql FROM sqlite_schema WHERE type = ?1 AND tbl_name = ?2 AND sql IS NOT "
        "NULL");
    list.bind(1, type).bind(2, table);
    while (list.step()) {
      const std::string name = list.text(0);
      if (std::find(std::begin(names), std::end(names), name) != std::end(names))
        dropped.emplace_back(name, list.text(1));
    }
    list = sql::Statement();
    for (const auto& [name, sql] : dropped)
      db_.exec((type == "index" ? "DROP INDEX " : "DROP TRIGGER ") + name);
  }

  sql::Database& db_;
  Definitions indexes_, triggers_;
};

// The autocomplete candidates an import writes: a name or gloss, keywords, related words and
// notation codes.
std::int64_t newCandidates(const LexiconContent& content) {
  std::size_t count = 0;
  for (const HandConfigurationEntry& entry : content.handConfigurations)
    count += 1 + entry.notations.size();
  for (const SignEntry& entry : content.signs) {
    count += 1 + entry.notations.size();
    count += entry.words.size();
  }
  return static_cast<std::int64_t>(count);
}

// The gesture and sign documents of an import: every name they use must resolve (in the content
// first, then in the lexicon) and every sign must flatten under the Movement-Hold rules; and what
// the row of each new sign needs (its stored document, its notations and words as JSON) with the
// autocomplete candidates of all of them. A large import does this on a thread of its own with
// a read-only connection while the import's connection plans and writes: its snapshot is the
// lexicon as it was when the import took the write lock, which is what the checks must see (the
// content itself comes from the overlay), and nothing else can change it before the import
// commits. The thread prepares the rows first (they need nothing from the plan), then gathers the
// candidates once the plan says which signs are new, then checks. The writer takes each text when
// it needs it, waiting if it came too soon; problems are collected and reported after the writes,
// which the import then rolls back.
class DocumentWork {
 public:
  // Starts at once when the import is large (after the import took the write lock); planned()
  // must follow. `signTexts`, when given, holds the text each sign was read from.
  DocumentWork(const std::filesystem::path& path, const LexiconContent& content,
               const std::vector<std::string_view>* signTexts)
      : content_(content), signTexts_(signTexts), prepared_(content.signs.size()) {
    if (content.gestures.size() + content.signs.size() < kThreadFrom) return;
    thread_ = std::thread([this, path] {
      try {
        sql::Database reader = sql::Database::open(path.string(), {.readOnly = true});
        reader.busyTimeout(10000);
        sql::Transaction snapshot(reader, sql::Transaction::Mode::Read);
        run(reader);
      } catch (...) {
        failure_ = std::current_exception();
        failed_.store(true, std::memory_order_release);
        made_.store(prepared_.size(), std::memory_order_release);
        made_.notify_all();
        gathered_.store(true, std::memory_order_release);
        gathered_.notify_all();
      }
    });
  }
  ~DocumentWork() {
    stop_.store(true, std::memory_order_relaxed);
    planned(nullptr, 0);  // a thread still waiting for the plan goes on, to stop
    if (thread_.joinable()) thread_.join();
  }
  DocumentWork(const DocumentWork&) = delete;
  DocumentWork& operator=(const DocumentWork&) = delete;

  // The plan, once: `replaced[i]` is the id sign i replaces (0: a new sign; it must live as long
  // as this); new signs get ids from `firstId` on (0: none, their candidates are not gathered).
  // A small import does all its work here, on the import's connection.
  void planned(sql::Database& db, const std::vector<std::int64_t>& replaced, std::int64_t firstId) {
    planned(&replaced, firstId);
    if (!thread_.joinable()) run(db);
  }

  // What the rows of sign `i` need; valid while this lives.
  const store::PreparedSign& prepared(std::size_t i) {
    waitFor(made_, i + 1);
    return prepared_[i];
  }
  // Where the candidates of every new sign are gathered (null when they are not): complete after
  // waitForCandidates().
  store::CandidateBatch* candidates() { return firstId_ == 0 ? nullptr : &candidates_; }
  void waitForCandidates() { waitFor(gathered_, true); }
  // The prepared rows, to be freed elsewhere (after finish()).
  std::vector<store::PreparedSign> releasePrepared() { return std::move(prepared_); }
  // Waits for the checks; the problems they found (empty when none). Rethrows what stopped them.
  std::string finish() {
    if (thread_.joinable()) thread_.join();
    if (failure_) std::rethrow_exception(failure_);
    std::string problems = gestureProblems_;
    if (!signProblems_.empty()) appendProblem(problems, signProblems_);
    return problems;
  }

 private:
  // Below this many documents the checks run on the import's own connection, before the writes.
  static constexpr std::size_t kThreadFrom = 256;
  // The writer is told about new texts in steps of this many (each telling may wake it).
  static constexpr std::size_t kPublishEvery = 64;

  void planned(const std::vector<std::int64_t>* replaced, std::int64_t firstId) {
    if (plan_.load(std::memory_order_acquire)) return;
    replaced_ = replaced;
    firstId_ = firstId;
    plan_.store(true, std::memory_order_release);
    plan_.notify_all();
  }

  template <typename T>
  void waitFor(std::atomic<T>& value, T enough) {
    T now = value.load(std::memory_order_acquire);
    while (now < enough) {
      value.wait(now, std::memory_order_acquire);
      now = value.load(std::memory_order_acquire);
    }
    // failure_ is read only once failed_ says it was written (it may be while the checks run).
    if (failed_.load(std::memory_order_acquire)) std::rethrow_exception(failure_);
  }

  // First what the writer waits for, then the checks, which it does not.
  void run(sql::Database& db) {
    for (std::size_t i = 0; i < content_.signs.size(); ++i) {
      if (stop_.load(std::memory_order_relaxed)) return;
      // The document as written (without white space) costs less than dumping it.
      std::optional<std::string> document;
      if (signTexts_ != nullptr && !(*signTexts_)[i].empty())
        document = signDocumentText((*signTexts_)[i]);
      prepared_[i] = store::prepareSign(content_.signs[i], std::move(document));
      if ((i + 1) % kPublishEvery == 0 || i + 1 == content_.signs.size()) {
        made_.store(i + 1, std::memory_order_release);
        made_.notify_all();
      }
    }
    plan_.wait(false, std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed) || replaced_ == nullptr) return;
    std::int64_t nextId = firstId_;
    for (std::size_t i = 0; i < content_.signs.size() && nextId != 0; ++i) {
      if (stop_.load(std::memory_order_relaxed)) return;
      if ((*replaced_)[i] != 0) continue;
      candidates_.add(content_.signs[i], nextId);  // the ids the writer gives, while they last
      nextId = nextId < std::numeric_limits<std::int64_t>::max() ? nextId + 1 : 0;
    }
    candidates_.sort();
    gathered_.store(true, std::memory_order_release);
    gathered_.notify_all();
    const DatabaseResolver resolver(db, &content_, true);
    checkDocuments(content_, resolver, signProblems_, gestureProblems_, &stop_);
  }

  const LexiconContent& content_;
  const std::vector<std::string_view>* signTexts_;
  const std::vector<std::int64_t>* replaced_ = nullptr;  // set by the plan
  std::int64_t firstId_ = 0;
  std::atomic<bool> plan_{false};
  std::vector<store::PreparedSign> prepared_;
  store::CandidateBatch candidates_;
  std::atomic<std::size_t> made_{0};
  std::atomic<bool> gathered_{false};
  std::atomic<bool> stop_{false};
  std::exception_ptr failure_;
  std::atomic<bool> failed_{false};
  std::string gestureProblems_, signProblems_;
  std::thread thread_;
};

// Imports of fewer signs free their content where they are.
constexpr std::size_t kDisposeFrom = 1000;

// What import will do with one entry: add it, or replace the entry with this id.
// `disposable`, when given, is `content` itself, which the caller drops afterwards: it is freed on
// another thread while the import builds its indexes and commits (freeing the documents of
// 100,000 signs took about as long as committing them).
// `signTexts`, when given, holds the text of each sign of `content`.
class SqliteImportLookup final : public ImportLookup {
 public:
  explicit SqliteImportLookup(sql::Database& db) : db_(db) {}
  std::optional<std::int64_t> findId(EntryKind kind, std::string_view name,
                                     std::string_view language) override {
    return store::findId(db_, kind, name, language);
  }
  bool languageExists(std::string_view code) override { return store::languageExists(db_, code); }

 private:
  sql::Database& db_;
};

Result<ImportReport> runImport(Lexicon::Impl& impl, const LexiconContent& content,
                               const ImportOptions& options, std::string problems,
                               LexiconContent* disposable = nullptr,
                               const std::vector<std::string_view>* signTexts = nullptr) {
  if (Status writable = impl.requireWritable(); !writable) return writable.error();
  try {
    sql::Database& db = impl.db;
    const ImportCache cache(db);
    // The write lock is taken first, so nothing changes between the checks and the writes.
    sql::Transaction transaction(db);
    ImportPlan plan;  // before `documents`, whose thread reads it until it is joined
    // A large import's documents are prepared on another thread while this one plans.
    DocumentWork documents(impl.path, content, signTexts);

    SqliteImportLookup lookup(db);
    planImport(content, options, lookup, plan, problems);
    // Gesture and sign documents (checked meanwhile when there are many).
    const std::int64_t firstSignId = store::nextSignId(db);
    documents.planned(db, plan.signs, firstSignId);
    if (!problems.empty()) {
      if (const std::string found = documents.finish(); !found.empty())
        appendProblem(problems, found);
      return Error{problems};  // the transaction rolls back: nothing changed
    }

    ImportReport report;
    DeferredSchema deferred(
        db, newCandidates(content),
        static_cast<std::size_t>(std::count(plan.signs.begin(), plan.signs.end(), 0)));
    auto apply = [&db](const auto& entries, const std::vector<std::int64_t>& ids,
                       std::int64_t& added, std::int64_t& replaced) {
      for (std::size_t i = 0; i < entries.size(); ++i) {
        std::int64_t id = ids[i];
        if (id != 0) {
          store::replace(db, id, entries[i]);
          ++replaced;
        } else {
          id = store::insert(db, entries[i]);
          ++added;
        }
      }
    };
    for (const SignLanguage& language : content.signLanguages) {
      if (!store::languageExists(db, language.code)) ++report.added.signLanguages;
      store::putLanguage(db, language);
    }
    apply(content.handConfigurations, plan.handConfigurations, report.added.handConfigurations,
          report.replaced.handConfigurations);
    apply(content.postures, plan.postures, report.added.postures, report.replaced.postures);
    apply(content.facialSignals, plan.facialSignals, report.added.facialSignals,
          report.replaced.facialSignals);
    apply(content.gestures, plan.gestures, report.added.gestures, report.replaced.gestures);
    std::vector<std::int64_t> signIds;
    signIds.reserve(content.signs.size());
    {
      // New signs many rows per statement; a replaced sign keeps what autocomplete learnt for it,
      // row by row.
      store::SignBulkWriter writer(db, documents.candidates());
      // The full-text rows first, while the other thread prepares the rest.
      std::vector<const SignEntry*> added;
      added.reserve(content.signs.size());
      for (std::size_t i = 0; i < content.signs.size(); ++i) {
        if (plan.signs[i] == 0) added.push_back(&content.signs[i]);
      }
      writer.writeSearchRows(added);
      for (std::size_t i = 0; i < content.signs.size(); ++i) {
        if (const std::int64_t id = plan.signs[i]; id != 0) {
          store::replace(db, id, content.signs[i]);
          signIds.push_back(id);
          ++report.replaced.signs;
        } else {
          signIds.push_back(writer.insert(content.signs[i], documents.prepared(i)));
          ++report.added.signs;
        }
      }
      documents.waitForCandidates();
      writer.finish();
    }
    for (std::size_t i = 0; i < content.signs.size(); ++i) {
      if (content.signs[i].links.empty() && plan.signs[i] == 0) continue;
      std::vector<std::int64_t> targets = plan.linkTargets[i];
      for (std::int64_t& target : targets) {
        if (target < 0) target = signIds[static_cast<std::size_t>(-target - 1)];
      }
      store::writeLinks(db, signIds[i], content.signs[i].links, targets);
    }
    // The indexes are built while the other thread may still be checking documents (an import
    // they fail builds them in vain, but a good one need not wait for the checks first).
    deferred.rebuild();
    const std::string found = documents.finish();
    // Nothing below reads the content.
    std::jthread disposer;
    if (content.signs.size() >= kDisposeFrom) {
      LexiconContent gone;
      if (disposable != nullptr) gone = std::move(*disposable);
      disposer = std::jthread([gone = std::move(gone), prepared = documents.releasePrepared()] {});
    }
    if (!found.empty()) return Error{found};  // the transaction rolls back: nothing changed
    transaction.commit();
    return report;
  } catch (const sql::SqliteError& error) {
    return Error{impl.describe(error)};
  }
}

}  // namespace

Result<ImportReport> Lexicon::importContent(const LexiconContent& content,
                                            const ImportOptions& options) {
  return runImport(*impl_, content, options, {});
}

Result<ImportReport> Lexicon::importDocument(const Json& document, const ImportOptions& options) {
  std::string problems;
  LexiconContent content = readLexiconDocument(document, problems);
  return runImport(*impl_, content, options, std::move(problems), &content);
}

Result<ImportReport> Lexicon::importText(std::string_view text, const ImportOptions& options) {
  // Depth, repeated keys, numbers beyond a double and U+0000 as in every document a person hands
  // in (any size: the reader streams). The reader itself reads what nlohmann reads.
  if (auto problem = jsonLimitProblem(text, {.maxBytes = 0})) return Error{*problem};
  std::string problems;
  std::vector<std::string_view> signTexts;
  auto content = readLexiconText(text, problems, &signTexts);
  if (!content) return content.error();
  const bool texts = signTexts.size() == content->signs.size();
  return runImport(*impl_, *content, options, std::move(problems), &*content,
                   texts ? &signTexts : nullptr);
}

Result<LexiconContent> Lexicon::exportContent(const ExportOptions& options) {
  try {
    sql::Database& db = impl_->db;
    sql::Transaction snapshot(db, sql::Transaction::Mode::Read);
    LexiconContent content;
    auto ids = [&db](const std::string& sql, const std::string& language = {}) {
      std::vector<std::int64_t> list;
      sql::Statement select = db.prepare(sql);
      if (sql.find("?1") != std::string::npos) select.bind(1, language);
      while (select.step()) list.push_back(select.integer(0));
      return list;
    };
    {
      sql::Statement select = db.prepare(
          "SELECT code, name FROM sign_language WHERE ?1 = '' OR code = ?1 ORDER BY code");
      select.bind(1, options.language);
      while (select.step()) content.signLanguages.push_back({select.text(0), select.text(1)});
    }
    for (std::int64_t id : ids("SELECT id FROM hand_configuration ORDER BY id")) {
      content.handConfigurations.push_back(*store::readHandConfiguration(db, id));
    }
    for (std::int64_t id : ids("SELECT id FROM posture ORDER BY id"))
      content.postures.push_back(*store::readPosture(db, id));
    for (std::int64_t id : ids("SELECT id FROM facial_signal ORDER BY id")) {
      content.facialSignals.push_back(*store::readFacialSignal(db, id));
    }
    for (std::int64_t id : ids("SELECT id FROM gesture ORDER BY id"))
      content.gestures.push_back(*store::readGesture(db, id));
    for (std::int64_t id :
         ids("SELECT id FROM sign WHERE ?1 = '' OR language = ?1 ORDER BY id", options.language)) {
      content.signs.push_back(*store::readSign(db, id));
    }
    snapshot.commit();
    return content;
  } catch (const sql::SqliteError& error) {
    return Error{impl_->describe(error)};
  } catch (const nlohmann::json::exception& error) {
    return Error{impl_->path.string() + ": the lexicon holds a document that does not read back (" +
                 std::string(error.what()) + ")"};
  }
}

}  // namespace signwright::lexicon
