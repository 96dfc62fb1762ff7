#include "signwright/notation/stokoe/stokoe.hpp"

#include <array>

namespace signwright::stokoe {
namespace detail {
std::string_view symbolsJsonText();  // generated from data/stokoe_symbols.json
}

namespace {

constexpr std::array<const char*, 8> kCategories{"tab",      "dez", "dezDiacritics", "orientation",
                                                 "relation", "sig", "sigDiacritics", "separators"};

std::vector<SymbolInfo> readInventory() {
  std::vector<SymbolInfo> symbols;
  const auto document = nlohmann::json::parse(detail::symbolsJsonText());
  for (const char* category : kCategories) {
    for (const auto& entry : document.at(category)) {
      SymbolInfo info;
      info.text = entry.at("text").get<std::string>();
      info.name = entry.value("name", std::string());
      info.meaning = entry.at("meaning").get<std::string>();
      std::string name = category;
      if (name == "dezDiacritics") name = "dezDiacritic";
      if (name == "sigDiacritics") name = "sigDiacritic";
      if (name == "separators") name = "separator";
      info.category = name;
      info.location = entry.value("location", std::string());
      info.movement = entry.value("movement", std::string());
      info.source = entry.value("source", std::string("stokoe1960"));
      symbols.push_back(std::move(info));
    }
  }
  return symbols;
}

std::string quoted(char c) {
  return std::string("'") + c + "'";
}

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}
  std::optional<SyntaxError> error;

  bool parse(Text& out) {
    out.signs.clear();
    if (text_.empty()) return fail(0, 0, "the text is empty: a sign is TAB/DEZ/SIG");
    Sign sign;
    while (true) {
      Syllable syllable;
      if (!readSyllable(syllable)) return false;
      sign.syllables.push_back(std::move(syllable));
      if (pos_ >= text_.size()) break;
      // readSyllable stops at '|' only.
      if (peek(1) == '|') {
        pos_ += 2;
        out.signs.push_back(std::move(sign));
        sign = Sign{};
      } else {
        ++pos_;
      }
      if (pos_ >= text_.size()) return fail(pos_, 0, "expected a syllable after the '|'");
    }
    out.signs.push_back(std::move(sign));
    return true;
  }

 private:
  char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  bool fail(std::size_t at, std::size_t length, std::string reason) {
    error = SyntaxError{at, length, std::move(reason)};
    return false;
  }

  bool readDez(Dez& dez, const char* role) {
    dez.offset = pos_;
    if (!findSymbol("dez", peek())) {
      if (pos_ >= text_.size() || peek() == '/' || peek() == '|') {
        return fail(pos_, 0,
                    std::string("expected a ") + role +
                        " (a hand shape: A B 5 C E F G H I K L O R V W X Y 3 8)");
      }
      return fail(pos_, 1,
                  quoted(peek()) + " is not a hand shape (A B 5 C E F G H I K L O R V W X Y 3 8)");
    }
    dez.shape = peek();
    ++pos_;
    while (findSymbol("dezDiacritic", peek())) dez.diacritics += text_[pos_++];
    while (findSymbol("orientation", peek())) {
      if (dez.orientation.size() == 2) {
        return fail(pos_, 1, "a dez takes at most two orientation marks");
      }
      dez.orientation += text_[pos_++];
    }
    return true;
  }

  bool readTab(Tab& tab) {
    tab.offset = pos_;
    if (peek() == '/') return true;  // zero tab, written as nothing
    if (findSymbol("dez", peek())) {
      Dez base;
      if (!readDez(base, "base hand")) return false;
      tab.hand = base;
      if (findSymbol("relation", peek())) tab.relation = text_[pos_++];
      return true;
    }
    if (!findSymbol("tab", peek())) {
      if (pos_ >= text_.size() || peek() == '|')
        return fail(pos_, 0, "expected a tab, '/' for the zero tab");
      return fail(
          pos_, 1,
          quoted(peek()) + " is not a tab (location): Q h u m l c k [ \\ j a b or a base hand");
    }
    tab.symbol = text_[pos_++];
    return true;
  }

