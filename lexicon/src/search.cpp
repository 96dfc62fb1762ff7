// Full-text search, autocomplete and location queries. Ranking is described in docs/lexicon.md.

#include <algorithm>
#include <cmath>

#include "document_checks.hpp"
#include "signwright/lexicon/lexicon.hpp"
#include "store_internal.hpp"

namespace signwright::lexicon {

using Json = nlohmann::ordered_json;

namespace {

// How many of the best bm25 matches are re-ranked with word weights and uses.
constexpr int kSearchPool = 200;

bool isWordByte(unsigned char c) {
  return c >= 0x80 || std::isalnum(c) != 0;
}

struct QueryWords {
  std::string match;                // the FTS5 query: every word, quoted; "word"* for a prefix
  std::vector<std::string> folded;  // the words and the whole query, for word weights
};

QueryWords queryWords(std::string_view query) {
  QueryWords words;
  std::size_t i = 0;
  while (i < query.size()) {
    while (i < query.size() && std::isspace(static_cast<unsigned char>(query[i])) != 0) ++i;
    std::size_t end = i;
    while (end < query.size() && std::isspace(static_cast<unsigned char>(query[end])) == 0) ++end;
    std::string chunk(query.substr(i, end - i));
    i = end;
    bool prefix = false;
    if (!chunk.empty() && chunk.back() == '*') {
      prefix = true;
      chunk.pop_back();
    }
    if (std::none_of(chunk.begin(), chunk.end(),
                     [](char c) { return isWordByte(static_cast<unsigned char>(c)); })) {
      continue;
    }
    std::string quotedChunk = "\"";
    for (char c : chunk) quotedChunk += c == '"' ? std::string("\"\"") : std::string(1, c);
    quotedChunk += prefix ? "\"*" : "\"";
    words.match += (words.match.empty() ? "" : " ") + quotedChunk;
    words.folded.push_back(foldText(chunk));
  }
  std::string whole(query);
  whole.erase(0, whole.find_first_not_of(" \t\n"));
  whole.erase(whole.find_last_not_of(" \t\n*") + 1);
  if (!whole.empty()) words.folded.push_back(foldText(whole));
  return words;
}

std::size_t utf8Length(std::string_view text) {
  std::size_t count = 0;
  for (char c : text) count += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
  return count;
}

// The smallest string greater than every string starting with `prefix` (byte order).
std::string prefixEnd(std::string prefix) {
  while (!prefix.empty()) {
    auto& last = reinterpret_cast<unsigned char&>(prefix.back());
    if (last < 0xFF) {
      ++last;
      return prefix;
    }
    prefix.pop_back();
  }
  return prefix;
}

std::optional<CompletionSource> sourceFrom(const std::string& text) {
  if (text == "gloss") return CompletionSource::Gloss;
  if (text == "keyword") return CompletionSource::Keyword;
  if (text == "notation") return CompletionSource::Notation;
  if (text == "name") return CompletionSource::Name;
  return std::nullopt;
}

}  // namespace

Result<std::vector<SearchHit>> Lexicon::search(std::string_view query,
                                               const SearchOptions& options) {
  const QueryWords words = queryWords(query);
  if (words.match.empty()) return Error{"search: the query has no words"};
  return guarded(*impl_, [&]() -> Result<std::vector<SearchHit>> {
    // bm25 column weights: gloss 10, keywords 4, related words 1, notations 4.
    sql::Statement& select = impl_->db.cached(R"sql(
      WITH hits AS (
        SELECT f.rowid AS id, -bm25(sign_search, 10.0, 4.0, 1.0, 4.0) AS relevance
        FROM sign_search f JOIN sign s ON s.id = f.rowid
        WHERE sign_search MATCH ?1 AND (?3 = '' OR s.language = ?3)
        ORDER BY bm25(sign_search, 10.0, 4.0, 1.0, 4.0) LIMIT ?4)
      SELECT s.id, s.gloss, s.language, h.relevance, s.uses,
        CASE WHEN lower(s.gloss) IN (SELECT value FROM json_each(?2)) THEN 1.0 ELSE
          coalesce((SELECT max(json_extract(w.value, '$[2]')) FROM json_each(s.words) w
                    WHERE lower(json_extract(w.value, '$[1]')) IN (SELECT value FROM json_each(?2))),
                   0.0) END
      FROM hits h JOIN sign s ON s.id = h.id)sql");
    select.bind(1, words.match).bind(2, Json(words.folded).dump()).bind(3, options.language);
    select.bind(4, kSearchPool);
    std::vector<SearchHit> hits;
    while (select.step()) {
      SearchHit hit;
      hit.signId = select.integer(0);
      hit.gloss = select.text(1);
      hit.language = select.text(2);
      const double relevance = select.real(3);
      const double uses = static_cast<double>(select.integer(4));
      // A match through a word counts with that word's weight; a match only through a prefix or a
      // notation counts half.
      const double wordWeight = select.isNull(5) ? 0.0 : select.real(5);
      hit.score =
          relevance * (wordWeight > 0.0 ? 0.5 + wordWeight : 0.5) * (1.0 + 0.1 * std::log1p(uses));
      hits.push_back(std::move(hit));
    }
    select.reset();
    std::stable_sort(hits.begin(), hits.end(), [](const SearchHit& a, const SearchHit& b) {
      if (a.score != b.score) return a.score > b.score;
      return a.gloss < b.gloss;
    });
    if (hits.size() > options.limit) hits.resize(options.limit);
    return hits;
  });
}

Result<std::vector<Completion>> Lexicon::complete(std::string_view prefix,
                                                  const CompletionOptions& options) {
  const std::string folded = foldText(prefix);
  if (folded.empty()) return Error{"complete: the prefix is empty"};
  return guarded(*impl_, [&]() -> Result<std::vector<Completion>> {
    const std::size_t length = utf8Length(folded);
    const std::string kind =
        options.kind ? (*options.kind == EntryKind::Sign ? "sign" : "handConfiguration") : "";
    // Short prefixes read an index ordered by score within each first one or two characters, so
    // the best candidates come first without sorting; longer prefixes select a range of the text
    // index (few rows) and sort it.
    // A candidate's weight is the mean of its entries' weights; its entry is named when one
    // entry carries it (entry_xor is then that entry's id).
    static constexpr const char* kColumns =
        "c.id, c.text, c.source, c.system, c.entry_kind, c.entries, c.entry_xor, c.language, "
        "c.weight_sum / c.entries, c.uses, "
        "CASE WHEN c.entries <> 1 THEN NULL WHEN c.entry_kind = 'sign' THEN (SELECT gloss FROM "
        "sign WHERE id = c.entry_xor) ELSE (SELECT name FROM hand_configuration WHERE id = "
        "c.entry_xor) END";
    static constexpr const char* kFilter =
        "AND (?3 = '' OR c.entry_kind = ?3) AND (?4 = '' OR c.language = ?4) ";
    static constexpr const char* kOrder = "ORDER BY c.weight_sum / c.entries + c.uses DESC ";
    static const std::string kByFirst = std::string("SELECT ") + kColumns +
                                        " FROM completion c WHERE substr(c.folded, 1, 1) = ?1 " +
                                        kFilter + kOrder + "LIMIT ?5";
    static const std::string kByFirstTwo = std::string("SELECT ") + kColumns +
                                           " FROM completion c WHERE substr(c.folded, 1, 2) = ?1 " +
                                           kFilter + kOrder + "LIMIT ?5";
    // The range's best ids first, so that the entry names are read for those alone.
    static const std::string kByRange =
        std::string("SELECT ") + kColumns +
        " FROM completion c WHERE c.id IN (SELECT c.id FROM completion c WHERE c.folded >= ?1 AND "
        "c.folded < ?2 " +
        kFilter + kOrder + "LIMIT ?5) " + kOrder;
    sql::Statement& select = impl_->db.cached(length == 1   ? kByFirst
                                              : length == 2 ? kByFirstTwo
                                                            : kByRange);
    select.bind(1, folded).bind(2, prefixEnd(folded)).bind(3, kind).bind(4, options.language);
    select.bind(5, static_cast<std::int64_t>(options.limit));
    std::vector<Completion> candidates;
    while (select.step()) {
      Completion c;
      c.id = select.integer(0);
      c.text = select.text(1);
      c.source = sourceFrom(select.text(2)).value_or(CompletionSource::Gloss);
      c.system = select.text(3);
      c.entryKind = select.text(4) == "sign" ? EntryKind::Sign : EntryKind::HandConfiguration;
      c.entries = select.integer(5);
      if (c.entries == 1) c.entryId = select.integer(6);
      c.language = select.text(7);
      c.weight = select.real(8);
      c.uses = select.integer(9);
      c.entryName = select.text(10);
      c.score = c.weight + static_cast<double>(c.uses);
      candidates.push_back(std::move(c));
    }
    select.reset();
    return candidates;
  });
}

Status Lexicon::choose(std::int64_t completionId) {
  if (impl_->readOnly) return Error{impl_->path.string() + ": opened read-only"};
  return guarded(*impl_, [&]() -> Status {
    sql::Transaction transaction(impl_->db);
    sql::Statement& raise = impl_->db.cached("UPDATE completion SET uses = uses + 1 WHERE id = ?1");
    raise.bind(1, completionId);
    raise.run();
    if (impl_->db.changes() == 0)
      return Error{"no autocomplete candidate with id " + std::to_string(completionId)};
    // The sign learns too when the text leads to it alone.
    sql::Statement& sign = impl_->db.cached(
        "UPDATE sign SET uses = uses + 1 WHERE id = (SELECT entry_xor FROM completion WHERE id = "
        "?1 "
        "AND entry_kind = 'sign' AND entries = 1)");
    sign.bind(1, completionId);
    sign.run();
    transaction.commit();
    return {};
  });
}

Result<PostureQueryResult> Lexicon::findPostures(const LocationQuery& query, std::size_t limit,
                                                 std::size_t offset) {
  return guarded(*impl_, [&]() -> Result<PostureQueryResult> {
    sql::Transaction snapshot(impl_->db, sql::Transaction::Mode::Read);
    PostureQueryResult result;
    // The counts per combination (at most 6,561 rows) give the total and the keys to read.
    Json keys = Json::array();
    sql::Statement& counts = impl_->db.cached(
        "SELECT location_key, postures FROM posture_location_count WHERE postures > 0");
    while (counts.step()) {
      const int key = static_cast<int>(counts.integer(0));
      if (!query.matches(locationFromKey(key))) continue;
      result.count += counts.integer(1);
      keys.push_back(key);
    }
    counts.reset();
    if (result.count > 0 && limit > 0) {
      sql::Statement& select =
          query.matchesAll()
              ? impl_->db.cached(
                    "SELECT id, name, location_key FROM posture ORDER BY location_key, name "
                    "LIMIT ?2 OFFSET ?3")
              : impl_->db.cached(
                    "SELECT id, name, location_key FROM posture WHERE location_key IN "
                    "(SELECT value FROM json_each(?1)) ORDER BY location_key, name LIMIT ?2 OFFSET "
                    "?3");
      if (!query.matchesAll()) select.bind(1, keys.dump());
      select.bind(2, static_cast<std::int64_t>(limit)).bind(3, static_cast<std::int64_t>(offset));
      while (select.step()) {
        result.postures.push_back({select.integer(0), select.text(1),
                                   locationFromKey(static_cast<int>(select.integer(2)))});
      }
      select.reset();
    }
    snapshot.commit();
    return result;
  });
}

}  // namespace signwright::lexicon
