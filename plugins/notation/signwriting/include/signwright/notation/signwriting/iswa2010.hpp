#pragma once
// The International SignWriting Alphabet 2010: which symbol keys exist. The table is review data in
// data/iswa2010.json (derived from the Sutton SignWriting font, tools/derive_iswa2010.mjs),
// embedded at build time and read once into a bit set.

#include <cstddef>
#include <vector>

#include "signwright/notation/signwriting/formal_signwriting.hpp"

namespace signwright::signwriting {

inline constexpr std::size_t kIswa2010SymbolCount = 37811;

// True for the 37,811 keys of ISWA 2010 (never for the null symbol).
bool isIswa2010(SymbolKey key);
// True when some fill and rotation of `base` exist.
bool isIswa2010Base(std::uint16_t base);
// Every key of the set, in id order.
std::vector<SymbolKey> iswa2010Keys();

}  // namespace signwright::signwriting
