#include "sqlite.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <system_error>
#include <utility>

namespace signwright::lexicon::sql {

namespace {

[[noreturn]] void fail(sqlite3* db, int code) {
  const char* message = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(code);
  throw SqliteError(code & 0xff, message);
}

void check(sqlite3* db, int code) {
  if (code != SQLITE_OK) fail(db, code);
}

}  // namespace

Statement::Statement(Statement&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), stmt_(std::exchange(other.stmt_, nullptr)) {}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    if (stmt_ != nullptr) sqlite3_finalize(stmt_);
    db_ = std::exchange(other.db_, nullptr);
    stmt_ = std::exchange(other.stmt_, nullptr);
  }
  return *this;
}

Statement::~Statement() {
  if (stmt_ != nullptr) sqlite3_finalize(stmt_);
}

Statement& Statement::bind(int index, std::int64_t value) {
  check(db_, sqlite3_bind_int64(stmt_, index, value));
  return *this;
}

Statement& Statement::bind(int index, double value) {
  check(db_, sqlite3_bind_double(stmt_, index, value));
  return *this;
}

Statement& Statement::bind(int index, std::string_view text) {
  check(db_,
        sqlite3_bind_text64(stmt_, index, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8));
  return *this;
}

Statement& Statement::bindRef(int index, std::string_view text) {
  check(db_,
        sqlite3_bind_text64(stmt_, index, text.data(), text.size(), SQLITE_STATIC, SQLITE_UTF8));
  return *this;
}

Statement& Statement::bindBlob(int index, std::span<const std::uint8_t> bytes) {
  check(db_, sqlite3_bind_blob64(stmt_, index, bytes.data(), bytes.size(), SQLITE_TRANSIENT));
  return *this;
}

Statement& Statement::bindNull(int index) {
  check(db_, sqlite3_bind_null(stmt_, index));
  return *this;
}

bool Statement::step() {
  const int code = sqlite3_step(stmt_);
  if (code == SQLITE_ROW) return true;
  if (code == SQLITE_DONE) return false;
  // The statement must be reset before it can run again; keep the error of the step.
  const std::string message = sqlite3_errmsg(db_);
  sqlite3_reset(stmt_);
  throw SqliteError(code & 0xff, message);
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t Statement::integer(int column) const {
  return sqlite3_column_int64(stmt_, column);
}
double Statement::real(int column) const {
  return sqlite3_column_double(stmt_, column);
}

std::string Statement::text(int column) const {
  const auto* data = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
  if (data == nullptr) return {};
  return std::string(data, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)));
}

std::vector<std::uint8_t> Statement::blob(int column) const {
  const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, column));
  if (data == nullptr) return {};
  return std::vector<std::uint8_t>(data, data + sqlite3_column_bytes(stmt_, column));
}

