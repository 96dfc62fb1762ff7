// The SignWriting notation system plugin: Formal SignWriting (FSW and SWU) through the
// NotationSystem interface, with transcription and seeding through the phonological description.
// A document's "encoding" ("fsw" or "swu") says what format() writes, so converting is
// parse, set "encoding", format.
#include <memory>
#include <string>

#include "signwright/kernel/plugin/export.hpp"
#include "signwright/notation/bridge/notation_plugin.hpp"
#include "signwright/notation/signwriting/formal_signwriting.hpp"
#include "signwright/notation/signwriting/iswa2010.hpp"
#include "signwright/notation/signwriting/json.hpp"
#include "signwright/notation/signwriting/motion.hpp"

namespace {

namespace sw = signwright::signwriting;
using nlohmann::ordered_json;
using signwright::Error;
using signwright::Result;

class SignWritingNotation final : public signwright::notation::MotionNotationSystem {
 public:
  static constexpr signwright::notation::MotionNotation kNotation{
      "signwriting",
      "SignWriting",
      "Sutton SignWriting as Formal SignWriting in ASCII (FSW) and SignWriting in Unicode (SWU), "
      "ISWA 2010 symbols",
      "signwright.notation.signwriting/1",
      sw::describe,
      [](const signwright::notation::SignDescription& description) {
        return sw::write(description, sw::Encoding::Fsw);
      }};
  using MotionNotationSystem::MotionNotationSystem;

 private:
  std::vector<signwright::plugin::NotationIssue> doValidate(
      std::string_view text) const noexcept override {
    return signwright::notation::validateFirstError([&] { return sw::validateText(text); });
  }

  Result<ordered_json> doParse(std::string_view text) const noexcept override {
    return signwright::plugin::guarded("parse", [&]() -> Result<ordered_json> {
      sw::SignText parsed;
      sw::Encoding encoding = sw::Encoding::Fsw;
      if (auto error = sw::parseText(text, parsed, &encoding)) {
        return Error{"offset " + std::to_string(error->offset) + ": " + error->reason};
      }
      return ordered_json{{"format", std::string(kNotation.documentFormat)},
                          {"encoding", std::string(sw::encodingName(encoding))},
                          {"items", sw::toJson(parsed)}};
    });
  }

  Result<std::string> doFormat(const ordered_json& document) const noexcept override {
    return signwright::plugin::guarded("format", [&]() -> Result<std::string> {
      std::string encodingName = document.value("encoding", std::string("fsw"));
      if (encodingName != "fsw" && encodingName != "swu") {
        return Error{"encoding: \"" + encodingName + "\" is neither \"fsw\" nor \"swu\""};
      }
      auto text = sw::fromJson(document.at("items"));
      if (!text) return text.error();
      return sw::formatText(*text, encodingName == "swu" ? sw::Encoding::Swu : sw::Encoding::Fsw);
    });
  }

  // One palette entry per base: its first variant.
  std::vector<signwright::plugin::NotationSymbol> doSymbols() const noexcept override {
    std::vector<signwright::plugin::NotationSymbol> symbols;
    std::uint16_t lastBase = 0;
    for (const sw::SymbolKey key : sw::iswa2010Keys()) {
      if (key.base == lastBase) continue;
      lastBase = key.base;
      std::string text;
      sw::appendSwuKey(text, key);
      const std::string group(sw::categoryName(sw::categoryOf(key)));
      std::string id = sw::keyText(key).substr(0, 4);
      symbols.push_back({id, text, sw::keyText(key), group,
                         "ISWA 2010 base " + id.substr(1) + " (" + group + ")"});
    }
    return symbols;
  }
};

}  // namespace

SIGNWRIGHT_PLUGIN_NOTATION_SYSTEM(signwright::notation::createMotionNotation<SignWritingNotation>)
