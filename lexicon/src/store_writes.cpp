#include "store_writes.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <tuple>
#include <unordered_map>

#include "document_checks.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/number_format.hpp"
#include "signwright/kernel/posture_json.hpp"
#include "store_internal.hpp"

namespace signwright::lexicon::store {

using Json = nlohmann::ordered_json;

namespace {

// Candidate weights of what is not weighted by hand: a gloss or a name is what people type most;
// a notation code ranks just below a full-weight keyword.
constexpr double kGlossWeight = 1.0;
constexpr double kNameWeight = 1.0;
constexpr double kNotationWeight = 0.8;

const char* tableOf(EntryKind kind) {
  switch (kind) {
    case EntryKind::HandConfiguration:
      return "hand_configuration";
    case EntryKind::Posture:
      return "posture";
    case EntryKind::FacialSignal:
      return "facial_signal";
    case EntryKind::Gesture:
      return "gesture";
    case EntryKind::Sign:
      return "sign";
  }
  return "";
}

const char* completionKind(EntryKind kind) {
  return kind == EntryKind::Sign ? "sign" : "handConfiguration";
}

std::string anglesText(const HandConfiguration& angles) {
  std::string text = "[";
  for (std::size_t i = 0; i < angles.size(); ++i) text += (i ? "," : "") + formatFloat(angles[i]);
  return text + "]";
}

HandConfiguration anglesFromText(const std::string& text) {
  HandConfiguration angles{};
  const Json array = Json::parse(text);
  for (std::size_t i = 0; i < angles.size() && i < array.size(); ++i)
    angles[i] = array[i].get<float>();
  return angles;
}

Review reviewFrom(const std::string& text) {
  return parseReview(text).value_or(Review::Approximation);
}

// ---- A sign's notations and words, JSON arrays in its row ----
// Written by hand, read with nlohmann: building the same arrays as nlohmann values and dumping
// them gave the same text in 0.12-0.22 s per 100,000 signs against 0.03-0.06 s, on the import
// thread that prepares the rows.

void appendJsonString(std::string& out, std::string_view text) {
  out += '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\u00";
      out += kHex[(c >> 4) & 0xf];
      out += kHex[c & 0xf];
    } else {
      out += c;
    }
  }
  out += '"';
}

// [[system, code], ...] by system.
std::string notationsColumn(const std::vector<Notation>& notations) {
  std::vector<const Notation*> order;
  order.reserve(notations.size());
  for (const Notation& n : notations) order.push_back(&n);
  std::sort(order.begin(), order.end(),
            [](const Notation* a, const Notation* b) { return a->system < b->system; });
  std::string text = "[";
  for (const Notation* n : order) {
    if (text.size() > 1) text += ',';
    text += '[';
    appendJsonString(text, n->system);
    text += ',';
    appendJsonString(text, n->code);
    text += ']';
  }
  return text + "]";
}

// [[relation, word, weight], ...] in the entry's order; a weight as the shortest text that reads
// back as the same double.
std::string wordsColumn(const std::vector<SignWord>& words) {
  std::string text = "[";
  for (const SignWord& w : words) {
    if (text.size() > 1) text += ',';
    text += "[\"";
    text += wordRelationName(w.relation);
    text += "\",";
    appendJsonString(text, w.word);
    char number[32];
    const auto written = std::to_chars(number, number + sizeof number, w.weight);
    text += ',';
    text.append(number, written.ptr);
    text += ']';
  }
  return text + "]";
}

std::vector<Notation> notationsFromColumn(const std::string& text) {
  std::vector<Notation> notations;
  for (const Json& pair : Json::parse(text))
    notations.push_back({pair.at(0).get<std::string>(), pair.at(1).get<std::string>()});
  return notations;
}

std::vector<SignWord> wordsFromColumn(const std::string& text) {
  std::vector<SignWord> words;
  for (const Json& triple : Json::parse(text)) {
    words.push_back(
        {triple.at(1).get<std::string>(),
         parseWordRelation(triple.at(0).get<std::string>()).value_or(WordRelation::Related),
         triple.at(2).get<double>()});
  }
  return words;
}

// One autocomplete text of an entry: its gloss or name, a keyword or a notation code. The views
// point into the entry.
struct Candidate {
  std::string_view source, system, text;
  double weight = 0.0;
};

template <typename Use>
void forEachCandidate(const SignEntry& entry, Use use) {
  use(Candidate{"gloss", "", entry.gloss, kGlossWeight});
  for (const SignWord& w : entry.words) {
    if (w.relation == WordRelation::Keyword) use(Candidate{"keyword", "", w.word, w.weight});
  }
  for (const Notation& n : entry.notations)
    use(Candidate{"notation", n.system, n.code, kNotationWeight});
}

