// Notation parsing throughput. The figure of issue 10 is BM_ParseFswSign's signs_per_second
// (budget: >= 1 M FSW signs/s; @sutton-signwriting/core's regular expressions do about 450 k/s
// on this machine). Issue 23's are BM_ParseHamNoSysSign's signs_per_second over dictionary-like
// entries (budget: >= 1 M signs/s) and BM_SeedHamNoSysSign's time for one sign (budget: 1 ms).
// BM_DrawSignPng and BM_DrawSignSvg draw a typical sign (a sort prefix, head, hand, movement and
// contact, LEARN of the default lexicon's kind) with the Sutton fonts, from the FSW text to the
// encoded PNG or the SVG text. BM_SeedSignWritingSign seeds each sign of the default lexicon from
// its SignWriting as `signwright notation seed` does (the reader, then the bridge's seeder with the
// lexicon's hand configurations: inverse kinematics for every key); BM_SeedSignWritingHandFromTable
// a hand symbol that no hand configuration has, whose shape comes from the ISWA 2010 table (budget:
// seeding a sign <= 1 ms).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "signwright/notation/signwriting/formal_signwriting.hpp"
#include "signwright/notation/signwriting/iswa2010.hpp"
#ifdef SIGNWRIGHT_SUTTON_FONTS_DIR
#include "signwright/notation/signwriting/drawing.hpp"
#endif
#include "signwright/notation/hamnosys/hamnosys.hpp"
#ifdef SIGNWRIGHT_DEFAULT_LEXICON_FILE
#include "signwright/lexicon/lexicon.hpp"
#include "signwright/notation/hamnosys/motion.hpp"
#include "signwright/notation/signwriting/motion.hpp"
#endif

namespace sw = signwright::signwriting;

