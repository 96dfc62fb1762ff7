#pragma once
// A thin RAII layer over the SQLite C API for the lexicon's own use (not installed). Failures
// throw SqliteError inside the library; the public Lexicon API turns them into Error values.

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace signwright::lexicon::sql {

class SqliteError : public std::runtime_error {
 public:
  SqliteError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const {
    return code_;
  }  // primary SQLite result code (SQLITE_BUSY, SQLITE_CORRUPT, ...)

 private:
  int code_;
};

class Statement {
 public:
  Statement() = default;
  Statement(sqlite3* db, sqlite3_stmt* stmt) : db_(db), stmt_(stmt) {}
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement();

  // Parameters are 1-based, as in SQL (?1, ?2, ...).
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view text);
  Statement& bind(int index, const char* text) { return bind(index, std::string_view(text)); }
  Statement& bind(int index, const std::string& text) {
    return bind(index, std::string_view(text));
  }
  // Binds text without copying it: it must stay as it is until the statement has run.
  Statement& bindRef(int index, std::string_view text);
  Statement& bindBlob(int index, std::span<const std::uint8_t> bytes);
  Statement& bindNull(int index);

  // Advances; true while a row is available. Throws on errors.
  bool step();
  // Runs a statement that returns no rows (or ignores them) and resets it.
  void run();
  void reset();

  std::int64_t integer(int column) const;
  double real(int column) const;
  std::string text(int column) const;
  std::vector<std::uint8_t> blob(int column) const;
  bool isNull(int column) const;

 private:
  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
};

struct OpenFlags {
  bool readOnly = false;
  bool create = false;
};

// Resets a statement when it goes out of scope, also when reading its row throws: a statement
// left stepping keeps its read transaction open (the connection would go on seeing that snapshot).
class ResetOnExit {
 public:
  explicit ResetOnExit(Statement& statement) : statement_(statement) {}
  ~ResetOnExit() { statement_.reset(); }
  ResetOnExit(const ResetOnExit&) = delete;
  ResetOnExit& operator=(const ResetOnExit&) = delete;

 private:
  Statement& statement_;
};

class Database {
 public:
  Database() = default;
  static Database open(const std::string& path, OpenFlags flags);
  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  ~Database();

  bool isOpen() const { return db_ != nullptr; }
  void exec(std::string_view sql);
  Statement prepare(std::string_view sql);
  // A statement prepared once per connection and reused (reset and unbound when handed out).
  Statement& cached(std::string_view sql);
  std::int64_t lastInsertId() const;
  int changes() const;
  std::int64_t scalar(std::string_view sql);  // first column of the first row (0 without rows)
  void busyTimeout(int milliseconds);
  sqlite3* handle() const { return db_; }
  void close();

 private:
  explicit Database(sqlite3* db) : db_(db) {}
  sqlite3* db_ = nullptr;
  std::unordered_map<std::string, std::unique_ptr<Statement>> cache_;
};

// Writes many rows of one table with one statement: INSERT OR FAIL INTO t (columns) SELECT * FROM
// (VALUES (...), (...), ...) WHERE column1 IS NOT NULL. Each execution of an INSERT opens and
// closes cursors on the table and each of its indexes, which costs more than writing one small
// row; a statement of many rows pays that once for all of them. A statement runs when it is full
// and on flush(); the rows not filled then are left NULL and skipped, so the first column must
// never be NULL. With a `parent` (a table this one refers to through a foreign key), the parent's
// waiting rows are written first.
//
// For use inside a transaction that is rolled back when a write fails. OR FAIL keeps the rows a
// failing statement wrote before the failing one, so that SQLite needs no statement journal for a
// table without foreign keys (a foreign key checked at each statement still needs one).
// `upsert`, when given, follows the rows: "ON CONFLICT (...) DO UPDATE SET ...".
class BatchInsert {
 public:
  BatchInsert(Database& db, std::string_view table, std::initializer_list<std::string_view> columns,
              int rowsPerStatement, BatchInsert* parent = nullptr, std::string_view upsert = {});
  BatchInsert(const BatchInsert&) = delete;
  BatchInsert& operator=(const BatchInsert&) = delete;

  // Starts the next row (running the statement first when it is full); bind its values with the
  // 0-based column index.
  BatchInsert& row();
  template <typename T>
  BatchInsert& bind(int column, T&& value) {
    statement_->bind(base_ + column + 1, std::forward<T>(value));
    return *this;
  }
  // Text that stays as it is until the statement runs (flush() at the latest): not copied.
  BatchInsert& bindRef(int column, std::string_view text) {
    statement_->bindRef(base_ + column + 1, text);
    return *this;
  }
  // Writes the rows bound so far.
  void flush();

 private:
  Statement* statement_ = nullptr;
  BatchInsert* parent_;
  int columns_;
  int rows_;
  int filled_ = 0;
  int base_ = 0;
};

// Runs `body` inside BEGIN IMMEDIATE ... COMMIT; rolls back if it throws. IMMEDIATE takes the write
// lock up front so that two processes wait (busy timeout) instead of failing half-way.
class Transaction {
 public:
  enum class Mode : std::uint8_t { Write = 1, Read = 2 };
  // Read: BEGIN DEFERRED, a consistent snapshot for several queries (WAL readers never wait).
  explicit Transaction(Database& db, Mode mode = Mode::Write);
  ~Transaction();
  void commit();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace signwright::lexicon::sql
