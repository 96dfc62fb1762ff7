// The Stokoe notation system plugin: ASCII-Stokoe through the NotationSystem interface, with
// transcription and seeding through the phonological description.
#include <memory>
#include <string>

#include "signwright/kernel/plugin/export.hpp"
#include "signwright/notation/bridge/notation_plugin.hpp"
#include "signwright/notation/stokoe/motion.hpp"
#include "signwright/notation/stokoe/stokoe.hpp"

namespace {

namespace st = signwright::stokoe;
using nlohmann::ordered_json;
using signwright::Error;
using signwright::Result;
using signwright::plugin::NotationInfo;
using signwright::plugin::NotationIssue;
using signwright::plugin::NotationSymbol;
using signwright::plugin::PluginContext;

constexpr const char* kDocumentFormat = "signwright.notation.stokoe/1";

// The character of a symbol named `name` in `category`; the error names the path.
Result<char> symbolNamed(std::string_view category, const ordered_json& name,
                         const std::string& path) {
  if (!name.is_string()) return Error{path + ": expected a symbol name"};
  for (const st::SymbolInfo& info : st::allSymbols()) {
    if (info.category == category && info.name == name.get<std::string>()) return info.text[0];
  }
  return Error{path + ": \"" + name.get<std::string>() + "\" is not a " + std::string(category) +
               " of ASCII-Stokoe"};
}

Result<st::Dez> dezFrom(const ordered_json& json, const std::string& path) {
  st::Dez dez;
  const std::string shape = json.at("shape").get<std::string>();
  if (shape.size() != 1 || !st::findSymbol("dez", shape[0]))
    return Error{path + ".shape: not a hand shape"};
  dez.shape = shape[0];
  for (std::size_t i = 0; i < json.at("diacritics").size(); ++i) {
    auto c = symbolNamed("dezDiacritic", json["diacritics"][i],
                         path + ".diacritics[" + std::to_string(i) + "]");
    if (!c) return c.error();
    dez.diacritics += *c;
  }
  for (std::size_t i = 0; i < json.at("orientation").size(); ++i) {
    auto c = symbolNamed("orientation", json["orientation"][i],
                         path + ".orientation[" + std::to_string(i) + "]");
    if (!c) return c.error();
    dez.orientation += *c;
  }
  return dez;
}

class StokoeNotation final : public signwright::notation::MotionNotationSystem {
 public:
  using MotionNotationSystem::MotionNotationSystem;

 private:
  NotationInfo doInfo() const noexcept override {
    return {"stokoe",
            "Stokoe",
            "ASCII-Stokoe notation: tab (location), dez (hand shape) and sig (movement)",
            kDocumentFormat,
            true,
            true};
  }

  std::vector<NotationIssue> doValidate(std::string_view text) const noexcept override {
    return signwright::plugin::guarded(
               "validate",
               [&]() -> Result<std::vector<NotationIssue>> {
                 std::vector<NotationIssue> issues;
                 st::Text parsed;
                 if (auto error = st::parse(text, parsed))
                   issues.push_back({error->offset, error->length, error->reason});
                 return issues;
               })
        .value();
  }

  Result<ordered_json> doParse(std::string_view text) const noexcept override {
    return signwright::plugin::guarded("parse", [&]() -> Result<ordered_json> {
      st::Text parsed;
      if (auto error = st::parse(text, parsed)) {
        return Error{"offset " + std::to_string(error->offset) + ": " + error->reason};
      }
      ordered_json document = st::toJson(parsed);
      return ordered_json{{"format", kDocumentFormat}, {"signs", document["signs"]}};
    });
  }

  Result<std::string> doFormat(const ordered_json& document) const noexcept override {
    return signwright::plugin::guarded("format", [&]() -> Result<std::string> {
      st::Text text;
      const auto& signs = document.at("signs");
      if (!signs.is_array() || signs.empty()) return Error{"signs: expected a non-empty list"};
      for (std::size_t s = 0; s < signs.size(); ++s) {
        st::Sign sign;
        const auto& syllables = signs[s].at("syllables");
        for (std::size_t y = 0; y < syllables.size(); ++y) {
          const std::string path =
              "signs[" + std::to_string(s) + "].syllables[" + std::to_string(y) + "]";
          const auto& json = syllables[y];
          st::Syllable syllable;
          const auto& tab = json.at("tab");
          if (tab.at("kind") == "baseHand") {
            auto hand = dezFrom(tab.at("hand"), path + ".tab.hand");
            if (!hand) return hand.error();
            syllable.tab.hand = *hand;
            const std::string relation = tab.value("relation", std::string());
            if (!relation.empty()) {
              auto c = symbolNamed("relation", tab["relation"], path + ".tab.relation");
              if (!c) return c.error();
              syllable.tab.relation = *c;
            }
          } else {
            const std::string symbol = tab.value("symbol", std::string());
            if (!symbol.empty()) {
              if (symbol.size() != 1 || !st::findSymbol("tab", symbol[0]))
                return Error{path + ".tab.symbol: not a tab"};
              syllable.tab.symbol = symbol[0];
            }
          }
          for (std::size_t d = 0; d < json.at("dez").size(); ++d) {
            auto dez = dezFrom(json["dez"][d], path + ".dez[" + std::to_string(d) + "]");
            if (!dez) return dez.error();
            syllable.dez.push_back(*dez);
          }
          for (const auto& group : json.at("sig")) {
            std::vector<st::SigSymbol> together;
            for (const auto& symbol : group) {
              st::SigSymbol sig;
              const std::string c = symbol.at("symbol").get<std::string>();
              if (c.size() != 1 || !st::findSymbol("sig", c[0]))
                return Error{path + ".sig: \"" + c + "\" is not a sig"};
              sig.symbol = c[0];
              for (const auto& diacritic : symbol.value("diacritics", ordered_json::array())) {
                auto d = symbolNamed("sigDiacritic", diacritic, path + ".sig");
                if (!d) return d.error();
                sig.diacritics += *d;
              }
              together.push_back(sig);
            }
            syllable.sig.push_back(std::move(together));
          }
          sign.syllables.push_back(std::move(syllable));
        }
        text.signs.push_back(std::move(sign));
      }
      std::string out = st::format(text);
      st::Text check;
      if (auto error = st::parse(out, check))
        return Error{"the document does not make a sign: " + error->reason};
      return out;
    });
  }

  Result<signwright::notation::SignDescription> describeText(
      std::string_view text, const signwright::notation::HandShapeCatalog& catalog) const override {
    return st::describe(text, catalog);
  }
  Result<std::string> writeDescription(
      const signwright::notation::SignDescription& description) const override {
    return st::write(description);
  }
  std::string_view systemId() const override { return "stokoe"; }

  std::vector<NotationSymbol> doSymbols() const noexcept override {
    std::vector<NotationSymbol> symbols;
    for (const st::SymbolInfo& info : st::allSymbols()) {
      symbols.push_back(
          {info.category + ":" + info.text, info.text, info.name, info.category, info.meaning});
    }
    return symbols;
  }
};

Result<std::unique_ptr<StokoeNotation>> createNotation(const PluginContext& context) {
  const auto& lexicon = context.configuration.at("lexicon");
  if (!lexicon.is_string())
    return Error{"configuration.lexicon: expected a path (\"\" for the default)"};
  return std::make_unique<StokoeNotation>(lexicon.get<std::string>());
}

}  // namespace

SIGNWRIGHT_PLUGIN_NOTATION_SYSTEM(createNotation)
