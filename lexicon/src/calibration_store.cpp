// Glove calibration profiles in the lexicon file (calibration_store.hpp). A connection of its own
// to the lexicon's file: WAL mode lets it work beside the Lexicon's connection.

#include "signwright/lexicon/calibration_store.hpp"

#include <sqlite3.h>

#include "signwright/kernel/iso_time.hpp"
#include "sqlite.hpp"

namespace signwright::lexicon {

namespace {

constexpr std::string_view kCreateTable = R"sql(
CREATE TABLE IF NOT EXISTS device_calibration (
  user TEXT NOT NULL CHECK (user <> ''),
  device TEXT NOT NULL CHECK (device <> ''),
  profile TEXT NOT NULL CHECK (json_valid(profile) AND json_type(profile) = 'object'),
  updated TEXT NOT NULL,
  PRIMARY KEY (user, device)
) WITHOUT ROWID;
)sql";

sql::Database connect(const Lexicon& lexicon) {
  sql::Database db = sql::Database::open(lexicon.path().string(),
                                         {.readOnly = lexicon.readOnly(), .create = false});
  db.busyTimeout(10000);
  return db;
}

bool hasTable(sql::Database& db) {
  sql::Statement query = db.prepare(
      "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = 'device_calibration'");
  return query.step();
}

Error failure(const Lexicon& lexicon, const sql::SqliteError& error) {
  if (error.code() == SQLITE_BUSY)
    return Error{lexicon.path().string() + ": the lexicon is busy; try again"};
  return Error{lexicon.path().string() + ": calibrations: " + error.what()};
}

CalibrationRecord readRow(sql::Statement& row) {
  CalibrationRecord record;
  record.user = row.text(0);
  record.device = row.text(1);
  record.profile = nlohmann::ordered_json::parse(row.text(2), nullptr, false);
  record.updated = row.text(3);
  return record;
}

}  // namespace

Status saveCalibration(Lexicon& lexicon, const CalibrationRecord& record) {
  if (Status writable = lexicon.checkWritable(); !writable) return writable;
  if (record.user.empty()) return Error{"calibration: no user"};
  if (record.device.empty()) return Error{"calibration: no device"};
  if (!record.profile.is_object()) return Error{"calibration: the profile must be a JSON object"};
  try {
    sql::Database db = connect(lexicon);
    sql::Transaction transaction(db);
    db.exec(kCreateTable);
    db.prepare(
          "INSERT INTO device_calibration (user, device, profile, updated) VALUES (?1, ?2, ?3, ?4) "
          "ON CONFLICT (user, device) DO UPDATE SET profile = excluded.profile, updated = "
          "excluded.updated")
        .bind(1, record.user)
        .bind(2, record.device)
        .bind(3, record.profile.dump())
        .bind(4, record.updated.empty() ? isoTimeNow() : record.updated)
        .run();
    transaction.commit();
  } catch (const sql::SqliteError& error) {
    return failure(lexicon, error);
  }
  return {};
}

Result<std::optional<CalibrationRecord>> loadCalibration(Lexicon& lexicon, std::string_view user,
                                                         std::string_view device) {
  try {
    sql::Database db = connect(lexicon);
    if (!hasTable(db)) return std::optional<CalibrationRecord>();
    sql::Statement row = db.prepare(
        "SELECT user, device, profile, updated FROM device_calibration WHERE user = ?1 AND device "
        "= ?2");
    row.bind(1, user).bind(2, device);
    if (!row.step()) return std::optional<CalibrationRecord>();
    return std::optional<CalibrationRecord>(readRow(row));
  } catch (const sql::SqliteError& error) {
    return failure(lexicon, error);
  }
}

Result<std::vector<CalibrationRecord>> listCalibrations(Lexicon& lexicon,
                                                        std::optional<std::string_view> user) {
  std::vector<CalibrationRecord> records;
  try {
    sql::Database db = connect(lexicon);
    if (!hasTable(db)) return records;
    sql::Statement rows = db.prepare(
        "SELECT user, device, profile, updated FROM device_calibration WHERE ?1 IS NULL OR user = "
        "?1 "
        "ORDER BY user, device");
    if (user) {
      rows.bind(1, *user);
    } else {
      rows.bindNull(1);
    }
    while (rows.step()) records.push_back(readRow(rows));
  } catch (const sql::SqliteError& error) {
    return failure(lexicon, error);
  }
  return records;
}

Result<bool> removeCalibration(Lexicon& lexicon, std::string_view user, std::string_view device) {
  if (Status writable = lexicon.checkWritable(); !writable) return writable.error();
  try {
    sql::Database db = connect(lexicon);
    if (!hasTable(db)) return false;
    sql::Transaction transaction(db);
    db.prepare("DELETE FROM device_calibration WHERE user = ?1 AND device = ?2")
        .bind(1, user)
        .bind(2, device)
        .run();
    const bool removed = db.changes() > 0;
    transaction.commit();
    return removed;
  } catch (const sql::SqliteError& error) {
    return failure(lexicon, error);
  }
}

}  // namespace signwright::lexicon