bool Statement::isNull(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

namespace {

// bit_xor(x): the exclusive or of a group's integers (0 for none). The autocomplete candidates
// keep the exclusive or of their entries' ids (see schema version 4).
void bitXorStep(sqlite3_context* context, int, sqlite3_value** values) {
  auto* sum =
      static_cast<sqlite3_int64*>(sqlite3_aggregate_context(context, sizeof(sqlite3_int64)));
  if (sum == nullptr) {
    sqlite3_result_error_nomem(context);
    return;
  }
  if (sqlite3_value_type(values[0]) != SQLITE_NULL) *sum ^= sqlite3_value_int64(values[0]);
}

void bitXorFinal(sqlite3_context* context) {
  auto* sum = static_cast<sqlite3_int64*>(sqlite3_aggregate_context(context, 0));
  sqlite3_result_int64(context, sum == nullptr ? 0 : *sum);
}

// SQLite counts every allocation it makes under one mutex for the whole process (for
// sqlite3_memory_used() and heap limits, which Signwright does not use). An import's two
// connections on two threads then contend for that mutex at every allocation: turned off, the
// benchmark's import of 100,000 signs took 1.70 s instead of 1.90 s (medians of ten alternating
// runs). This has to happen before SQLite initialises; when the process has used SQLite before,
// sqlite3_config() refuses and the counting stays on, which only costs that time.
void configureSqliteOnce() {
  static const bool configured = [] {
    sqlite3_config(SQLITE_CONFIG_MEMSTATUS, 0);
    return true;
  }();
  (void)configured;
}

}  // namespace

namespace {

// A file: URI for `path` (RFC 3986 percent escapes for what a URI would read as its syntax).
std::string fileUri(const std::string& path, std::string_view query) {
  std::string uri = "file:";
  for (const char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      static constexpr char kHex[] = "0123456789ABCDEF";
      const auto byte = static_cast<unsigned char>(c);
      uri += '%';
      uri += kHex[byte >> 4];
      uri += kHex[byte & 15];
    } else {
      uri += c;
    }
  }
  return uri + "?" + std::string(query);
}

enum class ReadAccess { ReadWriteQueryOnly, ReadOnly, Immutable };

// How a connection that only reads opens the file. A WAL database's reader needs the -shm and
// -wal files beside it; a read-only connection makes them when they are missing and leaves them
// behind, and cannot make them in a folder it may not write to.
// - The file and its folder writable, no -wal or -shm (the file at rest): a read-write connection
//   that refuses every write (PRAGMA query_only); the last connection's close removes the side
//   files again, as a writer's does.
// - The folder not writable and no -shm (an installed lexicon, a read-only mount): nobody can be
//   writing it, as no writer could make its log there: immutable, which needs no side files.
// - Otherwise (another process has it open, or the file alone is write-protected): read-only,
//   with the side files that are there.
ReadAccess readAccess(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path file(path);
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const bool hasWal = fs::exists(path + "-wal", ec);
  const bool hasShm = fs::exists(path + "-shm", ec);
  const bool folderWritable = ::access(folder.c_str(), W_OK) == 0;
  if (!folderWritable) return hasShm ? ReadAccess::ReadOnly : ReadAccess::Immutable;
  if (!hasWal && !hasShm && ::access(path.c_str(), W_OK) == 0)
    return ReadAccess::ReadWriteQueryOnly;
  return ReadAccess::ReadOnly;
}

}  // namespace

Database Database::open(const std::string& path, OpenFlags flags) {
  configureSqliteOnce();
  sqlite3* db = nullptr;
  const ReadAccess access = flags.readOnly ? readAccess(path) : ReadAccess::ReadWriteQueryOnly;
  int mode = flags.readOnly && access != ReadAccess::ReadWriteQueryOnly ? SQLITE_OPEN_READONLY
                                                                        : SQLITE_OPEN_READWRITE;
  if (flags.create && !flags.readOnly) mode |= SQLITE_OPEN_CREATE;
  // One connection per thread (NOMUTEX); EXRESCODE gives the precise reason on failure.
  mode |= SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE;
  std::string name = path;
  if (flags.readOnly && access == ReadAccess::Immutable) {
    name = fileUri(path, "immutable=1");
    mode |= SQLITE_OPEN_URI;
  }
  const int code = sqlite3_open_v2(name.c_str(), &db, mode, nullptr);
  if (code != SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(code);
    sqlite3_close_v2(db);
    throw SqliteError(code & 0xff, message);
  }
  sqlite3_extended_result_codes(db, 0);
  sqlite3_create_function_v2(db, "bit_xor", 1, SQLITE_UTF8 | SQLITE_DETERMINISTIC, nullptr, nullptr,
                             bitXorStep, bitXorFinal, nullptr);
  Database opened(db);
  if (flags.readOnly && access == ReadAccess::ReadWriteQueryOnly)
    opened.exec("PRAGMA query_only = 1");
  return opened;
}

