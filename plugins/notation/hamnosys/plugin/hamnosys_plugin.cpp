// The HamNoSys notation system plugin: HamNoSys 4 as Unicode text, as symbol names, as H-SiGML or
// as gestural SiGML, through the NotationSystem interface, with transcription and seeding through
// the phonological description. A document's "encoding" ("unicode", "names", "sigml" or
// "gestural-sigml") says what format() writes.
#include <memory>
#include <string>

#include "signwright/kernel/plugin/export.hpp"
#include "signwright/notation/bridge/notation_plugin.hpp"
#include "signwright/notation/hamnosys/gestural_sigml.hpp"
#include "signwright/notation/hamnosys/hamnosys.hpp"
#include "signwright/notation/hamnosys/motion.hpp"
#include "signwright/notation/hamnosys/sigml.hpp"
#include "signwright/notation/hamnosys/symbols.hpp"

namespace {

namespace hns = signwright::hamnosys;
using nlohmann::ordered_json;
using signwright::Error;
using signwright::Result;

std::optional<hns::SyntaxError> firstError(std::string_view text) {
  if (hns::looksLikeXml(text)) {
    hns::SigmlDocument document;
    return hns::parseSigml(text, document);
  }
  hns::ManualSign sign;
  return hns::parseManual(text, sign);
}

class HamNoSysNotation final : public signwright::notation::MotionNotationSystem {
 public:
  static constexpr signwright::notation::MotionNotation kNotation{
      "hamnosys",
      "HamNoSys",
      "The Hamburg Notation System 4 (Unicode private use symbols, symbol names, H-SiGML or "
      "gestural SiGML)",
      "signwright.notation.hamnosys/1",
      hns::describe,
      [](const signwright::notation::SignDescription& description) {
        return hns::write(description, hns::Encoding::Unicode);
      }};
  using MotionNotationSystem::MotionNotationSystem;

 private:
  std::vector<signwright::plugin::NotationIssue> doValidate(
      std::string_view text) const noexcept override {
    return signwright::notation::validateFirstError([&] { return firstError(text); });
  }

  Result<ordered_json> doParse(std::string_view text) const noexcept override {
    return signwright::plugin::guarded("parse", [&]() -> Result<ordered_json> {
      ordered_json signs = ordered_json::array();
      // What is unusual but readable, for NotationSystem::warnings().
      ordered_json warnings = ordered_json::array();
      auto warn = [&warnings](const hns::ManualSign& manual) {
        for (const hns::SyntaxError& w : manual.warnings) {
          warnings.push_back({{"offset", w.offset}, {"length", w.length}, {"reason", w.reason}});
        }
      };
      std::string encoding;
      auto fail = [](const hns::SyntaxError& error) {
        return Error{"offset " + std::to_string(error.offset) + ": " + error.reason};
      };
      if (hns::looksLikeXml(text)) {
        hns::SigmlDocument document;
        if (auto error = hns::parseSigml(text, document)) return fail(*error);
        encoding =
            document.signs.front().form == hns::SigmlForm::Gestural ? "gestural-sigml" : "sigml";
        for (const hns::SigmlSign& s : document.signs) {
          hns::ManualSign manual;
          if (auto error = hns::parseTokens(s.manual, text.size(), manual)) return fail(*error);
          warn(manual);
          signs.push_back(hns::signToJson(s, manual));
        }
      } else {
        hns::ManualSign manual;
        hns::Encoding used = hns::Encoding::Unicode;
        if (auto error = hns::parseManual(text, manual, &used)) return fail(*error);
        encoding = used == hns::Encoding::Names ? "names" : "unicode";
        warn(manual);
        signs.push_back(hns::signToJson(hns::SigmlSign{}, manual));
      }
      return ordered_json{{"format", std::string(kNotation.documentFormat)},
                          {"encoding", encoding},
                          {"signs", signs},
                          {"warnings", warnings}};
    });
  }

  Result<std::string> doFormat(const ordered_json& document) const noexcept override {
    return signwright::plugin::guarded("format", [&]() -> Result<std::string> {
      const std::string encoding = document.value("encoding", std::string("unicode"));
      if (encoding != "unicode" && encoding != "names" && encoding != "sigml" &&
          encoding != "gestural-sigml") {
        return Error{"encoding: \"" + encoding +
                     "\" is not unicode, names, sigml or gestural-sigml"};
      }
      auto read = hns::signsFromJson(document.at("signs"));
      if (!read) return read.error();
      const hns::SigmlDocument& sigml = *read;
      std::string text;
      if (encoding == "sigml") {
        text = hns::writeSigml(sigml);
      } else if (encoding == "gestural-sigml") {
        auto written = hns::writeGesturalSigml(sigml);
        if (!written) return written.error();
        text = std::move(*written);
      } else {
        if (sigml.signs.size() != 1)
          return Error{
              "signs: plain HamNoSys holds one sign; write several as sigml or gestural-sigml"};
        text =
            hns::formatTokens(sigml.signs[0].manual,
                              encoding == "names" ? hns::Encoding::Names : hns::Encoding::Unicode);
      }
      if (auto error = firstError(text))
        return Error{"the symbols do not make a sign: " + error->reason};
      return text;
    });
  }

  std::vector<signwright::plugin::NotationSymbol> doSymbols() const noexcept override {
    std::vector<signwright::plugin::NotationSymbol> symbols;
    for (const hns::SymbolInfo& info : hns::allSymbols()) {
      std::string text;
      hns::appendUtf8(text, info.code);
      symbols.push_back({std::string(info.name), text, std::string(info.sigmlName),
                         std::string(hns::groupName(info.group)),
                         std::string(info.groupDescription)});
    }
    return symbols;
  }
};

}  // namespace

SIGNWRIGHT_PLUGIN_NOTATION_SYSTEM(signwright::notation::createMotionNotation<HamNoSysNotation>)
