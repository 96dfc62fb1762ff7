#include "signwright/notation/signwriting/json.hpp"

#include <string>
#include <string_view>

namespace signwright::signwriting {
namespace {

using nlohmann::ordered_json;

ordered_json keyJson(SymbolKey key) {
  return key.isNull() ? ordered_json("S00000") : ordered_json(keyText(key));
}

std::string styleText(const std::optional<Style>& style) {
  std::string out;
  if (style) appendStyle(out, *style);
  return out;
}

ordered_json signJson(const Sign& sign) {
  ordered_json symbols = ordered_json::array();
  for (const SpatialSymbol& s : sign.symbols) {
    symbols.push_back({{"key", keyText(s.key)},
                       {"category", std::string(categoryName(categoryOf(s.key)))},
                       {"x", s.coord.x},
                       {"y", s.coord.y}});
  }
  ordered_json prefix = nullptr;
  if (sign.hasPrefix) {
    prefix = ordered_json::array();
    for (SymbolKey key : sign.sequence) prefix.push_back(keyJson(key));
  }
  return {{"kind", "sign"},
          {"prefix", prefix},
          {"box", std::string(1, static_cast<char>(sign.box))},
          {"max", {sign.max.x, sign.max.y}},
          {"symbols", symbols},
          {"style", sign.style ? ordered_json(styleText(sign.style)) : ordered_json(nullptr)}};
}

// Reads a key written in a document; the error names the path.
Result<SymbolKey> keyFrom(const ordered_json& value, const std::string& path, bool allowNull) {
  if (!value.is_string()) return Error{path + ": expected a symbol key"};
  const std::string text = value.get<std::string>();
  if (allowNull && text == "S00000") return SymbolKey{};
  const auto key = parseKey(text);
  if (!key) return Error{path + ": \"" + text + "\" is not an ISWA 2010 symbol key"};
  return *key;
}

Result<Coordinate> coordinateFrom(const ordered_json& x, const ordered_json& y,
                                  const std::string& path) {
  if (!x.is_number_integer() || !y.is_number_integer())
    return Error{path + ": expected integer coordinates"};
  const auto cx = x.get<long long>(), cy = y.get<long long>();
  if (cx < kMinCoordinate || cx > kMaxCoordinate || cy < kMinCoordinate || cy > kMaxCoordinate) {
    return Error{path + ": coordinates are 250..749"};
  }
  return Coordinate{static_cast<std::int16_t>(cx), static_cast<std::int16_t>(cy)};
}

Result<std::optional<Style>> styleFrom(const ordered_json& item, const std::string& path) {
  const auto found = item.find("style");
  if (found == item.end() || found->is_null()) return std::optional<Style>{};
  if (!found->is_string()) return Error{path + ".style: expected a style string"};
  const std::string text = found->get<std::string>();
  Style style;
  const auto read = parseStyle(text, style, false);
  if (read.errorOffset) return Error{path + ".style: " + read.reason};
  return std::optional<Style>(style);
}

}  // namespace

ordered_json toJson(const SignText& text) {
  ordered_json items = ordered_json::array();
  for (const TextItem& item : text.items) {
    if (const auto* sign = std::get_if<Sign>(&item)) {
      items.push_back(signJson(*sign));
    } else {
      const auto& p = std::get<Punctuation>(item);
      items.push_back(
          {{"kind", "punctuation"},
           {"key", keyText(p.key)},
           {"x", p.coord.x},
           {"y", p.coord.y},
           {"style", p.style ? ordered_json(styleText(p.style)) : ordered_json(nullptr)}});
    }
  }
  return items;
}

Result<SignText> fromJson(const ordered_json& items) {
  if (!items.is_array() || items.empty()) return Error{"items: expected a non-empty list"};
  SignText text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const ordered_json& item = items[i];
    const std::string path = "items[" + std::to_string(i) + "]";
    const std::string kind = item.value("kind", std::string());
    auto style = styleFrom(item, path);
    if (!style) return style.error();
    if (kind == "punctuation") {
      auto key = keyFrom(item.at("key"), path + ".key", false);
      if (!key) return key.error();
      if (key->base < kFirstPunctuationBase)
        return Error{path + ".key: not punctuation (S387..S38b)"};
      auto coord = coordinateFrom(item.at("x"), item.at("y"), path);
      if (!coord) return coord.error();
      text.items.emplace_back(Punctuation{*key, *coord, *style});
      continue;
    }
    if (kind != "sign") return Error{path + ".kind: expected \"sign\" or \"punctuation\""};
    Sign sign;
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
    sign.box = static_cast<BoxMarker>(box[0]);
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
  return text;
}

}  // namespace signwright::signwriting
