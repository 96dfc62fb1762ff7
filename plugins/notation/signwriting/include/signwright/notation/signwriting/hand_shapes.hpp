#pragma once
// Every ISWA 2010 hand base symbol (bases 100..204) as a hand shape: the finger states of
// data/iswa2010_hands.json (each finger extended, angled, hinged, curved, rounded, clawed, hooked,
// knuckle, curled or closed; spread or not; index and middle crossed; the thumb's state and the
// finger tip it touches) made into a right hand's joint angles, then solved by the kernel's hand
// constraint solver so that the shape is one the hand can take. The seed uses it when no hand
// configuration of the lexicon has a symbol's base as its code (the lexicon's codes come first).
// docs/notation.md, "SignWriting hand shapes".

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::signwriting {

inline constexpr std::uint16_t kFirstHandBase = 0x100;
inline constexpr std::uint16_t kLastHandBase = 0x204;
inline constexpr std::size_t kHandBaseCount = kLastHandBase - kFirstHandBase + 1;  // 261

struct IswaHandShape {
  std::uint16_t base = 0;      // 0x100 .. 0x204
  std::string iswaId;          // the ISWA 2010 symbol ID, "01-01-001-01"
  std::string name;            // the chart's name, "Hand-Fist Index"
  HandConfiguration angles{};  // a right hand, degrees, a fixed point of the solver
  ThumbContacts contacts = 0;  // the finger tip the thumb tip touches, if any
};

// Solves a right hand in place with the kernel's hand constraint solver (every default group) and
// the thumb contacts; false when the solver refuses it (a joint angle that is not finite).
bool solveHandShape(HandConfiguration& angles, ThumbContacts contacts);

// Reads a "signwright.iswa-hands/1" document: every hand base once, in order, each finger and
// thumb state one the document defines. Errors name the JSON path ("hands[3].ring: ...").
Result<std::vector<IswaHandShape>> parseIswaHandShapes(std::string_view json);

// The bundled table (data/iswa2010_hands.json), read and solved on first use; all 261 bases.
std::span<const IswaHandShape> iswaHandShapes();
// The shape of a hand base, or nullptr when `base` is not 0x100 .. 0x204.
const IswaHandShape* iswaHandShape(std::uint16_t base);

}  // namespace signwright::signwriting
