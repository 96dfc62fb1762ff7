#pragma once
// H-SiGML, the XML form of HamNoSys that SiGML players (JASigning, the ViSiCAST/eSIGN avatars)
// read:
//
//   <sigml>
//     <hns_sign gloss="HOUSE">
//       <hamnosys_nonmanual> <hnm_mouthpicture picture="haUs"/> </hamnosys_nonmanual>
//       <hamnosys_manual> <hamflathand/> <hamextfingeru/> <hampalmd/> ... </hamnosys_manual>
//     </hns_sign>
//   </sigml>
//
// Each manual symbol is an empty element named like the symbol (SiGML spells digits:
// hamfinger23). Non-manual elements are kept as written (name, attributes, children), so a
// document read and written again says the same. Errors give the byte offset into the XML.
//
// A <sigml> document may also hold gestural SiGML signs (<hamgestural_sign>, the form JASigning
// animates): parseSigml reads them into the same HamNoSys symbols (gestural_sigml.hpp says how),
// and writeGesturalSigml writes any sign in that form.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "signwright/kernel/result.hpp"
#include "signwright/notation/hamnosys/hamnosys.hpp"

namespace signwright::hamnosys {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlElement> children;
  std::string text;  // character data, trimmed
  friend bool operator==(const XmlElement&, const XmlElement&) = default;
};

// The XML form a sign was read from.
enum class SigmlForm : std::uint8_t {
  Hns = 1,       // <hns_sign>: HamNoSys symbols as elements
  Gestural = 2,  // <hamgestural_sign>: handconfig, location_bodyarm, directedmotion, ...
};

struct SigmlSign {
  std::string gloss;
  bool hasNonManual = false;
  // H-SiGML's hnm_* elements; a gestural sign's tiers as hnm_* elements where H-SiGML has one
  // for each of a tier's children, other tiers as written (gestural_sigml.hpp).
  std::vector<XmlElement> nonManual;
  std::vector<Token> manual;  // offsets and lengths point at the elements in the XML text
  SigmlForm form = SigmlForm::Hns;
  // Gestural SiGML: a <sign_manual> of several <sign_manual>s (a compound) reads as one sign per
  // part, numbered from 1; 0 for a sign of one part.
  int compoundPart = 0;
  // Gestural SiGML: what the HamNoSys symbols could not hold (an attribute left out, and why).
  std::vector<std::string> notes;
};

struct SigmlDocument {
  std::vector<SigmlSign> signs;
};

// True when the text looks like XML (its first non-blank character is '<').
bool looksLikeXml(std::string_view text);

std::optional<SyntaxError> parseSigml(std::string_view text, SigmlDocument& document);
// Indented, with an XML declaration; manual symbols by their SiGML names.
std::string writeSigml(const SigmlDocument& document);

// A sign as JSON, one of the "signs" of the plugin's documents (signwright.notation.hamnosys/1):
// {"gloss", "nonManual" (its elements as {"element", "attributes", "children", "text"}, or null
// without), "manual" (manualToJson)}, and for a gestural sign its "compoundPart" when it is part
// of a compound and its "notes" when there are (the document's encoding says the form). Plain
// HamNoSys is one sign without gloss or non-manual part.
nlohmann::ordered_json signToJson(const SigmlSign& sign, const ManualSign& manual);
// The signs signToJson could have made, read back (manual symbols from "manual"."symbols" by
// name); the error names the path of what is wrong ("signs[0].manual.symbols[2]: ..."). A value of
// the wrong JSON type throws nlohmann::json's exception.
Result<SigmlDocument> signsFromJson(const nlohmann::ordered_json& signs);

}  // namespace signwright::hamnosys
