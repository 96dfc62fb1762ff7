// signwright notation parse | validate | convert | transcribe | seed | symbols | search | draw |
//   check-corpus
//   --system stokoe|hamnosys|signwriting
// The notation systems are plugins (plugins/notation/*): this command finds the one whose id is
// the --system, through the plugin host, and works only through the NotationSystem interface.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "lexicon_access.hpp"
#include "signwright/app/notation_session.hpp"
#include "signwright/app/session.hpp"
#include "signwright/kernel/json_reader.hpp"
#include "signwright/kernel/plugin/notation_system.hpp"
#include "signwright/kernel/posture_json.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"
// The symbol search reads the lexicon; a build without the lexicon module has no `search`.
#if __has_include("signwright/lexicon/lexicon.hpp")
#define SIGNWRIGHT_NOTATION_SEARCH 1
#include "signwright/lexicon/lexicon.hpp"
#include "signwright/lexicon/user_lexicon.hpp"
#endif
// Drawing SignWriting needs the Sutton fonts' drawing library (plugins/notation/signwriting/draw).
#if __has_include("signwright/notation/signwriting/drawing.hpp")
#define SIGNWRIGHT_NOTATION_DRAW 1
#include "signwright/notation/signwriting/drawing.hpp"
#endif

namespace signwright::cli {
namespace {

using Json = nlohmann::ordered_json;
using plugin::NotationSystem;

using Loaded = app::NotationSession;

// Whether a subcommand needs the lexicon's hand configurations and names (transcribe, seed).
enum class LexiconUse { None = 1, HandShapesAndNames };

// The notation system plugin whose info().id is `system`, made with the command's lexicon (the
// session's one rule, app/session.hpp) when the subcommand needs one.
std::optional<Loaded> loadSystem(CommandContext& ctx, const std::string& system, LexiconUse use,
                                 int& exit) {
  std::optional<std::filesystem::path> lexicon;
  if (use == LexiconUse::HandShapesAndNames) {
    lexicon = commandLexiconPath(ctx, exit);
    if (!lexicon) return std::nullopt;
  }
  Loaded loaded;
  loaded.registry = app::loadPlugins(sessionOptions(ctx));
  const auto id = app::findNotationSystem(*loaded.registry, system);
  if (!id) {
    exit = ctx.fail(kExitBadInput, "--system " + system + ": no such notation system; known: " +
                                       app::knownNotationSystems(*loaded.registry));
    return std::nullopt;
  }
  auto made = app::makeNotationSystem(*loaded.registry, *id, lexicon);
  if (!made) {
    exit = ctx.fail(kExitFailed, made.error().message);
    return std::nullopt;
  }
  loaded.system = std::move(made).value();
  return loaded;
}

// The text argument: TEXT, or standard input with '-' (a trailing line break is dropped).
std::optional<std::string> textArgument(CommandContext& ctx, const Arguments& args, int& exit) {
  if (args.positionals().size() != 1) {
    exit = ctx.fail(kExitBadInput, "expected one TEXT argument ('-' reads standard input)");
    return std::nullopt;
  }
  const std::string& given = args.positionals()[0];
  if (given != "-") return given;
  auto text = readInput(ctx, "-");
  if (!text) {
    exit = kExitFailed;
    return std::nullopt;
  }
  while (!text->empty() && (text->back() == '\n' || text->back() == '\r')) text->pop_back();
  return text;
}

// Runs `body` with the loaded system after the common arguments were read.
template <typename Body>
int withSystem(CommandContext& ctx, std::vector<std::string> flags,
               std::vector<std::string> options, Body body, LexiconUse use = LexiconUse::None) {
  options.push_back("--system");
  Arguments args(ctx.args, std::move(flags), std::move(options));
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  const auto system = args.option("--system");
  if (!system) return ctx.fail(kExitBadInput, "--system stokoe|hamnosys|signwriting is required");
  int exit = kExitOk;
  auto loaded = loadSystem(ctx, *system, use, exit);
  if (!loaded) return exit;
  return body(args, *loaded->system);
}

// "offset N: why" plus the text with a caret under the offset, for people.
std::string positioned(std::string_view text, const plugin::NotationIssue& issue) {
  std::string out = "offset " + std::to_string(issue.offset) + ": " + issue.reason;
  if (!text.empty() && text.find('\n') == std::string_view::npos && text.size() < 200) {
    // Count the code points before the offset so the caret lands under the character.
    std::size_t column = 0;
    for (std::size_t i = 0; i < issue.offset && i < text.size(); ++i) {
      if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
    }
    out += "\n  " + std::string(text) + "\n  " + std::string(column, ' ') + "^";
  }
  return out;
}

int runValidate(CommandContext& ctx) {
  return withSystem(ctx, {"--json"}, {}, [&](const Arguments& args, NotationSystem& system) -> int {
    int exit = kExitOk;
    auto text = textArgument(ctx, args, exit);
    if (!text) return exit;
    const auto issues = system.validate(*text);
    // Warnings: what is unusual but readable; a valid text may have them, and stays valid.
    const auto warnings = issues.empty() ? system.warnings(*text) : decltype(issues){};
    auto listOf = [](const std::vector<plugin::NotationIssue>& found) {
      Json list = Json::array();
      for (const auto& issue : found) {
        list.push_back(
            {{"offset", issue.offset}, {"length", issue.length}, {"reason", issue.reason}});
      }
      return list;
    };
    if (args.flag("--json")) {
      ctx.out << Json{{"system", system.info().id},
                      {"valid", issues.empty()},
                      {"issues", listOf(issues)},
                      {"warnings", listOf(warnings)}}
                     .dump(2)
              << '\n';
      return issues.empty() ? kExitOk : static_cast<int>(kExitBadInput);
    }
    if (issues.empty()) {
      for (const auto& warning : warnings) {
        ctx.err << "signwright: " << ctx.name << ": warning: " << positioned(*text, warning)
                << '\n';
      }
      ctx.out << "valid " << system.info().name << '\n';
      return kExitOk;
    }
    return ctx.fail(kExitBadInput, positioned(*text, issues.front()));
  });
}

int runParse(CommandContext& ctx) {
  return withSystem(ctx, {"--json"}, {}, [&](const Arguments& args, NotationSystem& system) -> int {
    int exit = kExitOk;
    auto text = textArgument(ctx, args, exit);
    if (!text) return exit;
    if (auto issues = system.validate(*text); !issues.empty()) {
      return ctx.fail(kExitBadInput, positioned(*text, issues.front()));
    }
    auto document = system.parse(*text);
    if (!document) return ctx.fail(kExitBadInput, document.error().message);
    if (args.flag("--json")) {
      ctx.out << document->dump(2) << '\n';
    } else {
      auto formatted = system.format(*document);
      ctx.out << system.info().name << ": valid\n" << (formatted ? *formatted : *text) << '\n';
    }
    return kExitOk;
  });
}

int runConvert(CommandContext& ctx) {
  return withSystem(ctx, {}, {"--to"}, [&](const Arguments& args, NotationSystem& system) -> int {
    int exit = kExitOk;
    auto text = textArgument(ctx, args, exit);
    if (!text) return exit;
    const auto to = args.option("--to");
    if (!to)
      return ctx.fail(
          kExitBadInput,
          "--to ENCODING is required (signwriting: fsw, swu; hamnosys: unicode, names, sigml, "
          "gestural-sigml)");
    if (auto issues = system.validate(*text); !issues.empty()) {
      return ctx.fail(kExitBadInput, positioned(*text, issues.front()));
    }
    auto document = system.parse(*text);
    if (!document) return ctx.fail(kExitBadInput, document.error().message);
    if (!document->contains("encoding")) {
      return ctx.fail(kExitBadInput,
                      system.info().name + " has one encoding only: nothing to convert");
    }
    const std::string from = document->value("encoding", std::string());
    (*document)["encoding"] = *to;
    auto converted = system.format(*document);
    if (!converted)
      return ctx.fail(kExitBadInput, "--to " + *to + ": " + converted.error().message);
    // Nothing is lost without a word: what the converted text no longer holds (a SiGML sign's
    // gloss and non-manual part have no place in plain HamNoSys) is named, found by reading the
    // converted text back.
    if (auto back = system.parse(*converted); back && back->contains("signs")) {
      const Json& before = (*document)["signs"];
      const Json& after = (*back)["signs"];
      std::string lost;
      for (std::size_t i = 0; i < before.size(); ++i) {
        for (auto it = before[i].begin(); it != before[i].end(); ++it) {
          const bool kept =
              i < after.size() && after[i].contains(it.key()) && after[i][it.key()] == it.value();
          if (!kept)
            lost += (lost.empty() ? "" : ", ") + ("signs[" + std::to_string(i) + "]." + it.key());
        }
      }
      if (!lost.empty()) {
        ctx.err << "signwright: " << ctx.name << ": --to " << *to
                << " cannot hold everything; left out: " << lost
                << (from.empty() ? "" : " (--to " + from + " keeps them)") << '\n';
      }
    }
    ctx.out << *converted;
    if (converted->empty() || converted->back() != '\n') ctx.out << '\n';
    return kExitOk;
  });
}

int runTranscribe(CommandContext& ctx) {
  return withSystem(
      ctx, {}, {},
      [&](const Arguments& args, NotationSystem& system) -> int {
        if (args.positionals().size() != 1) {
          return ctx.fail(
              kExitBadInput,
              "expected one FILE: a posture or sign document ('-' reads standard input)");
        }
        auto text = readInput(ctx, args.positionals()[0]);
        if (!text) return static_cast<int>(kExitFailed);
        JsonProblems notJson;
        const auto parsed = parseJsonDocument<Json>(*text, notJson);
        if (!parsed) return ctx.fail(kExitBadInput, args.positionals()[0] + ": " + notJson.text());
        const Json& document = *parsed;
        const std::string format =
            document.is_object() ? document.value("format", std::string()) : std::string();
        Result<std::string> notation = Error{""};
        if (format.rfind("signwright.posture/", 0) == 0) {
          auto posture = postureFromJson(document);
          if (!posture)
            return ctx.fail(kExitBadInput, args.positionals()[0] + ": " + posture.error().message);
          notation = system.transcribe(*posture);
        } else if (format.rfind(plugin::kSignFormatPrefix, 0) == 0) {
          notation = system.transcribe(document);
        } else {
          return ctx.fail(
              kExitBadInput,
              args.positionals()[0] +
                  ": expected a posture (signwright.posture/1) or a sign (signwright.sign/1)");
        }
        if (!notation) return ctx.fail(kExitFailed, notation.error().message);
        ctx.out << *notation << '\n';
        return kExitOk;
      },
      LexiconUse::HandShapesAndNames);
}

int runSeed(CommandContext& ctx) {
  return withSystem(
      ctx, {}, {"--gloss", "--language"},
      [&](const Arguments& args, NotationSystem& system) -> int {
        int exit = kExitOk;
        auto text = textArgument(ctx, args, exit);
        if (!text) return exit;
        if (auto issues = system.validate(*text); !issues.empty()) {
          return ctx.fail(kExitBadInput, positioned(*text, issues.front()));
        }
        // A SiGML document of several signs seeds each, named by its gloss (SiGML's gloss names a
        // single sign too): one text per sign, written by the plugin in the document's encoding.
        std::vector<std::pair<std::string, std::string>> texts;  // gloss, text
        auto document = system.parse(*text);
        const std::string encoding = document ? document->value("encoding", std::string()) : "";
        const bool signs = (encoding == "sigml" || encoding == "gestural-sigml") &&
                           document->contains("signs") && !(*document)["signs"].empty();
        if (signs && (*document)["signs"].size() == 1) {
          texts.emplace_back((*document)["signs"][0].value("gloss", std::string()), *text);
        } else if (signs) {
          for (const Json& one : (*document)["signs"]) {
            Json single = *document;
            single["signs"] = Json::array({one});
            auto formatted = system.format(single);
            if (!formatted) return ctx.fail(kExitFailed, formatted.error().message);
            texts.emplace_back(one.value("gloss", std::string()), *formatted);
          }
        } else {
          texts.emplace_back(std::string(), *text);
        }
        Json seeded = Json::array();
        for (const auto& [gloss, one] : texts) {
          auto sign = system.seed(one);
          if (!sign) {
            return ctx.fail(kExitFailed, (texts.size() > 1 ? "sign '" + gloss + "': " : "") +
                                             sign.error().message);
          }
          if (auto given = args.option("--gloss")) {
            (*sign)["gloss"] = *given;
          } else if (!gloss.empty()) {
            (*sign)["gloss"] = gloss;
          }
          if (auto language = args.option("--language")) (*sign)["language"] = *language;
          seeded.push_back(std::move(*sign));
        }
        ctx.out << (seeded.size() == 1 ? seeded[0] : seeded).dump(2) << '\n';
        return kExitOk;
      },
      LexiconUse::HandShapesAndNames);
}

int runSymbols(CommandContext& ctx) {
  return withSystem(ctx, {"--json"}, {"--group"},
                    [&](const Arguments& args, NotationSystem& system) -> int {
                      const auto group = args.option("--group");
                      Json list = Json::array();
                      for (const auto& symbol : system.symbols()) {
                        if (group && symbol.group != *group) continue;
                        if (args.flag("--json")) {
                          list.push_back({{"id", symbol.id},
                                          {"text", symbol.text},
                                          {"name", symbol.name},
                                          {"group", symbol.group},
                                          {"description", symbol.description}});
                        } else {
                          ctx.out << symbol.id << '\t' << symbol.group << '\t' << symbol.name
                                  << '\t' << symbol.description << '\n';
                        }
                      }
                      if (args.flag("--json")) ctx.out << list.dump(2) << '\n';
                      return kExitOk;
                    });
}

#ifdef SIGNWRIGHT_NOTATION_SEARCH
// SignPuddle-like symbol queries over the lexicon's SignWriting: every term must be in the sign.
// A term is a key ("S14c20"), a base with a fill ("S14c2") or a base ("S14c"), with "u" for any
// fill or rotation ("S14cu0").
bool termMatches(std::string_view term, std::string_view key) {
  if (key.size() != 6 || term.size() < 4 || term.size() > 6) return false;
  for (std::size_t i = 0; i < term.size(); ++i) {
    if (i >= 4 && term[i] == 'u') continue;
    if (term[i] != key[i]) return false;
  }
  return true;
}

int runSearch(CommandContext& ctx) {
  return withSystem(
      ctx, {"--json"}, {"--limit"}, [&](const Arguments& args, NotationSystem& system) -> int {
        if (system.info().id != "signwriting")
          return ctx.fail(kExitBadInput, "search works with --system signwriting");
        if (args.positionals().empty())
          return ctx.fail(kExitBadInput,
                          "expected one or more symbol terms (S14c20, S14c2, S14c, S14cu0)");
        for (const std::string& term : args.positionals()) {
          bool shaped = term.size() >= 4 && term.size() <= 6 && term[0] == 'S';
          for (std::size_t i = 1; shaped && i < term.size(); ++i) {
            shaped =
                std::isxdigit(static_cast<unsigned char>(term[i])) || (i >= 4 && term[i] == 'u');
          }
          if (!shaped)
            return ctx.fail(kExitBadInput,
                            "'" + term + "' is not a symbol term (S14c20, S14c2, S14c, S14cu0)");
        }
        int exit = kExitOk;
        auto opened = openCommandLexicon(ctx, true, exit);
        if (!opened) return exit;
        auto content = opened->exportContent();
        if (!content) return ctx.fail(kExitFailed, content.error().message);
        std::size_t limit = 50;
        if (auto text = args.option("--limit"))
          limit = static_cast<std::size_t>(std::max(0, std::atoi(text->c_str())));
        Json hits = Json::array();
        for (const auto& sign : content->signs) {
          for (const auto& notation : sign.notations) {
            if (notation.system != "signwriting") continue;
            auto document = system.parse(notation.code);
            if (!document) continue;
            std::set<std::string> keys;
            for (const auto& item : (*document)["items"]) {
              for (const auto& symbol : item.value("symbols", Json::array()))
                keys.insert(symbol["key"].get<std::string>());
              if (item.contains("key")) keys.insert(item["key"].get<std::string>());
            }
            const bool all = std::all_of(
                args.positionals().begin(), args.positionals().end(), [&](const std::string& term) {
                  return std::any_of(keys.begin(), keys.end(), [&](const std::string& key) {
                    return termMatches(term, key);
                  });
                });
            if (all && hits.size() < limit) {
              hits.push_back({{"gloss", sign.gloss},
                              {"language", sign.language},
                              {"signwriting", notation.code}});
            }
          }
        }
        if (args.flag("--json")) {
          ctx.out << hits.dump(2) << '\n';
        } else {
          for (const auto& hit : hits) {
            ctx.out << hit["gloss"].get<std::string>() << " (" << hit["language"].get<std::string>()
                    << ")\t" << hit["signwriting"].get<std::string>() << '\n';
          }
          if (hits.empty()) ctx.out << "no sign of the lexicon has these symbols\n";
        }
        return kExitOk;
      });
}

#endif  // SIGNWRIGHT_NOTATION_SEARCH

#ifdef SIGNWRIGHT_NOTATION_DRAW
namespace sw = signwright::signwriting;

// A number option within [low, high]; the error names the option.
std::optional<double> numberOption(CommandContext& ctx, const Arguments& args, const char* name,
                                   double low, double high, double fallback, int& exit) {
  const auto text = args.option(name);
  if (!text) return fallback;
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  if (text->empty() || end == nullptr || *end != '\0' || !(value >= low && value <= high)) {
    exit = ctx.fail(kExitBadInput, std::string(name) + " " + *text + ": expected a number in [" +
                                       std::to_string(static_cast<int>(low)) + ", " +
                                       std::to_string(static_cast<int>(high)) + "]");
    return std::nullopt;
  }
  return value;
}

std::optional<sw::Rgba> colourOption(CommandContext& ctx, const Arguments& args, const char* name,
                                     sw::Rgba fallback, int& exit) {
  const auto text = args.option(name);
  if (!text) return fallback;
  if (auto colour = sw::parseColour(*text)) return colour;
  exit = ctx.fail(kExitBadInput, std::string(name) + " " + *text +
                                     ": expected #rgb, #rrggbb or a basic CSS colour name");
  return std::nullopt;
}

int runDraw(CommandContext& ctx) {
  return withSystem(
      ctx, {"--row"},
      {"--out", "--scale", "--size", "--line", "--fill", "--background", "--padding", "--spacing",
       "--fonts"},
      [&](const Arguments& args, NotationSystem& system) -> int {
        if (system.info().id != "signwriting")
          return ctx.fail(kExitBadInput, "draw works with --system signwriting only");
        int exit = kExitOk;
        auto text = textArgument(ctx, args, exit);
        if (!text) return exit;
        const auto out = args.option("--out");
        if (!out) return ctx.fail(kExitBadInput, "--out FILE.svg|FILE.png is required");
        std::string extension = std::filesystem::path(*out).extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (extension != ".svg" && extension != ".png")
          return ctx.fail(kExitBadInput, "--out " + *out +
                                             ": unknown picture type (the name must end in .svg "
                                             "or .png)");
        if (args.option("--scale") && args.option("--size"))
          return ctx.fail(kExitBadInput, "--scale and --size exclude each other");
        sw::DrawOptions options;
        const auto scale = numberOption(ctx, args, "--scale", 0.05, 50, 1.0, exit);
        const auto size = numberOption(ctx, args, "--size", 1, 20000, 0, exit);
        const auto padding = numberOption(ctx, args, "--padding", 0, 500, 0, exit);
        const auto spacing = numberOption(ctx, args, "--spacing", 0, 500, options.spacing, exit);
        const auto line = colourOption(ctx, args, "--line", options.line, exit);
        const auto fill = colourOption(ctx, args, "--fill", options.fill, exit);
        const auto background = colourOption(ctx, args, "--background", sw::Rgba{0, 0, 0, 0}, exit);
        if (!scale || !size || !padding || !spacing || !line || !fill || !background) return exit;
        options.line = *line;
        options.fill = *fill;
        if (background->a != 0) options.background = *background;
        options.padding = static_cast<int>(*padding);
        options.spacing = *spacing;
        if (args.flag("--row")) options.direction = sw::TextDirection::Row;

        sw::SignText signText;
        if (auto error = sw::parseText(*text, signText)) {
          return ctx.fail(kExitBadInput,
                          positioned(*text, {error->offset, error->length, error->reason}));
        }
        if (signText.items.empty())
          return ctx.fail(kExitBadInput, "nothing to draw: the text is empty");
        std::vector<std::filesystem::path> pluginDirectories;
        for (const auto& directory : plugin::pluginSearchPath(
                 plugin::processSearchPathInputs(ctx.global.pluginDirectories)))
          pluginDirectories.push_back(directory.path);
        const auto given = args.option("--fonts");
        auto folder = sw::findSuttonFonts(
            given ? std::optional<std::filesystem::path>(*given) : std::nullopt, pluginDirectories);
        if (!folder) return ctx.fail(kExitFailed, folder.error().message);
        auto fonts = sw::SuttonFonts::open(*folder);
        if (!fonts) return ctx.fail(kExitFailed, fonts.error().message);
        auto drawing = sw::layoutText(signText, *fonts, options);
        if (!drawing) return ctx.fail(kExitBadInput, drawing.error().message);
        double pixelsPerUnit = *scale;
        if (*size > 0) pixelsPerUnit = *size / std::max(drawing->width, drawing->height);

        int width = 0, height = 0;
        if (extension == ".svg") {
          const std::string svg = sw::drawingSvg(*drawing, *fonts, pixelsPerUnit);
          std::ofstream file(*out, std::ios::binary | std::ios::trunc);
          if (file) file << svg;
          if (file) file.close();
          if (!file)
            return ctx.fail(kExitFailed, *out + ": cannot write (" + std::strerror(errno) + ")");
          width = static_cast<int>(std::ceil(drawing->width * pixelsPerUnit));
          height = static_cast<int>(std::ceil(drawing->height * pixelsPerUnit));
        } else {
          const sw::RgbaPicture picture = sw::rasterise(*drawing, *fonts, pixelsPerUnit);
          if (Status written = sw::writePngFile(*out, picture); !written)
            return ctx.fail(kExitFailed, written.error().message);
          width = picture.width;
          height = picture.height;
        }
        ctx.out << "wrote " << *out << " (" << width << " x " << height << ", " << drawing->items
                << (drawing->items == 1 ? " item, " : " items, ") << drawing->symbols.size()
                << " symbols)\n";
        return kExitOk;
      });
}
#endif  // SIGNWRIGHT_NOTATION_DRAW

// check-corpus: one notation per line of each file, or SiGML documents (.sigml) of several signs.
struct CorpusEntry {
  std::string text;
  std::string where;  // "FILE:LINE", or "FILE" with the sign's index for a SiGML document
};

// How often each message came, with the first place it came from, most frequent first.
class MessageCounts {
 public:
  void add(const std::string& reason, const std::string& where) {
    // Offsets inside messages ("the bracket opened at offset 12") differ from entry to entry.
    std::string key;
    for (std::size_t i = 0; i < reason.size(); ++i) {
      key += reason[i];
      if (reason.compare(i, 7, "offset ") == 0 && i + 7 < reason.size() &&
          std::isdigit(static_cast<unsigned char>(reason[i + 7]))) {
        key += "ffset N";
        i += 7;
        while (i + 1 < reason.size() && std::isdigit(static_cast<unsigned char>(reason[i + 1])))
          ++i;
      }
    }
    auto [it, inserted] = index_.try_emplace(key, counts_.size());
    if (inserted) counts_.push_back({key, 0, where});
    ++counts_[it->second].count;
  }
  struct Count {
    std::string reason;
    std::size_t count = 0;
    std::string example;
  };
  std::vector<Count> sorted() const {
    std::vector<Count> list = counts_;
    std::stable_sort(list.begin(), list.end(),
                     [](const Count& a, const Count& b) { return a.count > b.count; });
    return list;
  }

