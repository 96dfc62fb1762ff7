#include "signwright/notation/hamnosys/hamnosys.hpp"

#include <array>
#include <cstdio>
#include <functional>

namespace signwright::hamnosys {
namespace {

// hamcross (HamNoSys 4, U+E0D3): a contact symbol that inside a hand shape crosses fingers.
constexpr char32_t kCrossCode = 0xE0D3;
constexpr char32_t kAlternating = 0xE0DD;  // hamalternatingmotion
constexpr char32_t kNonIpsi = 0xE0EB;      // hamnonipsi

std::string hexCode(char32_t code) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "U+%04X", static_cast<unsigned>(code));
  return buffer;
}

bool isSeparator(char c) {
  return c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool isLocationStart(Group group) {
  return group == Group::Location || group == Group::LocationSide || group == Group::ArmLocation ||
         group == Group::FingerPart || group == Group::WristPart || group == Group::Contact;
}
bool isPlace(Group group) {
  return group == Group::Location || group == Group::ArmLocation || group == Group::FingerPart ||
         group == Group::WristPart;
}
bool isMovementModifier(Group group) {
  return group == Group::Arc || group == Group::Wave || group == Group::Size ||
         group == Group::SizeChange || group == Group::Manner || group == Group::Ellipse ||
         group == Group::Clock || group == Group::Etc || group == Group::Coreference;
}

// The group of each code point, looked up once: the parser asks for groups several times per
// symbol (a fifth of its time went to the symbol table's look-up).
struct GroupTable {
  std::array<Group, 0x100> privateUse{};
  std::array<Group, 0x80> ascii{};
  GroupTable() {
    privateUse.fill(Group::Meta);
    ascii.fill(Group::Meta);
    for (const SymbolInfo& info : allSymbols()) {
      if (info.code >= 0xE000 && info.code < 0xE100) privateUse[info.code - 0xE000] = info.group;
      if (info.code < 0x80) ascii[info.code] = info.group;
    }
  }
};
// Built when the library is loaded (allSymbols() builds its own table on first use).
const GroupTable kGroups;
// What symbolByCode(code)->group gives, Meta for no symbol.
inline Group groupOf(char32_t code) {
  if (code >= 0xE000 && code < 0xE100) return kGroups.privateUse[code - 0xE000];
  return code < 0x80 ? kGroups.ascii[code] : Group::Meta;
}

// The deepest nesting of movement brackets read (a limit, not a figure of any dictionary).
constexpr int kMaxBracketDepth = 64;

class Parser {
 public:
  Parser(const std::vector<Token>& tokens, std::size_t textSize)
      : tokens_(tokens), textSize_(textSize) {}

  // `tokens_` may be `sign.tokens` itself (parseManual tokenizes into it).
  // The sign's vectors keep their capacity from an earlier parse (a corpus parsed sign after sign
  // into one ManualSign allocates less).
  std::optional<SyntaxError> parse(ManualSign& sign) {
    std::vector<Token> tokens = std::move(sign.tokens);
    std::vector<Action> actions = std::move(sign.actions);
    actions.clear();
    sign = ManualSign{};
    sign.tokens = std::move(tokens);
    sign.actions = std::move(actions);
    if (&tokens_ != &sign.tokens) sign.tokens.assign(tokens_.begin(), tokens_.end());
    warnings_ = &sign.warnings;
    skipPunctuation();
    if (atEnd()) return SyntaxError{0, 0, "the text is empty: a sign starts with a hand shape"};
    if (!readPart(sign)) return error_;
    // hamplus between whole signs (the Dicta-Sign GSL lexicon writes compounds so): each part
    // after it is a sign of its own, done after the first.
    while (code() == code::kPlus) {
      warnAt(i_,
             "hamplus between whole signs: read as the parts of a compound, one after the other");
      ++i_;
      ManualSign part;
      if (!readPart(part)) return error_;
      sign.parts.push_back(std::move(part));
    }
    return std::nullopt;
  }

 private:
  // Symmetry, hand shape, orientation, location and actions, up to the end or a hamplus between
  // whole signs.
  bool readPart(ManualSign& sign) {
    readPrefix(sign);
    if (!readHandConfiguration(sign)) return false;
    skipPunctuation();
    if (!atEnd() && startsLocation()) {
      Hands<Location> location;
      if (!readLocationHands(location)) return false;
      sign.location = std::move(location);
    }
    return readActions(sign.actions, 0, sign.location.has_value());
  }

  bool atEnd() const { return i_ >= tokens_.size(); }
  char32_t code(std::size_t ahead = 0) const {
    return i_ + ahead < tokens_.size() ? tokens_[i_ + ahead].code : 0;
  }
  Group group(std::size_t ahead = 0) const { return groupOf(code(ahead)); }
  bool is(Group wanted, std::size_t ahead = 0) const {
    return i_ + ahead < tokens_.size() && group(ahead) == wanted;
  }
  std::string currentName() const { return atEnd() ? "the end" : nameOf(code()); }

  bool fail(std::string reason) {
    if (atEnd()) {
      error_ = SyntaxError{textSize_, 0, std::move(reason)};
    } else {
      error_ = SyntaxError{tokens_[i_].offset, tokens_[i_].length, std::move(reason)};
    }
    return false;
  }
  bool failAt(std::size_t token, std::string reason) {
    error_ = SyntaxError{tokens_[token].offset, tokens_[token].length, std::move(reason)};
    return false;
  }
  void warnAt(std::size_t token, std::string reason) {
    warnings_->push_back({tokens_[token].offset, tokens_[token].length, std::move(reason)});
  }

  void skipPunctuation() {
    while (!atEnd() && group() == Group::Punctuation) ++i_;
  }

  bool startsLocation(std::size_t ahead = 0) const {
    if (i_ + ahead >= tokens_.size()) return false;
    if (isLocationStart(group(ahead))) return true;
    return code(ahead) == code::kParBegin && isLocationStart(group(ahead + 1));
  }
  bool startsOrientation(std::size_t ahead = 0) const {
    return is(Group::ExtendedFinger, ahead) || is(Group::Palm, ahead);
  }

  // A version mark, hamnondominant, and a symmetry operator with what follows it.
  void readPrefix(ManualSign& sign) {
    while (!atEnd()) {
      if (group() == Group::Meta) {
        sign.marks.push_back(code());
        ++i_;
      } else if (code() == code::kNonDominant) {
        if (sign.symmetry == 0) {
          sign.symmetry = code();
        } else {
          sign.symmetryModifiers.push_back(code());
        }
        ++i_;
      } else if (code() == kAlternating || code() == kNonIpsi) {
        warnAt(i_, nameOf(code()) + " without a symmetry operator before it");
        sign.symmetryModifiers.push_back(code());
        ++i_;
      } else if (group() == Group::Symmetry) {
        if (sign.symmetry == code::kSymmPar || sign.symmetry == code::kSymmLr) {
          warnAt(i_, "a second symmetry operator: " + nameOf(code()) + " after " +
                         nameOf(sign.symmetry));
          sign.symmetryModifiers.push_back(code());
        } else {
          if (sign.symmetry == code::kNonDominant) sign.symmetryModifiers.push_back(sign.symmetry);
          sign.symmetry = code();
        }
        ++i_;
        // hamalternatingmotion, hamnonipsi, and the modifiers that say what the symmetry holds
        // for (the DGS Corpus writes hamfingerstraightmod and hamlargemod here).
        while (!atEnd() && (code() == kAlternating || code() == kNonIpsi ||
                            group() == Group::Bending || group() == Group::Size)) {
          sign.symmetryModifiers.push_back(code());
          ++i_;
        }
      } else {
        break;
      }
    }
  }

  // The hand shape and orientation of the start: one hand's, [ dominant (hamplus) non-dominant ]
  // for each, or [ shape orientation (hamplus) shape orientation ] for both at once.
  bool readHandConfiguration(ManualSign& sign) {
    skipPunctuation();
    bool orientationRead = false;
    if (code() == code::kParBegin && (is(Group::HandShape, 1) || code(1) == code::kNonDominant)) {
      const std::size_t open = i_++;
      Orientation dominantOrientation, otherOrientation;
      bool dominantHas = false, otherHas = false;
      if (!readHandShapeValue(sign.handShape.dominant)) return false;
      if (startsOrientation()) {
        if (!readOrientationValue(dominantOrientation)) return false;
        dominantHas = true;
      }
      if (code() == code::kNonDominant) {
        sign.handShape.plus = false;
      } else if (!readPlus(open, sign.handShape.plus, Group::HandShape)) {
        return false;
      }
      HandShapeValue second;
      if (!readHandShapeValue(second)) return false;
      sign.handShape.nonDominant = std::move(second);
      if (startsOrientation()) {
        if (!readOrientationValue(otherOrientation)) return false;
        otherHas = true;
      }
      if (!close(open)) return false;
      if (dominantHas != otherHas) {
        return failAt(open, "the bracket gives one hand an orientation and the other none");
      }
      if (dominantHas) {
        sign.orientation.dominant = dominantOrientation;
        sign.orientation.nonDominant = otherOrientation;
        sign.orientation.plus = sign.handShape.plus;
        orientationRead = true;
      }
    } else if (is(Group::HandShape)) {
      if (!readHandShapeValue(sign.handShape.dominant)) return false;
    } else {
      return fail("a sign starts with a hand shape (hamfist .. hamceeopen), found " +
                  currentName());
    }
    if (orientationRead) return true;
    skipPunctuation();
    // The initial orientation starts with the extended finger direction; the palm may follow.
    if (!is(Group::ExtendedFinger) &&
        !(code() == code::kParBegin && is(Group::ExtendedFinger, 1))) {
      return fail(
          "expected an extended finger direction (hamextfingeru .. hamextfingeruo) after the "
          "hand shape, found " +
          currentName());
    }
    return readOrientationHands(sign.orientation);
  }

  // The index of a hamparbegin that opens a bracket of the two hands' values (`starts`: what
  // follows it begins such a value), stepped over; nullopt otherwise.
  std::optional<std::size_t> openHandsBracket(bool starts) {
    if (code() != code::kParBegin || !starts) return std::nullopt;
    return i_++;
  }

  // hamplus between the two values of a bracket opened at `open`, or the second value right
  // away (`plus` false).
  bool readPlus(std::size_t open, bool& plus, Group second) {
    if (code() == code::kPlus) {
      ++i_;
      plus = true;
      return true;
    }
    const bool secondStarts = second == Group::Location ? startsLocation() : is(second);
    if (secondStarts || (second == Group::ExtendedFinger && startsOrientation())) {
      plus = false;
      return true;
    }
    return fail("expected hamplus between the two hands' values of the bracket opened at offset " +
                std::to_string(tokens_[open].offset) + ", found " + currentName());
  }
  bool close(std::size_t open) {
    if (code() != code::kParEnd) {
      return fail("expected hamparend to close the bracket opened at offset " +
                  std::to_string(tokens_[open].offset) + ", found " + currentName());
    }
    ++i_;
    return true;
  }

  bool readHandShape(HandShape& shape) {
    if (code() == code::kNonDominant && (is(Group::Etc, 1) || is(Group::ExtendedFinger, 1))) {
      // hamnondominant (hametc) for the second hand's shape: whatever the hand has.
      warnAt(i_, "hamnondominant for a hand shape: the non-dominant hand keeps its own");
      shape.base = code();
      ++i_;
      if (is(Group::Etc)) {
        shape.details.push_back(code());
        ++i_;
      }
      return true;
    }
    if (!is(Group::HandShape)) {
      return fail("expected a hand shape (hamfist .. hamceeopen), found " + currentName());
    }
    shape.base = code();
    ++i_;
    while (!atEnd()) {
      const Group g = group();
      if (g == Group::Thumb && shape.thumb == 0 && shape.details.empty()) {
        shape.thumb = code();
      } else if (g == Group::Bending && shape.bending == 0 && shape.details.empty()) {
        shape.bending = code();
      } else if (g == Group::Thumb || g == Group::Bending || g == Group::FingerPart ||
                 (g == Group::Contact && code() == kCrossCode) || g == Group::Etc ||
                 (g == Group::Size && !shape.details.empty()) ||
                 (code() == code::kBetween && is(Group::FingerPart, 1) && !shape.details.empty())) {
        // Fingers with their own thumb position or bending; hamcross: crossed fingers (the R
        // hand: hamfinger23 hamcross); hametc: a shape not given in full; a size modifier after
        // a finger: how far it is spread or bent; hambetween two fingers.
        if (!shape.details.empty() && shape.details.back() == code() && g != Group::FingerPart) {
          warnAt(i_, nameOf(code()) + " is written twice in the hand shape");
        }
        shape.details.push_back(code());
      } else {
        break;
      }
      ++i_;
    }
    return true;
  }

  bool readHandShapeValue(HandShapeValue& value) {
    if (!readHandShape(value.shape)) return false;
    if (code() == code::kBetween && is(Group::HandShape, 1)) {
      ++i_;
      HandShape second;
      if (!readHandShape(second)) return false;
      value.between = std::move(second);
    }
    return true;
  }

  bool readExtendedFinger(Orientation& orientation) {
    orientation.extendedFinger = code();
    ++i_;
    if (is(Group::ExtendedFinger)) {
      orientation.extendedFingerCombined = code();
      ++i_;
    }
    if (code() == code::kBetween) {
      ++i_;
      if (!is(Group::ExtendedFinger)) {
        return fail("hambetween needs a second extended finger direction, found " + currentName());
      }
      orientation.extendedFingerBetween = code();
      ++i_;
      if (is(Group::ExtendedFinger)) ++i_;  // the second value combined, too
    }
    return true;
  }
  bool readPalm(Orientation& orientation) {
    orientation.palm = code();
    ++i_;
    if (is(Group::Palm)) {
      orientation.palmCombined = code();
      ++i_;
    }
    if (code() == code::kBetween) {
      ++i_;
      if (!is(Group::Palm)) {
        return fail("hambetween needs a second palm orientation, found " + currentName());
      }
      orientation.palmBetween = code();
      ++i_;
    }
    return true;
  }

  // An extended finger direction and a palm orientation, either left out (not both), with
  // hamorirelative after either.
  bool readOrientationValue(Orientation& orientation) {
    if (!startsOrientation()) {
      return fail(
          "expected an extended finger direction (hamextfingeru .. hamextfingeruo) or a palm "
          "orientation (hampalmu .. hampalmul), found " +
          currentName());
    }
    if (is(Group::ExtendedFinger) && !readExtendedFinger(orientation)) return false;
    readRelative(orientation);
    if (is(Group::Palm) && !readPalm(orientation)) return false;
    return readRelative(orientation);
  }
  bool readRelative(Orientation& orientation) {
    if (code() != code::kOriRelative) return true;
    if (orientation.relative) warnAt(i_, "hamorirelative is written twice");
    orientation.relative = true;
    ++i_;
    return true;
  }

  // An orientation for one hand or both: a value; [ value (hamplus) value ]; or an extended
  // finger direction for both followed by [ palm (hamplus) palm ] (or the other way round).
  // In a replacement (`replacing`) the second hand's value may be hamnomotion: that hand keeps
  // its orientation (the value is left empty).
  bool readOrientationHands(Hands<Orientation>& hands, bool replacing = false) {
    skipPunctuation();
    if (const auto bracket = openHandsBracket(startsOrientation(1))) {
      const std::size_t open = *bracket;
      if (!readOrientationValue(hands.dominant)) return false;
      Orientation second;
      if (replacing && code() == code::kPlus && is(Group::NoMotion, 1)) {
        i_ += 2;
        hands.nonDominant = second;
        return close(open);
      }
      if (!readPlus(open, hands.plus, Group::ExtendedFinger)) return false;
      if (!readOrientationValue(second)) return false;
      if (!close(open)) return false;
      // [ ext (+) ext ] palm: the palm holds for both; [ palm (+) palm ] after nothing is the
      // same the other way round.
      if (is(Group::Palm) && hands.dominant.palm == 0 && second.palm == 0) {
        if (!readPalm(hands.dominant)) return false;
        second.palm = hands.dominant.palm;
        second.palmBetween = hands.dominant.palmBetween;
        second.palmCombined = hands.dominant.palmCombined;
      }
      hands.nonDominant = second;
      return true;
    }
    if (!readOrientationValue(hands.dominant)) return false;
    if (hands.dominant.palm == 0 && code() == code::kParBegin && is(Group::Palm, 1)) {
      const std::size_t open = i_++;
      Orientation second = hands.dominant;
      if (!readPalm(hands.dominant)) return false;
      if (!readPlus(open, hands.plus, Group::Palm)) return false;
      if (!is(Group::Palm)) {
        return fail("expected the non-dominant hand's palm orientation, found " + currentName());
      }
      if (!readPalm(second)) return false;
      if (!close(open)) return false;
      hands.nonDominant = second;
    }
    return true;
  }

  bool readLocation(Location& location) {
    if (!atEnd() && group() == Group::LocationSide) {
      location.side = code();
      ++i_;
    }
    while (!atEnd() && isPlace(group())) {
      location.places.push_back(code());
      ++i_;
    }
    if (!atEnd() && group() == Group::LocationSide && location.side == 0) {
      location.side = code();
      ++i_;
    }
    if (code() == code::kBetween && (isPlace(group(1)) || is(Group::LocationSide, 1))) {
      ++i_;
      if (is(Group::LocationSide)) ++i_;  // the second place's side
      while (!atEnd() && isPlace(group())) {
        location.between.push_back(code());
        ++i_;
      }
      if (is(Group::LocationSide)) ++i_;
      if (location.between.empty()) {
        return fail("hambetween needs a second location, found " + currentName());
      }
    }
    while (!atEnd() && (group() == Group::Contact || group() == Group::Size ||
                        (group() == Group::Bending && !location.places.empty()))) {
      if (group() == Group::Contact && location.contact == 0) {
        location.contact = code();
      } else {
        if (group() == Group::Bending) {
          warnAt(i_, nameOf(code()) + " after a location: kept as a modifier of the location");
        }
        location.modifiers.push_back(code());
      }
      ++i_;
    }
    if (location.places.empty() && location.contact == 0) {
      return fail(
          "expected a location (hamhead .. hamfingerside, hamneutralspace) or a contact, "
          "found " +
          currentName());
    }
    // [[ contact place ... ]] right after a location: the places the hand touches in turn.
    while (code() == code::kSeqBegin && startsLocation(1) && inLocationBracket_ > 0) {
      const std::size_t open = i_++;
      while (!atEnd() && code() != code::kSeqEnd) {
        // Each is a contact and the place it is made at (hamclose hamfingermidjoint hampalm).
        char32_t contact = 0;
        if (is(Group::Contact)) contact = code(), ++i_;
        Location next;
        if (contact == 0 || startsLocation()) {
          if (!readLocation(next)) return false;
        }
        if (contact != 0) {
          if (next.contact != 0) next.modifiers.insert(next.modifiers.begin(), next.contact);
          next.contact = contact;
        }
        location.then.push_back(std::move(next));
      }
      if (atEnd()) return failAt(open, "hamseqbegin is not closed (expected hamseqend)");
      ++i_;
    }
    return true;
  }

  // A location for one hand or both ([ dominant (hamplus) non-dominant ] with an optional contact
  // between the hands after it).
  bool readLocationHands(Hands<Location>& hands) {
    skipPunctuation();
    if (const auto bracket = openHandsBracket(startsLocation(1))) {
      const std::size_t open = *bracket;
      ++inLocationBracket_;
      const bool read = readLocation(hands.dominant) &&
                        readPlus(open, hands.plus, Group::Location) &&
                        readLocation(hands.nonDominant.emplace());
      --inLocationBracket_;
      if (!read || !close(open)) return false;
      if (is(Group::Contact)) {
        hands.contact = code();
        ++i_;
      }
      return true;
    }
    return readLocation(hands.dominant);
  }

  // Modifiers after a movement; `between` joins a second movement of the same group.
  void readModifiers(Action& action, Group movement) {
    while (!atEnd()) {
      if (isMovementModifier(group())) {
        action.symbols.push_back(code());
        ++i_;
      } else if (code() == code::kBetween && group(1) == movement) {
        action.symbols.push_back(code());
        action.symbols.push_back(code(1));
        i_ += 2;
      } else {
        break;
      }
    }
  }

  bool readTarget(Action& action) {
    skipPunctuation();
    if (atEnd() || !startsLocation()) return true;
    Hands<Location> target;
    if (!readLocationHands(target)) return false;
    action.target = std::move(target);
    return true;
  }

  // Actions up to the end or to a closing symbol (depth > 0: inside brackets; at depth 0 a
  // hamplus ends the part). `located`: the sign has a location a repetition can repeat.
  bool readActions(std::vector<Action>& actions, int depth, bool located = false) {
    while (true) {
      skipPunctuation();
      if (atEnd()) return true;
      const char32_t c = code();
      if (c == code::kSeqEnd || c == code::kParEnd || c == code::kFusionEnd || c == code::kPlus ||
          c == code::kAltSeparator || c == code::kAltEnd) {
        if (depth > 0 || c == code::kPlus) return true;
        return fail(nameOf(c) + " closes a bracket that was not opened");
      }
      if (!readAction(actions, depth, located)) return false;
    }
  }

  bool readBracket(std::vector<Action>& actions, int depth, ActionKind kind, char32_t close) {
    const std::size_t open = i_;
    // Dictionaries nest a few brackets deep; a bound keeps the reader's recursion off the stack's
    // end for any text.
    if (depth >= kMaxBracketDepth) {
      return failAt(open, "brackets nested too deeply at offset " +
                              std::to_string(tokens_[open].offset) + " (more than " +
                              std::to_string(kMaxBracketDepth) + " levels)");
    }
    Action action;
    action.kind = kind;
    ++i_;
    if (!readActions(action.children, depth + 1)) return false;
    // hamplus gives the two hands' actions in a simultaneity bracket; dictionaries also write it
    // in sequence and fusion brackets (the two hands' sequences).
    const bool separatorAllowed = kind == ActionKind::Alternatives;
    if ((kind != ActionKind::Alternatives && code() == code::kPlus) ||
        (separatorAllowed && code() == code::kAltSeparator)) {
      if (code() == code::kPlus && kind != ActionKind::Simultaneous) {
        warnAt(i_, "hamplus in a " + std::string(actionKindName(kind)) +
                       " bracket: read as the two hands' actions");
      }
      action.hasPlus = true;
      ++i_;
      if (!readActions(action.second, depth + 1)) return false;
    }
    if (atEnd()) {
      return failAt(open,
                    nameOf(tokens_[open].code) + " is not closed (expected " + nameOf(close) + ")");
    }
    if (code() != close) {
      return fail("expected " + nameOf(close) + " to close the bracket opened at offset " +
                  std::to_string(tokens_[open].offset) + ", found " + currentName());
    }
    ++i_;
    readModifiers(action, Group::Bracket);
    actions.push_back(std::move(action));
    return true;
  }

  // hamreplace and what changes: a hand shape, an extended finger direction, a palm orientation,
  // any of them, each for one hand or both.
  bool readReplace(Action& action) {
    const std::size_t replace = i_;
    action.kind = ActionKind::Replace;
    action.symbols.push_back(code());
    ++i_;
    // A change of size or manner before the new values (hamreplace hamincreasing ...).
    while (is(Group::SizeChange) || is(Group::Manner) || is(Group::Size)) {
      action.symbols.push_back(code());
      ++i_;
    }
    if (is(Group::HandShape) || (code() == code::kParBegin && is(Group::HandShape, 1))) {
      Hands<HandShapeValue> shape;
      if (code() == code::kParBegin) {
        const std::size_t open = i_++;
        if (!readHandShapeValue(shape.dominant)) return false;
        if (!readPlus(open, shape.plus, Group::HandShape)) return false;
        HandShapeValue second;
        if (!readHandShapeValue(second)) return false;
        shape.nonDominant = std::move(second);
        if (!close(open)) return false;
      } else if (!readHandShapeValue(shape.dominant)) {
        return false;
      }
      action.handShape = std::move(shape);
    }
    if (startsOrientation() || (code() == code::kParBegin && startsOrientation(1))) {
      Hands<Orientation> orientation;
      if (!readOrientationHands(orientation, true)) return false;
      action.orientation = std::move(orientation);
    }
    if (!action.handShape && !action.orientation) {
      return fail("hamreplace needs a new hand shape or orientation after it, found " +
                  currentName());
    }
    (void)replace;
    readModifiers(action, Group::Replace);
    return true;
  }

  bool readAction(std::vector<Action>& actions, int depth, bool located) {
    const char32_t c = code();
    const Group g = group();
    Action action;
    switch (g) {
      case Group::StraightMove:
      case Group::CircularMove:
      case Group::WristMove:
      case Group::CrossMove:
        action.kind = g == Group::StraightMove   ? ActionKind::Straight
                      : g == Group::CircularMove ? ActionKind::Circular
                      : g == Group::WristMove    ? ActionKind::Wrist
                                                 : ActionKind::Cross;
        action.symbols.push_back(c);
        ++i_;
        readModifiers(action, g);
        if (!readTarget(action)) return false;
        actions.push_back(std::move(action));
        return true;
      case Group::NoMotion:
      case Group::Manner:
      case Group::Etc:
      case Group::Coreference:
      case Group::Meta:
        action.kind = g == Group::NoMotion ? ActionKind::NoMotion : ActionKind::Manner;
        action.symbols.push_back(c);
        ++i_;
        readModifiers(action, g);
        actions.push_back(std::move(action));
        return true;
      case Group::Repetition:
        // At the start of a bracket a repetition repeats what came before the bracket; after a
        // location alone, the contact.
        if (actions.empty() && depth == 0 && !located) {
          return fail(nameOf(c) + " repeats a movement: write it after one");
        }
        if (actions.empty() && depth == 0) {
          warnAt(i_, nameOf(c) + " after the location: read as repeating the contact");
        }
        action.kind = ActionKind::Repetition;
        action.symbols.push_back(c);
        ++i_;
        while (!atEnd() && (group() == Group::Repetition || isMovementModifier(group()))) {
          action.symbols.push_back(code());
          ++i_;
        }
        actions.push_back(std::move(action));
        return true;
      case Group::Replace:
        if (!readReplace(action)) return false;
        actions.push_back(std::move(action));
        return true;
      default:
        break;
    }
    if (startsLocation()) {
      action.kind = ActionKind::Target;
      if (!readTarget(action)) return false;
      readModifiers(action, Group::Location);
      actions.push_back(std::move(action));
      return true;
    }
    if (c == code::kSeqBegin)
      return readBracket(actions, depth, ActionKind::Sequence, code::kSeqEnd);
    if (c == code::kParBegin)
      return readBracket(actions, depth, ActionKind::Simultaneous, code::kParEnd);
    if (c == code::kFusionBegin)
      return readBracket(actions, depth, ActionKind::Fusion, code::kFusionEnd);
    if (c == code::kAltBegin)
      return readBracket(actions, depth, ActionKind::Alternatives, code::kAltEnd);
    switch (g) {
      case Group::HandShape:
      case Group::ExtendedFinger:
      case Group::Palm:
        return fail(nameOf(c) +
                    ": a new hand shape or orientation among the movements needs "
                    "hamreplace before it");
      case Group::Symmetry:
        return fail(nameOf(c) + ": a symmetry operator stands at the start of the sign");
      case Group::Thumb:
      case Group::Bending:
        return fail(nameOf(c) + " modifies a hand shape: write it right after one");
      case Group::Arc:
      case Group::Wave:
      case Group::Size:
      case Group::SizeChange:
      case Group::Ellipse:
      case Group::Clock:
        return fail(nameOf(c) + " modifies a movement: write it right after one");
      case Group::Between:
        return fail("hambetween stands between two values of the same kind");
      case Group::OrientationRelative:
        return fail(
            "hamorirelative belongs between an extended finger direction and a palm "
            "orientation");
      default:
        return fail(nameOf(c) + " cannot stand here");
    }
  }

  const std::vector<Token>& tokens_;
  std::size_t textSize_;
  std::size_t i_ = 0;
  std::optional<SyntaxError> error_;
  std::vector<SyntaxError>* warnings_ = nullptr;
  int inLocationBracket_ = 0;  // inside [ location (hamplus) location ]
};

nlohmann::ordered_json codeOrNull(char32_t code) {
  return code == 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(nameOf(code));
}
nlohmann::ordered_json codesToJson(const std::vector<char32_t>& codes) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (char32_t c : codes) list.push_back(nameOf(c));
  return list;
}
nlohmann::ordered_json toJson(const HandShape& shape) {
  return {{"base", codeOrNull(shape.base)},
          {"thumb", codeOrNull(shape.thumb)},
          {"bending", codeOrNull(shape.bending)},
          {"details", codesToJson(shape.details)}};
}
nlohmann::ordered_json toJson(const HandShapeValue& value) {
  nlohmann::ordered_json json = toJson(value.shape);
  json["between"] = value.between ? toJson(*value.between) : nlohmann::ordered_json(nullptr);
  return json;
}
nlohmann::ordered_json toJson(const Orientation& orientation) {
  return {{"extendedFinger", codeOrNull(orientation.extendedFinger)},
          {"extendedFingerBetween", codeOrNull(orientation.extendedFingerBetween)},
          {"relative", orientation.relative},
          {"palm", codeOrNull(orientation.palm)},
          {"palmBetween", codeOrNull(orientation.palmBetween)},
          {"extendedFingerCombined", codeOrNull(orientation.extendedFingerCombined)},
          {"palmCombined", codeOrNull(orientation.palmCombined)}};
}
nlohmann::ordered_json toJson(const Location& location) {
  nlohmann::ordered_json json{{"side", codeOrNull(location.side)},
                              {"places", codesToJson(location.places)},
                              {"between", codesToJson(location.between)},
                              {"contact", codeOrNull(location.contact)},
                              {"modifiers", codesToJson(location.modifiers)}};
  if (!location.then.empty()) {
    nlohmann::ordered_json then = nlohmann::ordered_json::array();
    for (const Location& next : location.then) then.push_back(toJson(next));
    json["then"] = std::move(then);
  }
  return json;
}
template <typename T>
nlohmann::ordered_json toJson(const Hands<T>& hands) {
  nlohmann::ordered_json json{{"dominant", toJson(hands.dominant)},
                              {"nonDominant", hands.nonDominant ? toJson(*hands.nonDominant)
                                                                : nlohmann::ordered_json(nullptr)}};
  if (hands.nonDominant) json["plus"] = hands.plus;
  if (hands.contact) json["contact"] = nameOf(hands.contact);
  return json;
}
nlohmann::ordered_json toJson(const Action& action) {
  nlohmann::ordered_json json{{"kind", actionKindName(action.kind)},
                              {"symbols", codesToJson(action.symbols)}};
  if (action.target) json["target"] = toJson(*action.target);
  if (action.handShape) json["handShape"] = toJson(*action.handShape);
  if (action.orientation) json["orientation"] = toJson(*action.orientation);
  if (!action.children.empty() || action.hasPlus) {
    nlohmann::ordered_json children = nlohmann::ordered_json::array();
    for (const Action& child : action.children) children.push_back(toJson(child));
    json["children"] = std::move(children);
  }
  if (action.hasPlus) {
    nlohmann::ordered_json second = nlohmann::ordered_json::array();
    for (const Action& child : action.second) second.push_back(toJson(child));
    json["second"] = std::move(second);
  }
  return json;
}

}  // namespace

