#pragma once
// The lexicon: a SQLite database of hand configurations, postures, facial signals, gestures and
// signs, searchable by full text, by prefix (autocomplete that learns from choices) and by the
// location classes of the hands and elbows. Schema, ranking and file format: docs/lexicon.md.
//
// Every change runs in its own transaction (BEGIN IMMEDIATE), the database is in WAL mode with
// foreign keys on and a busy timeout, so the editor and the command line can use one file at once.
// A Lexicon object is one connection: use it from one thread at a time.
//
// Opening never writes to a file before it has been recognised as a lexicon this build can read:
// a file that is not SQLite, not a lexicon, corrupt, or from a newer schema version is refused
// and left byte-for-byte as it was.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/posture_reference.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/lexicon/entries.hpp"
#include "signwright/lexicon/interchange.hpp"
#include "signwright/lexicon/location_classes.hpp"

namespace signwright::lexicon {

// "SWLX" in the SQLite header's application_id field.
inline constexpr std::int32_t kApplicationId = 0x53574C58;
// The schema version this build writes (PRAGMA user_version); older versions are migrated.
inline constexpr int kSchemaVersion = 9;

struct OpenOptions {
  bool create = false;           // create a new lexicon when the file does not exist
  bool readOnly = false;         // never write (an older schema is then refused, not migrated)
  bool verifyIntegrity = false;  // also run PRAGMA quick_check (reads the whole file)
  int busyTimeoutMs = 10000;     // how long to wait for another process's write lock
};

// What the file at a path is, read from its header without opening it as a database.
struct FileCheck {
  bool exists = false;
  int schemaVersion = 0;
};
// Checks that `path` looks like a lexicon this build can open (header only): SQLite magic, page
// size, application_id, schema version and file size. The error says what the file is instead.
Result<FileCheck> checkLexiconFile(const std::filesystem::path& path);

// "PATH: the lexicon is damaged (WHAT); ..." with what the user can do about it (check, repair).
std::string damagedMessage(const std::filesystem::path& path, const std::string& what);

struct Stats {
  std::int64_t handConfigurations = 0;
  std::int64_t postures = 0;
  std::int64_t facialSignals = 0;
  std::int64_t gestures = 0;
  std::int64_t signs = 0;
  std::int64_t signLanguages = 0;
};

struct SearchOptions {
  std::size_t limit = 20;
  std::string language;  // only signs of this sign language; empty: all
};

struct SearchHit {
  std::int64_t signId = 0;
  std::string gloss;
  std::string language;
  double score = 0.0;  // higher is better (see docs/lexicon.md, "Search and ranking")
};

enum class CompletionSource : std::uint8_t {
  Gloss = 1,     // a sign's gloss
  Keyword = 2,   // a sign's keyword
  Notation = 3,  // a notation code of a sign or hand configuration
  Name = 4,      // a hand configuration's name
};
std::string_view completionSourceName(CompletionSource source);

struct CompletionOptions {
  std::size_t limit = 10;
  std::optional<EntryKind> kind;  // only signs or only hand configurations
  std::string language;           // only signs of this sign language
};

// One text that starts with the prefix: a gloss, keyword, notation code or name, once per entry
// kind, sign language, source and notation system however many entries carry it.
struct Completion {
  std::int64_t id = 0;  // pass to choose()
  std::string text;     // what matched the prefix, as written (by the first entry that had it)
  CompletionSource source = CompletionSource::Gloss;
  std::string system;  // notation system for CompletionSource::Notation
  EntryKind entryKind = EntryKind::Sign;
  std::int64_t entries = 0;  // how many entries carry the text
  std::int64_t entryId = 0;  // the entry when exactly one carries it, else 0
  std::string entryName;     // that entry's gloss or name ("" when several carry the text)
  std::string language;      // the signs' language ("" for hand configurations)
  double weight = 0.0;       // the mean weight the entries give the text
  std::int64_t uses = 0;     // times it was chosen
  double score = 0.0;        // weight + uses: the ranking
};

// Where a writing candidate was found (docs/lexicon.md, "Writing candidates").
enum class SignTextSource : std::uint8_t {
  Gloss = 1,
  Keyword = 2,
  RelatedWord = 3,  // a synonym, antonym, compound or related word
  Notation = 4,     // a notation code
};

struct SignCandidateOptions {
  std::size_t limit = 9;
  std::string language;  // required: only signs of this sign language
  // Also the letter signs of the manual alphabets (glosses that start with "#"); without, they
  // are left out.
  bool letters = false;
};

// A sign whose gloss, word or notation code starts with what was typed.
struct SignCandidate {
  std::int64_t signId = 0;
  std::string gloss;
  std::string language;
  SignTextSource source = SignTextSource::Gloss;
  bool exact = false;  // the text is what was typed (case folded)
  std::string text;    // the text that matched, as written
  std::int64_t uses = 0;
  std::vector<Notation> notations;  // the sign's notations
};

struct PostureMatch {
  std::int64_t id = 0;
  std::string name;
  LocationClasses locations;
};

struct PostureQueryResult {
  std::int64_t count = 0;              // every matching posture
  std::vector<PostureMatch> postures;  // the requested page, by location then name
};

struct ImportOptions {
  // Replace entries that already exist (same name, or same gloss and language) instead of
  // reporting them as errors.
  bool replace = false;
  // Why a notation a sign carries does not read in its system, or nothing (also for a system
  // the caller does not know). The command line checks with the notation plugins, so that a shared
  // lexicon cannot carry a text that no reader takes; without it notations are stored as they are.
  std::function<std::optional<std::string>(const Notation&)> checkNotation;
};

struct ImportReport {
  Stats added;
  Stats replaced;
};

struct ExportOptions {
  std::string language;  // only signs (and their language) of this sign language; empty: all
};

// What `repairLexicon` copied and what it could not read.
struct RepairReport {
  Stats copied;  // entries (and sign languages) read and written into the new lexicon
  Stats lost;    // entries the damaged file lists (in a table or one of its indexes) but that
                 // could not be read
  std::int64_t linksLost = 0;  // links between signs whose other sign could not be read
  std::int64_t propertiesCopied = 0;
  std::int64_t calibrationsCopied = 0;
};

// Copies what can still be read of the lexicon at `damaged` into a new lexicon at `target`
// (docs/lexicon.md, "Damaged files"). `damaged` is only read (never written, not even its side
// files), and `target` must not exist; the new file is built under a temporary name and linked
// into place when complete. Every entry id is gathered from its table and from each of the
// table's indexes, and each entry is then read by itself, so one damaged page loses only the
// entries stored on it. Entries are written through the same rows as any write (search and
// autocomplete built again; what autocomplete learnt of a text is not carried over, a sign's
// uses are). Only the current schema is read.
Result<RepairReport> repairLexicon(const std::filesystem::path& damaged,
                                   const std::filesystem::path& target);

class Lexicon {
 public:
  static Result<Lexicon> open(const std::filesystem::path& path, const OpenOptions& options = {});
  // Creates a new, empty lexicon; refuses an existing file.
  static Result<Lexicon> create(const std::filesystem::path& path);

