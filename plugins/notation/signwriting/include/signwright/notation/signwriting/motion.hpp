#pragma once
// SignWriting and postures. Hand symbols (ISWA hand category) carry the hand shape in their base
// (the lexicon's "signwriting" code of a hand configuration is a key; its base decides), the palm
// in their fill and the finger direction in their rotation:
//   fill 0/1/2   hand in the wall plane, palm toward the signer / side on / away from the signer;
//   fill 3/4/5   hand in the floor plane, palm up / side on / down;
//   rotation     0-7 a right hand, fingers turned counterclockwise from up (wall plane) or from
//                away (floor plane) in steps of 45 degrees, as the signer sees them; 8-f the left
//                hand, turned clockwise.
// Location is where the hand is drawn relative to a head symbol (ISWA head category); a sign
// without one is signed in neutral space. A touch symbol (bases 205-20e) is contact; straight
// arrows (wall plane single 22a-22d and double 22f, floor plane single 265-268 and double 26a) are
// straight movements, turned like fingers; diagonal arrows (away 255-258, toward 259-25c) add
// the movement away from or toward the signer to their wall-plane direction; arm circles (wall
// plane 2e3-2e6, floor plane 2e7-2ec) are circular movements in that plane. A second symbol of the
// dominant hand is the orientation it turns to. A sign text (signs separated by spaces: a compound)
// seeds its first sign. The offsets of the locations are Signwright's convention for writing and
// reading (motion/signwriting_motion.cpp), so a transcription reads back to the same location.

#include <string>
#include <string_view>

#include "signwright/notation/bridge/phonology.hpp"
#include "signwright/notation/signwriting/formal_signwriting.hpp"

namespace signwright::signwriting {

Result<notation::SignDescription> describe(std::string_view text,
                                           const notation::HandShapeCatalog& catalog);
// An FSW (or SWU) sign with a sort prefix.
Result<std::string> write(const notation::SignDescription& description, Encoding encoding);

// The hand symbol for a hand shape key, a palm normal and a finger direction (the fill and
// rotation nearest to them that ISWA 2010 has for the base).
SymbolKey handSymbol(SymbolKey shape, glm::vec3 palmNormal, glm::vec3 fingerDirection, Side side);
// The palm normal and finger direction a hand symbol shows.
void handOrientation(SymbolKey key, glm::vec3& palmNormal, glm::vec3& fingerDirection);

}  // namespace signwright::signwriting
