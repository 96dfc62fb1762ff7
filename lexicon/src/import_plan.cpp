// The checks of an import that need no writes (import_plan.hpp).

#include "import_plan.hpp"

#include <map>
#include <set>
#include <unordered_map>

#include "database_resolver.hpp"
#include "document_checks.hpp"
#include "signwright/kernel/json_reader.hpp"

namespace signwright::lexicon {

namespace {

std::string inQuotes(std::string_view name) {
  return "\"" + std::string(name) + "\"";
}

using SignKey = std::pair<std::string, std::string>;  // gloss, language
struct SignKeyHash {
  std::size_t operator()(const SignKey& key) const {
    const std::size_t gloss = std::hash<std::string>()(key.first);
    return gloss ^ (std::hash<std::string>()(key.second) + 0x9e3779b97f4a7c15ULL + (gloss << 6) +
                    (gloss >> 2));
  }
};

// Checks one list: duplicates within the content and names that exist in the lexicon.
template <typename Entry, typename NameOf>
void planList(ImportLookup& lookup, EntryKind kind, const std::vector<Entry>& entries,
              const std::vector<std::size_t>& origins, std::string_view list,
              std::string_view field, const ImportOptions& options, NameOf nameOf,
              std::vector<std::int64_t>& plan, std::string& problems) {
  plan.assign(entries.size(), 0);
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string name = nameOf(entries[i]);
    const std::string path = entryPath(list, origins, i) + "." + std::string(field);
    if (const auto [it, inserted] = seen.emplace(name, i); !inserted) {
      appendProblem(problems, path + ": " + inQuotes(name) + " is already defined at " +
                                  entryPath(list, origins, it->second));
      continue;
    }
    if (const auto id = lookup.findId(kind, name, {})) {
      if (options.replace) {
        plan[i] = *id;
      } else {
        appendProblem(problems, path + ": " + inQuotes(name) +
                                    " already exists in the lexicon (import with replace to "
                                    "replace it)");
      }
    }
  }
}

// Every notation of `entries` read by options.checkNotation; a text it refuses is a problem at
// the notation, naming the entry.
template <typename Entry, typename NameOf>
void checkNotations(const std::vector<Entry>& entries, const std::vector<std::size_t>& origins,
                    std::string_view list, const ImportOptions& options, std::string& problems,
                    NameOf nameOf) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    for (const Notation& notation : entries[i].notations) {
      if (auto why = options.checkNotation(notation)) {
        appendProblem(problems, entryPath(list, origins, i) + ".notations." + notation.system +
                                    ": " + nameOf(entries[i]) + ": " + *why);
      }
    }
  }
}

}  // namespace

std::string entryPath(std::string_view list, const std::vector<std::size_t>& origins,
                      std::size_t index) {
  return std::string(list) + "[" + std::to_string(index < origins.size() ? origins[index] : index) +
         "]";
}

