#pragma once
// Gestural SiGML, the XML form of HamNoSys that JASigning animates and that sign language
// dictionaries publish (Elliott, Glauert, Kennaway, Marshall, Safar: "Linguistic modelling and
// language-processing technologies for Avatar-based sign language presentation", UAIS 2008; the
// ViSiCAST/eSIGN gestural SiGML DTD):
//
//   <sigml>
//     <hamgestural_sign gloss="I">
//       <sign_nonmanual> <mouthing_tier> <mouth_picture picture="aI"/> </mouthing_tier>
//       </sign_nonmanual>
//       <sign_manual both_hands="true" lr_symm="true">
//         <handconfig handshape="finger2" thumbpos="across"/>
//         <handconfig extfidir="il" palmor="r"/>
//         <location_bodyarm location="chest" contact="touch"/>
//         <rpt_motion repetition="fromstart"> <directedmotion direction="o" size="small"/>
//         </rpt_motion>
//       </sign_manual>
//     </hamgestural_sign>
//   </sigml>
//
// parseSigml (sigml.hpp) reads such a sign into the HamNoSys symbols the manual part stands for,
// in the order HamNoSys writes them, so that it takes the text's path from there (parseTokens,
// seeding, conversion). Each symbol points at the element it came from. The reading, element by
// element (values are HamNoSys names without "ham"; SiGML spells digits):
//
//   sign_manual        nondominant -> hamnondominant; both_hands -> hamsymmpar, with lr_symm
//                      hamsymmlr; outofphase -> hamalternatingmotion. A sign_manual of
//                      sign_manuals (a compound) reads as one sign per part.
//   handconfig         handshape (flat = hamflathand, cee12open = hamceeopen), thumbpos
//                      (out, across, opposed = hamthumbopenmod), ceeopening (tight = across,
//                      slack = opposed), mainbend (bent = hamfingerstraightmod, round =
//                      hamfingerbendmod, hooked, dblbent, dblhooked), specialfingers and bend1..5
//                      (finger details), contactpair with contactkind (finger, part, finger:
//                      "12" "nail" is hamthumb hamfingernail hamindexfinger), second_*
//                      (hambetween), extfidir and palmor (the 18 and 8
//                      directions; a three-letter direction is the first two hambetween the last
//                      two), rel_palmor (hamorirelative); split_handconfig gives each hand its own
//                      values: [ dominant hamplus non-dominant ]
//   location_bodyarm   location, side (left_* before the location, right_* after: hamlrbeside,
//                      hamlrat), second_location (hambetween), contact (touch, close,
//                      armextended, ...); a location_hand inside is the part of the hand there
//   location_hand      digits (hamthumb .. hampinky), location (tip, nail, pad, midjoint, base,
//                      side; palm, handback, thumbside, pinkyside, wristback, thumbball), side
//   handconstellation  [ hand location hamplus hand location ] contact [body location]
//   split_location     [ location hamplus location ]
//   directedmotion     direction, second_direction, size, curve (hamarc*), curve_size,
//                      zigzag_style (zigzag, wavy), zigzag_size, ellipse_direction, incrdecr
//                      (hamincreasing, hamdecreasing) and incrdecr_size, and the manners fast,
//                      slow, tense, rest, halt (="true", or manner="fast")
//   circularmotion     axis (hamcircle*), second_axis, start and end (hamclock*), clockplus
//                      (hamclockfull), size, ellipse_direction, manners
//   wristmotion        motion (nodding, swinging, twisting, stircw, stirccw), size, manners
//   fingerplay         hamfingerplay;  nomotion: hamnomotion
//   tgt_motion         a movement, then changeposture with the new handconfig (hamreplace; a
//                      new palm alone keeps the finger direction and the other way round, as
//                      HamNoSys writes both), and/or the location it ends at
//   par_motion         [ .. ];  seq_motion [[ .. ]] (fused: the fusion brackets);
//   split_motion       [ dominant hamplus non-dominant ];  rpt_motion: its movement, then
//                      repetition and second_repetition (fromstart, fromstart_several, continue,
//                      continue_several, reverse), repetition_incrdecr(_size) and
//                      repetition_baseshift (a straight move)
//
// What HamNoSys has no symbol for (a speed, holdover, a palmar or dorsal side of most hand parts,
// oi_symm and ud_symm, ...) is left out and named in the sign's notes. An element or value that
// is not gestural SiGML is an error with its offset.
//
// The non-manual tiers (sign_nonmanual) are kept. A tier whose every child has an H-SiGML
// element is held as those elements (mouthing_tier's mouth_picture and mouth_gesture as
// hnm_mouthpicture picture= and hnm_mouthgesture tag=; facialexpr_tier's eye_brows, eye_lids,
// nose; eyegaze_tier's eye_gaze; head_tier, body_tier, shoulder_tier and extra_tier's
// head_movement, body_movement, shoulder_movement, extra_movement as hnm_eyebrows, hnm_eyelids,
// hnm_nose, hnm_eyegaze, hnm_head, hnm_body, hnm_shoulder, hnm_extra with tag= their movement),
// other attributes (speed, amount, ...) kept on them; a tier with groups (*_par) or other
// elements is held as written. So H-SiGML and gestural SiGML convert into each other, and a
// gestural sign read and written again says the same.

#include <string>

#include "signwright/kernel/result.hpp"
#include "signwright/notation/hamnosys/sigml.hpp"

namespace signwright::hamnosys {

// The document as gestural SiGML, indented, with an XML declaration; a sign's manual symbols
// are parsed (the error names the sign and what cannot be written: an alternative, a crossing
// movement, a lone manner).
Result<std::string> writeGesturalSigml(const SigmlDocument& document);

// The sign_nonmanual tiers of hnm_* elements (and tiers kept as written), and back.
XmlElement gesturalNonManual(const std::vector<XmlElement>& nonManual);
std::vector<XmlElement> nonManualFromGestural(const XmlElement& signNonManual);

}  // namespace signwright::hamnosys
