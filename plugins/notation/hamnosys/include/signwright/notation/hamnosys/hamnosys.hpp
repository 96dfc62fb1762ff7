#pragma once
// HamNoSys 4 strings as structure. A manual sign is written, in this order:
//
//   [symmetry]  hand shape  orientation  [location]  actions...
//
//   symmetry     hamsymmpar | hamsymmlr (+ hamalternatingmotion, hamnonipsi), or hamnondominant
//   hand shape   a basic shape (hamfist .. hamceeopen) with thumb (hamthumbacrossmod ..) and
//                bending (hamfingerbendmod ..) modifiers and finger details (hamindexfinger ..);
//                "a hambetween b" for a shape in between; [ dominant hamplus non-dominant ] for two
//   orientation  an extended finger direction (hamextfingeru ..), optionally hamorirelative, and a
//                palm orientation (hampalmu ..), each optionally "a hambetween b"; [ .. hamplus ..
//                ]
//   location     an optional side (hamlrbeside, hamlrat), a place on the head, body, arm or hand
//                (hamchest, hamneutralspace, hamindexfinger hamfingertip, ..), optionally
//                "a hambetween b", and a contact (hamtouch, hamclose, ..); [ .. hamplus .. ]
//   actions      straight (hammoveu ..) with arcs, waves, sizes and manners; circular (hamcircleo
//                ..) with clock positions and ellipses; wrist movements (hamnodding ..); a target
//                location or contact; hamreplace with a new hand shape or orientation;
//                hamnomotion; repetitions (hamrepeatfromstart ..); sequence [[ .. ]], simultaneity
//                [ .. ] (with hamplus for the two hands) and fusion brackets; { a | b }
//                alternatives
//
// after T. Hanke, "HamNoSys — representing sign language data in language resources and language
// processing contexts" (LREC 2004 workshop) and the HamNoSys 4 symbol set. Errors give the byte
// offset of the first symbol that does not fit and why.
//
// As dictionaries write it (docs/notation.md, "As dictionaries write it"), also: two-handed
// brackets without hamplus, and [ shape orientation hamplus shape orientation ]; symmetry
// operators followed by the modifiers they hold for; the palm left out, two directions side by
// side; [ part hamplus part ] contact (hand constellations) and places touched in turn; hamreplace
// with any subset of shape, finger direction and palm; repetitions at a bracket's start; hamplus
// between whole signs (a compound: `parts`). What is unusual but readable is a warning
// (ManualSign::warnings), not an error.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/notation/hamnosys/symbols.hpp"