namespace {

// Signs as they appear in SignPuddle dictionaries: a sort prefix of 2 to 6 symbols and the same
// symbols in the sign box (the spec's examples have 2 to 5). Fixed seed: every run parses the
// same text.
std::vector<std::string> corpus(sw::Encoding encoding) {
  const auto keys = sw::iswa2010Keys();
  std::vector<std::string> signs;
  std::uint32_t state = 12345;
  auto next = [&state]() {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (int i = 0; i < 1024; ++i) {
    sw::Sign sign;
    sign.hasPrefix = true;
    const int count = 2 + static_cast<int>(next() % 5);
    for (int s = 0; s < count; ++s) {
      const sw::SymbolKey key = keys[next() % keys.size()];
      sign.sequence.push_back(key);
      sign.symbols.push_back({key,
                              {static_cast<std::int16_t>(460 + next() % 60),
                               static_cast<std::int16_t>(460 + next() % 60)}});
    }
    sign.max = {540, 540};
    signs.push_back(sw::formatSign(sign, encoding));
  }
  return signs;
}

void parseSigns(benchmark::State& state, sw::Encoding encoding) {
  const auto signs = corpus(encoding);
  std::size_t bytes = 0;
  for (const auto& s : signs) bytes += s.size();
  sw::Sign sign;
  std::size_t parsed = 0;
  for (auto _ : state) {
    for (const std::string& text : signs) {
      const auto error = sw::parseSign(text, sign);
      benchmark::DoNotOptimize(error);
      benchmark::DoNotOptimize(sign.symbols.data());
    }
    parsed += signs.size();
  }
  state.counters["signs_per_second"] =
      benchmark::Counter(static_cast<double>(parsed), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes * (parsed / signs.size())));
}

void BM_ParseFswSign(benchmark::State& state) {
  parseSigns(state, sw::Encoding::Fsw);
}
void BM_ParseSwuSign(benchmark::State& state) {
  parseSigns(state, sw::Encoding::Swu);
}

void BM_ConvertFswToSwu(benchmark::State& state) {
  const auto signs = corpus(sw::Encoding::Fsw);
  std::size_t converted = 0;
  for (auto _ : state) {
    for (const std::string& text : signs) {
      auto result = sw::convertText(text, sw::Encoding::Swu);
      benchmark::DoNotOptimize(result.text.data());
    }
    converted += signs.size();
  }
  state.counters["signs_per_second"] =
      benchmark::Counter(static_cast<double>(converted), benchmark::Counter::kIsRate);
}

#ifdef SIGNWRIGHT_SUTTON_FONTS_DIR
constexpr const char* kTypicalSign =
    "AS15a20S20500S22a06M552x519S2ff00482x483S15a20502x475S20500494x475S22a06528x479";

// Parse, lay out and write: what `signwright notation draw` does per sign after start-up.
template <typename Write>
void drawSign(benchmark::State& state, Write write) {
  auto fonts = sw::SuttonFonts::open(SIGNWRIGHT_SUTTON_FONTS_DIR);
  if (!fonts) {
    state.SkipWithError(fonts.error().message.c_str());
    return;
  }
  std::size_t bytes = 0;
  for (auto _ : state) {
    sw::SignText text;
    if (sw::parseText(kTypicalSign, text)) {
      state.SkipWithError("the sign does not parse");
      return;
    }
    auto drawing = sw::layoutText(text, *fonts);
    if (!drawing) {
      state.SkipWithError(drawing.error().message.c_str());
      return;
    }
    bytes = write(*drawing, *fonts);
  }
  state.counters["signs_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["output_bytes"] = static_cast<double>(bytes);
}

void BM_DrawSignPng(benchmark::State& state) {
  // 2 pixels per FSW unit: 140 x 72 pixels for this sign.
  drawSign(state, [](const sw::Drawing& drawing, const sw::SuttonFonts& fonts) {
    auto png = sw::encodePng(sw::rasterise(drawing, fonts, 2.0));
    benchmark::DoNotOptimize(png);
    return png ? png->size() : 0;
  });
}

void BM_DrawSignSvg(benchmark::State& state) {
  drawSign(state, [](const sw::Drawing& drawing, const sw::SuttonFonts& fonts) {
    const std::string svg = sw::drawingSvg(drawing, fonts, 2.0);
    benchmark::DoNotOptimize(svg.data());
    return svg.size();
  });
}
#endif

// HamNoSys entries shaped like those of the DGS, PJM, GSL and LSF dictionaries (one- and
// two-handed, symmetry operators, hand constellations, replacements, repetitions; 13 symbols on
// average, as theirs), made up from these templates with a fixed seed. {H}: a hand shape with a
// modifier, {E}: an extended finger direction, {P}: a palm orientation, {L}: a location, {M}: a
// straight movement.
std::vector<std::string> hamnosysCorpus() {
  const std::vector<std::string> templates{
      "{H} {E} {P} {L} {M}",
      "hamsymmlr {H} {E} {P} {L} hamlrat hamclose hamparbegin {M} hamsmallmod hamreplace {E} "
      "hamparend hamrepeatfromstart",
      "hamparbegin {H} {E} {P} hamplus {H} {E} {P} hamparend hamtouch {M} hamarcu",
      "{H} {E} {P} {L} hamseqbegin hamtouch hamthumb hamfingerpad hamseqend hamreplace {E} {P}",
      "hamsymmlr hamalternatingmotion {H} {E} {P} hamparbegin hamshoulders hamlrat hamclose "
      "hamplus hamchest hamparend hamcircleo hamrepeatfromstart",
      "{H} hambetween {H} {E} hamextfingerol {P} hamchest hamclose hamparbegin {M} hamreplace {H} "
      "hamparend",
      "hamsymmpar {H} hamparbegin {E} {P} hamplus {E} {P} hamparend hamparbegin hampalm hamplus "
      "hamhandback hamparend hamtouch {M} hamsmallmod hamrepeatfromstartseveral",
      "{H} {E} {P} {L} hamtouch {M} hamplus {H} {E} {P} {L} {M}",
  };
  const std::vector<std::string> shapes{"hamflathand",
                                        "hamfist hamthumboutmod",
                                        "hamfinger2 hamthumbacrossmod",
                                        "hamfinger2345",
                                        "hamfinger23spread hamfingerbendmod",
                                        "hampinchall",
                                        "hamceeall hamthumbopenmod",
                                        "hampinch12open"};
  const std::vector<std::string> fingers{"hamextfingeru",  "hamextfingerol", "hamextfingero",
                                         "hamextfingeruo", "hamextfingerl",  "hamextfingerdl"};
  const std::vector<std::string> palms{"hampalml",  "hampalmd", "hampalmdl",
                                       "hampalmul", "hampalmu", "hampalmr"};
  const std::vector<std::string> places{"hamchest",        "hamforehead", "hamchin", "hamshoulders",
                                        "hamneutralspace", "hamlips",     "hamcheek"};
  const std::vector<std::string> moves{"hammoveo", "hammoved", "hammovei", "hammoveu", "hammovel"};
  std::uint32_t state = 2023;
  auto pick = [&state](const std::vector<std::string>& from) -> const std::string& {
    state = state * 1664525u + 1013904223u;
    return from[(state >> 8) % from.size()];
  };
  std::vector<std::string> signs;
  for (int i = 0; i < 1024; ++i) {
    std::string names;
    for (const char* c = pick(templates).c_str(); *c; ++c) {
      if (*c != '{') {
        names += *c;
        continue;
      }
      const char slot = c[1];
      c += 2;
      names += pick(slot == 'H'   ? shapes
                    : slot == 'E' ? fingers
                    : slot == 'P' ? palms
                    : slot == 'L' ? places
                                  : moves);
    }
    std::vector<signwright::hamnosys::Token> tokens;
    if (signwright::hamnosys::tokenize(names, tokens)) std::abort();
    signs.push_back(
        signwright::hamnosys::formatTokens(tokens, signwright::hamnosys::Encoding::Unicode));
  }
  return signs;
}

void BM_ParseHamNoSysSign(benchmark::State& state) {
  const auto signs = hamnosysCorpus();
  signwright::hamnosys::ManualSign sign;
  std::size_t parsed = 0, symbols = 0;
  for (const std::string& text : signs) symbols += text.size() / 3;
  for (auto _ : state) {
    for (const std::string& text : signs) {
      const auto error = signwright::hamnosys::parseManual(text, sign);
      if (error) state.SkipWithError(error->reason.c_str());
      benchmark::DoNotOptimize(sign.tokens.data());
    }
    parsed += signs.size();
  }
  state.counters["signs_per_second"] =
      benchmark::Counter(static_cast<double>(parsed), benchmark::Counter::kIsRate);
  state.counters["symbols_per_sign"] =
      static_cast<double>(symbols) / static_cast<double>(signs.size());
}

#ifdef SIGNWRIGHT_DEFAULT_LEXICON_FILE
// One dictionary sign seeded with the default lexicon's hand configurations: read into the
// description, then arm inverse kinematics for the start and each movement's key.
void BM_SeedHamNoSysSign(benchmark::State& state) {
  signwright::lexicon::OpenOptions options;
  options.readOnly = true;
  auto opened = signwright::lexicon::Lexicon::open(SIGNWRIGHT_DEFAULT_LEXICON_FILE, options);
  if (!opened) {
    state.SkipWithError(opened.error().message.c_str());
    return;
  }
  auto content = opened->exportContent();
  if (!content) {
    state.SkipWithError(content.error().message.c_str());
    return;
  }
  const signwright::notation::HandShapeCatalog catalog(content->handConfigurations);
  std::vector<signwright::hamnosys::Token> tokens;
  signwright::hamnosys::tokenize(
      "hamflathand hamthumboutmod hamextfingerul hampalml hamchin hamtouch hamparbegin hammoveo "
      "hamarcd hamreplace hamextfingeruo hampalmul hamparend",
      tokens);
  const std::string text =
      signwright::hamnosys::formatTokens(tokens, signwright::hamnosys::Encoding::Unicode);
  for (auto _ : state) {
    auto description = signwright::hamnosys::describe(text, catalog);
    if (!description) {
      state.SkipWithError(description.error().message.c_str());
      break;
    }
    auto sign = signwright::notation::seedSign(*description, catalog);
    if (!sign) {
      state.SkipWithError(sign.error().message.c_str());
      break;
    }
    benchmark::DoNotOptimize(sign->size());
  }
}

// The default lexicon's hand configurations and the SignWriting of its signs.
struct SeedingLexicon {
  signwright::notation::HandShapeCatalog catalog;
  std::vector<std::string> signs;
};
const SeedingLexicon& seedingLexicon() {
  static const SeedingLexicon loaded = [] {
    SeedingLexicon result;
    signwright::lexicon::OpenOptions options;
    options.readOnly = true;
    auto opened = signwright::lexicon::Lexicon::open(SIGNWRIGHT_DEFAULT_LEXICON_FILE, options);
    if (!opened) return result;
    auto content = opened->exportContent();
    if (!content) return result;
    result.catalog = signwright::notation::HandShapeCatalog(content->handConfigurations);
    for (const auto& sign : content->signs) {
      for (const auto& notation : sign.notations) {
        if (notation.system == "signwriting") result.signs.push_back(notation.code);
      }
    }
    return result;
  }();
  return loaded;
}

void seedSigns(benchmark::State& state, const std::vector<std::string>& signs) {
  const SeedingLexicon& lexicon = seedingLexicon();
  if (lexicon.signs.empty()) {
    state.SkipWithError("the default lexicon could not be read: " SIGNWRIGHT_DEFAULT_LEXICON_FILE);
    return;
  }
  std::size_t i = 0, seeded = 0;
  for (auto _ : state) {
    const std::string& text = signs[i++ % signs.size()];
    auto description = sw::describe(text, lexicon.catalog);
    if (!description) continue;
    auto sign = signwright::notation::seedSign(*description, lexicon.catalog);
    if (sign) ++seeded;
    benchmark::DoNotOptimize(sign);
  }
  state.counters["seeded"] = static_cast<double>(seeded) / static_cast<double>(state.iterations());
}

void BM_SeedSignWritingSign(benchmark::State& state) {
  seedSigns(state, seedingLexicon().signs);
}
void BM_SeedSignWritingHandFromTable(benchmark::State& state) {
  // Hand-Fist Index Thumb Hook, palm away, at the chin with a touch and a straight arrow down.
  seedSigns(state, {"M518x560S2ff00482x483S1e620490x503S20500515x503S22a04495x530"});
}
#endif

}  // namespace

BENCHMARK(BM_ParseFswSign);
BENCHMARK(BM_ParseSwuSign);
BENCHMARK(BM_ConvertFswToSwu);
BENCHMARK(BM_ParseHamNoSysSign);
#ifdef SIGNWRIGHT_DEFAULT_LEXICON_FILE
BENCHMARK(BM_SeedHamNoSysSign)->Unit(benchmark::kMicrosecond);
#endif
#ifdef SIGNWRIGHT_SUTTON_FONTS_DIR
BENCHMARK(BM_DrawSignPng)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DrawSignSvg)->Unit(benchmark::kMicrosecond);
#endif
#ifdef SIGNWRIGHT_DEFAULT_LEXICON_FILE
BENCHMARK(BM_SeedSignWritingSign)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SeedSignWritingHandFromTable)->Unit(benchmark::kMicrosecond);
#endif
BENCHMARK_MAIN();
