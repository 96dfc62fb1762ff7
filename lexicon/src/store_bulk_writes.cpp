// Writing many new signs at once, many rows per statement (for imports of many signs).
#include <algorithm>
#include <limits>
#include <tuple>
#include <unordered_map>

#include "document_checks.hpp"
#include "store_rows.hpp"
#include "store_writes.hpp"

namespace signwright::lexicon::store {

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

}  // namespace signwright::lexicon::store
