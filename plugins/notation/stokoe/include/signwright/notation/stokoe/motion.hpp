#pragma once
// ASCII-Stokoe and postures. The tab's location word (data/stokoe_symbols.json) names the body
// location; the dez letter with its diacritics is the lexicon's "stokoe" code of a hand
// configuration; the orientation marks set the palm (t toward the signer, f away, a up, b down,
// < toward the other side, > toward the own side) and the fingers (^ up, v down); the sig's
// direction symbols become straight movements, @ a circle, s b w n wrist movements, x in the first
// group contact at the start and later a contact movement. A base hand as tab places the
// non-dominant hand, with its dez, in neutral space.

#include <string>
#include <string_view>

#include "signwright/notation/bridge/phonology.hpp"
#include "signwright/notation/stokoe/stokoe.hpp"

namespace signwright::stokoe {

Result<notation::SignDescription> describe(std::string_view text,
                                           const notation::HandShapeCatalog& catalog);
Result<std::string> write(const notation::SignDescription& description);

// The tab written for a body location ("" for neutral space, the zero tab).
std::string tabOfLocation(notation::BodyLocation location);

}  // namespace signwright::stokoe
