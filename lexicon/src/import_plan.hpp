#pragma once
// The checks of an import that need no writes, shared by the SQLite and the PostgreSQL lexicon:
// duplicates within the content, names that exist already (unless replacing), sign languages, a
// sign's lists, links, and the notations (with ImportOptions::checkNotation). Internal.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/lexicon/interchange.hpp"
#include "signwright/lexicon/lexicon.hpp"

namespace signwright::lexicon {

// What the lexicon holds already, asked by the planning.
class ImportLookup {
 public:
  virtual ~ImportLookup() = default;
  virtual std::optional<std::int64_t> findId(EntryKind kind, std::string_view name,
                                             std::string_view language) = 0;
  virtual bool languageExists(std::string_view code) = 0;
};

struct ImportPlan {
  // Per entry the id it replaces, 0 when it is new.
  std::vector<std::int64_t> handConfigurations, postures, facialSignals, gestures, signs;
  // Per sign its links' targets: an id in the lexicon, or -(index + 1) for a sign of the content.
  std::vector<std::vector<std::int64_t>> linkTargets;
};

// "signs[7]": the entry's place in the document it was read from.
std::string entryPath(std::string_view list, const std::vector<std::size_t>& origins,
                      std::size_t index);

// Appends every problem found to `problems` (one per line).
void planImport(const LexiconContent& content, const ImportOptions& options, ImportLookup& lookup,
                ImportPlan& plan, std::string& problems);

// Every sign document of the content flattens and every gesture document reads, with the names
// `resolver` answers (the content first, then the lexicon); each problem is appended to
// `signProblems` or `gestureProblems`. Stops early when `stop` is set.
void checkDocuments(const LexiconContent& content, const LexiconResolver& resolver,
                    std::string& signProblems, std::string& gestureProblems,
                    const std::atomic<bool>* stop = nullptr);

}  // namespace signwright::lexicon