 private:
  std::map<std::string, std::size_t> index_;
  std::vector<Count> counts_;
};

struct CorpusCounts {
  std::size_t entries = 0, valid = 0, withWarnings = 0, invalid = 0, seeded = 0, seedFailed = 0;
  MessageCounts invalidMessages, seedMessages, warningMessages;
};

// The entries of FILE, or of every file of DIR (sorted by name); false with `why` when the path
// cannot be read.
bool readCorpus(const std::filesystem::path& path, bool sigmlDocuments,
                std::vector<std::pair<std::string, std::vector<CorpusEntry>>>& files,
                std::string& why) {
  std::error_code error;
  std::vector<std::filesystem::path> paths;
  if (std::filesystem::is_directory(path, error)) {
    for (const auto& item : std::filesystem::directory_iterator(path, error)) {
      if (item.is_regular_file()) paths.push_back(item.path());
    }
    if (error) {
      why = path.string() + ": cannot list the folder (" + error.message() + ")";
      return false;
    }
    std::sort(paths.begin(), paths.end());
    if (paths.empty()) {
      why = path.string() + ": the folder holds no files";
      return false;
    }
  } else if (std::filesystem::is_regular_file(path, error)) {
    paths.push_back(path);
  } else {
    why = path.string() + ": no such file or folder";
    return false;
  }
  for (const auto& file : paths) {
    std::ifstream stream(file, std::ios::binary);
    if (!stream) {
      why = file.string() + ": cannot read";
      return false;
    }
    const std::string name = file.filename().string();
    std::vector<CorpusEntry> entries;
    if (sigmlDocuments && file.extension() == ".sigml") {
      std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
      entries.push_back({std::move(text), name});
    } else {
      std::string line;
      std::size_t number = 0;
      while (std::getline(stream, line)) {
        ++number;
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (line.empty()) continue;
        entries.push_back({line, name + ":" + std::to_string(number)});
      }
    }
    files.emplace_back(name, std::move(entries));
  }
  return true;
}

// One text through validate, warnings and seed. A SiGML document of several signs is checked sign
// by sign (each written back as a document of its own).
void checkEntry(const NotationSystem& system, const CorpusEntry& entry, CorpusCounts& file,
                CorpusCounts& all) {
  auto each = [&](auto&& update) {
    update(file);
    update(all);
  };
  std::vector<CorpusEntry> parts{entry};
  if (entry.text.find('<') != std::string::npos) {
    if (auto document = system.parse(entry.text);
        document && document->contains("signs") && (*document)["signs"].size() > 1) {
      parts.clear();
      std::size_t index = 0;
      for (const auto& sign : (*document)["signs"]) {
        Json one = *document;
        one["signs"] = Json::array({sign});
        one.erase("warnings");
        auto text = system.format(one);
        ++index;
        parts.push_back(
            {text ? *text : std::string(), entry.where + " sign " + std::to_string(index)});
      }
    }
  }
  const bool seeds = system.info().seeds;
  for (const CorpusEntry& part : parts) {
    const auto issues = system.validate(part.text);
    if (!issues.empty()) {
      each([&](CorpusCounts& c) {
        ++c.entries;
        ++c.invalid;
        c.invalidMessages.add(issues.front().reason, part.where);
      });
      continue;
    }
    const auto warnings = system.warnings(part.text);
    std::optional<Result<Json>> sign;
    if (seeds) sign.emplace(system.seed(part.text));
    each([&](CorpusCounts& c) {
      ++c.entries;
      ++c.valid;
      if (!warnings.empty()) ++c.withWarnings;
      for (const auto& warning : warnings) c.warningMessages.add(warning.reason, part.where);
      if (!sign) return;
      if (*sign) {
        ++c.seeded;
      } else {
        ++c.seedFailed;
        c.seedMessages.add(sign->error().message, part.where);
      }
    });
  }
}

Json countsJson(const MessageCounts& messages) {
  Json list = Json::array();
  for (const auto& count : messages.sorted()) {
    list.push_back({{"reason", count.reason}, {"count", count.count}, {"example", count.example}});
  }
  return list;
}

std::string percent(std::size_t part, std::size_t whole) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f %%",
                whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0);
  return buffer;
}

