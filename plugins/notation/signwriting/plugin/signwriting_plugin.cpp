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
#include "signwright/notation/signwriting/motion.hpp"

namespace {

namespace sw = signwright::signwriting;
using nlohmann::ordered_json;
using signwright::Error;
using signwright::Result;
using signwright::plugin::NotationInfo;
using signwright::plugin::NotationIssue;
using signwright::plugin::NotationSymbol;
using signwright::plugin::PluginContext;

constexpr const char* kDocumentFormat = "signwright.notation.signwriting/1";

ordered_json keyJson(sw::SymbolKey key) {
  return key.isNull() ? ordered_json("S00000") : ordered_json(sw::keyText(key));
}

std::string styleText(const std::optional<sw::Style>& style) {
  std::string out;
  if (style) sw::appendStyle(out, *style);
  return out;
}

ordered_json signJson(const sw::Sign& sign) {
  ordered_json symbols = ordered_json::array();
  for (const sw::SpatialSymbol& s : sign.symbols) {
    symbols.push_back({{"key", sw::keyText(s.key)},
                       {"category", std::string(sw::categoryName(sw::categoryOf(s.key)))},
                       {"x", s.coord.x},
                       {"y", s.coord.y}});
  }
  ordered_json prefix = nullptr;
  if (sign.hasPrefix) {
    prefix = ordered_json::array();
    for (sw::SymbolKey key : sign.sequence) prefix.push_back(keyJson(key));
  }
  return {{"kind", "sign"},
          {"prefix", prefix},
          {"box", std::string(1, static_cast<char>(sign.box))},
          {"max", {sign.max.x, sign.max.y}},
          {"symbols", symbols},
          {"style", sign.style ? ordered_json(styleText(sign.style)) : ordered_json(nullptr)}};
}

// Reads a key written in a document; the error names the path.
Result<sw::SymbolKey> keyFrom(const ordered_json& value, const std::string& path, bool allowNull) {
  if (!value.is_string()) return Error{path + ": expected a symbol key"};
  const std::string text = value.get<std::string>();
  if (allowNull && text == "S00000") return sw::SymbolKey{};
  const auto key = sw::parseKey(text);
  if (!key) return Error{path + ": \"" + text + "\" is not an ISWA 2010 symbol key"};
  return *key;
}

Result<sw::Coordinate> coordinateFrom(const ordered_json& x, const ordered_json& y,
                                      const std::string& path) {
  if (!x.is_number_integer() || !y.is_number_integer())
    return Error{path + ": expected integer coordinates"};
  const auto cx = x.get<long long>(), cy = y.get<long long>();
  if (cx < sw::kMinCoordinate || cx > sw::kMaxCoordinate || cy < sw::kMinCoordinate ||
      cy > sw::kMaxCoordinate) {
    return Error{path + ": coordinates are 250..749"};
  }
  return sw::Coordinate{static_cast<std::int16_t>(cx), static_cast<std::int16_t>(cy)};
}

Result<std::optional<sw::Style>> styleFrom(const ordered_json& item, const std::string& path) {
  const auto found = item.find("style");
  if (found == item.end() || found->is_null()) return std::optional<sw::Style>{};
  if (!found->is_string()) return Error{path + ".style: expected a style string"};
  const std::string text = found->get<std::string>();
  sw::Style style;
  const auto read = sw::parseStyle(text, style, false);
  if (read.errorOffset) return Error{path + ".style: " + read.reason};
  return std::optional<sw::Style>(style);
}

class SignWritingNotation final : public signwright::notation::MotionNotationSystem {
 public:
  using MotionNotationSystem::MotionNotationSystem;

 private:
  NotationInfo doInfo() const noexcept override {
    return {
        "signwriting",
        "SignWriting",
        "Sutton SignWriting as Formal SignWriting in ASCII (FSW) and SignWriting in Unicode (SWU), "
        "ISWA 2010 symbols",
        kDocumentFormat,
        true,
        true};
  }

  std::vector<NotationIssue> doValidate(std::string_view text) const noexcept override {
    return signwright::plugin::guarded(
               "validate",
               [&]() -> Result<std::vector<NotationIssue>> {
                 std::vector<NotationIssue> issues;
                 if (auto error = sw::validateText(text))
                   issues.push_back({error->offset, error->length, error->reason});
                 return issues;
               })
        .value();
  }

