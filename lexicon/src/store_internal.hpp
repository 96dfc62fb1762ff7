#pragma once
// Internal pieces of the store shared by its source files.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "signwright/lexicon/lexicon.hpp"
#include "sqlite.hpp"

namespace signwright::lexicon {

struct Lexicon::Impl {
  std::filesystem::path path;
  sql::Database db;
  int schemaVersion = 0;
  bool readOnly = false;

  // "PATH: why", with the SQLite reason put in words a user can act on.
  std::string describe(const sql::SqliteError& error) const;
  // What every write asks first: refused when the lexicon was opened read-only, or when the file
  // is damaged (PRAGMA quick_check, run once per file and process; see intactForWrites()).
  Status requireWritable();
};

// What `function` returns, or an Error in words when the store fails (an SQLite error, or a stored
// document that does not read back).
template <typename Function>
auto guarded(Lexicon::Impl& impl, Function&& function) -> decltype(function()) {
  try {
    return function();
  } catch (const sql::SqliteError& error) {
    return Error{impl.describe(error)};
  } catch (const nlohmann::json::exception& error) {
    return Error{impl.path.string() + ": the lexicon holds a document that does not read back (" +
                 std::string(error.what()) + ")"};
  }
}

// Text indexed for the notation column of full-text search: the codes themselves, plus each
// SignWriting symbol key inside a Formal SignWriting string so that "S14c20" finds a sign.
std::string notationSearchText(const std::vector<Notation>& notations);

}  // namespace signwright::lexicon
