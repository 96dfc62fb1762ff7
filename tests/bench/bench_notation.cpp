// Notation parsing throughput. The figure of issue 10 is BM_ParseFswSign's signs_per_second
// (budget: >= 1 M FSW signs/s; @sutton-signwriting/core's regular expressions do about 450 k/s
// on this machine). BM_DrawSignPng and BM_DrawSignSvg draw a typical sign (a sort prefix, head,
// hand, movement and contact, LEARN of the default lexicon's kind) with the Sutton fonts, from
// the FSW text to the encoded PNG or the SVG text. BM_SeedSignWritingSign seeds each sign of the
// default lexicon from its SignWriting as `signwright notation seed` does (the reader, then the
// bridge's seeder with the lexicon's hand configurations: inverse kinematics for every key);
// BM_SeedSignWritingHandFromTable a hand symbol that no hand configuration has, whose shape comes
// from the ISWA 2010 table (budget: seeding a sign <= 1 ms).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "signwright/notation/signwriting/formal_signwriting.hpp"
#include "signwright/notation/signwriting/iswa2010.hpp"
#ifdef SIGNWRIGHT_SUTTON_FONTS_DIR
#include "signwright/notation/signwriting/drawing.hpp"
#endif
#ifdef SIGNWRIGHT_DEFAULT_LEXICON_FILE
#include "signwright/lexicon/lexicon.hpp"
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

#ifdef SIGNWRIGHT_DEFAULT_LEXICON_FILE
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
#ifdef SIGNWRIGHT_SUTTON_FONTS_DIR
BENCHMARK(BM_DrawSignPng)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DrawSignSvg)->Unit(benchmark::kMicrosecond);
#endif
#ifdef SIGNWRIGHT_DEFAULT_LEXICON_FILE
BENCHMARK(BM_SeedSignWritingSign)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SeedSignWritingHandFromTable)->Unit(benchmark::kMicrosecond);
#endif
BENCHMARK_MAIN();