  Result<ordered_json> doParse(std::string_view text) const noexcept override {
    return signwright::plugin::guarded("parse", [&]() -> Result<ordered_json> {
      sw::SignText parsed;
      sw::Encoding encoding = sw::Encoding::Fsw;
      if (auto error = sw::parseText(text, parsed, &encoding)) {
        return Error{"offset " + std::to_string(error->offset) + ": " + error->reason};
      }
      ordered_json items = ordered_json::array();
      for (const sw::TextItem& item : parsed.items) {
        if (const auto* sign = std::get_if<sw::Sign>(&item)) {
          items.push_back(signJson(*sign));
        } else {
          const auto& p = std::get<sw::Punctuation>(item);
          items.push_back(
              {{"kind", "punctuation"},
               {"key", sw::keyText(p.key)},
               {"x", p.coord.x},
               {"y", p.coord.y},
               {"style", p.style ? ordered_json(styleText(p.style)) : ordered_json(nullptr)}});
        }
      }
      return ordered_json{{"format", kDocumentFormat},
                          {"encoding", std::string(sw::encodingName(encoding))},
                          {"items", items}};
    });
  }

  Result<std::string> doFormat(const ordered_json& document) const noexcept override {
    return signwright::plugin::guarded("format", [&]() -> Result<std::string> {
      std::string encodingName = document.value("encoding", std::string("fsw"));
      if (encodingName != "fsw" && encodingName != "swu") {
        return Error{"encoding: \"" + encodingName + "\" is neither \"fsw\" nor \"swu\""};
      }
      const auto& items = document.at("items");
      if (!items.is_array() || items.empty()) return Error{"items: expected a non-empty list"};
      sw::SignText text;
      for (std::size_t i = 0; i < items.size(); ++i) {
        const ordered_json& item = items[i];
        const std::string path = "items[" + std::to_string(i) + "]";
        const std::string kind = item.value("kind", std::string());
        auto style = styleFrom(item, path);
        if (!style) return style.error();
        if (kind == "punctuation") {
          auto key = keyFrom(item.at("key"), path + ".key", false);
          if (!key) return key.error();
          if (key->base < sw::kFirstPunctuationBase)
            return Error{path + ".key: not punctuation (S387..S38b)"};
          auto coord = coordinateFrom(item.at("x"), item.at("y"), path);
          if (!coord) return coord.error();
          text.items.emplace_back(sw::Punctuation{*key, *coord, *style});
          continue;
        }
        if (kind != "sign") return Error{path + ".kind: expected \"sign\" or \"punctuation\""};
        sw::Sign sign;
        const auto& prefix = item.at("prefix");
        if (!prefix.is_null()) {
          sign.hasPrefix = true;
          if (!prefix.is_array() || prefix.empty())
            return Error{path + ".prefix: a sort prefix needs a symbol"};
          for (std::size_t k = 0; k < prefix.size(); ++k) {
            auto key = keyFrom(prefix[k], path + ".prefix[" + std::to_string(k) + "]", true);
            if (!key) return key.error();
            sign.sequence.push_back(*key);
          }
        }
        const std::string box = item.at("box").get<std::string>();
        if (box.size() != 1 || std::string_view("BLMR").find(box[0]) == std::string_view::npos) {
          return Error{path + ".box: expected B, L, M or R"};
        }
        sign.box = static_cast<sw::BoxMarker>(box[0]);
        auto max = coordinateFrom(item.at("max").at(0), item.at("max").at(1), path + ".max");
        if (!max) return max.error();
        sign.max = *max;
        const auto& symbols = item.at("symbols");
        for (std::size_t s = 0; s < symbols.size(); ++s) {
          const std::string at = path + ".symbols[" + std::to_string(s) + "]";
          auto key = keyFrom(symbols[s].at("key"), at + ".key", false);
          if (!key) return key.error();
          auto coord = coordinateFrom(symbols[s].at("x"), symbols[s].at("y"), at);
          if (!coord) return coord.error();
          sign.symbols.push_back({*key, *coord});
        }
        sign.style = *style;
        text.items.emplace_back(std::move(sign));
      }
      return sw::formatText(text, encodingName == "swu" ? sw::Encoding::Swu : sw::Encoding::Fsw);
    });
  }

  Result<signwright::notation::SignDescription> describeText(
      std::string_view text, const signwright::notation::HandShapeCatalog& catalog) const override {
    return sw::describe(text, catalog);
  }
  Result<std::string> writeDescription(
      const signwright::notation::SignDescription& description) const override {
    return sw::write(description, sw::Encoding::Fsw);
  }
  std::string_view systemId() const override { return "signwriting"; }

  // One palette entry per base: its first variant.
  std::vector<NotationSymbol> doSymbols() const noexcept override {
    std::vector<NotationSymbol> symbols;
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

Result<std::unique_ptr<SignWritingNotation>> createNotation(const PluginContext& context) {
  const auto& lexicon = context.configuration.at("lexicon");
  if (!lexicon.is_string())
    return Error{"configuration.lexicon: expected a path (\"\" for the default)"};
  return std::make_unique<SignWritingNotation>(lexicon.get<std::string>());
}

}  // namespace

SIGNWRIGHT_PLUGIN_NOTATION_SYSTEM(createNotation)