namespace signwright::hamnosys {

// One symbol of a text: its code point and its bytes.
struct Token {
  char32_t code = 0;
  std::size_t offset = 0;
  std::size_t length = 0;
};

struct HandShape {
  char32_t base = 0;  // hamfist .. hamceeopen
  char32_t thumb = 0;
  char32_t bending = 0;
  std::vector<char32_t> details;  // fingers and their modifiers, as written
};

// One value, or two with hambetween.
struct HandShapeValue {
  HandShape shape;
  std::optional<HandShape> between;
};

// Either part may be left out (0) where HamNoSys lets it follow: in a replacement only what changes
// is written, and after the initial extended finger direction the palm may be left out.
struct Orientation {
  char32_t extendedFinger = 0;
  char32_t extendedFingerBetween = 0;
  // A second direction written right after the first: the direction half way between the two
  // (hamextfingeruo hamextfingerol).
  char32_t extendedFingerCombined = 0;
  bool relative = false;  // hamorirelative
  char32_t palm = 0;
  char32_t palmBetween = 0;
  char32_t palmCombined = 0;
};

struct Location {
  char32_t side = 0;              // hamlrbeside, hamlrat
  std::vector<char32_t> places;   // hamchest, or hamindexfinger hamfingertip ...
  std::vector<char32_t> between;  // the second place of "a hambetween b"
  char32_t contact = 0;           // hamtouch, hamclose, ...
  // Contact symbols after the first (hamlrat hamarmextended), and size modifiers of the location.
  std::vector<char32_t> modifiers;
  // Inside a two-handed location bracket: [[ contact place ... ]] after the place, the places
  // touched in turn.
  std::vector<Location> then;
};

// The dominant hand's value, and the non-dominant hand's when written as [ a hamplus b ].
// `plus` is false when the two values stand side by side in the bracket without hamplus, as
// dictionaries also write them. For locations, `contact` is a contact written after the bracket:
// the two hands' parts touching or close to each other (a hand constellation).
template <typename T>
struct Hands {
  T dominant;
  std::optional<T> nonDominant;
  bool plus = true;
  char32_t contact = 0;
};

enum class ActionKind : std::uint8_t {
  Straight = 1,
  Circular,
  Wrist,
  Cross,
  Target,  // a location and/or contact the hands go to
  Replace,
  NoMotion,
  Manner,      // a lone manner (hamrest, hamhalt, ...)
  Repetition,  // applies to what comes before it
  Sequence,
  Simultaneous,
  Fusion,
  Alternatives,
};
std::string_view actionKindName(ActionKind kind);  // "straight", "circular", ...

struct Action {
  ActionKind kind = ActionKind::Straight;
  std::vector<char32_t> symbols;  // the action's own symbols (movement and modifiers)
  std::optional<Hands<Location>> target;
  // Replace: the new values.
  std::optional<Hands<HandShapeValue>> handShape;
  std::optional<Hands<Orientation>> orientation;
  // Brackets: the actions inside; for Simultaneous with hamplus, `second` holds the other hand's.
  std::vector<Action> children;
  std::vector<Action> second;
  bool hasPlus = false;
};

struct SyntaxError {
  std::size_t offset = 0;
  std::size_t length = 1;
  std::string reason;
};

struct ManualSign {
  // Marks before the sign: the version (hamversionfourzero), hammime (the sign is mimed, not
  // signed: a non-manual reading of the whole).
  std::vector<char32_t> marks;
  char32_t symmetry = 0;  // hamsymmpar, hamsymmlr, or hamnondominant
  // What follows the symmetry operator: hamalternatingmotion, hamnonipsi, and the modifiers that
  // say what the symmetry holds for (hamfingerstraightmod, hamlargemod, ...); hamnondominant
  // when it is written with a symmetry operator.
  std::vector<char32_t> symmetryModifiers;
  Hands<HandShapeValue> handShape;
  Hands<Orientation> orientation;
  std::optional<Hands<Location>> location;
  std::vector<Action> actions;
  std::vector<Token> tokens;  // every symbol, in order
  // What is unusual but readable (a symbol written twice, a value in an unusual place), in order;
  // the same structure as an error.
  std::vector<SyntaxError> warnings;
  // The signs after a hamplus between whole signs (a compound), each done after the one before.
  // Their tokens and warnings are this sign's.
  std::vector<ManualSign> parts;
};

// How HamNoSys is written down.
enum class Encoding : std::uint8_t {
  Unicode = 1,  // the code points, UTF-8
  Names = 2,    // TeX or SiGML names separated by commas or spaces ("hamflathand,hampalml")
};

// The symbols of a text; Names is detected when the text starts with "ham".
std::optional<SyntaxError> tokenize(std::string_view text, std::vector<Token>& tokens,
                                    Encoding* encoding = nullptr);
// A manual sign (tokenize + the grammar above).
std::optional<SyntaxError> parseManual(std::string_view text, ManualSign& sign,
                                       Encoding* encoding = nullptr);
std::optional<SyntaxError> parseTokens(const std::vector<Token>& tokens, std::size_t textSize,
                                       ManualSign& sign);

// Code points as text.
std::string formatCodes(const std::vector<char32_t>& codes, Encoding encoding);
std::string formatTokens(const std::vector<Token>& tokens, Encoding encoding);

// The structure as JSON (symbol names), without "format".
nlohmann::ordered_json manualToJson(const ManualSign& sign);
// The name of a code point ("hamflathand"), or "U+XXXX" for none.
std::string nameOf(char32_t code);

}  // namespace signwright::hamnosys
