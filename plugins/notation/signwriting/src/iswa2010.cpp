#include "signwright/notation/signwriting/iswa2010.hpp"

#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace signwright::signwriting {
namespace detail {
std::string_view iswa2010JsonText();  // generated from data/iswa2010.json
}

namespace {

constexpr std::size_t kIdCount = 1 + (kLastBase - kFirstBase + 1) * 96;

struct Table {
  std::array<std::uint64_t, (kIdCount + 63) / 64> bits{};
  std::size_t count = 0;

  bool has(std::uint16_t id) const { return (bits[id >> 6] >> (id & 63)) & 1u; }
};

// The table is part of the program: a malformed one is a build defect, found by the first test.
Table readTable() {
  Table table;
  const auto document = nlohmann::json::parse(detail::iswa2010JsonText());
  for (const auto& row : document.at("bases")) {
    const auto base =
        static_cast<std::uint16_t>(std::stoul(row.at(0).get<std::string>(), nullptr, 16));
    const std::string masks = row.at(1).get<std::string>();
    for (std::uint8_t fill = 0; fill < 6; ++fill) {
      const auto mask =
          static_cast<std::uint16_t>(std::stoul(masks.substr(fill * 5u, 4), nullptr, 16));
      for (std::uint8_t rotation = 0; rotation < 16; ++rotation) {
        if (!((mask >> rotation) & 1u)) continue;
        const std::uint16_t id = SymbolKey{base, fill, rotation}.id();
        table.bits[id >> 6] |= std::uint64_t{1} << (id & 63);
        ++table.count;
      }
    }
  }
  if (table.count != document.at("symbolCount").get<std::size_t>()) std::abort();
  return table;
}

const Table& table() {
  static const Table instance = readTable();
  return instance;
}

}  // namespace

bool isIswa2010(SymbolKey key) {
  if (key.base < kFirstBase || key.base > kLastBase || key.fill > 5 || key.rotation > 15)
    return false;
  return table().has(key.id());
}

bool isIswa2010Base(std::uint16_t base) {
  if (base < kFirstBase || base > kLastBase) return false;
  for (std::uint8_t fill = 0; fill < 6; ++fill) {
    for (std::uint8_t rotation = 0; rotation < 16; ++rotation) {
      if (table().has(SymbolKey{base, fill, rotation}.id())) return true;
    }
  }
  return false;
}

std::vector<SymbolKey> iswa2010Keys() {
  std::vector<SymbolKey> keys;
  keys.reserve(table().count);
  for (std::uint16_t id = 1; id < kIdCount; ++id) {
    if (table().has(id)) keys.push_back(SymbolKey::fromId(id));
  }
  return keys;
}

}  // namespace signwright::signwriting