  Lexicon(Lexicon&&) noexcept;
  Lexicon& operator=(Lexicon&&) noexcept;
  ~Lexicon();

  const std::filesystem::path& path() const;
  int schemaVersion() const;
  bool readOnly() const;

  Result<Stats> stats();

  // ---- Damage (docs/lexicon.md, "Damaged files") ----
  // Whether the lexicon may be written: open for writing, and the file not damaged. Every write
  // asks this first; the check (PRAGMA quick_check, which reads the whole file) runs once per file
  // and process, its verdict kept for the file.
  Status checkWritable();
  // PRAGMA quick_check, once per file and process as above: empty when the file is intact, else
  // what SQLite found (at most 100 lines).
  Result<std::vector<std::string>> quickCheck();
  // PRAGMA integrity_check, run now (it also compares every index with its table): empty when
  // the file is intact, else what SQLite found (at most `limit` lines).
  Result<std::vector<std::string>> integrityCheck(int limit = 100);

  // ---- Sign languages ----
  Status addSignLanguage(const SignLanguage& language);  // replaces the name of an existing code
  Result<std::vector<SignLanguage>> signLanguages();

  // ---- Create: each returns the new entry's id; a duplicate name is an error ----
  Result<std::int64_t> add(const HandConfigurationEntry& entry);
  Result<std::int64_t> add(const PostureEntry& entry);
  Result<std::int64_t> add(const FacialSignalEntry& entry);
  Result<std::int64_t> add(const GestureEntry& entry);
  Result<std::int64_t> add(const SignEntry& entry);  // adds an unknown sign language by its code

