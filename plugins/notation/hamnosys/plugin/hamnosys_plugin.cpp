// The HamNoSys notation system plugin: HamNoSys 4 as Unicode text, as symbol names, or as H-SiGML,
// through the NotationSystem interface, with transcription and seeding through the phonological
// description. A document's "encoding" ("unicode", "names" or "sigml") says what format() writes.
#include <memory>
#include <string>

#include "signwright/kernel/plugin/export.hpp"
#include "signwright/notation/bridge/notation_plugin.hpp"
#include "signwright/notation/hamnosys/hamnosys.hpp"
#include "signwright/notation/hamnosys/motion.hpp"
#include "signwright/notation/hamnosys/sigml.hpp"
#include "signwright/notation/hamnosys/symbols.hpp"

namespace {

namespace hns = signwright::hamnosys;
using nlohmann::ordered_json;
using signwright::Error;
using signwright::Result;
using signwright::plugin::NotationInfo;
using signwright::plugin::NotationIssue;
using signwright::plugin::NotationSymbol;
using signwright::plugin::PluginContext;

constexpr const char* kDocumentFormat = "signwright.notation.hamnosys/1";

ordered_json elementJson(const hns::XmlElement& element) {
  ordered_json attributes = ordered_json::object();
  for (const auto& [name, value] : element.attributes) attributes[name] = value;
  ordered_json children = ordered_json::array();
  for (const auto& child : element.children) children.push_back(elementJson(child));
  ordered_json json{{"element", element.name}, {"attributes", attributes}};
  if (!children.empty()) json["children"] = children;
  if (!element.text.empty()) json["text"] = element.text;
  return json;
}

Result<hns::XmlElement> elementFrom(const ordered_json& json, const std::string& path) {
  hns::XmlElement element;
  element.name = json.at("element").get<std::string>();
  if (element.name.empty()) return Error{path + ".element: empty"};
  // Held in a variable: a range-for over items() of the temporary that value() returns would
  // iterate a destroyed object.
  const ordered_json attributes = json.value("attributes", ordered_json::object());
  for (const auto& [name, value] : attributes.items()) {
    element.attributes.emplace_back(name, value.get<std::string>());
  }
  const auto children = json.value("children", ordered_json::array());
  for (std::size_t i = 0; i < children.size(); ++i) {
    auto child = elementFrom(children[i], path + ".children[" + std::to_string(i) + "]");
    if (!child) return child.error();
    element.children.push_back(std::move(*child));
  }
  element.text = json.value("text", std::string());
  return element;
}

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
  using MotionNotationSystem::MotionNotationSystem;

 private:
  NotationInfo doInfo() const noexcept override {
    return {"hamnosys",
            "HamNoSys",
            "The Hamburg Notation System 4 (Unicode private use symbols, symbol names, or H-SiGML)",
            kDocumentFormat,
            true,
            true};
  }

  std::vector<NotationIssue> doValidate(std::string_view text) const noexcept override {
    return signwright::plugin::guarded(
               "validate",
               [&]() -> Result<std::vector<NotationIssue>> {
                 std::vector<NotationIssue> issues;
                 if (auto error = firstError(text))
                   issues.push_back({error->offset, error->length, error->reason});
                 return issues;
               })
        .value();
  }

  Result<ordered_json> doParse(std::string_view text) const noexcept override {
    return signwright::plugin::guarded("parse", [&]() -> Result<ordered_json> {
      ordered_json signs = ordered_json::array();
      std::string encoding;
      auto fail = [](const hns::SyntaxError& error) {
        return Error{"offset " + std::to_string(error.offset) + ": " + error.reason};
      };
      if (hns::looksLikeXml(text)) {
        encoding = "sigml";
        hns::SigmlDocument document;
        if (auto error = hns::parseSigml(text, document)) return fail(*error);
        for (const hns::SigmlSign& s : document.signs) {
          hns::ManualSign manual;
          if (auto error = hns::parseTokens(s.manual, text.size(), manual)) return fail(*error);
          ordered_json nonManual = ordered_json::array();
          for (const auto& element : s.nonManual) nonManual.push_back(elementJson(element));
          signs.push_back({{"gloss", s.gloss},
                           {"nonManual", s.hasNonManual ? nonManual : ordered_json(nullptr)},
                           {"manual", hns::manualToJson(manual)}});
        }
      } else {
        hns::ManualSign manual;
        hns::Encoding used = hns::Encoding::Unicode;
        if (auto error = hns::parseManual(text, manual, &used)) return fail(*error);
        encoding = used == hns::Encoding::Names ? "names" : "unicode";
        signs.push_back(
            {{"gloss", ""}, {"nonManual", nullptr}, {"manual", hns::manualToJson(manual)}});
      }
      return ordered_json{{"format", kDocumentFormat}, {"encoding", encoding}, {"signs", signs}};
    });
  }