void planImport(const LexiconContent& content, const ImportOptions& options, ImportLookup& lookup,
                ImportPlan& plan, std::string& problems) {
  const auto& origins = content.origins;
  std::set<std::string> languages;
  {
    std::set<std::string> declared;
    for (std::size_t i = 0; i < content.signLanguages.size(); ++i) {
      const SignLanguage& language = content.signLanguages[i];
      const std::string path = entryPath("signLanguages", origins.signLanguages, i) + ".code";
      if (!isLanguageCode(language.code)) {
        appendProblem(problems,
                      path + ": " + inQuotes(language.code) + " is not an ISO 639-3 code");
      } else if (!declared.insert(language.code).second) {
        appendProblem(problems, path + ": " + inQuotes(language.code) + " is listed twice");
      }
    }
    languages = declared;
  }
  // A sign's notations are whole texts; a hand configuration's are symbols of a hand shape
  // (a SignWriting key, a Stokoe dez), which no system reads as a text on their own.
  if (options.checkNotation) {
    checkNotations(content.signs, origins.signs, "signs", options, problems,
                   [](const SignEntry& e) { return "sign " + e.gloss + " (" + e.language + ")"; });
  }
  planList(
      lookup, EntryKind::HandConfiguration, content.handConfigurations, origins.handConfigurations,
      "handConfigurations", "name", options, [](const HandConfigurationEntry& e) { return e.name; },
      plan.handConfigurations, problems);
  planList(
      lookup, EntryKind::Posture, content.postures, origins.postures, "postures", "name", options,
      [](const PostureEntry& e) { return e.name; }, plan.postures, problems);
  planList(
      lookup, EntryKind::FacialSignal, content.facialSignals, origins.facialSignals,
      "facialSignals", "name", options, [](const FacialSignalEntry& e) { return e.name; },
      plan.facialSignals, problems);
  planList(
      lookup, EntryKind::Gesture, content.gestures, origins.gestures, "gestures", "gesture.name",
      options, [](const GestureEntry& e) { return e.name; }, plan.gestures, problems);

  // Signs: key (gloss, language), the language must be known, links must point at signs that
  // exist in the lexicon or in the content.
  plan.signs.assign(content.signs.size(), 0);
  std::unordered_map<SignKey, std::size_t, SignKeyHash> signIndex;
  signIndex.reserve(content.signs.size());
  for (std::size_t i = 0; i < content.signs.size(); ++i) {
    const SignEntry& sign = content.signs[i];
    // The path is made only for a problem (most imports have none).
    auto path = [&] { return entryPath("signs", origins.signs, i); };
    if (sign.gloss.empty()) appendProblem(problems, path() + ".sign.gloss: must not be empty");
    if (!isLanguageCode(sign.language)) {
      appendProblem(problems, path() + ".sign.language: " + inQuotes(sign.language) +
                                  " is not an ISO 639-3 code");
    } else if (languages.count(sign.language) == 0) {
      if (lookup.languageExists(sign.language)) {
        languages.insert(sign.language);
      } else {
        appendProblem(problems, path() + ".sign.language: the sign language " +
                                    inQuotes(sign.language) +
                                    " is neither in the lexicon nor in signLanguages");
      }
    }
    if (const std::string lists = signListsProblem(sign); !lists.empty()) {
      appendProblems(problems, path() + ".", lists);
    }
    const SignKey key{sign.gloss, sign.language};
    if (const auto [it, inserted] = signIndex.emplace(key, i); !inserted) {
      appendProblem(problems, path() + ".sign.gloss: " + inQuotes(sign.gloss) + " (" +
                                  sign.language + ") is already defined at " +
                                  entryPath("signs", origins.signs, it->second));
      continue;
    }
    if (const auto id = lookup.findId(EntryKind::Sign, sign.gloss, sign.language)) {
      if (options.replace) {
        plan.signs[i] = *id;
      } else {
        appendProblem(problems,
                      path() + ".sign.gloss: " + inQuotes(sign.gloss) + " (" + sign.language +
                          ") already exists in the lexicon (import with replace to replace it)");
      }
    }
  }
  std::vector<std::vector<std::int64_t>>& linkTargets = plan.linkTargets;
  linkTargets.assign(content.signs.size(), {});
  // Targets inside the content get their id after insertion; remember them as -(index + 1).
  for (std::size_t i = 0; i < content.signs.size(); ++i) {
    const SignEntry& sign = content.signs[i];
    for (std::size_t k = 0; k < sign.links.size(); ++k) {
      const SignLink& link = sign.links[k];
      const std::string language = link.language.empty() ? sign.language : link.language;
      if (const auto it = signIndex.find({link.gloss, language}); it != signIndex.end()) {
        linkTargets[i].push_back(-static_cast<std::int64_t>(it->second) - 1);
      } else if (const auto id = lookup.findId(EntryKind::Sign, link.gloss, language)) {
        linkTargets[i].push_back(*id);
      } else {
        appendProblem(problems, entryPath("signs", origins.signs, i) + ".relatedSigns[" +
                                    std::to_string(k) + "].gloss: no sign " + inQuotes(link.gloss) +
                                    " (" + language + ") in the lexicon or in this document");
        linkTargets[i].push_back(0);
      }
    }
  }
}

void checkDocuments(const LexiconContent& content, const LexiconResolver& resolver,
                    std::string& signProblems, std::string& gestureProblems,
                    const std::atomic<bool>* stop) {
  const auto& origins = content.origins;
  auto stopped = [stop] { return stop != nullptr && stop->load(std::memory_order_relaxed); };
  for (std::size_t i = 0; i < content.signs.size(); ++i) {
    if (stopped()) return;
    if (Status valid = checkSignDocument(content.signs[i].document, resolver,
                                         entryPath("signs", origins.signs, i) + ".");
        !valid) {
      appendProblem(signProblems, valid.error().message);
    }
  }
  for (std::size_t i = 0; i < content.gestures.size(); ++i) {
    if (stopped()) return;
    auto gesture = readGestureDocument(content.gestures[i].document, resolver,
                                       entryPath("gestures", origins.gestures, i) + ".");
    if (!gesture) appendProblem(gestureProblems, gesture.error().message);
  }
}

}  // namespace signwright::lexicon
