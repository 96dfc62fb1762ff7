// Reading the entries of the store back from their rows.
#include <nlohmann/json.hpp>

#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/posture_json.hpp"
#include "store_rows.hpp"
#include "store_writes.hpp"

namespace signwright::lexicon::store {

using Json = nlohmann::ordered_json;

namespace {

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

}  // namespace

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
