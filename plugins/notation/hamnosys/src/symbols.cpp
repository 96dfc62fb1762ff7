#include "signwright/notation/hamnosys/symbols.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "hamnosys_table.inc"

namespace signwright::hamnosys {
namespace detail {
std::string_view groupsJsonText();  // generated from data/hamnosys_groups.json
}

namespace {

struct RawSymbol {
  const char* name;
  char32_t code;
};
struct RawAlias {
  const char* sigml;
  const char* tex;
};
constexpr RawSymbol kRawSymbols[] = SIGNWRIGHT_HAMNOSYS_SYMBOLS;
constexpr RawAlias kRawAliases[] = SIGNWRIGHT_HAMNOSYS_SIGML_ALIASES;

constexpr std::array<std::pair<std::string_view, Group>, 36> kGroupNames{{
    {"handshape", Group::HandShape},
    {"thumb", Group::Thumb},
    {"bending", Group::Bending},
    {"extendedFinger", Group::ExtendedFinger},
    {"palm", Group::Palm},
    {"location", Group::Location},
    {"locationSide", Group::LocationSide},
    {"coreference", Group::Coreference},
    {"armLocation", Group::ArmLocation},
    {"fingerPart", Group::FingerPart},
    {"wristPart", Group::WristPart},
    {"straightMove", Group::StraightMove},
    {"circularMove", Group::CircularMove},
    {"wristMove", Group::WristMove},
    {"replace", Group::Replace},
    {"crossMove", Group::CrossMove},
    {"noMotion", Group::NoMotion},
    {"clock", Group::Clock},
    {"arc", Group::Arc},
    {"wave", Group::Wave},
    {"ellipse", Group::Ellipse},
    {"sizeChange", Group::SizeChange},
    {"size", Group::Size},
    {"manner", Group::Manner},
    {"contact", Group::Contact},
    {"repetition", Group::Repetition},
    {"bracket", Group::Bracket},
    {"between", Group::Between},
    {"plus", Group::Plus},
    {"symmetry", Group::Symmetry},
    {"hand", Group::Hand},
    {"etc", Group::Etc},
    {"orientationRelative", Group::OrientationRelative},
    {"meta", Group::Meta},
    {"punctuation", Group::Punctuation},
    {"alternative", Group::Alternative},
}};

struct Inventory {
  std::vector<std::string> descriptions;  // owns the group descriptions
  std::vector<SymbolInfo> symbols;
  std::vector<std::pair<std::string_view, std::size_t>> byName;  // sorted
  std::array<int, 0x100> byPrivateCode{};                        // U+E000 + i -> index + 1
  std::array<int, 0x80> byAsciiCode{};
};

// The tables are part of the program: a malformed one is a build defect, caught by the tests.
Inventory build() {
  Inventory inventory;
  const auto groups = nlohmann::json::parse(detail::groupsJsonText()).at("groups");
  inventory.descriptions.reserve(groups.size());
  struct Range {
    char32_t first, last;
    Group group;
    std::size_t description;
  };
  std::vector<Range> ranges;
  for (const auto& g : groups) {
    const std::string name = g.at("group").get<std::string>();
    const auto found = std::find_if(kGroupNames.begin(), kGroupNames.end(),
                                    [&](const auto& entry) { return entry.first == name; });
    if (found == kGroupNames.end()) std::abort();
    inventory.descriptions.push_back(g.at("description").get<std::string>());
    ranges.push_back(
        {static_cast<char32_t>(std::stoul(g.at("first").get<std::string>(), nullptr, 16)),
         static_cast<char32_t>(std::stoul(g.at("last").get<std::string>(), nullptr, 16)),
         found->second, inventory.descriptions.size() - 1});
  }
  for (const RawSymbol& raw : kRawSymbols) {
    SymbolInfo info;
    info.name = raw.name;
    info.sigmlName = raw.name;
    for (const RawAlias& alias : kRawAliases) {
      if (info.name == alias.tex) info.sigmlName = alias.sigml;
    }
    info.code = raw.code;
    bool grouped = false;
    for (const Range& range : ranges) {
      if (raw.code >= range.first && raw.code <= range.last) {
        info.group = range.group;
        info.groupDescription = inventory.descriptions[range.description];
        grouped = true;
      }
    }
    if (!grouped) std::abort();
    inventory.symbols.push_back(info);
  }
  for (std::size_t i = 0; i < inventory.symbols.size(); ++i) {
    const SymbolInfo& info = inventory.symbols[i];
    inventory.byName.emplace_back(info.name, i);
    if (info.sigmlName != info.name) inventory.byName.emplace_back(info.sigmlName, i);
    if (info.code >= 0xE000 && info.code < 0xE100) {
      inventory.byPrivateCode[info.code - 0xE000] = static_cast<int>(i + 1);
    } else if (info.code < 0x80) {
      inventory.byAsciiCode[info.code] = static_cast<int>(i + 1);
    }
  }
  std::sort(inventory.byName.begin(), inventory.byName.end());
  return inventory;
}

const Inventory& inventory() {
  static const Inventory instance = build();
  return instance;
}

}  // namespace

std::string_view groupName(Group group) {
  for (const auto& [name, value] : kGroupNames) {
    if (value == group) return name;
  }
  return "unknown";
}

std::span<const SymbolInfo> allSymbols() {
  return inventory().symbols;
}

const SymbolInfo* symbolByCode(char32_t code) {
  const Inventory& table = inventory();
  int index = 0;
  if (code >= 0xE000 && code < 0xE100) {
    index = table.byPrivateCode[code - 0xE000];
  } else if (code < 0x80) {
    index = table.byAsciiCode[code];
  }
  return index > 0 ? &table.symbols[static_cast<std::size_t>(index - 1)] : nullptr;
}

const SymbolInfo* symbolByName(std::string_view name) {
  const auto& byName = inventory().byName;
  const auto found =
      std::lower_bound(byName.begin(), byName.end(), name,
                       [](const auto& entry, std::string_view key) { return entry.first < key; });
  if (found == byName.end() || found->first != name) return nullptr;
  return &inventory().symbols[found->second];
}

}  // namespace signwright::hamnosys
