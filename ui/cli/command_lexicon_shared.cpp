// signwright lexicon history | save | review: the revisions and the audit log of a shared lexicon
// (--db postgresql://...); docs/lexicon.md, "A shared lexicon on PostgreSQL".
#include "command.hpp"
#include "lexicon_access.hpp"
#include "signwright/lexicon/interchange.hpp"
#include "signwright/lexicon/lexicon_store.hpp"

namespace signwright::cli {
namespace {

using Json = nlohmann::ordered_json;
using namespace signwright::lexicon;

// A revision number given on the command line (1 or more).
std::optional<std::int64_t> revisionOption(const CommandContext& ctx, const Arguments& args,
                                           int& exitCode) {
  const auto text = args.option("--revision");
  if (!text) {
    exitCode = ctx.fail(kExitBadInput,
                        "needs --revision N: the revision your change is based on ('lexicon "
                        "history GLOSS' shows it)");
    return std::nullopt;
  }
  try {
    std::size_t used = 0;
    const long long value = std::stoll(*text, &used);
    if (used == text->size() && value >= 1) return value;
  } catch (const std::exception&) {
  }
  exitCode =
      ctx.fail(kExitBadInput, "--revision: expected a whole number from 1, not '" + *text + "'");
  return std::nullopt;
}

Json revisionJson(const EntryRevision& revision) {
  return Json{{"revision", revision.revision}, {"by", revision.by}, {"at", revision.at}};
}

int runHistory(CommandContext& ctx) {
  Arguments args(ctx.args, {"--json"}, {"--language"});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  if (args.positionals().size() != 1) return ctx.fail(kExitBadInput, "takes one gloss");
  const std::string gloss = args.positionals()[0];
  const std::string language = args.option("--language").value_or("ase");
  int exitCode = kExitOk;
  auto lexicon = openCommandStore(ctx, true, exitCode);
  if (!lexicon) return exitCode;
  auto events = lexicon->signHistory(gloss, language);
  if (!events) return ctx.fail(kExitFailed, events.error().message);
  if (events->empty())
    return ctx.fail(kExitFailed,
                    "no sign " + gloss + " (" + language + ") was ever in the lexicon");
  if (args.flag("--json")) {
    Json list = Json::array();
    for (const HistoryEvent& e : *events) {
      list.push_back({{"revision", e.revision},
                      {"action", e.action},
                      {"by", e.by},
                      {"at", e.at},
                      {"gloss", e.name}});
    }
    ctx.out << Json{{"gloss", gloss}, {"language", language}, {"history", list}}.dump(2) << '\n';
    return kExitOk;
  }
  for (const HistoryEvent& e : *events) {
    ctx.out << e.at << "  revision " << e.revision << "  " << e.action << " by " << e.by
            << (e.name != gloss ? "  (as " + e.name + ")" : "") << '\n';
  }
  return kExitOk;
}

int runSave(CommandContext& ctx) {
  Arguments args(ctx.args, {"--json"}, {"--revision"});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  if (args.positionals().size() != 1)
    return ctx.fail(kExitBadInput, "takes one signwright.lexicon/1 file (or -) with one sign");
  int exitCode = kExitOk;
  const auto basedOn = revisionOption(ctx, args, exitCode);
  if (!basedOn) return exitCode;
  const std::string source = args.positionals()[0];
  const auto text = readInput(ctx, source);
  if (!text) return kExitFailed;
  auto content = parseLexiconDocument(*text);
  if (!content) return ctx.fail(kExitBadInput, source + ": " + content.error().message);
  if (content->signs.size() != 1 || !content->handConfigurations.empty() ||
      !content->postures.empty() || !content->facialSignals.empty() || !content->gestures.empty()) {
    return ctx.fail(kExitBadInput, source + ": holds " + std::to_string(content->signs.size()) +
                                       " signs and other entries; save takes one sign");
  }
  SignEntry sign = content->signs.front();
  auto lexicon = openCommandStore(ctx, false, exitCode);
  if (!lexicon) return exitCode;
  auto stored = lexicon->sign(sign.gloss, sign.language);
  if (!stored) return ctx.fail(kExitFailed, stored.error().message);
  if (!*stored) {
    return ctx.fail(kExitFailed, "no sign " + sign.gloss + " (" + sign.language +
                                     ") in the lexicon; add it with 'lexicon import'");
  }
  sign.id = (*stored)->id;
  auto saved = lexicon->saveSign(sign, *basedOn);
  if (!saved) return ctx.fail(kExitFailed, saved.error().message);
  if (args.flag("--json")) {
    ctx.out << revisionJson(*saved).dump(2) << '\n';
  } else {
    ctx.out << "saved " << sign.gloss << " (" << sign.language << ") as revision "
            << saved->revision << '\n';
  }
  return kExitOk;
}

int runReview(CommandContext& ctx) {
  Arguments args(ctx.args, {"--json"}, {"--revision", "--language"});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  if (args.positionals().size() != 1) return ctx.fail(kExitBadInput, "takes one gloss");
  int exitCode = kExitOk;
  const auto basedOn = revisionOption(ctx, args, exitCode);
  if (!basedOn) return exitCode;
  const std::string gloss = args.positionals()[0];
  const std::string language = args.option("--language").value_or("ase");
  auto lexicon = openCommandStore(ctx, false, exitCode);
  if (!lexicon) return exitCode;
  auto stored = lexicon->sign(gloss, language);
  if (!stored) return ctx.fail(kExitFailed, stored.error().message);
  if (!*stored)
    return ctx.fail(kExitFailed, "no sign " + gloss + " (" + language + ") in the lexicon");
  auto reviewed = lexicon->markReviewed((*stored)->id, *basedOn);
  if (!reviewed) return ctx.fail(kExitFailed, reviewed.error().message);
  if (args.flag("--json")) {
    ctx.out << revisionJson(*reviewed).dump(2) << '\n';
  } else {
    ctx.out << "marked " << gloss << " (" << language << ") reviewed: revision "
            << reviewed->revision << '\n';
  }
  return kExitOk;
}

const CommandRegistration history{
    {"lexicon history", "who changed a sign and when (a shared lexicon's audit log)",
     "usage: signwright --db postgresql://... lexicon history GLOSS [--language CODE] [--json]\n\n"
     "Lists every change of the sign, oldest first: its time (UTC), the revision it made, what\n"
     "(added, changed, reviewed, removed) and the database role that did it. The last line's\n"
     "revision is the one to base a save on. The language is ase unless --language is given.\n"
     "A lexicon file keeps no history (exit 1).\n",
     runHistory}};

const CommandRegistration save{
    {"lexicon save", "save a changed sign unless someone changed it meanwhile",
     "usage: signwright --db postgresql://... lexicon save FILE|- --revision N [--json]\n\n"
     "FILE is a signwright.lexicon/1 document with one sign (as 'lexicon export' writes it). The\n"
     "sign replaces the one of its gloss and language only if that is still at revision N;\n"
     "otherwise nothing is written and the command says who changed it and when (exit 1): take\n"
     "their revision ('lexicon history'), merge, and save again. Prints the new revision.\n",
     runSave}};

const CommandRegistration review{
    {"lexicon review", "mark a sign reviewed (a reviewer's right)",
     "usage: signwright --db postgresql://... lexicon review GLOSS --revision N [--language "
     "CODE] [--json]\n\n"
     "Marks the sign reviewed if it is still at revision N. Only members of the role\n"
     "signwright_reviewer (and the lexicon's owner) may; an editor's later change makes the sign\n"
     "an approximation again.\n",
     runReview}};

}  // namespace
}  // namespace signwright::cli
