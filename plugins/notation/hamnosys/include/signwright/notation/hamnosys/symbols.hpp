#pragma once
// The HamNoSys 4 symbol inventory: every symbol's TeX name ("hamflathand"), SiGML element name
// ("hamfinger23" where the TeX name spells digits out), code point (U+E000..U+E0F1 and a few ASCII
// characters) and group. The table is read out of hamnosys.sty (HamNoSys4TeX, vendored unmodified)
// at build time; the groups come from data/hamnosys_groups.json.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "signwright/kernel/utf8.hpp"

namespace signwright::hamnosys {

enum class Group : std::uint8_t {
  HandShape = 1,
  Thumb,
  Bending,
  ExtendedFinger,
  Palm,
  Location,
  LocationSide,
  Coreference,
  ArmLocation,
  FingerPart,
  WristPart,
  StraightMove,
  CircularMove,
  WristMove,
  Replace,
  CrossMove,
  NoMotion,
  Clock,
  Arc,
  Wave,
  Ellipse,
  SizeChange,
  Size,
  Manner,
  Contact,
  Repetition,
  Bracket,
  Between,
  Plus,
  Symmetry,
  Hand,
  Etc,
  OrientationRelative,
  Meta,
  Punctuation,
  Alternative,
};
// The group's name in data/hamnosys_groups.json ("handShape" is "handshape").
std::string_view groupName(Group group);

struct SymbolInfo {
  std::string_view name;       // TeX name: "hamfingertwothree"
  std::string_view sigmlName;  // SiGML element name: "hamfinger23"
  char32_t code = 0;
  Group group = Group::Meta;
  std::string_view groupDescription;
};

// Every symbol, in the order of hamnosys.sty.
std::span<const SymbolInfo> allSymbols();
const SymbolInfo* symbolByCode(char32_t code);
// By TeX or SiGML name.
const SymbolInfo* symbolByName(std::string_view name);

// Well-known code points used by the parser and the bridge to postures.
namespace code {
inline constexpr char32_t kFist = 0xE000;
inline constexpr char32_t kFlatHand = 0xE001;
inline constexpr char32_t kThumbAcross = 0xE00D;
inline constexpr char32_t kExtFingerU = 0xE020;
inline constexpr char32_t kExtFingerO = 0xE029;
inline constexpr char32_t kPalmD = 0xE03C;
inline constexpr char32_t kPalmL = 0xE03E;
inline constexpr char32_t kNeutralSpace = 0xE05F;
inline constexpr char32_t kReplace = 0xE0AA;
inline constexpr char32_t kSeqBegin = 0xE0E0;
inline constexpr char32_t kSeqEnd = 0xE0E1;
inline constexpr char32_t kParBegin = 0xE0E2;
inline constexpr char32_t kParEnd = 0xE0E3;
inline constexpr char32_t kFusionBegin = 0xE0E4;
inline constexpr char32_t kFusionEnd = 0xE0E5;
inline constexpr char32_t kBetween = 0xE0E6;
inline constexpr char32_t kPlus = 0xE0E7;
inline constexpr char32_t kSymmPar = 0xE0E8;
inline constexpr char32_t kSymmLr = 0xE0E9;
inline constexpr char32_t kNonDominant = 0xE0EA;
inline constexpr char32_t kOriRelative = 0xE0ED;
inline constexpr char32_t kAltBegin = 0x7B;
inline constexpr char32_t kAltSeparator = 0x7C;
inline constexpr char32_t kAltEnd = 0x7D;
}  // namespace code

// UTF-8 of a code point (the kernel's encoder).
using signwright::appendUtf8;

}  // namespace signwright::hamnosys