  // ---- Read ----
  Result<std::optional<HandConfigurationEntry>> handConfiguration(std::string_view name);
  Result<std::optional<PostureEntry>> posture(std::string_view name);
  Result<std::optional<FacialSignalEntry>> facialSignal(std::string_view name);
  Result<std::optional<GestureEntry>> gesture(std::string_view name);
  Result<std::optional<SignEntry>> sign(std::string_view gloss, std::string_view language);
  Result<std::optional<SignEntry>> sign(std::int64_t id);
  // Names (or "GLOSS" with language) of every entry of a kind, sorted.
  Result<std::vector<std::string>> names(EntryKind kind);

  // ---- Update: by entry.id (which must exist); the name may change ----
  Status update(const HandConfigurationEntry& entry);
  Status update(const PostureEntry& entry);
  Status update(const FacialSignalEntry& entry);
  Status update(const GestureEntry& entry);
  Status update(const SignEntry& entry);

  // ---- Delete: by id; a sign's words, notations and links go with it ----
  Status remove(EntryKind kind, std::int64_t id);

  // ---- Search ----
  Result<std::vector<SearchHit>> search(std::string_view query, const SearchOptions& options = {});
  Result<std::vector<Completion>> complete(std::string_view prefix,
                                           const CompletionOptions& options = {});
  // Records that the user chose a candidate: its uses (and the sign's) go up by one, so it ranks
  // higher next time.
  Status choose(std::int64_t completionId);
  // Signs to write with: those whose gloss, keyword, other word or notation code starts with
  // `prefix` (ASCII case folded), each once at its best match: first the gloss that is the
  // prefix, then by source (gloss, keyword, related word, notation), then by the sign's uses
  // (most first), then by the text that matched, then by gloss.
  Result<std::vector<SignCandidate>> signCandidates(std::string_view prefix,
                                                    const SignCandidateOptions& options);
  // Adds `uses` (> 0) to each sign's uses, all in one transaction; an unknown sign id is an error
  // and changes nothing.
  Status addSignUses(const std::vector<std::pair<std::int64_t, std::int64_t>>& uses);
  Result<PostureQueryResult> findPostures(const LocationQuery& query, std::size_t limit = 100,
                                          std::size_t offset = 0);

  // ---- Properties: short texts the lexicon keeps about itself (docs/lexicon.md) ----
  // nullopt when the key is not set (or the file predates properties: schema < 8).
  Result<std::optional<std::string>> property(std::string_view key);
  Status setProperty(std::string_view key, std::string_view value);

  // ---- Interchange (signwright.lexicon/1) ----
  // Validates everything first (the document, every entry, every reference against the lexicon and
  // the document itself) and then applies all of it in one transaction, or nothing. The error
  // lists every problem, one per line, each with its JSON path.
  Result<ImportReport> importDocument(const nlohmann::ordered_json& document,
                                      const ImportOptions& options = {});
  Result<ImportReport> importText(std::string_view text, const ImportOptions& options = {});
  Result<ImportReport> importContent(const LexiconContent& content,
                                     const ImportOptions& options = {});
  Result<LexiconContent> exportContent(const ExportOptions& options = {});

  // Answers the names that gesture and sign documents use (postures, hand configurations,
  // facial signals, gestures, signs) from this lexicon; valid while the lexicon is. It reads the
  // database on every call, so it sees changes.
  std::unique_ptr<LexiconResolver> resolver();

  struct Impl;

 private:
  explicit Lexicon(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace signwright::lexicon