template <typename Use>
void forEachCandidate(const HandConfigurationEntry& entry, Use use) {
  use(Candidate{"name", "", entry.name, kNameWeight});
  for (const Notation& n : entry.notations)
    use(Candidate{"notation", n.system, n.code, kNotationWeight});
}

// The column names of a candidate's key, in the order of the unique index completion_by_text.
constexpr const char* kCandidateKey = "folded, entry_kind, language, source, system";

// One more entry carries the candidate (a new row when none did).
void addCandidate(sql::Database& db, EntryKind kind, std::int64_t id, std::string_view language,
                  const Candidate& c) {
  static const std::string sql =
      std::string(
          "INSERT INTO completion (folded, text, source, system, entry_kind, language, entries, "
          "entry_xor, weight_sum) VALUES (?1, ?2, ?3, ?4, ?5, ?6, 1, ?7, ?8) ON CONFLICT (") +
      kCandidateKey +
      ") DO UPDATE SET entries = entries + 1, entry_xor = (entry_xor | excluded.entry_xor) - "
      "(entry_xor & excluded.entry_xor), weight_sum = weight_sum + excluded.weight_sum";
  sql::Statement& upsert = db.cached(sql);
  upsert.bind(1, foldText(c.text)).bind(2, c.text).bind(3, c.source).bind(4, c.system);
  upsert.bind(5, completionKind(kind)).bind(6, language).bind(7, id).bind(8, c.weight);
  upsert.run();
}

// The entry no longer carries the candidate (the row goes with its last entry, and with it what
// was learnt from choices).
void removeCandidate(sql::Database& db, EntryKind kind, std::int64_t id, std::string_view language,
                     const Candidate& c) {
  const std::string folded = foldText(c.text);
  sql::Statement& drop = db.cached(
      "DELETE FROM completion WHERE folded = ?1 AND entry_kind = ?2 AND language = ?3 AND source "
      "= ?4 AND system = ?5 AND entries = 1");
  drop.bind(1, folded).bind(2, completionKind(kind)).bind(3, language).bind(4, c.source);
  drop.bind(5, c.system);
  drop.run();
  if (db.changes() > 0) return;
  // The sum of the others' weights is positive; max() keeps rounding from making it 0.
  sql::Statement& update = db.cached(
      "UPDATE completion SET entries = entries - 1, entry_xor = (entry_xor | ?6) - (entry_xor & "
      "?6), weight_sum = max(weight_sum - ?7, 1e-9) WHERE folded = ?1 AND entry_kind = ?2 AND "
      "language = ?3 AND source = ?4 AND system = ?5");
  update.bind(1, folded).bind(2, completionKind(kind)).bind(3, language).bind(4, c.source);
  update.bind(5, c.system).bind(6, id).bind(7, c.weight);
  update.run();
}

// What a stored sign's candidates come from: its gloss, language, keywords and notations.
std::vector<Notation> readNotations(sql::Database& db, const char* sql, std::int64_t id);

SignEntry storedSignCandidates(sql::Database& db, std::int64_t id) {
  SignEntry entry;
  sql::Statement& sign =
      db.cached("SELECT gloss, language, notations, words FROM sign WHERE id = ?1");
  const sql::ResetOnExit reset(sign);
  sign.bind(1, id);
  if (sign.step()) {
    entry.gloss = sign.text(0);
    entry.language = sign.text(1);
    entry.notations = notationsFromColumn(sign.text(2));
    entry.words = wordsFromColumn(sign.text(3));
  }
  return entry;
}

HandConfigurationEntry storedHandCandidates(sql::Database& db, std::int64_t id) {
  HandConfigurationEntry entry;
  sql::Statement& hand = db.cached("SELECT name FROM hand_configuration WHERE id = ?1");
  hand.bind(1, id);
  if (hand.step()) entry.name = hand.text(0);
  hand.reset();
  entry.notations = readNotations(
      db, "SELECT system, code FROM hand_configuration_notation WHERE hand_configuration_id = ?1",
      id);
  return entry;
}

template <typename Entry>
void removeCandidates(sql::Database& db, EntryKind kind, std::int64_t id, std::string_view language,
                      const Entry& stored) {
  forEachCandidate(stored, [&](const Candidate& c) { removeCandidate(db, kind, id, language, c); });
}

// Rows written one statement each: edits of single entries, replacements, small imports.
class RowStatements {
 public:
  explicit RowStatements(sql::Database& db) : db_(db) {}