void printCounts(std::ostream& out, const CorpusCounts& c, std::size_t top) {
  out << "  entries:        " << c.entries << '\n'
      << "  valid:          " << c.valid << " (" << percent(c.valid, c.entries) << ")\n"
      << "  with warnings:  " << c.withWarnings << '\n'
      << "  invalid:        " << c.invalid << " (" << percent(c.invalid, c.entries) << ")\n"
      << "  seeded:         " << c.seeded << " (" << percent(c.seeded, c.entries) << ")\n"
      << "  seed failures:  " << c.seedFailed << '\n';
  auto list = [&](const char* title, const MessageCounts& messages) {
    const auto sorted = messages.sorted();
    if (sorted.empty()) return;
    out << "  " << title << ":\n";
    for (std::size_t i = 0; i < sorted.size() && i < top; ++i) {
      out << "    " << sorted[i].count << "  " << sorted[i].reason << "  (" << sorted[i].example
          << ")\n";
    }
    if (sorted.size() > top) out << "    ... " << sorted.size() - top << " more messages\n";
  };
  list("invalid", c.invalidMessages);
  list("seed failures", c.seedMessages);
  list("warnings", c.warningMessages);
}

int runCheckCorpus(CommandContext& ctx) {
  return withSystem(
      ctx, {"--json"}, {"--top"},
      [&](const Arguments& args, NotationSystem& system) -> int {
        if (args.positionals().size() != 1)
          return ctx.fail(kExitBadInput, "expected one FILE or DIR of notations");
        std::size_t top = 10;
        if (auto text = args.option("--top")) {
          char* end = nullptr;
          const long value = std::strtol(text->c_str(), &end, 10);
          if (text->empty() || *end != '\0' || value < 1)
            return ctx.fail(kExitBadInput, "--top " + *text + ": expected a number of 1 or more");
          top = static_cast<std::size_t>(value);
        }
        std::vector<std::pair<std::string, std::vector<CorpusEntry>>> files;
        std::string why;
        if (!readCorpus(args.positionals()[0], system.info().id == "hamnosys", files, why))
          return ctx.fail(kExitBadInput, why);
        std::size_t total = 0;
        for (const auto& file : files) total += file.second.size();
        CorpusCounts all;
        std::vector<std::pair<std::string, CorpusCounts>> perFile;
        std::size_t done = 0;
        for (const auto& [name, entries] : files) {
          CorpusCounts counts;
          for (const CorpusEntry& entry : entries) {
            checkEntry(system, entry, counts, all);
            if (++done % 1000 == 0 && total >= 2000) {
              ctx.err << "signwright: " << ctx.name << ": " << done << " of " << total
                      << " entries\n";
            }
          }
          perFile.emplace_back(name, std::move(counts));
        }
        if (args.flag("--json")) {
          auto toJson = [&](const CorpusCounts& c) {
            return Json{{"entries", c.entries},
                        {"valid", c.valid},
                        {"validWithWarnings", c.withWarnings},
                        {"invalid", c.invalid},
                        {"seeded", c.seeded},
                        {"seedFailed", c.seedFailed},
                        {"invalidMessages", countsJson(c.invalidMessages)},
                        {"seedMessages", countsJson(c.seedMessages)},
                        {"warningMessages", countsJson(c.warningMessages)}};
          };
          Json document = toJson(all);
          document["system"] = system.info().id;
          Json list = Json::array();
          for (const auto& [name, counts] : perFile) {
            Json item = toJson(counts);
            item["file"] = name;
            list.push_back(std::move(item));
          }
          document["files"] = std::move(list);
          ctx.out << document.dump(2) << '\n';
          return kExitOk;
        }
        ctx.out << system.info().name << " corpus " << args.positionals()[0] << '\n';
        printCounts(ctx.out, all, top);
        if (perFile.size() > 1) {
          for (const auto& [name, counts] : perFile) {
            ctx.out << name << '\n';
            printCounts(ctx.out, counts, top);
          }
        }
        return kExitOk;
      },
      LexiconUse::HandShapesAndNames);
}

