// Opening, creating and migrating lexicon files. Nothing is written to an existing file until its
// header and schema have been recognised (checkLexiconFile, then a read-only connection).

#include <sqlite3.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <set>
#include <system_error>

#include "schema.hpp"
#include "store_internal.hpp"

namespace signwright::lexicon {

namespace fs = std::filesystem;

namespace {

std::uint32_t bigEndian32(const unsigned char* bytes) {
  return static_cast<std::uint32_t>(bytes[0]) << 24 | static_cast<std::uint32_t>(bytes[1]) << 16 |
         static_cast<std::uint32_t>(bytes[2]) << 8 | static_cast<std::uint32_t>(bytes[3]);
}

std::string hex32(std::uint32_t value) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%08x", value);
  return buffer;
}

Error fileError(const fs::path& path, const std::string& why) {
  return Error{path.string() + ": " + why};
}

}  // namespace

std::string Lexicon::Impl::describe(const sql::SqliteError& error) const {
  switch (error.code()) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return path.string() + ": the lexicon is busy (another process kept it locked); try again";
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
      return damagedMessage(path, error.what());
    case SQLITE_READONLY:
      return path.string() + ": the lexicon is read-only (" + error.what() + ")";
    case SQLITE_FULL:
      return path.string() + ": the disk is full";
    default:
      return path.string() + ": " + error.what();
  }
}

Result<FileCheck> checkLexiconFile(const fs::path& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    if (ec && ec != std::errc::no_such_file_or_directory) return fileError(path, ec.message());
    return FileCheck{false, 0};
  }
  if (fs::is_directory(status)) return fileError(path, "is a directory, not a lexicon");
  const auto size = fs::file_size(path, ec);
  if (ec) return fileError(path, ec.message());
  if (size == 0) return fileError(path, "is an empty file, not a lexicon (it was left unchanged)");
  std::ifstream file(path, std::ios::binary);
  if (!file) return fileError(path, "cannot be opened for reading");
  std::array<unsigned char, 100> header{};
  file.read(reinterpret_cast<char*>(header.data()), header.size());
  const auto got = static_cast<std::size_t>(file.gcount());
  static constexpr char kMagic[16] = {'S', 'Q', 'L', 'i', 't', 'e', ' ', 'f',
                                      'o', 'r', 'm', 'a', 't', ' ', '3', '\0'};
  if (got < 16 || !std::equal(kMagic, kMagic + 16, header.begin())) {
    return fileError(path, "is not a lexicon (not an SQLite database; it was left unchanged)");
  }
  if (got < header.size())
    return fileError(path, "is corrupt (its header is truncated; it was left unchanged)");
  std::uint32_t pageSize = static_cast<std::uint32_t>(header[16]) << 8 | header[17];
  if (pageSize == 1) pageSize = 65536;
  if (pageSize < 512 || pageSize > 65536 || (pageSize & (pageSize - 1)) != 0) {
    return fileError(path, "is corrupt (invalid page size " + std::to_string(pageSize) +
                               "; it was left unchanged)");
  }
  const std::uint32_t applicationId = bigEndian32(&header[68]);
  const auto userVersion = static_cast<std::int32_t>(bigEndian32(&header[60]));
  if (applicationId != static_cast<std::uint32_t>(kApplicationId)) {
    if (applicationId == 0) {
      return fileError(
          path, "is an SQLite database but not a Signwright lexicon (it was left unchanged)");
    }
    return fileError(path, "is the database of another application (application_id " +
                               hex32(applicationId) + ", a lexicon has " +
                               hex32(static_cast<std::uint32_t>(kApplicationId)) +
                               "; it was left unchanged)");
  }
  if (userVersion > kSchemaVersion) {
    return fileError(path, "was written by a newer Signwright (lexicon schema version " +
                               std::to_string(userVersion) + ", this build reads up to " +
                               std::to_string(kSchemaVersion) + "); it was left unchanged");
  }
  if (userVersion < 1) {
    return fileError(path, "is corrupt (lexicon schema version " + std::to_string(userVersion) +
                               "; it was left unchanged)");
  }
  // The page count in the header is valid when "version-valid-for" equals the change counter.
  const std::uint32_t changeCounter = bigEndian32(&header[24]);
  const std::uint32_t validFor = bigEndian32(&header[92]);
  const std::uint32_t pageCount = bigEndian32(&header[28]);
  // While another process has the database open its log (-wal) holds the newest pages and the
  // file's own header may run ahead of the file during a checkpoint; only a file at rest (no log,
  // or an empty one) must be as long as its header says.
  std::error_code walError;
  const fs::path wal = path.string() + "-wal";
  const bool atRest = !fs::exists(wal, walError) || fs::file_size(wal, walError) == 0;
  if (atRest && validFor == changeCounter && pageCount > 0 &&
      size < static_cast<std::uintmax_t>(pageCount) * static_cast<std::uintmax_t>(pageSize)) {
    return fileError(path, "is corrupt (truncated: " + std::to_string(size) +
                               " bytes, the header promises " +
                               std::to_string(static_cast<std::uintmax_t>(pageCount) * pageSize) +
                               "; it was left unchanged)");
  }
  if (size % pageSize != 0) {
    return fileError(path,
                     "is corrupt (its size is not a whole number of pages; it was left unchanged)");
  }
  return FileCheck{true, userVersion};
}