  void search(std::int64_t id, const std::string& gloss, const std::string& keywords,
              const std::string& related, const std::string& notations) {
    sql::Statement& insert = db_.cached(
        "INSERT INTO sign_search (rowid, gloss, keywords, related, notations) VALUES (?1, ?2, ?3, "
        "?4, ?5)");
    // The texts outlive the statement's run: bound without a copy.
    insert.bind(1, id).bindRef(2, gloss).bindRef(3, keywords).bindRef(4, related);
    insert.bindRef(5, notations);
    insert.run();
  }
  void candidate(EntryKind kind, std::int64_t id, std::string_view language, const Candidate& c) {
    addCandidate(db_, kind, id, language, c);
  }
  sql::Database& database() const { return db_; }

 private:
  sql::Database& db_;
};

// ---- Hand configurations ----

void writeHandDetails(sql::Database& db, std::int64_t id, const HandConfigurationEntry& entry) {
  sql::Statement& notation = db.cached(
      "INSERT INTO hand_configuration_notation (hand_configuration_id, system, code) VALUES (?1, "
      "?2, ?3)");
  for (const Notation& n : entry.notations) {
    notation.bind(1, id).bind(2, n.system).bind(3, n.code);
    notation.run();
  }
  forEachCandidate(entry, [&](const Candidate& c) {
    addCandidate(db, EntryKind::HandConfiguration, id, "", c);
  });
}

void bindHand(sql::Statement& statement, const HandConfigurationEntry& entry) {
  statement.bind(1, entry.name).bind(2, anglesText(entry.angles));
  if (entry.icon.empty()) {
    statement.bindNull(3);
  } else {
    statement.bindBlob(3, entry.icon);
  }
  statement.bind(4, entry.info.description)
      .bind(5, reviewName(entry.info.review))
      .bind(6, entry.info.source)
      .bind(7, static_cast<std::int64_t>(entry.contacts));
}

// ---- Postures ----

std::string postureDocument(const Posture& posture) {
  Posture stored = posture;
  stored[Field::ID] = 0;  // the row id is the posture id
  PostureWriteOptions options;
  options.includeFormat = false;
  options.includeComputed = false;
  options.onlyNonDefault = true;
  return postureToJson(stored, options).dump();
}

void bindPosture(sql::Statement& statement, const PostureEntry& entry, Posture& posture) {
  fillComputedFields(posture);  // computed fields are never taken from the caller
  const LocationClasses classes = classifyLocations(posture.computed);
  statement.bind(1, entry.name).bind(2, postureDocument(posture));
  int column = 3;
  for (Side side : {Side::Right, Side::Left}) {
    const std::size_t s = sideIndex(side);
    for (const glm::vec3& v : {posture.computed.palmCenter[s], posture.computed.elbowCenter[s]}) {
      statement.bind(column++, static_cast<double>(v.x));
      statement.bind(column++, static_cast<double>(v.y));
      statement.bind(column++, static_cast<double>(v.z));
    }
  }
  for (Side side : {Side::Right, Side::Left}) {
    const SideLocation& location = classes.side(side);
    statement.bind(column++, static_cast<int>(location.hand.across));
    statement.bind(column++, static_cast<int>(location.hand.depth));
    statement.bind(column++, static_cast<int>(location.hand.height));
    statement.bind(column++, static_cast<int>(location.elbowHeight));
  }
  statement.bind(column++, locationKey(classes));
  statement.bind(column++, entry.info.description);
  statement.bind(column++, reviewName(entry.info.review));
  statement.bind(column++, entry.info.source);
}

constexpr const char* kPostureColumns =
    "name, document, r_palm_x, r_palm_y, r_palm_z, r_elbow_x, r_elbow_y, r_elbow_z, "
    "l_palm_x, l_palm_y, l_palm_z, l_elbow_x, l_elbow_y, l_elbow_z, "
    "r_hand_across, r_hand_depth, r_hand_height, r_elbow_height, "
    "l_hand_across, l_hand_depth, l_hand_height, l_elbow_height, location_key, description, "
    "review, source";

// ---- Facial signals ----

std::string headText(const FacialSignalEntry& entry) {
  Json head = Json::object();
  for (const auto& [dof, value] : entry.head)
    head[std::string(dofInfo(dof).path)] = shortestDouble(value);
  return head.dump();
}

void bindFacial(sql::Statement& statement, const FacialSignalEntry& entry) {
  statement.bind(1, entry.name).bind(2, entry.expression ? static_cast<int>(*entry.expression) : 0);
  statement.bind(3, static_cast<double>(entry.degree)).bind(4, entry.rEyeId).bind(5, entry.lEyeId);
  statement.bind(6, entry.mouthId).bind(7, headText(entry)).bind(8, entry.info.description);
  statement.bind(9, reviewName(entry.info.review)).bind(10, entry.info.source);
}

// ---- Signs ----

