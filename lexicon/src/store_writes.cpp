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
#include "store_rows.hpp"

namespace signwright::lexicon::store {

using Json = nlohmann::ordered_json;

namespace {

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

std::string anglesText(const HandConfiguration& angles) {
  std::string text = "[";
  for (std::size_t i = 0; i < angles.size(); ++i) text += (i ? "," : "") + formatFloat(angles[i]);
  return text + "]";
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

// Runs the INSERT `sql` with the values `bind` sets; the new row's id.
template <typename Bind>
std::int64_t insertRow(sql::Database& db, std::string_view sql, Bind bind) {
  sql::Statement& statement = db.cached(sql);
  bind(statement);
  statement.run();
  return db.lastInsertId();
}

// Runs the UPDATE `sql` with the values `bind` sets and the row's id as parameter `idParameter`.
template <typename Bind>
void updateRow(sql::Database& db, std::string_view sql, int idParameter, std::int64_t id,
               Bind bind) {
  sql::Statement& statement = db.cached(sql);
  bind(statement);
  statement.bind(idParameter, id);
  statement.run();
}

void bindGesture(sql::Statement& statement, const GestureEntry& entry) {
  statement.bind(1, entry.name).bind(2, entry.document.dump()).bind(3, entry.info.description);
  statement.bind(4, reviewName(entry.info.review)).bind(5, entry.info.source);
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
  const std::int64_t id =
      insertRow(db,
                "INSERT INTO hand_configuration (name, angles, icon, description, review, source, "
                "contacts) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
                [&](sql::Statement& statement) { bindHand(statement, entry); });
  writeHandDetails(db, id, entry);
  return id;
}

void replace(sql::Database& db, std::int64_t id, const HandConfigurationEntry& entry) {
  // The new candidates are added before the old ones are removed, so that a text both carry keeps
  // what was learnt from choices.
  const HandConfigurationEntry stored = storedHandCandidates(db, id);
  updateRow(db,
            "UPDATE hand_configuration SET name = ?1, angles = ?2, icon = ?3, description = ?4, "
            "review = ?5, source = ?6, contacts = ?7 WHERE id = ?8",
            8, id, [&](sql::Statement& statement) { bindHand(statement, entry); });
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
  Posture posture = entry.posture;
  return insertRow(db, sql,
                   [&](sql::Statement& statement) { bindPosture(statement, entry, posture); });
}

void replace(sql::Database& db, std::int64_t id, const PostureEntry& entry) {
  static const std::string sql =
      std::string("UPDATE posture SET (") + kPostureColumns +
      ") = (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, "
      "?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26) WHERE id = ?27";
  Posture posture = entry.posture;
  updateRow(db, sql, 27, id,
            [&](sql::Statement& statement) { bindPosture(statement, entry, posture); });
}

std::int64_t insert(sql::Database& db, const FacialSignalEntry& entry) {
  return insertRow(db,
                   "INSERT INTO facial_signal (name, expression, degree, r_eye_id, l_eye_id, "
                   "mouth_id, head, description, review, source) VALUES (?1, ?2, ?3, ?4, ?5, ?6, "
                   "?7, ?8, ?9, ?10)",
                   [&](sql::Statement& statement) { bindFacial(statement, entry); });
}

void replace(sql::Database& db, std::int64_t id, const FacialSignalEntry& entry) {
  updateRow(db,
            "UPDATE facial_signal SET (name, expression, degree, r_eye_id, l_eye_id, mouth_id, "
            "head, description, review, source) = (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10) WHERE "
            "id = ?11",
            11, id, [&](sql::Statement& statement) { bindFacial(statement, entry); });
}

std::int64_t insert(sql::Database& db, const GestureEntry& entry) {
  return insertRow(
      db,
      "INSERT INTO gesture (name, document, description, review, source) VALUES (?1, ?2, ?3, "
      "?4, ?5)",
      [&](sql::Statement& statement) { bindGesture(statement, entry); });
}

void replace(sql::Database& db, std::int64_t id, const GestureEntry& entry) {
  updateRow(db,
            "UPDATE gesture SET (name, document, description, review, source) = (?1, ?2, ?3, ?4, "
            "?5) WHERE id = ?6",
            6, id, [&](sql::Statement& statement) { bindGesture(statement, entry); });
}

std::int64_t insert(sql::Database& db, const SignEntry& entry) {
  const std::int64_t id = insertRow(
      db,
      "INSERT INTO sign (gloss, language, document, description, review, source, notations, "
      "words) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
      [&](sql::Statement& statement) { bindSign(statement, entry); });
  RowStatements rows(db);
  writeSignDetails(rows, id, entry);
  return id;
}

void replace(sql::Database& db, std::int64_t id, const SignEntry& entry) {
  const SignEntry stored = storedSignCandidates(db, id);  // added before removed, as for hands
  updateRow(db,
            "UPDATE sign SET (gloss, language, document, description, review, source, notations, "
            "words) = (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8) WHERE id = ?9",
            9, id, [&](sql::Statement& statement) { bindSign(statement, entry); });
  dropSignDetails(db, id);
  RowStatements rows(db);
  writeSignDetails(rows, id, entry);
  removeCandidates(db, EntryKind::Sign, id, stored.language, stored);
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

}  // namespace signwright::lexicon::store