  Result<std::string> doFormat(const ordered_json& document) const noexcept override {
    return signwright::plugin::guarded("format", [&]() -> Result<std::string> {
      const std::string encoding = document.value("encoding", std::string("unicode"));
      if (encoding != "unicode" && encoding != "names" && encoding != "sigml") {
        return Error{"encoding: \"" + encoding + "\" is not unicode, names or sigml"};
      }
      const auto& signs = document.at("signs");
      if (!signs.is_array() || signs.empty()) return Error{"signs: expected a non-empty list"};
      hns::SigmlDocument sigml;
      for (std::size_t i = 0; i < signs.size(); ++i) {
        const std::string path = "signs[" + std::to_string(i) + "]";
        hns::SigmlSign sign;
        sign.gloss = signs[i].value("gloss", std::string());
        const auto& symbols = signs[i].at("manual").at("symbols");
        for (std::size_t s = 0; s < symbols.size(); ++s) {
          const std::string name = symbols[s].get<std::string>();
          const hns::SymbolInfo* info = hns::symbolByName(name);
          if (!info) {
            return Error{path + ".manual.symbols[" + std::to_string(s) + "]: \"" + name +
                         "\" is not a HamNoSys symbol"};
          }
          sign.manual.push_back({info->code, 0, 0});
        }
        const auto nonManual = signs[i].value("nonManual", ordered_json(nullptr));
        if (!nonManual.is_null()) {
          sign.hasNonManual = true;
          for (std::size_t n = 0; n < nonManual.size(); ++n) {
            auto element =
                elementFrom(nonManual[n], path + ".nonManual[" + std::to_string(n) + "]");
            if (!element) return element.error();
            sign.nonManual.push_back(std::move(*element));
          }
        }
        sigml.signs.push_back(std::move(sign));
      }
      std::string text;
      if (encoding == "sigml") {
        text = hns::writeSigml(sigml);
      } else {
        if (sigml.signs.size() != 1)
          return Error{"signs: plain HamNoSys holds one sign; write several as sigml"};
        text =
            hns::formatTokens(sigml.signs[0].manual,
                              encoding == "names" ? hns::Encoding::Names : hns::Encoding::Unicode);
      }
      if (auto error = firstError(text))
        return Error{"the symbols do not make a sign: " + error->reason};
      return text;
    });
  }

  Result<signwright::notation::SignDescription> describeText(
      std::string_view text, const signwright::notation::HandShapeCatalog& catalog) const override {
    return hns::describe(text, catalog);
  }
  Result<std::string> writeDescription(
      const signwright::notation::SignDescription& description) const override {
    return hns::write(description, hns::Encoding::Unicode);
  }
  std::string_view systemId() const override { return "hamnosys"; }

  std::vector<NotationSymbol> doSymbols() const noexcept override {
    std::vector<NotationSymbol> symbols;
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

Result<std::unique_ptr<HamNoSysNotation>> createNotation(const PluginContext& context) {
  const auto& lexicon = context.configuration.at("lexicon");
  if (!lexicon.is_string())
    return Error{"configuration.lexicon: expected a path (\"\" for the default)"};
  return std::make_unique<HamNoSysNotation>(lexicon.get<std::string>());
}

}  // namespace

SIGNWRIGHT_PLUGIN_NOTATION_SYSTEM(createNotation)
