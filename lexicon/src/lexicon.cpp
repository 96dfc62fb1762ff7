// The public Lexicon methods: each runs in its own transaction and turns SQLite failures into
// Error values that name the file.

#include "signwright/lexicon/lexicon.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "database_resolver.hpp"
#include "document_checks.hpp"
#include "store_internal.hpp"
#include "store_writes.hpp"

namespace signwright::lexicon {

namespace {

Status requireWritable(Lexicon::Impl& impl) {
  return impl.requireWritable();
}

std::string inQuotes(std::string_view name) {
  return "\"" + std::string(name) + "\"";
}

// Checks an entry's own fields before it is written by add() or update().
Status checkName(EntryKind kind, std::string_view name) {
  if (name.empty()) return Error{kindWords(kind) + ": the name must not be empty"};
  return {};
}

template <typename Entry>
Result<std::int64_t> addEntry(Lexicon::Impl& impl, EntryKind kind, const Entry& entry,
                              std::string_view name, std::string_view language = {}) {
  if (Status writable = requireWritable(impl); !writable) return writable.error();
  if (Status named = checkName(kind, name); !named) return named.error();
  return guarded(impl, [&]() -> Result<std::int64_t> {
    sql::Transaction transaction(impl.db);
    if (store::findId(impl.db, kind, name, language)) {
      return Error{kindWords(kind) + " " + inQuotes(name) +
                   (language.empty() ? "" : " (" + std::string(language) + ")") +
                   " already exists"};
    }
    const std::int64_t id = store::insert(impl.db, entry);
    transaction.commit();
    return id;
  });
}

template <typename Entry>
Status updateEntry(Lexicon::Impl& impl, EntryKind kind, const Entry& entry, std::string_view name,
                   std::string_view language = {}) {
  if (Status writable = requireWritable(impl); !writable) return writable;
  if (Status named = checkName(kind, name); !named) return named;
  return guarded(impl, [&]() -> Status {
    sql::Transaction transaction(impl.db);
    const auto existing = store::findId(impl.db, kind, name, language);
    if (existing && *existing != entry.id) {
      return Error{"another " + kindWords(kind) + " is already named " + inQuotes(name)};
    }
    sql::Statement exists =
        impl.db.prepare(std::string("SELECT 1 FROM ") +
                        (kind == EntryKind::HandConfiguration ? "hand_configuration"
                         : kind == EntryKind::Posture         ? "posture"
                         : kind == EntryKind::FacialSignal    ? "facial_signal"
                         : kind == EntryKind::Gesture         ? "gesture"
                                                              : "sign") +
                        " WHERE id = ?1");
    exists.bind(1, entry.id);
    if (!exists.step())
      return Error{"no " + kindWords(kind) + " with id " + std::to_string(entry.id)};
    exists.reset();
    store::replace(impl.db, entry.id, entry);
    transaction.commit();
    return {};
  });
}

template <typename Entry, typename Read>
Result<std::optional<Entry>> readByName(Lexicon::Impl& impl, EntryKind kind, std::string_view name,
                                        Read read, std::string_view language = {}) {
  return guarded(impl, [&]() -> Result<std::optional<Entry>> {
    const auto id = store::findId(impl.db, kind, name, language);
    if (!id) return std::optional<Entry>();
    return read(impl.db, *id);
  });
}

Status checkGesture(Lexicon::Impl& impl, const GestureEntry& entry) {
  try {
    return checkGestureEntry(entry, DatabaseResolver(impl.db, nullptr, true));
  } catch (const sql::SqliteError& error) {
    return Error{impl.describe(error)};
  }
}

Status checkSign(Lexicon::Impl& impl, const SignEntry& entry) {
  return checkSignEntry(
      entry, DatabaseResolver(impl.db, nullptr, true),
      [&impl](const std::string& code) { return store::languageExists(impl.db, code); });
}

// Resolves a sign's links to ids; every target must exist.
Result<std::vector<std::int64_t>> linkTargets(sql::Database& db, const SignEntry& entry) {
  std::vector<std::int64_t> ids;
  std::string problems;
  for (std::size_t i = 0; i < entry.links.size(); ++i) {
    const SignLink& link = entry.links[i];
    const std::string language = link.language.empty() ? entry.language : link.language;
    if (auto id = store::findId(db, EntryKind::Sign, link.gloss, language)) {
      ids.push_back(*id);
    } else {
      appendProblem(problems, "links[" + std::to_string(i) + "]: no sign " + inQuotes(link.gloss) +
                                  " (" + language + ")");
    }
  }
  if (!problems.empty()) return Error{problems};
  return ids;
}

}  // namespace

std::string notationSearchText(const std::vector<Notation>& notations) {
  std::string text;
  for (const Notation& notation : notations) {
    text += (text.empty() ? "" : " ") + notation.code;
    if (notation.system != "signwriting") continue;
    // Symbol keys: S, then a base symbol 100..38b (three hex digits), fill 0..5, rotation 0..f.
    const std::string& code = notation.code;
    for (std::size_t i = 0; i + 6 <= code.size(); ++i) {
      if (code[i] != 'S') continue;
      const std::string key = code.substr(i, 6);
      bool hex = true;
      for (std::size_t k = 1; k < 6; ++k)
        hex = hex && std::isxdigit(static_cast<unsigned char>(key[k])) != 0;
      if (hex && key != code) text += " " + key;
    }
  }
  return text;
}

std::string_view completionSourceName(CompletionSource source) {
  switch (source) {
    case CompletionSource::Gloss:
      return "gloss";
    case CompletionSource::Keyword:
      return "keyword";
    case CompletionSource::Notation:
      return "notation";
    case CompletionSource::Name:
      return "name";
  }
  return "?";
}

std::unique_ptr<LexiconResolver> Lexicon::resolver() {
  return std::make_unique<DatabaseResolver>(impl_->db, nullptr, false);
}

Result<Stats> Lexicon::stats() {
  return guarded(*impl_, [&]() -> Result<Stats> {
    // One read transaction, so that the counts belong together.
    sql::Transaction snapshot(impl_->db, sql::Transaction::Mode::Read);
    Stats stats;
    stats.handConfigurations = impl_->db.scalar("SELECT count(*) FROM hand_configuration");
    stats.postures = impl_->db.scalar("SELECT total(postures) FROM posture_location_count");
    stats.facialSignals = impl_->db.scalar("SELECT count(*) FROM facial_signal");
    stats.gestures = impl_->db.scalar("SELECT count(*) FROM gesture");
    stats.signs = impl_->db.scalar("SELECT count(*) FROM sign");
    stats.signLanguages = impl_->db.scalar("SELECT count(*) FROM sign_language");
    snapshot.commit();
    return stats;
  });
}

Status Lexicon::addSignLanguage(const SignLanguage& language) {
  if (Status writable = requireWritable(*impl_); !writable) return writable;
  if (!isLanguageCode(language.code)) {
    return Error{"\"" + language.code + "\" is not an ISO 639-3 code (three lower-case letters)"};
  }
  return guarded(*impl_, [&]() -> Status {
    sql::Transaction transaction(impl_->db);
    store::putLanguage(impl_->db, language);
    transaction.commit();
    return {};
  });
}

Result<std::vector<SignLanguage>> Lexicon::signLanguages() {
  return guarded(*impl_, [&]() -> Result<std::vector<SignLanguage>> {
    std::vector<SignLanguage> languages;
    sql::Statement select = impl_->db.prepare("SELECT code, name FROM sign_language ORDER BY code");
    while (select.step()) languages.push_back({select.text(0), select.text(1)});
    return languages;
  });
}

Result<std::int64_t> Lexicon::add(const HandConfigurationEntry& entry) {
  return addEntry(*impl_, EntryKind::HandConfiguration, entry, entry.name);
}
Result<std::int64_t> Lexicon::add(const PostureEntry& entry) {
  return addEntry(*impl_, EntryKind::Posture, entry, entry.name);
}
Result<std::int64_t> Lexicon::add(const FacialSignalEntry& entry) {
  return addEntry(*impl_, EntryKind::FacialSignal, entry, entry.name);
}
Result<std::int64_t> Lexicon::add(const GestureEntry& entry) {
  if (Status valid = checkGesture(*impl_, entry); !valid) return valid.error();
  return addEntry(*impl_, EntryKind::Gesture, entry, entry.name);
}

Result<std::int64_t> Lexicon::add(const SignEntry& entry) {
  if (Status writable = requireWritable(*impl_); !writable) return writable.error();
  if (Status named = checkName(EntryKind::Sign, entry.gloss); !named) return named.error();
  return guarded(*impl_, [&]() -> Result<std::int64_t> {
    sql::Transaction transaction(impl_->db);
    if (Status valid = checkSign(*impl_, entry); !valid) return valid.error();
    if (store::findId(impl_->db, EntryKind::Sign, entry.gloss, entry.language)) {
      return Error{"sign " + inQuotes(entry.gloss) + " (" + entry.language + ") already exists"};
    }
    auto targets = linkTargets(impl_->db, entry);
    if (!targets) return Error{"sign " + inQuotes(entry.gloss) + ": " + targets.error().message};
    const std::int64_t id = store::insert(impl_->db, entry);
    store::writeLinks(impl_->db, id, entry.links, *targets);
    transaction.commit();
    return id;
  });
}

Result<std::optional<HandConfigurationEntry>> Lexicon::handConfiguration(std::string_view name) {
  return readByName<HandConfigurationEntry>(*impl_, EntryKind::HandConfiguration, name,
                                            store::readHandConfiguration);
}
Result<std::optional<PostureEntry>> Lexicon::posture(std::string_view name) {
  return readByName<PostureEntry>(*impl_, EntryKind::Posture, name, store::readPosture);
}
Result<std::optional<FacialSignalEntry>> Lexicon::facialSignal(std::string_view name) {
  return readByName<FacialSignalEntry>(*impl_, EntryKind::FacialSignal, name,
                                       store::readFacialSignal);
}
Result<std::optional<GestureEntry>> Lexicon::gesture(std::string_view name) {
  return readByName<GestureEntry>(*impl_, EntryKind::Gesture, name, store::readGesture);
}
Result<std::optional<SignEntry>> Lexicon::sign(std::string_view gloss, std::string_view language) {
  return readByName<SignEntry>(*impl_, EntryKind::Sign, gloss, store::readSign, language);
}
Result<std::optional<SignEntry>> Lexicon::sign(std::int64_t id) {
  return guarded(
      *impl_, [&]() -> Result<std::optional<SignEntry>> { return store::readSign(impl_->db, id); });
}

Result<std::optional<std::string>> Lexicon::property(std::string_view key) {
  if (impl_->schemaVersion < 8) return std::optional<std::string>{};
  return guarded(*impl_, [&]() -> Result<std::optional<std::string>> {
    sql::Statement& select = impl_->db.cached("SELECT value FROM lexicon_property WHERE key = ?1");
    select.bind(1, key);
    std::optional<std::string> value;
    if (select.step()) value = select.text(0);
    select.reset();
    return value;
  });
}

Status Lexicon::setProperty(std::string_view key, std::string_view value) {
  if (Status writable = requireWritable(*impl_); !writable) return writable;
  if (key.empty()) return Error{"a lexicon property needs a name"};
  return guarded(*impl_, [&]() -> Status {
    sql::Statement& upsert = impl_->db.cached(
        "INSERT INTO lexicon_property (key, value) VALUES (?1, ?2) "
        "ON CONFLICT (key) DO UPDATE SET value = excluded.value");
    upsert.bind(1, key).bind(2, value).run();
    return {};
  });
}

Result<std::vector<std::string>> Lexicon::names(EntryKind kind) {
  return guarded(*impl_, [&]() -> Result<std::vector<std::string>> {
    const char* sql =
        kind == EntryKind::HandConfiguration ? "SELECT name FROM hand_configuration ORDER BY name"
        : kind == EntryKind::Posture         ? "SELECT name FROM posture ORDER BY name"
        : kind == EntryKind::FacialSignal    ? "SELECT name FROM facial_signal ORDER BY name"
        : kind == EntryKind::Gesture         ? "SELECT name FROM gesture ORDER BY name"
                                             : "SELECT gloss || ' (' || language || ')' FROM sign "
                                               "ORDER BY gloss, language";
    std::vector<std::string> names;
    sql::Statement select = impl_->db.prepare(sql);
    while (select.step()) names.push_back(select.text(0));
    return names;
  });
}

Status Lexicon::update(const HandConfigurationEntry& entry) {
  return updateEntry(*impl_, EntryKind::HandConfiguration, entry, entry.name);
}
Status Lexicon::update(const PostureEntry& entry) {
  return updateEntry(*impl_, EntryKind::Posture, entry, entry.name);
}
Status Lexicon::update(const FacialSignalEntry& entry) {
  return updateEntry(*impl_, EntryKind::FacialSignal, entry, entry.name);
}
Status Lexicon::update(const GestureEntry& entry) {
  if (Status valid = checkGesture(*impl_, entry); !valid) return valid;
  return updateEntry(*impl_, EntryKind::Gesture, entry, entry.name);
}

Status Lexicon::update(const SignEntry& entry) {
  if (Status writable = requireWritable(*impl_); !writable) return writable;
  if (Status named = checkName(EntryKind::Sign, entry.gloss); !named) return named;
  return guarded(*impl_, [&]() -> Status {
    sql::Transaction transaction(impl_->db);
    if (Status valid = checkSign(*impl_, entry); !valid) return valid;
    const auto existing = store::findId(impl_->db, EntryKind::Sign, entry.gloss, entry.language);
    if (existing && *existing != entry.id) {
      return Error{"another sign is already glossed " + inQuotes(entry.gloss) + " (" +
                   entry.language + ")"};
    }
    if (!store::readSign(impl_->db, entry.id))
      return Error{"no sign with id " + std::to_string(entry.id)};
    auto targets = linkTargets(impl_->db, entry);
    if (!targets) return Error{"sign " + inQuotes(entry.gloss) + ": " + targets.error().message};
    store::replace(impl_->db, entry.id, entry);
    store::writeLinks(impl_->db, entry.id, entry.links, *targets);
    transaction.commit();
    return {};
  });
}

Status Lexicon::remove(EntryKind kind, std::int64_t id) {
  if (Status writable = requireWritable(*impl_); !writable) return writable;
  return guarded(*impl_, [&]() -> Status {
    sql::Transaction transaction(impl_->db);
    if (!store::remove(impl_->db, kind, id))
      return Error{"no " + kindWords(kind) + " with id " + std::to_string(id)};
    transaction.commit();
    return {};
  });
}

}  // namespace signwright::lexicon
