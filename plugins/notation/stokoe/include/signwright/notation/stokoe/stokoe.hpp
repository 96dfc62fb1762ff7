#pragma once
// ASCII-Stokoe: Stokoe notation of a sign as tab (where), dez (which hand shape, facing how) and
// sig (what it does), written TAB/DEZ/SIG, with syllables separated by "|" and the signs of a
// compound by "||":
//
//   l/Bt/x|Ba-/Ba/x     GOOD: lower face, flat hand facing the signer, touch | on a flat base
//                       hand (palm up, the active hand above it), flat hand palm up, touch
//   c/O</x,t,x          DEAF: cheek, O-hand facing the other side, touch, then toward, then touch
//   [/8t/^x             FEEL: trunk, open-8 facing the signer, up and touching at once
//
// The inventory (data/stokoe_symbols.json) says which character means what and where each comes
// from (Stokoe 1960, DASL 1976, Mandel 1993). Errors give the byte offset and why.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/result.hpp"

namespace signwright::stokoe {

struct Dez {
  char shape = 0;           // 'B', '5', ...
  std::string diacritics;   // "'" thumb extended, '"' bent
  std::string orientation;  // up to two marks: 't', 'a', '<', ...
  std::size_t offset = 0;
  friend bool operator==(const Dez&, const Dez&) = default;
};

struct Tab {
  char symbol = 0;          // 0: zero tab written as nothing; 'Q', 'l', '[', ...
  std::optional<Dez> hand;  // a base hand as the tab ("Ba-")
  char relation = 0;        // '-' above, '_' below (with a base hand)
  std::size_t offset = 0;
  friend bool operator==(const Tab&, const Tab&) = default;
};

struct SigSymbol {
  char symbol = 0;
  std::string diacritics;  // '.' repeated, '!' sharp
  std::size_t offset = 0;
  friend bool operator==(const SigSymbol&, const SigSymbol&) = default;
};

struct Syllable {
  Tab tab;
  std::vector<Dez> dez;  // one, or two for a double dez
  // Groups in time order (separated by ','); the symbols of a group happen at once.
  std::vector<std::vector<SigSymbol>> sig;
  friend bool operator==(const Syllable&, const Syllable&) = default;
};

struct Sign {
  std::vector<Syllable> syllables;  // separated by '|'
  friend bool operator==(const Sign&, const Sign&) = default;
};

struct Text {
  std::vector<Sign> signs;  // the parts of a compound, separated by "||"
  friend bool operator==(const Text&, const Text&) = default;
};

struct SyntaxError {
  std::size_t offset = 0;
  std::size_t length = 1;
  std::string reason;
};

std::optional<SyntaxError> parse(std::string_view text, Text& out);
std::string format(const Text& text);

// What a symbol means, from the inventory; nullptr when it is not one.
struct SymbolInfo {
  std::string text;
  std::string name;
  std::string meaning;
  std::string category;  // "tab", "dez", "dezDiacritic", "orientation", "relation", "sig", ...
  std::string location;  // tab: a location word ("chin", "chest", "neutral")
  std::string movement;  // sig: a movement class ("up", "contact", "circle", ...)
  std::string source;
};
const SymbolInfo* findSymbol(std::string_view category, char symbol);
// Every symbol of the inventory, by category in the file's order.
const std::vector<SymbolInfo>& allSymbols();

nlohmann::ordered_json toJson(const Text& text);
// The text of a document toJson could have made ({"signs": ...}; the names and offsets it adds
// are not read). The error names the path of what is wrong ("signs[0].syllables[1].dez[0].shape:
// ..."). A value of the wrong JSON type throws nlohmann::json's exception.
Result<Text> fromJson(const nlohmann::ordered_json& document);

}  // namespace signwright::stokoe