// The full-text columns of a sign besides its gloss.
struct SearchTexts {
  std::string keywords, related, notations;
};

SearchTexts searchTexts(const SignEntry& entry) {
  SearchTexts texts;
  for (const SignWord& w : entry.words) {
    std::string& text = w.relation == WordRelation::Keyword ? texts.keywords : texts.related;
    if (!text.empty()) text += ' ';
    text += w.word;
  }
  texts.notations = notationSearchText(entry.notations);
  return texts;
}

// A sign's rows besides its own, one statement each: the full-text row and the autocomplete
// candidates (SignBulkWriter writes the same rows, many per statement).
void writeSignDetails(RowStatements& rows, std::int64_t id, const SignEntry& entry) {
  const SearchTexts texts = searchTexts(entry);
  rows.search(id, entry.gloss, texts.keywords, texts.related, texts.notations);
  forEachCandidate(
      entry, [&](const Candidate& c) { rows.candidate(EntryKind::Sign, id, entry.language, c); });
}

void bindSign(sql::Statement& statement, const SignEntry& entry) {
  statement.bind(1, entry.gloss).bind(2, entry.language).bind(3, entry.document.dump());
  statement.bind(4, entry.info.description)
      .bind(5, reviewName(entry.info.review))
      .bind(6, entry.info.source);
  statement.bind(7, notationsColumn(entry.notations)).bind(8, wordsColumn(entry.words));
}

void dropSignDetails(sql::Database& db, std::int64_t id) {
  sql::Statement& statement = db.cached("DELETE FROM sign_search WHERE rowid = ?1");
  statement.bind(1, id);
  statement.run();
}

std::vector<Notation> readNotations(sql::Database& db, const char* sql, std::int64_t id) {
  std::vector<Notation> notations;
  sql::Statement& select = db.cached(sql);
  select.bind(1, id);
  while (select.step()) notations.push_back({select.text(0), select.text(1)});
  select.reset();
  return notations;
}

}  // namespace

std::optional<std::int64_t> findId(sql::Database& db, EntryKind kind, std::string_view name,
                                   std::string_view language) {
  sql::Statement* select = nullptr;
  switch (kind) {
    case EntryKind::HandConfiguration:
      select = &db.cached("SELECT id FROM hand_configuration WHERE name = ?1");
      break;
    case EntryKind::Posture:
      select = &db.cached("SELECT id FROM posture WHERE name = ?1");
      break;
    case EntryKind::FacialSignal:
      select = &db.cached("SELECT id FROM facial_signal WHERE name = ?1");
      break;
    case EntryKind::Gesture:
      select = &db.cached("SELECT id FROM gesture WHERE name = ?1");
      break;
    case EntryKind::Sign:
      select = &db.cached("SELECT id FROM sign WHERE gloss = ?1 AND language = ?2");
      select->bind(2, language);
      break;
  }
  select->bind(1, name);
  std::optional<std::int64_t> id;
  if (select->step()) id = select->integer(0);
  select->reset();
  return id;
}

bool languageExists(sql::Database& db, std::string_view code) {
  sql::Statement& select = db.cached("SELECT 1 FROM sign_language WHERE code = ?1");
  select.bind(1, code);
  const bool found = select.step();
  select.reset();
  return found;
}

void putLanguage(sql::Database& db, const SignLanguage& language) {
  sql::Statement& upsert = db.cached(
      "INSERT INTO sign_language (code, name) VALUES (?1, ?2) ON CONFLICT (code) DO UPDATE SET "
      "name = excluded.name");
  upsert.bind(1, language.code).bind(2, language.name);
  upsert.run();
}