const char* const kSystems =
    "--system is the notation system plugin's id: stokoe, hamnosys or signwriting. Plugins are\n"
    "found on the plugin search path (signwright plugins lists them); --db PATH chooses the\n"
    "lexicon whose hand configurations give hand shapes for transcribe and seed.\n";

const CommandRegistration notation{
    {"notation",
     "read, check, convert and write sign language notation (Stokoe, HamNoSys, SignWriting)",
     std::string("usage: signwright notation SUBCOMMAND --system SYSTEM ...\n\n") + kSystems +
         "See docs/notation.md.\n",
     nullptr}};

const CommandRegistration validate{
    {"notation validate", "check a notation text: exit 0 when valid, 2 with the position when not",
     std::string("usage: signwright notation validate --system SYSTEM [--json] TEXT|-\n\n") +
         "Prints 'valid' (exit 0) or the first problem with its byte offset (exit 2). What is\n"
         "unusual but readable is a warning: on stderr, and under \"warnings\" with --json\n"
         "(beside \"issues\", the errors); warnings leave the text valid. HamNoSys reads\n"
         "Unicode, symbol names, H-SiGML and gestural SiGML.\n" +
         kSystems,
     runValidate}};

const CommandRegistration parse{
    {"notation parse", "print the structure of a notation text",
     std::string("usage: signwright notation parse --system SYSTEM [--json] TEXT|-\n\n") +
         "--json prints the plugin's document (signwright.notation.<system>/1): symbols, hand\n"
         "shape, orientation, location and movements as the notation writes them.\n" +
         kSystems,
     runParse}};