namespace {

// Files SQLite keeps beside a WAL database. A read-only connection to a WAL database creates
// them when they are missing and leaves them behind; after a refusal the ones it created (empty
// or an empty log) are removed again, so a refused file is left as it was found.
class SideFiles {
 public:
  explicit SideFiles(const fs::path& path)
      : wal_(path.string() + "-wal"), shm_(path.string() + "-shm") {
    std::error_code ec;
    hadWal_ = fs::exists(wal_, ec);
    hadShm_ = fs::exists(shm_, ec);
  }
  void removeCreated() const {
    std::error_code ec;
    if (!hadWal_ && fs::exists(wal_, ec) && fs::file_size(wal_, ec) == 0) {
      fs::remove(wal_, ec);
      if (!hadShm_) fs::remove(shm_, ec);
    }
  }

 private:
  fs::path wal_, shm_;
  bool hadWal_ = false, hadShm_ = false;
};

// Reads the schema through a read-only connection: a corrupt file fails here, before anything
// could be written to it. The header may lag behind a WAL database's log, so the version and
// application id are checked again through SQL. Returns the schema version.
Result<int> verifySchema(const fs::path& path, int headerVersion, bool integrity) {
  const SideFiles sideFiles(path);
  auto refuse = [&](Error error) -> Result<int> {
    sideFiles.removeCreated();
    return error;
  };
  try {
    int version = headerVersion;
    {
      sql::Database db = sql::Database::open(path.string(), {.readOnly = true, .create = false});
      db.busyTimeout(10000);
      version = static_cast<int>(db.scalar("PRAGMA user_version"));
      if (db.scalar("PRAGMA application_id") != kApplicationId) {
        db.close();
        return refuse(fileError(path, "is not a Signwright lexicon (it was left unchanged)"));
      }
      if (version > kSchemaVersion) {
        db.close();
        return refuse(fileError(path, "was written by a newer Signwright (lexicon schema version " +
                                          std::to_string(version) + ", this build reads up to " +
                                          std::to_string(kSchemaVersion) +
                                          "); it was left unchanged"));
      }
      std::set<std::string, std::less<>> tables;
      sql::Statement list =
          db.prepare("SELECT name FROM sqlite_schema WHERE type IN ('table', 'view')");
      while (list.step()) tables.insert(list.text(0));
      std::string missing;
      for (std::string_view table : requiredTables(version)) {
        if (tables.count(table) == 0) missing += (missing.empty() ? "" : ", ") + std::string(table);
      }
      if (!missing.empty()) {
        list = sql::Statement();
        db.close();
        return refuse(fileError(path, "is not a lexicon of schema version " +
                                          std::to_string(version) + " (missing tables: " + missing +
                                          "; it was left unchanged)"));
      }
      if (integrity) {
        sql::Statement check = db.prepare("PRAGMA quick_check");
        std::string result;
        while (check.step()) result += (result.empty() ? "" : "; ") + check.text(0);
        if (result != "ok") {
          check = sql::Statement();
          list = sql::Statement();
          db.close();
          return refuse(fileError(path, "is corrupt (" + result + "; it was left unchanged)"));
        }
      }
    }
    return version;
  } catch (const sql::SqliteError& error) {
    if (error.code() == SQLITE_CORRUPT || error.code() == SQLITE_NOTADB) {
      return refuse(
          fileError(path, std::string("is corrupt (") + error.what() + "; it was left unchanged)"));
    }
    if (error.code() == SQLITE_BUSY)
      return refuse(fileError(path, "is busy (locked by another process); try again"));
    return refuse(fileError(path, std::string("cannot be read: ") + error.what()));
  }
}

void configure(sql::Database& db, int busyTimeoutMs, bool writable) {
  db.busyTimeout(busyTimeoutMs);
  db.exec("PRAGMA foreign_keys = ON");
  if (writable) {
    // WAL: readers never block the writer nor the writer the readers. NORMAL is durable across
    // application crashes; after a power cut the last commits may be lost, never the file.
    db.exec("PRAGMA synchronous = NORMAL");
    sql::Statement mode = db.prepare("PRAGMA journal_mode");
    if (mode.step() && mode.text(0) != "wal") {
      mode.reset();
      db.exec("PRAGMA journal_mode = WAL");
    }
  }
}

// Applies the migrations after `from` in one transaction. Another process may have migrated the
// file meanwhile, so the version is read again under the write lock.
void migrate(sql::Database& db) {
  sql::Transaction transaction(db);
  const auto current = static_cast<int>(db.scalar("PRAGMA user_version"));
  for (const Migration& migration : migrations()) {
    if (migration.toVersion <= current) continue;
    db.exec(migration.sql);
  }
  db.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
  transaction.commit();
  // Copy the log into the file now, so that the file's own header shows the new version to a
  // process that looks at it before opening it. Best effort: a reader may hold the log.
  try {
    db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  } catch (const sql::SqliteError&) {
  }
}

}  // namespace

