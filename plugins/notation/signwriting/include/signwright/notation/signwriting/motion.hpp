#pragma once
// SignWriting and postures. Hand symbols (ISWA hand category) carry the hand shape in their base
// (the lexicon's "signwriting" code of a hand configuration is a key; its base decides; a base no
// configuration has seeds the ISWA 2010 table's shape, hand_shapes.hpp), the palm in their fill
// and the finger direction in their rotation:
//   fill 0/1/2   hand in the wall plane, palm toward the signer / side on / away from the signer;
//   fill 3/4/5   hand in the floor plane, palm up / side on / down;
//   rotation     0-7 a right hand, turned counterclockwise from fingers up (wall plane) or away
//                (floor plane) in steps of 45 degrees as the signer sees it, palm and fingers
//                together (side on at rotation 0: the palm faces the midline); 8-f the left hand,
//                the right hand's mirror image.
// Location is where the hand is drawn relative to a head symbol (ISWA head category); a sign
// without one is signed in neutral space. A contact symbol (touch, grasp, strike, brush, rub: bases
// 205-213) is contact; straight arrows (wall plane single 22a-22d, double 22f and triple 234, floor
// plane single 265-268, double 26a and triple 26f) are straight movements, turned like fingers, as
// long as their size; diagonal arrows (away 255-258, toward 259-25c) add the movement away from or
// toward the signer to their wall-plane direction; arm circles (wall plane 2e3-2e6, floor plane
// 2e7-2ec) and wrist circles (2ed-2f0) are circular movements in that plane; wrist flexes,
// rotations and shaking are wrist movements. The other movement symbols and the face symbols are
// listed in the description's notes. A second symbol of the dominant hand is the orientation it
// turns to; a sign with a left hand only is seeded as its mirror image on the right hand. A sign
// text (signs separated by spaces: a compound) seeds its first sign. The offsets
// of the locations are Signwright's convention for writing and reading
// (motion/signwriting_motion.cpp), so a transcription reads back to the same location.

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