std::string_view actionKindName(ActionKind kind) {
  switch (kind) {
    case ActionKind::Straight:
      return "straight";
    case ActionKind::Circular:
      return "circular";
    case ActionKind::Wrist:
      return "wrist";
    case ActionKind::Cross:
      return "cross";
    case ActionKind::Target:
      return "target";
    case ActionKind::Replace:
      return "replace";
    case ActionKind::NoMotion:
      return "noMotion";
    case ActionKind::Manner:
      return "manner";
    case ActionKind::Repetition:
      return "repetition";
    case ActionKind::Sequence:
      return "sequence";
    case ActionKind::Simultaneous:
      return "simultaneous";
    case ActionKind::Fusion:
      return "fusion";
    case ActionKind::Alternatives:
      return "alternatives";
  }
  return "unknown";
}

std::string nameOf(char32_t code) {
  const SymbolInfo* info = symbolByCode(code);
  return info ? std::string(info->name) : hexCode(code);
}

std::optional<SyntaxError> tokenize(std::string_view text, std::vector<Token>& tokens,
                                    Encoding* encoding) {
  tokens.clear();
  std::size_t start = 0;
  while (start < text.size() && isSeparator(text[start]) && text[start] != ',') ++start;
  const bool names = text.substr(start, 3) == "ham";
  if (encoding) *encoding = names ? Encoding::Names : Encoding::Unicode;
  if (names) {
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && isSeparator(text[i])) ++i;
      const std::size_t begin = i;
      while (i < text.size() && !isSeparator(text[i])) ++i;
      if (i == begin) break;
      const std::string_view name = text.substr(begin, i - begin);
      const SymbolInfo* info = symbolByName(name);
      if (!info) {
        return SyntaxError{begin, name.size(),
                           "'" + std::string(name) + "' is not a HamNoSys symbol name"};
      }
      tokens.push_back({info->code, begin, name.size()});
    }
    return std::nullopt;
  }
  std::size_t i = 0;
  while (i < text.size()) {
    char32_t code = 0;
    const std::size_t length = decodeUtf8(text, i, code);
    if (length == 0) return SyntaxError{i, 1, "not valid UTF-8"};
    if (!symbolByCode(code)) {
      return SyntaxError{i, length, hexCode(code) + " is not a HamNoSys 4 symbol"};
    }
    tokens.push_back({code, i, length});
    i += length;
  }
  return std::nullopt;
}