Lexicon::Lexicon(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Lexicon::Lexicon(Lexicon&&) noexcept = default;
Lexicon& Lexicon::operator=(Lexicon&&) noexcept = default;
Lexicon::~Lexicon() = default;

const fs::path& Lexicon::path() const {
  return impl_->path;
}
int Lexicon::schemaVersion() const {
  return impl_->schemaVersion;
}
bool Lexicon::readOnly() const {
  return impl_->readOnly;
}

Result<Lexicon> Lexicon::create(const fs::path& path) {
  std::error_code ec;
  if (fs::exists(path, ec))
    return fileError(path, "already exists; a lexicon is never overwritten");
  // Built under a temporary name and linked into place, so that the path never holds a half-made
  // lexicon and an existing file is never replaced (link fails if the path appeared meanwhile).
  const fs::path temporary = path.string() + ".creating-" + std::to_string(::getpid());
  fs::remove(temporary, ec);
  try {
    {
      sql::Database db =
          sql::Database::open(temporary.string(), {.readOnly = false, .create = true});
      db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
      db.exec("PRAGMA journal_mode = WAL");
      configure(db, 10000, true);
      migrate(db);
      // Made here, not copied from the default lexicon: it takes in no default entries
      // (user_lexicon.hpp, "Newer default lexicons").
      db.exec("INSERT INTO lexicon_property (key, value) VALUES ('default.revision', '')");
    }
  } catch (const sql::SqliteError& error) {
    fs::remove(temporary, ec);
    return fileError(path, std::string("cannot be created: ") + error.what());
  }
  fs::create_hard_link(temporary, path, ec);
  const std::error_code linkError = ec;
  fs::remove(temporary, ec);
  if (linkError) {
    if (fs::exists(path)) return fileError(path, "already exists; a lexicon is never overwritten");
    return fileError(path, "cannot be created: " + linkError.message());
  }
  return open(path);
}

Result<Lexicon> Lexicon::open(const fs::path& path, const OpenOptions& options) {
  auto check = checkLexiconFile(path);
  if (!check) return check.error();
  if (!check->exists) {
    if (options.create && !options.readOnly) return create(path);
    return fileError(path, "no lexicon here (create one with 'signwright lexicon init')");
  }
  const auto version = verifySchema(path, check->schemaVersion, options.verifyIntegrity);
  if (!version) return version.error();
  if (options.readOnly && *version < kSchemaVersion) {
    return fileError(path, "has lexicon schema version " + std::to_string(*version) +
                               " and must be migrated to version " +
                               std::to_string(kSchemaVersion) + "; open it once for writing");
  }
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->readOnly = options.readOnly;
  try {
    impl->db = sql::Database::open(path.string(), {.readOnly = options.readOnly, .create = false});
    configure(impl->db, options.busyTimeoutMs, !options.readOnly);
    if (!options.readOnly && impl->db.scalar("PRAGMA user_version") < kSchemaVersion) {
      // A migration is a write: a damaged file is refused before it.
      if (Status writable = impl->requireWritable(); !writable) return writable.error();
      migrate(impl->db);
    }
    impl->schemaVersion = static_cast<int>(impl->db.scalar("PRAGMA user_version"));
  } catch (const sql::SqliteError& error) {
    return Error{impl->describe(error)};
  }
  return Lexicon(std::move(impl));
}

}  // namespace signwright::lexicon