const CommandRegistration convert{
    {"notation convert", "write a notation text in another encoding (FSW/SWU, HamNoSys/SiGML)",
     std::string("usage: signwright notation convert --system SYSTEM --to ENCODING TEXT|-\n\n") +
         "signwriting: --to fsw | swu. hamnosys: --to unicode | names | sigml (H-SiGML) |\n"
         "gestural-sigml (gestural SiGML, as JASigning animates it); either SiGML form reads.\n" +
         kSystems,
     runConvert}};

const CommandRegistration transcribe{
    {"notation transcribe", "write a posture or a sign in a notation",
     std::string("usage: signwright notation transcribe --system SYSTEM FILE|-\n\n") +
         "FILE is a posture (signwright.posture/1) or a sign with inline postures "
         "(signwright.sign/1).\n"
         "The nearest hand configuration of the lexicon gives the hand shape; location class,\n"
         "orientation and movement come from forward kinematics.\n" +
         kSystems,
     runTranscribe}};

const CommandRegistration seed{
    {"notation seed", "make a sign (signwright.sign/1) from a notation text, to refine",
     std::string(
         "usage: signwright notation seed --system SYSTEM [--gloss G] [--language L] TEXT|-\n\n") +
         "Hand shapes come from the lexicon's notation codes, orientation through the forearm and\n"
         "wrist, location through arm inverse kinematics, movements as paths. A SiGML text\n"
         "(H-SiGML or gestural) of several signs seeds each: a JSON array of sign documents.\n"
         "A SiGML sign is named by its gloss unless --gloss is given.\n" +
         kSystems,
     runSeed}};

