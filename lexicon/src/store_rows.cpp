#include "store_rows.hpp"

#include <algorithm>
#include <charconv>

#include <nlohmann/json.hpp>

#include "document_checks.hpp"
#include "signwright/kernel/number_format.hpp"
#include "store_internal.hpp"

namespace signwright::lexicon::store {

using Json = nlohmann::ordered_json;

const char* completionKind(EntryKind kind) {
  return kind == EntryKind::Sign ? "sign" : "handConfiguration";
}

// ---- A sign's notations and words, JSON arrays in its row ----
// Written by hand, read with nlohmann: building the same arrays as nlohmann values and dumping
// them gave the same text in 0.12-0.22 s per 100,000 signs against 0.03-0.06 s, on the import
// thread that prepares the rows.

namespace {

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

}  // namespace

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

std::vector<Notation> readNotations(sql::Database& db, const char* sql, std::int64_t id) {
  std::vector<Notation> notations;
  sql::Statement& select = db.cached(sql);
  select.bind(1, id);
  while (select.step()) notations.push_back({select.text(0), select.text(1)});
  select.reset();
  return notations;
}

}  // namespace signwright::lexicon::store
