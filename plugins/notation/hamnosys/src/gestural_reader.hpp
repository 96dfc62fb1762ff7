#pragma once
// The gestural SiGML reader parseSigml calls for each <hamgestural_sign> (gestural_sigml.hpp
// describes the reading).

#include <optional>
#include <vector>

#include "signwright/notation/hamnosys/sigml.hpp"
#include "xml.hpp"

namespace signwright::hamnosys {

// Appends the sign (a compound: one sign per part); the error points into the XML.
std::optional<SyntaxError> readGesturalSign(const xml::Node& sign, std::vector<SigmlSign>& signs);

}  // namespace signwright::hamnosys