Database::Database(Database&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), cache_(std::move(other.cache_)) {}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    close();
    db_ = std::exchange(other.db_, nullptr);
    cache_ = std::move(other.cache_);
  }
  return *this;
}

Database::~Database() {
  close();
}

void Database::close() {
  cache_.clear();  // statements first: a connection with live statements does not close
  if (db_ != nullptr) sqlite3_close_v2(db_);
  db_ = nullptr;
}

void Database::exec(std::string_view sql) {
  char* message = nullptr;
  const std::string text(sql);
  const int code = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &message);
  if (code != SQLITE_OK) {
    std::string why = message != nullptr ? message : sqlite3_errstr(code);
    sqlite3_free(message);
    throw SqliteError(code & 0xff, why);
  }
}

Statement Database::prepare(std::string_view sql) {
  sqlite3_stmt* stmt = nullptr;
  check(db_, sqlite3_prepare_v3(db_, sql.data(), static_cast<int>(sql.size()), 0, &stmt, nullptr));
  return Statement(db_, stmt);
}

Statement& Database::cached(std::string_view sql) {
  auto it = cache_.find(std::string(sql));
  if (it == cache_.end()) {
    sqlite3_stmt* stmt = nullptr;
    check(db_, sqlite3_prepare_v3(db_, sql.data(), static_cast<int>(sql.size()),
                                  SQLITE_PREPARE_PERSISTENT, &stmt, nullptr));
    it = cache_.emplace(std::string(sql), std::make_unique<Statement>(db_, stmt)).first;
  }
  it->second->reset();
  return *it->second;
}

std::int64_t Database::lastInsertId() const {
  return sqlite3_last_insert_rowid(db_);
}
int Database::changes() const {
  return sqlite3_changes(db_);
}

std::int64_t Database::scalar(std::string_view sql) {
  Statement statement = prepare(sql);
  return statement.step() ? statement.integer(0) : 0;
}

void Database::busyTimeout(int milliseconds) {
  check(db_, sqlite3_busy_timeout(db_, milliseconds));
}

BatchInsert::BatchInsert(Database& db, std::string_view table,
                         std::initializer_list<std::string_view> columns, int rowsPerStatement,
                         BatchInsert* parent, std::string_view upsert)
    : parent_(parent), columns_(static_cast<int>(columns.size())), rows_(rowsPerStatement) {
  std::string sql = "INSERT OR FAIL INTO " + std::string(table) + " (";
  for (std::string_view column : columns) {
    if (column != *columns.begin()) sql += ", ";
    sql += column;
  }
  sql += ") SELECT * FROM (VALUES ";
  std::string row = "(";
  for (int c = 0; c < columns_; ++c) row += c == 0 ? "?" : ", ?";
  row += ")";
  for (int r = 0; r < rows_; ++r) sql += (r == 0 ? "" : ", ") + row;
  sql += ") WHERE column1 IS NOT NULL";
  if (!upsert.empty()) sql += " " + std::string(upsert);
  // Cached: a connection that imports again reuses the statement.
  statement_ = &db.cached(sql);
}

BatchInsert& BatchInsert::row() {
  if (filled_ == rows_) flush();
  base_ = filled_ * columns_;
  ++filled_;
  return *this;
}

void BatchInsert::flush() {
  if (filled_ == 0) return;
  if (parent_ != nullptr) parent_->flush();
  // run() resets the statement and sets every parameter to NULL again.
  statement_->run();
  filled_ = 0;
}

Transaction::Transaction(Database& db, Mode mode) : db_(db) {
  db_.exec(mode == Mode::Write ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED");
}

Transaction::~Transaction() {
  if (!done_) {
    try {
      db_.exec("ROLLBACK");
    } catch (const SqliteError&) {
      // The transaction may already have been rolled back by SQLite itself (for example after
      // SQLITE_FULL); nothing is left to undo.
    }
  }
}

void Transaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

}  // namespace signwright::lexicon::sql
