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

class StokoeNotation final : public signwright::notation::MotionNotationSystem {
 public:
  static constexpr signwright::notation::MotionNotation kNotation{
      "stokoe",
      "Stokoe",
      "ASCII-Stokoe notation: tab (location), dez (hand shape) and sig (movement)",
      "signwright.notation.stokoe/1",
      st::describe,
      st::write};
  using MotionNotationSystem::MotionNotationSystem;

 private:
  std::vector<signwright::plugin::NotationIssue> doValidate(
      std::string_view text) const noexcept override {
    return signwright::notation::validateFirstError([&] {
      st::Text parsed;
      return st::parse(text, parsed);
    });
  }

  Result<ordered_json> doParse(std::string_view text) const noexcept override {
    return signwright::plugin::guarded("parse", [&]() -> Result<ordered_json> {
      st::Text parsed;
      if (auto error = st::parse(text, parsed)) {
        return Error{"offset " + std::to_string(error->offset) + ": " + error->reason};
      }
      ordered_json document = st::toJson(parsed);
      return ordered_json{{"format", std::string(kNotation.documentFormat)},
                          {"signs", document["signs"]}};
    });
  }

  Result<std::string> doFormat(const ordered_json& document) const noexcept override {
    return signwright::plugin::guarded("format", [&]() -> Result<std::string> {
      auto text = st::fromJson(document);
      if (!text) return text.error();
      std::string out = st::format(*text);
      st::Text check;
      if (auto error = st::parse(out, check))
        return Error{"the document does not make a sign: " + error->reason};
      return out;
    });
  }

  std::vector<signwright::plugin::NotationSymbol> doSymbols() const noexcept override {
    std::vector<signwright::plugin::NotationSymbol> symbols;
    for (const st::SymbolInfo& info : st::allSymbols()) {
      symbols.push_back(
          {info.category + ":" + info.text, info.text, info.name, info.category, info.meaning});
    }
    return symbols;
  }
};

}  // namespace

SIGNWRIGHT_PLUGIN_NOTATION_SYSTEM(signwright::notation::createMotionNotation<StokoeNotation>)