const CommandRegistration checkCorpus{
    {"notation check-corpus",
     "check a corpus of notations (one per line, or SiGML files): valid, warnings, seeded",
     std::string("usage: signwright notation check-corpus --system SYSTEM [--json] [--top N] "
                 "FILE|DIR\n\n") +
         "Reads one notation per line of FILE, or of every file of DIR (by name; empty lines are\n"
         "skipped). With --system hamnosys, a .sigml file in DIR is a SiGML document of one or\n"
         "more signs, each checked. Each entry is validated, its warnings are collected and, when\n"
         "valid, it is seeded. Prints the counts (entries, valid, with warnings, invalid, seeded,\n"
         "seed failures), the --top N (default 10) most frequent messages of each kind with their\n"
         "count and the first FILE:LINE that gave them, and the same for each file of DIR.\n"
         "--json prints them as a document. Progress goes to stderr every 1000 entries.\n"
         "Exit 0 when the corpus could be read (whatever its entries say), 2 for a missing file\n"
         "or folder or a bad option.\n" +
         kSystems,
     runCheckCorpus}};

const CommandRegistration symbols{
    {"notation symbols", "list a notation system's symbols (a palette)",
     std::string("usage: signwright notation symbols --system SYSTEM [--group G] [--json]\n\n") +
         kSystems,
     runSymbols}};