std::int64_t insert(sql::Database& db, const HandConfigurationEntry& entry) {
  sql::Statement& statement = db.cached(
      "INSERT INTO hand_configuration (name, angles, icon, description, review, source, "
      "contacts) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  bindHand(statement, entry);
  statement.run();
  const std::int64_t id = db.lastInsertId();
  writeHandDetails(db, id, entry);
  return id;
}

void replace(sql::Database& db, std::int64_t id, const HandConfigurationEntry& entry) {
  // The new candidates are added before the old ones are removed, so that a text both carry keeps
  // what was learnt from choices.
  const HandConfigurationEntry stored = storedHandCandidates(db, id);
  sql::Statement& statement = db.cached(
      "UPDATE hand_configuration SET name = ?1, angles = ?2, icon = ?3, description = ?4, review = "
      "?5, source = ?6, contacts = ?7 "
      "WHERE id = ?8");
  bindHand(statement, entry);
  statement.bind(8, id);
  statement.run();
  sql::Statement& drop =
      db.cached("DELETE FROM hand_configuration_notation WHERE hand_configuration_id = ?1");
  drop.bind(1, id);
  drop.run();
  writeHandDetails(db, id, entry);
  removeCandidates(db, EntryKind::HandConfiguration, id, "", stored);
}

std::int64_t insert(sql::Database& db, const PostureEntry& entry) {
  static const std::string sql =
      std::string("INSERT INTO posture (") + kPostureColumns +
      ") VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, "
      "?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26)";
  sql::Statement& statement = db.cached(sql);
  Posture posture = entry.posture;
  bindPosture(statement, entry, posture);
  statement.run();
  return db.lastInsertId();
}

void replace(sql::Database& db, std::int64_t id, const PostureEntry& entry) {
  static const std::string sql =
      std::string("UPDATE posture SET (") + kPostureColumns +
      ") = (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, "
      "?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26) WHERE id = ?27";
  sql::Statement& statement = db.cached(sql);
  Posture posture = entry.posture;
  bindPosture(statement, entry, posture);
  statement.bind(27, id);
  statement.run();
}

std::int64_t insert(sql::Database& db, const FacialSignalEntry& entry) {
  sql::Statement& statement = db.cached(
      "INSERT INTO facial_signal (name, expression, degree, r_eye_id, l_eye_id, mouth_id, head, "
      "description, review, "
      "source) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
  bindFacial(statement, entry);
  statement.run();
  return db.lastInsertId();
}

void replace(sql::Database& db, std::int64_t id, const FacialSignalEntry& entry) {
  sql::Statement& statement = db.cached(
      "UPDATE facial_signal SET (name, expression, degree, r_eye_id, l_eye_id, mouth_id, head, "
      "description, review, "
      "source) = (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10) WHERE id = ?11");
  bindFacial(statement, entry);
  statement.bind(11, id);
  statement.run();
}

std::int64_t insert(sql::Database& db, const GestureEntry& entry) {
  sql::Statement& statement = db.cached(
      "INSERT INTO gesture (name, document, description, review, source) VALUES (?1, ?2, ?3, ?4, "
      "?5)");
  statement.bind(1, entry.name).bind(2, entry.document.dump()).bind(3, entry.info.description);
  statement.bind(4, reviewName(entry.info.review)).bind(5, entry.info.source);
  statement.run();
  return db.lastInsertId();
}

void replace(sql::Database& db, std::int64_t id, const GestureEntry& entry) {
  sql::Statement& statement = db.cached(
      "UPDATE gesture SET (name, document, description, review, source) = (?1, ?2, ?3, ?4, ?5) "
      "WHERE id = ?6");
  statement.bind(1, entry.name).bind(2, entry.document.dump()).bind(3, entry.info.description);
  statement.bind(4, reviewName(entry.info.review)).bind(5, entry.info.source).bind(6, id);
  statement.run();
}

std::int64_t insert(sql::Database& db, const SignEntry& entry) {
  sql::Statement& statement = db.cached(
      "INSERT INTO sign (gloss, language, document, description, review, source, notations, "
      "words) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  bindSign(statement, entry);
  statement.run();
  const std::int64_t id = db.lastInsertId();
  RowStatements rows(db);
  writeSignDetails(rows, id, entry);
  return id;
}

void replace(sql::Database& db, std::int64_t id, const SignEntry& entry) {
  const SignEntry stored = storedSignCandidates(db, id);  // added before removed, as for hands
  sql::Statement& statement = db.cached(
      "UPDATE sign SET (gloss, language, document, description, review, source, notations, words) "
      "= (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8) WHERE id = ?9");
  bindSign(statement, entry);
  statement.bind(9, id);
  statement.run();
  dropSignDetails(db, id);
  RowStatements rows(db);
  writeSignDetails(rows, id, entry);
  removeCandidates(db, EntryKind::Sign, id, stored.language, stored);
}

// ---- Many new signs ----

PreparedSign prepareSign(const SignEntry& entry, std::optional<std::string> document) {
  PreparedSign prepared;
  prepared.document = document ? std::move(*document) : entry.document.dump();
  prepared.notationsColumn = notationsColumn(entry.notations);
  prepared.wordsColumn = wordsColumn(entry.words);
  return prepared;
}

// The candidates gathered so far, each the first of a chain of those with the same folded text
// (few share one), found by the rest of the key along the chain. The texts, languages and systems
// are the entries' own.
struct CandidateBatch::Impl {
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  struct Pending {
    const std::string* folded;  // a key of byFolded
    std::string_view text, kind, language, source, system;
    std::int64_t entries = 0, entryXor = 0;
    double weightSum = 0.0;
    std::size_t next = kNone;  // the next candidate of the same folded text
  };

  void add(EntryKind kind, std::int64_t id, std::string_view language, const Candidate& c) {
    const std::string_view kindName = completionKind(kind);
    auto [it, added] = byFolded.try_emplace(foldText(c.text), kNone);
    std::size_t* link = &it->second;
    while (*link != kNone) {
      Pending& p = pending[*link];
      if (p.kind == kindName && p.language == language && p.source == c.source &&
          p.system == c.system) {
        break;
      }
      link = &p.next;
    }
    std::size_t index = *link;
    if (index == kNone) {
      // `link` may point into `pending`, which push_back can move: it is not read after that.
      index = *link = pending.size();
      pending.push_back({&it->first, c.text, kindName, language, c.source, c.system});
    }
    Pending& p = pending[index];
    ++p.entries;
    p.entryXor ^= id;
    p.weightSum += c.weight;
  }

  std::vector<Pending> pending;
  std::unordered_map<std::string, std::size_t> byFolded;
  std::vector<const Pending*> order;  // pending in the order of the unique index, when sorted
};

CandidateBatch::CandidateBatch() : impl_(std::make_unique<Impl>()) {}
CandidateBatch::~CandidateBatch() = default;
CandidateBatch::CandidateBatch(CandidateBatch&&) noexcept = default;
CandidateBatch& CandidateBatch::operator=(CandidateBatch&&) noexcept = default;

void CandidateBatch::add(const SignEntry& entry, std::int64_t id) {
  impl_->order.clear();
  forEachCandidate(entry,
                   [&](const Candidate& c) { impl_->add(EntryKind::Sign, id, entry.language, c); });
}

void CandidateBatch::sort() {
  auto& order = impl_->order;
  order.clear();
  order.reserve(impl_->pending.size());
  for (const Impl::Pending& p : impl_->pending) order.push_back(&p);
  auto key = [](const Impl::Pending* p) {
    return std::tie(*p->folded, p->kind, p->language, p->source, p->system);
  };
  std::sort(order.begin(), order.end(),
            [&](const Impl::Pending* a, const Impl::Pending* b) { return key(a) < key(b); });
}

// Written in the order of the unique index, many rows per statement, each adding to a candidate
// that is there already.
void CandidateBatch::write(sql::Database& db) {
  auto& pending = impl_->pending;
  if (pending.empty()) return;
  if (impl_->order.size() != pending.size()) sort();
  sql::BatchInsert candidates(
      db, "completion",
      {"folded", "text", "source", "system", "entry_kind", "language", "entries", "entry_xor",
       "weight_sum"},
      64, nullptr,
      std::string("ON CONFLICT (") + kCandidateKey +
          ") DO UPDATE SET entries = entries + excluded.entries, entry_xor = (entry_xor | "
          "excluded.entry_xor) - (entry_xor & excluded.entry_xor), weight_sum = weight_sum + "
          "excluded.weight_sum");
  for (const Impl::Pending* p : impl_->order) {
    candidates.row().bindRef(0, *p->folded).bindRef(1, p->text).bindRef(2, p->source);
    candidates.bindRef(3, p->system).bindRef(4, p->kind).bindRef(5, p->language);
    candidates.bind(6, p->entries).bind(7, p->entryXor).bind(8, p->weightSum);
  }
  candidates.flush();
  pending.clear();
  impl_->byFolded.clear();
  impl_->order.clear();
}

// Rows of many signs, written many rows per statement (but for the full-text index). Text of the
// entries and of their prepared rows is bound without a copy (bindRef): both outlive the
// statements (see finish()).
struct SignBulkWriter::Batches {
  explicit Batches(sql::Database& db)
      : rows(db),
        signs(db, "sign",
              {"id", "gloss", "language", "document", "description", "review", "source",
               "notations", "words"},
              kRowsPerStatement) {}

  // Enough to make the cost of a statement small against its rows' (one statement per row wrote a
  // completion row in about twice the time); more only makes longer statements.
  static constexpr int kRowsPerStatement = 64;

  // The full-text rows are written all before or all after the others, one statement per row. A
  // statement of many rows (into a table with a foreign key or a unique index) takes a savepoint,
  // and at every savepoint FTS5 writes the terms it holds as a new segment: written in between,
  // the full-text index came out in a segment per 64 signs, which cost merging while writing and
  // made searches slower afterwards. (A statement of many rows into the full-text table itself
  // always takes a savepoint.)
  void flush(bool withCandidates) {
    signs.flush();
    if (withCandidates) candidates->write(rows.database());
    for (const auto& [id, entry] : searches) search(id, *entry);
    searches.clear();
  }
  void search(std::int64_t id, const SignEntry& entry) {
    const SearchTexts texts = searchTexts(entry);
    rows.search(id, entry.gloss, texts.keywords, texts.related, texts.notations);
  }

  RowStatements rows;
  sql::BatchInsert signs;
  std::vector<std::pair<std::int64_t, const SignEntry*>> searches;  // written at the end
  CandidateBatch* candidates = nullptr;                             // written with the rows
  CandidateBatch own;  // ... when the writer gathers them itself
};

SignBulkWriter::SignBulkWriter(sql::Database& db, CandidateBatch* gathered) : db_(db) {
  // The ids INSERT would give: one more than the largest. (When the largest is the largest
  // possible, SQLite picks unused ids at random; those signs go through store::insert.)
  nextId_ = nextSignId(db);
  batches_ = std::make_unique<Batches>(db_);
  gathered_ = gathered != nullptr;
  batches_->candidates = gathered != nullptr ? gathered : &batches_->own;
}

SignBulkWriter::~SignBulkWriter() = default;

std::int64_t SignBulkWriter::insert(const SignEntry& entry, const PreparedSign& prepared) {
  if (nextId_ == 0) {  // the waiting signs first: the id SQLite picks must not be one of theirs
    batches_->flush(false);
    return store::insert(db_, entry);
  }
  const std::int64_t id = nextId_;
  nextId_ = id < std::numeric_limits<std::int64_t>::max() ? id + 1 : 0;
  Batches& b = *batches_;
  b.signs.row().bind(0, id).bindRef(1, entry.gloss).bindRef(2, entry.language);
  b.signs.bindRef(3, prepared.document).bindRef(4, entry.info.description);
  b.signs.bindRef(5, reviewName(entry.info.review)).bindRef(6, entry.info.source);
  b.signs.bindRef(7, prepared.notationsColumn).bindRef(8, prepared.wordsColumn);
  if (searchesWritten_ > 0) {
    --searchesWritten_;
  } else {
    b.searches.emplace_back(id, &entry);
  }
  if (!gathered_) b.own.add(entry, id);
  return id;
}

void SignBulkWriter::writeSearchRows(const std::vector<const SignEntry*>& entries) {
  if (nextId_ == 0) return;
  const auto first = nextId_ + static_cast<std::int64_t>(searchesWritten_);
  const auto count = static_cast<std::int64_t>(entries.size());
  if (count > std::numeric_limits<std::int64_t>::max() - first) return;  // the ids run out
  for (std::int64_t k = 0; k < count; ++k)
    batches_->search(first + k, *entries[static_cast<std::size_t>(k)]);
  searchesWritten_ += entries.size();
}

void SignBulkWriter::finish() {
  batches_->flush(true);
}

std::int64_t nextSignId(sql::Database& db) {
  const std::int64_t last = db.scalar("SELECT coalesce(max(id), 0) FROM sign");
  return last < std::numeric_limits<std::int64_t>::max() ? last + 1 : 0;
}

void writeLinks(sql::Database& db, std::int64_t signId, const std::vector<SignLink>& links,
                const std::vector<std::int64_t>& targetIds) {
  sql::Statement& drop = db.cached("DELETE FROM sign_link WHERE sign_id = ?1");
  drop.bind(1, signId);
  drop.run();
  sql::Statement& insert = db.cached(
      "INSERT OR IGNORE INTO sign_link (sign_id, relation, target_id, position) VALUES (?1, ?2, "
      "?3, ?4)");
  for (std::size_t i = 0; i < links.size(); ++i) {
    insert.bind(1, signId).bind(2, linkRelationName(links[i].relation)).bind(3, targetIds[i]);
    insert.bind(4, static_cast<std::int64_t>(i));
    insert.run();
  }
}

bool remove(sql::Database& db, EntryKind kind, std::int64_t id) {
  if (kind == EntryKind::Sign) {
    const SignEntry stored = storedSignCandidates(db, id);
    removeCandidates(db, kind, id, stored.language, stored);
    dropSignDetails(db, id);
  }
  if (kind == EntryKind::HandConfiguration)
    removeCandidates(db, kind, id, "", storedHandCandidates(db, id));
  sql::Statement statement =
      db.prepare(std::string("DELETE FROM ") + tableOf(kind) + " WHERE id = ?1");
  statement.bind(1, id);
  statement.run();
  return db.changes() > 0;
}

std::optional<HandConfigurationEntry> readHandConfiguration(sql::Database& db, std::int64_t id) {
  sql::Statement& select = db.cached(
      "SELECT name, angles, icon, description, review, source, contacts FROM hand_configuration "
      "WHERE id = ?1");
  const sql::ResetOnExit reset(select);
  select.bind(1, id);
  if (!select.step()) return std::nullopt;
  HandConfigurationEntry entry;
  entry.id = id;
  entry.name = select.text(0);
  entry.angles = anglesFromText(select.text(1));
  entry.icon = select.blob(2);
  entry.info = {select.text(3), reviewFrom(select.text(4)), select.text(5)};
  entry.contacts = static_cast<ThumbContacts>(select.integer(6) & kAllThumbContacts);
  select.reset();
  entry.notations = readNotations(db,
                                  "SELECT system, code FROM hand_configuration_notation WHERE "
                                  "hand_configuration_id = ?1 ORDER BY system",
                                  id);
  return entry;
}

std::optional<PostureEntry> readPosture(sql::Database& db, std::int64_t id) {
  sql::Statement& select = db.cached(
      "SELECT name, document, location_key, description, review, source FROM posture WHERE id = "
      "?1");
  const sql::ResetOnExit reset(select);
  select.bind(1, id);
  if (!select.step()) return std::nullopt;
  PostureEntry entry;
  entry.id = id;
  entry.name = select.text(0);
  PostureJsonOptions options;
  options.requireFormat = false;
  auto posture = parsePosture(select.text(1), options);
  if (!posture)
    throw sql::SqliteError(
        11 /* SQLITE_CORRUPT */,
        "stored posture \"" + entry.name + "\" does not read back: " + posture.error().message);
  entry.posture = std::move(posture).value();
  entry.posture[Field::ID] = id;
  fillComputedFields(entry.posture);
  entry.locations = locationFromKey(static_cast<int>(select.integer(2)));
  entry.info = {select.text(3), reviewFrom(select.text(4)), select.text(5)};
  select.reset();
  return entry;
}

std::optional<FacialSignalEntry> readFacialSignal(sql::Database& db, std::int64_t id) {
  sql::Statement& select = db.cached(
      "SELECT name, expression, degree, r_eye_id, l_eye_id, mouth_id, head, description, review, "
      "source "
      "FROM facial_signal WHERE id = ?1");
  const sql::ResetOnExit reset(select);
  select.bind(1, id);
  if (!select.step()) return std::nullopt;
  FacialSignalEntry entry;
  entry.id = id;
  entry.name = select.text(0);
  if (const auto expression = select.integer(1); expression >= 1 && expression <= 6) {
    entry.expression = static_cast<FacialExpression>(expression);
  }
  entry.degree = static_cast<float>(select.real(2));
  entry.rEyeId = select.integer(3);
  entry.lEyeId = select.integer(4);
  entry.mouthId = select.integer(5);
  const Json head = Json::parse(select.text(6));
  for (auto it = head.begin(); it != head.end(); ++it) {
    if (const auto dof = findDof(it.key())) entry.head.emplace_back(*dof, it.value().get<float>());
  }
  entry.info = {select.text(7), reviewFrom(select.text(8)), select.text(9)};
  select.reset();
  return entry;
}

std::optional<GestureEntry> readGesture(sql::Database& db, std::int64_t id) {
  sql::Statement& select =
      db.cached("SELECT name, document, description, review, source FROM gesture WHERE id = ?1");
  const sql::ResetOnExit reset(select);
  select.bind(1, id);
  if (!select.step()) return std::nullopt;
  GestureEntry entry;
  entry.id = id;
  entry.name = select.text(0);
  entry.document = Json::parse(select.text(1));
  entry.info = {select.text(2), reviewFrom(select.text(3)), select.text(4)};
  select.reset();
  return entry;
}

std::optional<SignEntry> readSign(sql::Database& db, std::int64_t id) {
  sql::Statement& select = db.cached(
      "SELECT gloss, language, document, description, review, source, uses, notations, words FROM "
      "sign WHERE id = ?1");
  const sql::ResetOnExit reset(select);  // also when the stored JSON does not read back
  select.bind(1, id);
  if (!select.step()) return std::nullopt;
  SignEntry entry;
  entry.id = id;
  entry.gloss = select.text(0);
  entry.language = select.text(1);
  entry.document = Json::parse(select.text(2));
  entry.info = {select.text(3), reviewFrom(select.text(4)), select.text(5)};
  entry.uses = select.integer(6);
  entry.notations = notationsFromColumn(select.text(7));
  entry.words = wordsFromColumn(select.text(8));
  select.reset();
  sql::Statement& links = db.cached(
      "SELECT s.gloss, s.language, l.relation FROM sign_link l JOIN sign s ON s.id = l.target_id "
      "WHERE l.sign_id = ?1 ORDER BY l.position");
  links.bind(1, id);
  while (links.step()) {
    entry.links.push_back({links.text(0), links.text(1),
                           parseLinkRelation(links.text(2)).value_or(LinkRelation::Related)});
  }
  links.reset();
  return entry;
}

}  // namespace signwright::lexicon::store
