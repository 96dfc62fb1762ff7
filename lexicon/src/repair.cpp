// Repair: what can be read of a damaged lexicon, copied entry by entry into a new one.

#include <sqlite3.h>
#include <unistd.h>

#include <map>
#include <set>
#include <system_error>

#include "store_internal.hpp"
#include "store_writes.hpp"

namespace signwright::lexicon {

namespace fs = std::filesystem;

namespace {

bool unreadable(const sql::SqliteError& error) {
  return error.code() == SQLITE_CORRUPT || error.code() == SQLITE_NOTADB ||
         error.code() == SQLITE_ERROR || error.code() == SQLITE_IOERR;
}

// Every id of `table` that its own b-tree or any of its indexes still gives: a scan of the table
// stops at its first damaged page, and an index lists the ids stored after it.
std::set<std::int64_t> readableIds(sql::Database& db, const std::string& table) {
  std::set<std::int64_t> ids;
  auto gather = [&](const std::string& sql) {
    try {
      sql::Statement scan = db.prepare(sql);
      while (scan.step()) ids.insert(scan.integer(0));
    } catch (const sql::SqliteError& error) {
      if (!unreadable(error)) throw;
    }
  };
  gather("SELECT rowid FROM " + table + " NOT INDEXED");
  std::vector<std::string> indexes;
  try {
    sql::Statement list = db.prepare(
        "SELECT name FROM sqlite_schema WHERE type = 'index' AND tbl_name = ?1 AND sql IS NOT "
        "NULL AND sql NOT LIKE '% WHERE %'");
    list.bind(1, table);
    while (list.step()) indexes.push_back(list.text(0));
  } catch (const sql::SqliteError& error) {
    if (!unreadable(error)) throw;
  }
  // The unique constraints' own indexes (sqlite_autoindex_...) have no SQL but are indexes too.
  try {
    sql::Statement list = db.prepare("SELECT name FROM pragma_index_list(?1) WHERE partial = 0");
    list.bind(1, table);
    while (list.step()) indexes.push_back(list.text(0));
  } catch (const sql::SqliteError& error) {
    if (!unreadable(error)) throw;
  }
  for (const std::string& index : std::set<std::string>(indexes.begin(), indexes.end()))
    gather("SELECT rowid FROM " + table + " INDEXED BY \"" + index + "\"");
  return ids;
}

std::int64_t& count(Stats& stats, EntryKind kind) {
  switch (kind) {
    case EntryKind::HandConfiguration:
      return stats.handConfigurations;
    case EntryKind::Posture:
      return stats.postures;
    case EntryKind::FacialSignal:
      return stats.facialSignals;
    case EntryKind::Gesture:
      return stats.gestures;
    case EntryKind::Sign:
      break;
  }
  return stats.signs;
}

// Copies each readable entry of one kind; `written` is called with the entry and its new id.
template <typename Entry, typename Read, typename Written>
void copyEntries(sql::Database& from, sql::Database& to, EntryKind kind, const char* table,
                 Read read, RepairReport& report, Written written) {
  for (const std::int64_t id : readableIds(from, table)) {
    std::optional<Entry> entry;
    try {
      entry = read(from, id);
    } catch (const sql::SqliteError& error) {
      if (!unreadable(error)) throw;
    } catch (const nlohmann::json::exception&) {
    }
    if (!entry) {
      ++count(report.lost, kind);
      continue;
    }
    written(*entry, store::insert(to, *entry));
    ++count(report.copied, kind);
  }
}

// The rows of a small table of plain values (sign languages, properties, calibrations; some
// without rowids), read in one scan until the first damaged page.
std::int64_t copyRows(sql::Database& from, sql::Database& to, const std::string& table,
                      const std::string& columns, int width, const std::string& insert) {
  std::int64_t copied = 0;
  sql::Statement& write = to.cached(insert);
  try {
    sql::Statement rows = from.prepare("SELECT " + columns + " FROM " + table);
    while (rows.step()) {
      for (int c = 0; c < width; ++c) write.bind(c + 1, rows.text(c));
      write.run();
      ++copied;
    }
  } catch (const sql::SqliteError& error) {
    if (!unreadable(error)) throw;
  }
  return copied;
}

Error repairError(const fs::path& path, const std::string& why) {
  return Error{path.string() + ": " + why};
}

}  // namespace

Result<RepairReport> repairLexicon(const fs::path& damaged, const fs::path& target) {
  std::error_code ec;
  if (fs::exists(target, ec) || fs::is_symlink(target, ec))
    return repairError(target, "already exists; a lexicon is never overwritten");
  auto check = checkLexiconFile(damaged);
  if (!check) return check.error();
  if (!check->exists) return repairError(damaged, "no lexicon here");
  const fs::path temporary = target.string() + ".repairing-" + std::to_string(::getpid());
  fs::remove(temporary, ec);
  RepairReport report;
  try {
    sql::Database from = sql::Database::open(damaged.string(), {.readOnly = true});
    from.busyTimeout(10000);
    const auto version = from.scalar("PRAGMA user_version");
    if (version != kSchemaVersion) {
      return repairError(damaged, "has lexicon schema version " + std::to_string(version) +
                                      "; repair reads version " + std::to_string(kSchemaVersion) +
                                      " only");
    }
    {
      auto created = Lexicon::create(temporary);
      if (!created) return created.error();
    }
    {
      sql::Database to = sql::Database::open(temporary.string(), {});
      to.busyTimeout(10000);
      to.exec("PRAGMA foreign_keys = ON");
      sql::Transaction transaction(to);
      to.exec("DELETE FROM lexicon_property");
      report.copied.signLanguages =
          copyRows(from, to, "sign_language", "code, name", 2,
                   "INSERT OR IGNORE INTO sign_language (code, name) VALUES (?1, ?2)");
      report.propertiesCopied =
          copyRows(from, to, "lexicon_property", "key, value", 2,
                   "INSERT OR REPLACE INTO lexicon_property (key, value) VALUES (?1, ?2)");
      auto none = [](const auto&, std::int64_t) {};
      copyEntries<HandConfigurationEntry>(from, to, EntryKind::HandConfiguration,
                                          "hand_configuration", store::readHandConfiguration,
                                          report, none);
      copyEntries<PostureEntry>(from, to, EntryKind::Posture, "posture", store::readPosture, report,
                                none);
      copyEntries<FacialSignalEntry>(from, to, EntryKind::FacialSignal, "facial_signal",
                                     store::readFacialSignal, report, none);
      copyEntries<GestureEntry>(from, to, EntryKind::Gesture, "gesture", store::readGesture, report,
                                none);
      // Signs first, their links once every sign that survived is there.
      std::vector<std::pair<std::int64_t, SignEntry>> signs;
      copyEntries<SignEntry>(from, to, EntryKind::Sign, "sign", store::readSign, report,
                             [&](const SignEntry& entry, std::int64_t id) {
                               if (!store::languageExists(to, entry.language))
                                 store::putLanguage(to, {entry.language, entry.language});
                               signs.emplace_back(id, entry);
                             });
      sql::Statement& uses = to.cached("UPDATE sign SET uses = ?2 WHERE id = ?1");
      for (const auto& [id, sign] : signs) {
        if (sign.uses > 0) uses.bind(1, id).bind(2, sign.uses).run();
        std::vector<SignLink> kept;
        std::vector<std::int64_t> targets;
        for (const SignLink& link : sign.links) {
          const std::string language = link.language.empty() ? sign.language : link.language;
          if (auto other = store::findId(to, EntryKind::Sign, link.gloss, language)) {
            kept.push_back(link);
            targets.push_back(*other);
          } else {
            ++report.linksLost;
          }
        }
        if (!kept.empty()) store::writeLinks(to, id, kept, targets);
      }
      if (from.scalar("SELECT count(*) FROM sqlite_schema WHERE name = 'device_calibration'") > 0) {
        sql::Statement definition =
            from.prepare("SELECT sql FROM sqlite_schema WHERE name = 'device_calibration'");
        if (definition.step()) to.exec(definition.text(0));
        report.calibrationsCopied =
            copyRows(from, to, "device_calibration", "user, device, profile, updated", 4,
                     "INSERT INTO device_calibration (user, device, profile, updated) VALUES (?1, "
                     "?2, ?3, ?4)");
      }
      transaction.commit();
      to.exec("PRAGMA wal_checkpoint(TRUNCATE)");
    }
  } catch (const sql::SqliteError& error) {
    fs::remove(temporary, ec);
    fs::remove(temporary.string() + "-wal", ec);
    fs::remove(temporary.string() + "-shm", ec);
    return repairError(damaged, std::string("could not be repaired: ") + error.what());
  }
  fs::create_hard_link(temporary, target, ec);
  const std::error_code linkError = ec;
  fs::remove(temporary, ec);
  if (linkError) {
    if (fs::exists(target))
      return repairError(target, "already exists; a lexicon is never overwritten");
    return repairError(target, "cannot be created: " + linkError.message());
  }
  return report;
}

}  // namespace signwright::lexicon