  bool readSig(std::vector<std::vector<SigSymbol>>& groups) {
    std::vector<SigSymbol> group;
    while (pos_ < text_.size() && peek() != '|') {
      if (peek() == ',') {
        if (group.empty()) return fail(pos_, 1, "',' (then) needs a sig before it");
        groups.push_back(std::move(group));
        group.clear();
        ++pos_;
        if (pos_ >= text_.size() || peek() == '|')
          return fail(pos_, 0, "',' (then) needs a sig after it");
        continue;
      }
      if (!findSymbol("sig", peek())) {
        if (findSymbol("sigDiacritic", peek())) {
          return fail(pos_, 1, quoted(peek()) + " marks a sig: write it right after one");
        }
        return fail(pos_, 1, quoted(peek()) + " is not a sig (movement) symbol");
      }
      SigSymbol symbol;
      symbol.offset = pos_;
      symbol.symbol = text_[pos_++];
      while (findSymbol("sigDiacritic", peek())) symbol.diacritics += text_[pos_++];
      group.push_back(std::move(symbol));
    }
    if (group.empty()) return fail(pos_, 0, "expected a sig (movement) after the second '/'");
    groups.push_back(std::move(group));
    return true;
  }

  bool readSyllable(Syllable& syllable) {
    if (!readTab(syllable.tab)) return false;
    if (peek() != '/') {
      return fail(pos_, pos_ < text_.size() ? 1 : 0, "expected '/' between the tab and the dez");
    }
    ++pos_;
    Dez dez;
    if (!readDez(dez, "dez")) return false;
    syllable.dez.push_back(dez);
    if (findSymbol("dez", peek())) {
      Dez second;
      if (!readDez(second, "second dez")) return false;
      syllable.dez.push_back(second);
    }
    if (peek() != '/') {
      if (pos_ >= text_.size()) return fail(pos_, 0, "expected '/' between the dez and the sig");
      if (findSymbol("dez", peek())) return fail(pos_, 1, "a sign has at most two dez");
      return fail(pos_, 1,
                  quoted(peek()) +
                      " is not a diacritic or orientation of the dez, nor the '/' before the sig");
    }
    ++pos_;
    return readSig(syllable.sig);
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

void appendDez(std::string& out, const Dez& dez) {
  out += dez.shape;
  out += dez.diacritics;
  out += dez.orientation;
}

nlohmann::ordered_json dezJson(const Dez& dez) {
  const SymbolInfo* info = findSymbol("dez", dez.shape);
  nlohmann::ordered_json orientation = nlohmann::ordered_json::array();
  for (char c : dez.orientation) orientation.push_back(findSymbol("orientation", c)->name);
  nlohmann::ordered_json diacritics = nlohmann::ordered_json::array();
  for (char c : dez.diacritics) diacritics.push_back(findSymbol("dezDiacritic", c)->name);
  return {{"shape", std::string(1, dez.shape)},
          {"name", info ? info->name : std::string()},
          {"diacritics", diacritics},
          {"orientation", orientation},
          {"offset", dez.offset}};
}

}  // namespace

const std::vector<SymbolInfo>& allSymbols() {
  static const std::vector<SymbolInfo> symbols = readInventory();
  return symbols;
}

const SymbolInfo* findSymbol(std::string_view category, char symbol) {
  if (symbol == '\0') return nullptr;
  for (const SymbolInfo& info : allSymbols()) {
    if (info.category == category && info.text.size() == 1 && info.text[0] == symbol) return &info;
  }
  return nullptr;
}

std::optional<SyntaxError> parse(std::string_view text, Text& out) {
  Parser parser(text);
  if (!parser.parse(out)) return parser.error;
  return std::nullopt;
}

std::string format(const Text& text) {
  std::string out;
  for (std::size_t s = 0; s < text.signs.size(); ++s) {
    if (s > 0) out += "||";
    const Sign& sign = text.signs[s];
    for (std::size_t y = 0; y < sign.syllables.size(); ++y) {
      if (y > 0) out += '|';
      const Syllable& syllable = sign.syllables[y];
      if (syllable.tab.hand) {
        appendDez(out, *syllable.tab.hand);
        if (syllable.tab.relation) out += syllable.tab.relation;
      } else if (syllable.tab.symbol) {
        out += syllable.tab.symbol;
      }
      out += '/';
      for (const Dez& dez : syllable.dez) appendDez(out, dez);
      out += '/';
      for (std::size_t g = 0; g < syllable.sig.size(); ++g) {
        if (g > 0) out += ',';
        for (const SigSymbol& symbol : syllable.sig[g]) {
          out += symbol.symbol;
          out += symbol.diacritics;
        }
      }
    }
  }
  return out;
}

nlohmann::ordered_json toJson(const Text& text) {
  nlohmann::ordered_json signs = nlohmann::ordered_json::array();
  for (const Sign& sign : text.signs) {
    nlohmann::ordered_json syllables = nlohmann::ordered_json::array();
    for (const Syllable& syllable : sign.syllables) {
      nlohmann::ordered_json tab;
      if (syllable.tab.hand) {
        tab = {
            {"kind", "baseHand"},
            {"hand", dezJson(*syllable.tab.hand)},
            {"relation", syllable.tab.relation ? findSymbol("relation", syllable.tab.relation)->name
                                               : std::string()}};
      } else {
        const char symbol = syllable.tab.symbol ? syllable.tab.symbol : 'Q';
        const SymbolInfo* info = findSymbol("tab", symbol);
        tab = {{"kind", "location"},
               {"symbol", syllable.tab.symbol ? std::string(1, symbol) : std::string()},
               {"name", info->name},
               {"location", info->location}};
      }
      tab["offset"] = syllable.tab.offset;
      nlohmann::ordered_json dez = nlohmann::ordered_json::array();
      for (const Dez& d : syllable.dez) dez.push_back(dezJson(d));
      nlohmann::ordered_json sig = nlohmann::ordered_json::array();
      for (const auto& group : syllable.sig) {
        nlohmann::ordered_json together = nlohmann::ordered_json::array();
        for (const SigSymbol& symbol : group) {
          const SymbolInfo* info = findSymbol("sig", symbol.symbol);
          nlohmann::ordered_json diacritics = nlohmann::ordered_json::array();
          for (char c : symbol.diacritics)
            diacritics.push_back(findSymbol("sigDiacritic", c)->name);
          together.push_back({{"symbol", std::string(1, symbol.symbol)},
                              {"name", info->name},
                              {"movement", info->movement},
                              {"diacritics", diacritics},
                              {"offset", symbol.offset}});
        }
        sig.push_back(std::move(together));
      }
      syllables.push_back({{"tab", tab}, {"dez", dez}, {"sig", sig}});
    }
    signs.push_back({{"syllables", syllables}});
  }
  return {{"signs", signs}};
}

namespace {

using nlohmann::ordered_json;

// The character of a symbol named `name` in `category`; the error names the path.
Result<char> symbolNamed(std::string_view category, const ordered_json& name,
                         const std::string& path) {
  if (!name.is_string()) return Error{path + ": expected a symbol name"};
  for (const SymbolInfo& info : allSymbols()) {
    if (info.category == category && info.name == name.get<std::string>()) return info.text[0];
  }
  return Error{path + ": \"" + name.get<std::string>() + "\" is not a " + std::string(category) +
               " of ASCII-Stokoe"};
}

Result<Dez> dezFrom(const ordered_json& json, const std::string& path) {
  Dez dez;
  const std::string shape = json.at("shape").get<std::string>();
  if (shape.size() != 1 || !findSymbol("dez", shape[0]))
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

}  // namespace

Result<Text> fromJson(const nlohmann::ordered_json& document) {
  Text text;
  const auto& signs = document.at("signs");
  if (!signs.is_array() || signs.empty()) return Error{"signs: expected a non-empty list"};
  for (std::size_t s = 0; s < signs.size(); ++s) {
    Sign sign;
    const auto& syllables = signs[s].at("syllables");
    for (std::size_t y = 0; y < syllables.size(); ++y) {
      const std::string path =
          "signs[" + std::to_string(s) + "].syllables[" + std::to_string(y) + "]";
      const auto& json = syllables[y];
      Syllable syllable;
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
          if (symbol.size() != 1 || !findSymbol("tab", symbol[0]))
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
        std::vector<SigSymbol> together;
        for (const auto& symbol : group) {
          SigSymbol sig;
          const std::string c = symbol.at("symbol").get<std::string>();
          if (c.size() != 1 || !findSymbol("sig", c[0]))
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
  return text;
}

}  // namespace signwright::stokoe
