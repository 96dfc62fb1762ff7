#pragma once
// HamNoSys and postures: a HamNoSys sign read into the shared phonological description (for
// seeding), and a description written as HamNoSys (for transcribing).
//
// Hand shape: the symbols of the hand shape (base, thumb, bending, finger details) are the
// lexicon's "hamnosys" code of a hand configuration. Orientation: the extended finger direction
// is one of the 18 HamNoSys directions (u d l r o i and their diagonals); the palm faces one of 8
// directions around the finger axis, u ur r dr d dl l ul, read as body directions projected onto
// the plane perpendicular to the fingers (when the fingers point up or down, u means out and d in).
// Location: one HamNoSys location symbol per body location (several read into one, e.g.
// hamshoulders and hamshouldertop both mean the shoulder); hamtouch, haminterlock and hambrushing
// mean contact. Movements: straight moves in 18 directions, circles, wrist movements, a contact
// target, repetitions.

#include <string>
#include <string_view>

#include "signwright/notation/bridge/phonology.hpp"
#include "signwright/notation/hamnosys/hamnosys.hpp"

namespace signwright::hamnosys {

// Reads HamNoSys (Unicode, names or SiGML: the first sign) into a description.
Result<notation::SignDescription> describe(std::string_view text,
                                           const notation::HandShapeCatalog& catalog);
// Writes a description as HamNoSys in `encoding`.
Result<std::string> write(const notation::SignDescription& description, Encoding encoding);

// The location of a location symbol, and the symbol of a location.
std::optional<notation::BodyLocation> locationOfSymbol(char32_t code);
char32_t symbolOfLocation(notation::BodyLocation location);

}  // namespace signwright::hamnosys