std::optional<SyntaxError> parseTokens(const std::vector<Token>& tokens, std::size_t textSize,
                                       ManualSign& sign) {
  return Parser(tokens, textSize).parse(sign);
}

std::optional<SyntaxError> parseManual(std::string_view text, ManualSign& sign,
                                       Encoding* encoding) {
  // Tokenized into the sign's own vector, whose capacity a caller that parses sign after sign
  // into one ManualSign reuses.
  if (auto error = tokenize(text, sign.tokens, encoding)) return error;
  return parseTokens(sign.tokens, text.size(), sign);
}

std::string formatCodes(const std::vector<char32_t>& codes, Encoding encoding) {
  std::string out;
  for (char32_t c : codes) {
    if (encoding == Encoding::Names) {
      if (!out.empty()) out += ',';
      out += nameOf(c);
    } else {
      appendUtf8(out, c);
    }
  }
  return out;
}

std::string formatTokens(const std::vector<Token>& tokens, Encoding encoding) {
  std::vector<char32_t> codes;
  codes.reserve(tokens.size());
  for (const Token& t : tokens) codes.push_back(t.code);
  return formatCodes(codes, encoding);
}

namespace {
// The structure of one part of a sign (manualToJson without the symbols).
nlohmann::ordered_json partToJson(const ManualSign& sign) {
  nlohmann::ordered_json actions = nlohmann::ordered_json::array();
  for (const Action& action : sign.actions) actions.push_back(toJson(action));
  nlohmann::ordered_json json{
      {"symmetry", codeOrNull(sign.symmetry)},
      {"symmetryModifiers", codesToJson(sign.symmetryModifiers)},
      {"handShape", toJson(sign.handShape)},
      {"orientation", toJson(sign.orientation)},
      {"location", sign.location ? toJson(*sign.location) : nlohmann::ordered_json(nullptr)},
      {"actions", std::move(actions)}};
  if (!sign.marks.empty()) json["marks"] = codesToJson(sign.marks);
  return json;
}
}  // namespace

nlohmann::ordered_json manualToJson(const ManualSign& sign) {
  nlohmann::ordered_json json = partToJson(sign);
  std::vector<char32_t> codes;
  for (const Token& t : sign.tokens) codes.push_back(t.code);
  json["symbols"] = codesToJson(codes);
  if (!sign.parts.empty()) {
    nlohmann::ordered_json parts = nlohmann::ordered_json::array();
    for (const ManualSign& part : sign.parts) parts.push_back(partToJson(part));
    json["parts"] = std::move(parts);
  }
  return json;
}

}  // namespace signwright::hamnosys