#ifdef SIGNWRIGHT_NOTATION_SEARCH
const CommandRegistration search{
    {"notation search", "find the lexicon's signs by SignWriting symbols",
     "usage: signwright notation search --system signwriting [--json] [--limit N] TERM...\n\n"
     "Every TERM must appear in the sign: S14c20 (a key), S14c2 (a base and fill), S14c (a base),\n"
     "with u for any fill or rotation (S14cu0). --db PATH chooses the lexicon.\n",
     runSearch}};
#endif

#ifdef SIGNWRIGHT_NOTATION_DRAW
const CommandRegistration draw{
    {"notation draw", "draw SignWriting with the Sutton SignWriting fonts as SVG or PNG",
     "usage: signwright notation draw --system signwriting TEXT|- --out FILE.svg|FILE.png\n"
     "         [--scale S | --size PX] [--line C] [--fill C] [--background C]\n"
     "         [--padding N] [--spacing N] [--row] [--fonts DIR]\n\n"
     "Draws a sign or a sign text (signs and punctuation, FSW or SWU) with the Sutton SignWriting\n"
     "fonts: each symbol's fill glyph under its line glyph, at its coordinate. One sign keeps its\n"
     "box (the SVG's viewBox is the sign's minimum and size); several are drawn in a column\n"
     "centred on x = 500 (--row: a row on y = 500), --spacing N units apart (default 20).\n"
     "The type follows the name: .svg (outlines as paths, no font needed) or .png (RGBA).\n"
     "  --scale S       pixels per FSW unit (default 1; 0.05..50)\n"
     "  --size PX       scale so that the longer side is PX pixels\n"
     "  --line C        line colour (default black); --fill C fill colour (default white)\n"
     "  --background C  background (default transparent)\n"
     "  --padding N     FSW units around the picture (default 0)\n"
     "  --fonts DIR     the folder of SuttonSignWritingLine.ttf and SuttonSignWritingFill.ttf\n"
     "                  (default: sw_notation_signwriting/fonts on the plugin search path)\n"
     "Colours are #rgb, #rrggbb or basic CSS names. A style string in the text wins over the\n"
     "options: colorize -C, padding P, background G, line and fill D, zoom Z (not Zx), and the\n"
     "symbols' colours D01_c_; the symbols' zooms are not drawn.\n"
     "Exit 2 for invalid text (with its offset), an unknown type or a bad option; 1 when the\n"
     "fonts are missing or the file cannot be written.\n",
     runDraw}};
#endif

}  // namespace
}  // namespace signwright::cli
