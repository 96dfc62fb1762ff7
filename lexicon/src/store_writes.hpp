#pragma once
// Row-level writes and reads used by the public Lexicon methods and by import. Each runs inside
// the caller's transaction and throws sql::SqliteError on failure.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "signwright/lexicon/entries.hpp"
#include "sqlite.hpp"

namespace signwright::lexicon::store {

std::optional<std::int64_t> findId(sql::Database& db, EntryKind kind, std::string_view name,
                                   std::string_view language = {});
bool languageExists(sql::Database& db, std::string_view code);
void putLanguage(sql::Database& db, const SignLanguage& language);

std::int64_t insert(sql::Database& db, const HandConfigurationEntry& entry);
std::int64_t insert(sql::Database& db, const PostureEntry& entry);
std::int64_t insert(sql::Database& db, const FacialSignalEntry& entry);
std::int64_t insert(sql::Database& db, const GestureEntry& entry);
// Signs are written in two steps so that links can point at signs written later.
std::int64_t insert(sql::Database& db, const SignEntry& entry);
void replace(sql::Database& db, std::int64_t id, const HandConfigurationEntry& entry);
void replace(sql::Database& db, std::int64_t id, const PostureEntry& entry);
void replace(sql::Database& db, std::int64_t id, const FacialSignalEntry& entry);
void replace(sql::Database& db, std::int64_t id, const GestureEntry& entry);
void replace(sql::Database& db, std::int64_t id, const SignEntry& entry);
// What the rows of a new sign need besides the entry, made beforehand (on any thread).
struct PreparedSign {
  std::string document;                      // entry.document as JSON text
  std::string notationsColumn, wordsColumn;  // its notations and words as the sign row holds them
};
// `document`, when given, is entry.document written already (signDocumentText()), else it is
// dumped.
PreparedSign prepareSign(const SignEntry& entry, std::optional<std::string> document = {});

// The autocomplete candidates of many new signs gathered per distinct text (on any thread), then
// written at once. The entries must stay as they are until write().
class CandidateBatch {
 public:
  CandidateBatch();
  ~CandidateBatch();
  CandidateBatch(CandidateBatch&&) noexcept;
  CandidateBatch& operator=(CandidateBatch&&) noexcept;
  void add(const SignEntry& entry, std::int64_t id);  // every candidate of a new sign
  // Puts what was added in the order write() writes it (write() does unless this came after the
  // last add()); for the thread that gathers.
  void sort();
  void write(sql::Database& db);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The id the next new sign gets from SQLite (one more than the largest), 0 when the largest is the
// largest possible (SQLite then picks unused ids at random).
std::int64_t nextSignId(sql::Database& db);

// Adds new signs with statements of many rows each (for imports of many signs). Each sign gets the
// id INSERT would give it (nextSignId() and on). Rows are written when a statement is full;
// finish() writes the rest and must come before anything reads or refers to the new signs. The
// entries and their prepared rows are read when their rows are written: they must stay as they
// are until finish(). The candidates are gathered by the writer unless `gathered` holds those of
// every sign given to insert() with the ids it will give (nextSignId() and on, in order, as long
// as they do not run out). For a transaction that is rolled back if a write fails (see
// sql::BatchInsert).
class SignBulkWriter {
 public:
  explicit SignBulkWriter(sql::Database& db, CandidateBatch* gathered = nullptr);
  ~SignBulkWriter();
  SignBulkWriter(const SignBulkWriter&) = delete;
  SignBulkWriter& operator=(const SignBulkWriter&) = delete;
  std::int64_t insert(const SignEntry& entry, const PreparedSign& prepared);  // the new id
  // Writes the full-text rows of the signs insert() will be given next, in that order, before
  // any of their other rows (insert() then writes none of theirs): they need only the entries'
  // texts, so they can be written while what the other rows need is still being made. Does
  // nothing when the ids would run out (insert() then writes them as usual).
  void writeSearchRows(const std::vector<const SignEntry*>& entries);
  void finish();

 private:
  struct Batches;
  sql::Database& db_;
  std::unique_ptr<Batches> batches_;
  std::int64_t nextId_ = 0;          // 0: the ids ran out, insert row by row
  std::size_t searchesWritten_ = 0;  // of the signs insert() is given next
  bool gathered_ = false;
};

// Replaces a sign's links; every target must exist (targetIds gives their ids in order).
void writeLinks(sql::Database& db, std::int64_t signId, const std::vector<SignLink>& links,
                const std::vector<std::int64_t>& targetIds);
bool remove(sql::Database& db, EntryKind kind, std::int64_t id);

std::optional<HandConfigurationEntry> readHandConfiguration(sql::Database& db, std::int64_t id);
std::optional<PostureEntry> readPosture(sql::Database& db, std::int64_t id);
std::optional<FacialSignalEntry> readFacialSignal(sql::Database& db, std::int64_t id);
std::optional<GestureEntry> readGesture(sql::Database& db, std::int64_t id);
std::optional<SignEntry> readSign(sql::Database& db, std::int64_t id);

}  // namespace signwright::lexicon::store
