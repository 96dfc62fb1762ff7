// Gestural SiGML read into HamNoSys symbols and written from the HamNoSys structure
// (gestural_sigml.hpp).
#include "signwright/notation/hamnosys/gestural_sigml.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "gestural_reader.hpp"
#include "signwright/notation/hamnosys/symbols.hpp"
#include "xml.hpp"

namespace signwright::hamnosys {
namespace detail {
std::string_view gesturalSigmlJsonText();  // generated from data/gestural_sigml.json
}
namespace {

// ---- The vocabulary: gestural SiGML values and the HamNoSys symbols they stand for ------------

// One attribute's values and their symbols, in the order of data/gestural_sigml.json.
struct Value {
  std::string gestural;
  std::string symbol;
};
using Table = std::vector<Value>;

// The non-manual elements: tier, gestural element and its attribute, H-SiGML element and its.
struct NonManualValue {
  std::string tier;
  std::string element;
  std::string attribute;
  std::string hnm;
  std::string hnmAttribute;
};

struct Vocabulary {
  Table handShapes, thumbs, ceeOpenings, bends, digits, handParts, repetitions, sizes, waves;
  std::vector<NonManualValue> nonManuals;
};

// data/gestural_sigml.json, read once; a malformed file is a build defect the tests catch.
const Vocabulary& vocabulary() {
  static const Vocabulary v = [] {
    const auto json = nlohmann::ordered_json::parse(detail::gesturalSigmlJsonText());
    auto table = [&](const char* key) {
      Table t;
      for (const auto& [gestural, symbol] : json.at(key).items()) {
        t.push_back({gestural, symbol.get<std::string>()});
      }
      return t;
    };
    Vocabulary out{table("handshape"),   table("thumbpos"),
                   table("ceeopening"),  table("mainbend"),
                   table("digits"),      table("handPart"),
                   table("repetition"),  table("size"),
                   table("zigzagStyle"), {}};
    for (const auto& n : json.at("nonManual")) {
      out.nonManuals.push_back(
          {n.at("tier"), n.at("element"), n.at("attribute"), n.at("hnm"), n.at("hnmAttribute")});
    }
    return out;
  }();
  return v;
}

constexpr std::array<std::string_view, 5> kManners{"fast", "slow", "tense", "rest", "halt"};
constexpr std::array<std::string_view, 18> kDirections{"u", "ur", "r",  "dr", "d",  "dl",
                                                       "l", "ul", "ol", "o",  "or", "il",
                                                       "i", "ir", "ui", "di", "do", "uo"};
constexpr std::array<std::string_view, 8> kPalms{"u", "ur", "r", "dr", "d", "dl", "l", "ul"};

char32_t codeOf(std::string_view name) {
  const SymbolInfo* info = symbolByName(name);
  return info ? info->code : 0;
}

const Value* byGestural(const Table& table, std::string_view value) {
  for (const Value& v : table) {
    if (v.gestural == value) return &v;
  }
  return nullptr;
}
std::string_view gesturalOf(const Table& table, char32_t code) {
  for (const Value& v : table) {
    if (codeOf(v.symbol) == code) return v.gestural;
  }
  return {};
}
std::string choices(const Table& table) {
  std::string out;
  for (const Value& v : table) out += (out.empty() ? "" : ", ") + std::string(v.gestural);
  return out;
}

bool isDirection(std::string_view letters) {
  return std::find(kDirections.begin(), kDirections.end(), letters) != kDirections.end();
}

// The letters a symbol name ends with after `prefix` ("hamextfingeruo" -> "uo"), or "".
std::string_view suffix(char32_t code, std::string_view prefix) {
  const SymbolInfo* info = symbolByCode(code);
  if (!info || info->name.substr(0, prefix.size()) != prefix) return {};
  return info->name.substr(prefix.size());
}

const NonManualValue* nonManualByElement(std::string_view element) {
  for (const NonManualValue& v : vocabulary().nonManuals) {
    if (!v.element.empty() && v.element == element) return &v;
  }
  return nullptr;
}
const NonManualValue* nonManualByHnm(std::string_view hnm) {
  for (const NonManualValue& v : vocabulary().nonManuals) {
    if (!v.hnm.empty() && v.hnm == hnm) return &v;
  }
  return nullptr;
}

// ---- Reading ----------------------------------------------------------------------------------

// An element's attributes; what was not asked for is noted when done.
class Attributes {
 public:
  explicit Attributes(const xml::Node& node) : node_(node), used_(node.element.attributes.size()) {}

  std::optional<std::string> get(std::string_view name) {
    const auto& attributes = node_.element.attributes;
    for (std::size_t i = 0; i < attributes.size(); ++i) {
      if (attributes[i].first == name) {
        used_[i] = true;
        return attributes[i].second;
      }
    }
    return std::nullopt;
  }
  bool flag(std::string_view name) {
    const auto value = get(name);
    return value && (*value == "true" || *value == "1");
  }
  void finish(std::vector<std::string>& notes) const {
    const auto& attributes = node_.element.attributes;
    for (std::size_t i = 0; i < attributes.size(); ++i) {
      if (used_[i]) continue;
      notes.push_back("<" + node_.element.name + "> at offset " + std::to_string(node_.offset) +
                      ": " + attributes[i].first + "=\"" + attributes[i].second +
                      "\" is left out (HamNoSys has no symbol for it)");
    }
  }

 private:
  const xml::Node& node_;
  std::vector<bool> used_;
};

// One hand's configuration attributes as given: name, value and the element they came from.
struct Given {
  std::string name;
  std::string value;
  const xml::Node* node = nullptr;
};
using GivenList = std::vector<Given>;

constexpr std::array<std::string_view, 16> kShapeAttributes{"handshape",
                                                            "thumbpos",
                                                            "mainbend",
                                                            "ceeopening",
                                                            "second_handshape",
                                                            "second_thumbpos",
                                                            "second_mainbend",
                                                            "second_ceeopening",
                                                            "specialfingers",
                                                            "bend1",
                                                            "bend2",
                                                            "bend3",
                                                            "bend4",
                                                            "bend5",
                                                            "approx_shape",
                                                            "thumbenclosed"};
constexpr std::array<std::string_view, 5> kOrientationAttributes{
    "extfidir", "second_extfidir", "palmor", "second_palmor", "rel_palmor"};

bool isShapeAttribute(std::string_view name) {
  return std::find(kShapeAttributes.begin(), kShapeAttributes.end(), name) !=
             kShapeAttributes.end() ||
         name == "exempteddigits" || name == "contactpair" || name == "contactkind" ||
         name == "opposedfinger" || name == "thumbcontact" || name == "successivefingers";
}
bool isOrientationAttribute(std::string_view name) {
  return std::find(kOrientationAttributes.begin(), kOrientationAttributes.end(), name) !=
             kOrientationAttributes.end() ||
         name == "abs_palmor" || name == "approx_extfidir" || name == "approx_palmor";
}

// Configuration attributes for both hands and for each hand (split_handconfig).
struct Configuration {
  GivenList both, dominant, nonDominant;
  bool empty() const { return both.empty() && dominant.empty() && nonDominant.empty(); }
};

struct Orientation2 {
  char32_t finger = 0;
  char32_t palm = 0;
};

class Reader {
 public:
  Reader(std::vector<Token>& tokens, std::vector<std::string>& notes)
      : tokens_(tokens), notes_(notes) {}
  std::optional<SyntaxError> error;

  bool manual(const xml::Node& node) {
    Attributes attributes(node);
    if (attributes.flag("nondominant")) emit(node, "hamnondominant");
    const bool lr = attributes.flag("lr_symm");
    const bool oi = attributes.flag("oi_symm");
    const bool ud = attributes.flag("ud_symm");
    const bool both = attributes.flag("both_hands");
    if (both || lr || oi || ud) {
      emit(node, lr ? "hamsymmlr" : "hamsymmpar");
      if (oi || ud) {
        notes_.push_back("<sign_manual> at offset " + std::to_string(node.offset) + ": " +
                         (oi ? "oi_symm" : "ud_symm") +
                         " is left out (the reading knows no HamNoSys symbol for it)");
      }
      if (attributes.flag("outofphase")) emit(node, "hamalternatingmotion");
      if (attributes.flag("nonipsi") || attributes.flag("realspace")) emit(node, "hamnonipsi");
    }
    attributes.finish(notes_);
    enum class Phase { Configuration, Location, Movement } phase = Phase::Configuration;
    Configuration configuration;
    for (const xml::Node& child : node.children) {
      const std::string& name = child.element.name;
      if (name == "handconfig" || name == "split_handconfig") {
        if (phase != Phase::Configuration) {
          return fail(child, "<" + name +
                                 "> comes before the location and the movements (a new hand "
                                 "configuration later is <tgt_motion> with <changeposture/>)");
        }
        if (!collect(child, configuration)) return false;
        continue;
      }
      if (phase == Phase::Configuration) {
        if (!initialConfiguration(node, configuration)) return false;
        phase = Phase::Location;
      }
      if (phase == Phase::Location && isLocation(name)) {
        if (!location(child)) return false;
        phase = Phase::Movement;
        continue;
      }
      phase = Phase::Movement;
      if (!movement(child)) return false;
    }
    if (phase == Phase::Configuration && !initialConfiguration(node, configuration)) return false;
    return true;
  }

 private:
  static bool isLocation(std::string_view name) {
    return name == "location_bodyarm" || name == "location_hand" || name == "handconstellation" ||
           name == "split_location";
  }

  bool fail(const xml::Node& at, std::string reason) {
    error = SyntaxError{at.offset, at.length, "gestural SiGML: " + std::move(reason)};
    return false;
  }
  void emit(const xml::Node& at, std::string_view name) {
    const char32_t code = codeOf(name);
    tokens_.push_back({code, at.offset, at.length});
  }
  void emitCode(const xml::Node& at, char32_t code) {
    tokens_.push_back({code, at.offset, at.length});
  }
  void note(const xml::Node& at, const std::string& what) {
    notes_.push_back("<" + at.element.name + "> at offset " + std::to_string(at.offset) + ": " +
                     what);
  }

  bool mapped(const xml::Node& at, std::string_view attribute, const std::string& value,
              const Table& table, const char* what) {
    const Value* found = byGestural(table, value);
    if (!found) {
      return fail(at, std::string(attribute) + "=\"" + value + "\" is not " + what + " (" +
                          choices(table) + ")");
    }
    emit(at, found->symbol);
    return true;
  }

  // A direction of `prefix` ("hammove", "hamextfinger", "hamcircle"); three letters are the
  // first two hambetween the last two ("uol": hamextfingeruo hambetween hamextfingerol).
  // With a second direction of its own (`between` false) a three-letter direction is its first
  // two letters, and the rest is noted.
  bool direction(const xml::Node& at, std::string_view attribute, const std::string& value,
                 std::string_view prefix, bool between = true) {
    if (isDirection(value)) {
      emit(at, std::string(prefix) + value);
      return true;
    }
    if (value.size() == 3) {
      const std::string first = value[0] == value[1] ? value.substr(0, 1) : value.substr(0, 2);
      const std::string second = value.substr(1, 2);
      if (!between && isDirection(first)) {
        emit(at, std::string(prefix) + first);
        note(at, std::string(attribute) + "=\"" + value + "\" is read as \"" + first +
                     "\" (HamNoSys writes one direction between two)");
        return true;
      }
      if (isDirection(first) && isDirection(second)) {
        emit(at, std::string(prefix) + first);
        emit(at, "hambetween");
        emit(at, std::string(prefix) + second);
        return true;
      }
    }
    return fail(at, std::string(attribute) + "=\"" + value +
                        "\" is not a direction (u, d, l, r, o, i and their combinations)");
  }
  bool palm(const xml::Node& at, std::string_view attribute, const std::string& value) {
    if (std::find(kPalms.begin(), kPalms.end(), value) == kPalms.end()) {
      return fail(at, std::string(attribute) + "=\"" + value +
                          "\" is not a palm orientation (u, ur, r, dr, d, dl, l, ul)");
    }
    emit(at, "hampalm" + value);
    return true;
  }

  static const Given* find(const GivenList& list, std::string_view name) {
    for (const Given& g : list) {
      if (g.name == name) return &g;
    }
    return nullptr;
  }
  static bool hasAny(const GivenList& list, bool (*kind)(std::string_view)) {
    return std::any_of(list.begin(), list.end(), [&](const Given& g) { return kind(g.name); });
  }

  bool add(GivenList& list, const xml::Node& node) {
    for (const auto& [name, value] : node.element.attributes) {
      if (find(list, name)) return fail(node, name + " is given twice for the same hand");
      list.push_back({name, value, &node});
    }
    if (!node.children.empty()) return fail(node.children.front(), "<handconfig> is empty");
    return true;
  }

  bool collect(const xml::Node& node, Configuration& configuration) {
    if (node.element.name == "handconfig") return add(configuration.both, node);
    if (node.children.size() != 2 || node.children[0].element.name != "handconfig" ||
        node.children[1].element.name != "handconfig") {
      return fail(node, "<split_handconfig> holds two <handconfig>s, the dominant hand's first");
    }
    return add(configuration.dominant, node.children[0]) &&
           add(configuration.nonDominant, node.children[1]);
  }

  // A hand's attributes: its own and those of both hands.
  static GivenList merged(const GivenList& own, const GivenList& both) {
    GivenList all = own;
    for (const Given& g : both) {
      if (!find(own, g.name)) all.push_back(g);
    }
    return all;
  }

  bool shape(const GivenList& given, const xml::Node& context) {
    const Given* base = find(given, "handshape");
    if (!base) return fail(context, "a hand configuration's shape needs a handshape");
    const xml::Node& at = *base->node;
    if (!mapped(at, "handshape", base->value, vocabulary().handShapes, "a hand shape"))
      return false;
    const bool cee = base->value.rfind("cee", 0) == 0;
    auto modifiers = [&](const char* thumbName, const char* bendName, const char* ceeName) -> bool {
      if (const Given* g = find(given, thumbName)) {
        if (!mapped(*g->node, thumbName, g->value, vocabulary().thumbs, "a thumb position"))
          return false;
      } else if (const Given* c = find(given, ceeName); c && cee) {
        if (!mapped(*c->node, ceeName, c->value, vocabulary().ceeOpenings, "a cee opening"))
          return false;
      }
      if (const Given* g = find(given, bendName)) {
        if (byGestural(vocabulary().bends, g->value)) {
          emit(*g->node, byGestural(vocabulary().bends, g->value)->symbol);
        } else {
          note(*g->node, std::string(bendName) + "=\"" + g->value +
                             "\" is left out (HamNoSys bends all fingers bent, round, hooked, "
                             "dblbent or dblhooked)");
        }
      }
      return true;
    };
    if (!modifiers("thumbpos", "mainbend", "ceeopening")) return false;
    // Finger details: the special fingers, then each finger bent on its own.
    if (const Given* g = find(given, "specialfingers")) {
      for (char digit : g->value) {
        const Value* finger = byGestural(vocabulary().digits, std::string(1, digit));
        if (!finger) return fail(*g->node, "specialfingers=\"" + g->value + "\": digits 1..5");
        emit(*g->node, finger->symbol);
      }
    }
    for (char digit = '1'; digit <= '5'; ++digit) {
      const std::string name = std::string("bend") + digit;
      const Given* g = find(given, name);
      if (!g) continue;
      const Value* bend = byGestural(vocabulary().bends, g->value);
      if (!bend) {
        note(*g->node, name + "=\"" + g->value + "\" is left out (not one of " +
                           choices(vocabulary().bends) + ")");
        continue;
      }
      emit(*g->node, byGestural(vocabulary().digits, std::string(1, digit))->symbol);
      emit(*g->node, bend->symbol);
    }
    // Two fingers in contact by a part of the first (contactpair="12" contactkind="nail": the
    // thumb's nail on the index): finger, part, finger.
    const Given* pair = find(given, "contactpair");
    const Given* kind = find(given, "contactkind");
    if (pair && kind) {
      const Value* first = pair->value.size() == 2
                               ? byGestural(vocabulary().digits, pair->value.substr(0, 1))
                               : nullptr;
      const Value* second =
          first ? byGestural(vocabulary().digits, pair->value.substr(1, 1)) : nullptr;
      const Value* part = byGestural(vocabulary().handParts, kind->value);
      if (!second || !part || symbolByName(part->symbol)->group != Group::FingerPart) {
        return fail(*pair->node, "contactpair=\"" + pair->value + "\" contactkind=\"" +
                                     kind->value +
                                     "\": two digits 1..5 and a part of a finger (tip, nail, "
                                     "pad, midjoint, base, side)");
      }
      emit(*pair->node, first->symbol);
      emit(*kind->node, part->symbol);
      emit(*pair->node, second->symbol);
    }
    if (const Given* second = find(given, "second_handshape")) {
      emit(*second->node, "hambetween");
      if (!mapped(*second->node, "second_handshape", second->value, vocabulary().handShapes,
                  "a hand shape"))
        return false;
      if (!modifiers("second_thumbpos", "second_mainbend", "second_ceeopening")) return false;
    }
    for (const Given& g : given) {
      if (isShapeAttribute(g.name) && g.name != "handshape" && g.name != "thumbpos" &&
          g.name != "mainbend" && g.name != "ceeopening" && g.name.rfind("second_", 0) != 0 &&
          g.name != "specialfingers" && g.name.rfind("bend", 0) != 0 &&
          !(pair && kind && (g.name == "contactpair" || g.name == "contactkind"))) {
        note(*g.node, g.name + "=\"" + g.value + "\" is left out (HamNoSys has no symbol for it)");
      }
    }
    return true;
  }

  // An orientation; `state` gives what a change leaves out and takes what is set.
  bool orientation(const GivenList& given, const xml::Node& context, Orientation2& state,
                   bool change) {
    const Given* finger = find(given, "extfidir");
    const Given* palmGiven = find(given, "palmor");
    if (finger) {
      const std::size_t first = tokens_.size();
      if (!direction(*finger->node, "extfidir", finger->value, "hamextfinger",
                     !find(given, "second_extfidir"))) {
        return false;
      }
      state.finger = tokens_[first].code;  // of "a hambetween b", a
      if (const Given* g = find(given, "second_extfidir")) {
        emit(*g->node, "hambetween");
        if (!direction(*g->node, "second_extfidir", g->value, "hamextfinger")) return false;
      }
    } else if (change && state.finger) {
      emitCode(context, state.finger);
    } else {
      return fail(palmGiven ? *palmGiven->node : context,
                  "the orientation needs an extended finger direction (extfidir)");
    }
    if (const Given* g = find(given, "rel_palmor"); g && (g->value == "true" || g->value == "1")) {
      emit(*g->node, "hamorirelative");
    }
    if (palmGiven) {
      if (!palm(*palmGiven->node, "palmor", palmGiven->value)) return false;
      state.palm = tokens_.back().code;
      if (const Given* g = find(given, "second_palmor")) {
        emit(*g->node, "hambetween");
        if (!palm(*g->node, "second_palmor", g->value)) return false;
      }
    } else if (change && state.palm) {
      emitCode(context, state.palm);
    } else {
      return fail(finger ? *finger->node : context,
                  "the orientation needs a palm orientation (palmor) after the extended finger "
                  "direction");
    }
    for (const Given& g : given) {
      if (g.name == "abs_palmor" || g.name.rfind("approx_", 0) == 0) {
        note(*g.node, g.name + "=\"" + g.value + "\" is left out (HamNoSys has no symbol for it)");
      } else if (!isShapeAttribute(g.name) && !isOrientationAttribute(g.name)) {
        note(*g.node, g.name + "=\"" + g.value + "\" is left out (not a handconfig attribute)");
      }
    }
    return true;
  }

  // Shapes, then orientations, each one value or [ dominant hamplus non-dominant ].
  bool configuration(const Configuration& c, const xml::Node& context, bool change,
                     bool keepOrientation = false) {
    const GivenList dominant = merged(c.dominant, c.both);
    const GivenList other = merged(c.nonDominant, c.both);
    const bool twoShapes =
        hasAny(c.dominant, isShapeAttribute) || hasAny(c.nonDominant, isShapeAttribute);
    const bool twoOrientations =
        hasAny(c.dominant, isOrientationAttribute) || hasAny(c.nonDominant, isOrientationAttribute);
    auto shapes = [&](const GivenList& list) {
      GivenList out;
      for (const Given& g : list) {
        if (isShapeAttribute(g.name)) out.push_back(g);
      }
      return out;
    };
    auto orientations = [&](const GivenList& list) {
      GivenList out;
      for (const Given& g : list) {
        if (!isShapeAttribute(g.name)) out.push_back(g);
      }
      return out;
    };
    const bool anyShape = twoShapes || hasAny(c.both, isShapeAttribute);
    const bool anyOrientation = twoOrientations || hasAny(c.both, isOrientationAttribute);
    if (!change && !anyShape) return fail(context, "the sign needs a <handconfig handshape=...>");
    if (anyShape) {
      if (twoShapes) {
        emit(context, "hamparbegin");
        if (!shape(shapes(dominant), context)) return false;
        emit(context, "hamplus");
        if (!shape(shapes(other), context)) return false;
        emit(context, "hamparend");
      } else if (!shape(shapes(dominant), context)) {
        return false;
      }
    }
    if (!change && !anyOrientation) {
      return fail(context, "the sign needs an orientation: <handconfig extfidir=... palmor=...>");
    }
    if (anyOrientation) {
      if (twoOrientations) {
        emit(context, "hamparbegin");
        if (!orientation(orientations(dominant), context, dominantState_, change)) return false;
        emit(context, "hamplus");
        if (!orientation(orientations(other), context, otherState_, change)) return false;
        emit(context, "hamparend");
      } else {
        if (!orientation(orientations(dominant), context, dominantState_, change)) return false;
        otherState_ = dominantState_;
      }
    } else if (keepOrientation && dominantState_.finger && dominantState_.palm) {
      // A hand part after a new hand shape would read as its finger details: the orientation,
      // unchanged, stands between them.
      const bool two =
          otherState_.finger != dominantState_.finger || otherState_.palm != dominantState_.palm;
      if (two) emit(context, "hamparbegin");
      emitCode(context, dominantState_.finger);
      emitCode(context, dominantState_.palm);
      if (two) {
        emit(context, "hamplus");
        emitCode(context, otherState_.finger);
        emitCode(context, otherState_.palm);
        emit(context, "hamparend");
      }
    }
    return true;
  }

  bool initialConfiguration(const xml::Node& manual, const Configuration& c) {
    return configuration(c, manual, false);
  }

  // Side symbols: left_* before the location, right_* after it.
  static std::string_view sideSymbol(std::string_view side) {
    if (side == "right_beside" || side == "left_beside") return "hamlrbeside";
    if (side == "right_at" || side == "left_at") return "hamlrat";
    return {};
  }
  static bool sideBefore(std::string_view side) { return side.rfind("left_", 0) == 0; }

  bool bodyLocationName(const xml::Node& at, std::string_view attribute, const std::string& value) {
    const std::string name = value == "neutral" ? "hamneutralspace" : "ham" + value;
    const SymbolInfo* info = symbolByName(name);
    if (!info || (info->group != Group::Location && info->group != Group::ArmLocation)) {
      return fail(at, std::string(attribute) + "=\"" + value +
                          "\" is not a location on the body or arm (chest, shoulders, chin, ...)");
    }
    emitCode(at, info->code);
    return true;
  }
  bool contact(const xml::Node& at, const std::string& value) {
    const SymbolInfo* info = symbolByName("ham" + value);
    if (!info || info->group != Group::Contact) {
      return fail(at, "contact=\"" + value +
                          "\" is not a contact (touch, close, interlock, cross, armextended, "
                          "behind, brushing)");
    }
    emitCode(at, info->code);
    return true;
  }

  // The part of a hand: a left side, the fingers, the part (a palmar or dorsal side where a
  // symbol says it), a right side.
  bool handPart(const xml::Node& at, Attributes& attributes, const char* digitsName,
                const char* locationName, const char* sideName, bool sideAllowed = true,
                bool placeFollows = false) {
    const auto digits = attributes.get(digitsName);
    auto part = attributes.get(locationName);
    auto side = attributes.get(sideName);
    // A location has one side, written before its first place or after its places.
    if (side && !sideSymbol(*side).empty() &&
        (!sideAllowed || (placeFollows && !sideBefore(*side)))) {
      note(at, std::string(sideName) + "=\"" + *side +
                   "\" is left out (HamNoSys writes one side for a location, before its first "
                   "place or after the last)");
      side.reset();
    }
    std::string_view before, after;
    if (side && !sideSymbol(*side).empty()) {
      (sideBefore(*side) ? before : after) = sideSymbol(*side);
    } else if (side) {
      const bool palmar = *side == "palmar";
      const bool dorsal = *side == "dorsal";
      const bool named =
          part && ((dorsal && (*part == "wristback" || *part == "handback" || *part == "nail")) ||
                   (palmar && (*part == "palm" || *part == "pad" || *part == "wristpulse")));
      if (part && *part == "wristback" && palmar) {
        part = "wristpulse";
      } else if (part && *part == "tip" && (palmar || dorsal)) {
        part = palmar ? "pad" : "nail";
      } else if (part && *part == "palm" && dorsal) {
        part = "handback";
      } else if (part && *part == "handback" && palmar) {
        part = "palm";
      } else if (!named) {
        note(at, std::string(sideName) + "=\"" + *side + "\" is left out (HamNoSys has no " +
                     *side + " side of " + (part ? *part : std::string("a finger")) + ")");
      }
    }
    if (!before.empty()) emit(at, before);
    if (digits) {
      for (char digit : *digits) {
        const Value* finger = byGestural(vocabulary().digits, std::string(1, digit));
        if (!finger) return fail(at, std::string(digitsName) + "=\"" + *digits + "\": digits 1..5");
        emit(at, finger->symbol);
      }
    }
    if (part && !mapped(at, locationName, *part, vocabulary().handParts, "a part of the hand"))
      return false;
    if (!after.empty()) emit(at, after);
    return digits || part;
  }

  bool handLocation(const xml::Node& node, bool allowContact, bool sideAllowed = true,
                    bool placeFollows = false) {
    Attributes attributes(node);
    const bool between = attributes.get("second_location") || attributes.get("second_digits");
    if (!handPart(node, attributes, "digits", "location", "side", sideAllowed,
                  placeFollows || between)) {
      return fail(node, "<location_hand> needs digits or a location (tip, palm, ...)");
    }
    if (between) {
      emit(node, "hambetween");
      if (!handPart(node, attributes, "second_digits", "second_location", "second_side", false)) {
        return false;
      }
    }
    if (const auto c = attributes.get("contact")) {
      if (!allowContact) {
        note(node, "contact=\"" + *c +
                       "\" is left out (the contact of the hands is the "
                       "constellation's)");
      } else if (!contact(node, *c)) {
        return false;
      }
    }
    attributes.finish(notes_);
    for (const xml::Node& child : node.children) {
      note(child, "a location inside <location_hand> is left out");
    }
    return true;
  }

  bool bodyLocation(const xml::Node& node) {
    Attributes attributes(node);
    const auto place = attributes.get("location");
    const auto side = attributes.get("side");
    const auto contactValue = attributes.get("contact");
    std::string_view after;
    if (side) {
      if (sideSymbol(*side).empty()) {
        note(node, "side=\"" + *side + "\" is left out (HamNoSys writes a side as beside or at)");
      } else if (sideBefore(*side)) {
        emit(node, sideSymbol(*side));
      } else {
        after = sideSymbol(*side);
      }
    }
    for (const xml::Node& child : node.children) {
      if (child.element.name != "location_hand") {
        return fail(child, "<location_bodyarm> holds a <location_hand> only");
      }
      if (!handLocation(child, false, !side, true)) return false;
    }
    if (place) {
      if (!bodyLocationName(node, "location", *place)) return false;
    } else if (!contactValue) {
      return fail(node, "<location_bodyarm> needs a location (chest, shoulders, ...)");
    }
    if (!after.empty()) emit(node, after);
    if (const auto second = attributes.get("second_location")) {
      if (!place) return fail(node, "second_location needs a location to be between");
      emit(node, "hambetween");
      if (!bodyLocationName(node, "second_location", *second)) return false;
      if (const auto secondSide = attributes.get("second_side")) {
        note(node, "second_side=\"" + *secondSide +
                       "\" is left out (HamNoSys writes one side for a location between two)");
      }
    }
    if (contactValue && !contact(node, *contactValue)) return false;
    attributes.finish(notes_);
    return true;
  }

  // split_location, split_motion: [ dominant hamplus non-dominant ].
  bool split(const xml::Node& node, const char* what,
             const std::function<bool(const xml::Node&)>& read) {
    if (node.children.size() != 2) {
      return fail(node,
                  "<" + node.element.name + "> holds two " + what + ", the dominant hand's first");
    }
    emit(node, "hamparbegin");
    if (!read(node.children[0])) return false;
    emit(node, "hamplus");
    if (!read(node.children[1])) return false;
    emit(node, "hamparend");
    return true;
  }

  bool location(const xml::Node& node) {
    const std::string& name = node.element.name;
    if (name == "location_bodyarm") return bodyLocation(node);
    if (name == "location_hand") return handLocation(node, true);
    if (name == "split_location") {
      return split(node, "locations", [this](const xml::Node& n) { return location(n); });
    }
    // handconstellation: the hands' parts, their contact, then where they are.
    Attributes attributes(node);
    std::vector<const xml::Node*> hands, body;
    for (const xml::Node& child : node.children) {
      if (child.element.name == "location_hand") {
        hands.push_back(&child);
      } else if (child.element.name == "location_bodyarm") {
        body.push_back(&child);
      } else {
        return fail(child, "<handconstellation> holds <location_hand>s and a <location_bodyarm>");
      }
    }
    if ((hands.size() != 2 && !hands.empty()) || body.size() > 1) {
      return fail(node,
                  "<handconstellation> holds two <location_hand>s (the dominant hand's "
                  "first) or none, and at most one <location_bodyarm>");
    }
    const auto c = attributes.get("contact");
    if (hands.empty() && !c) {
      return fail(node, "<handconstellation> without the hands' parts needs their contact");
    }
    // Without the hands' parts the hands as a whole: their contact alone.
    if (!hands.empty()) {
      emit(node, "hamparbegin");
      if (!handLocation(*hands[0], true)) return false;
      emit(node, "hamplus");
      if (!handLocation(*hands[1], true)) return false;
      emit(node, "hamparend");
    }
    if (c && !contact(node, *c)) return false;
    attributes.finish(notes_);
    if (!body.empty() && !bodyLocation(*body[0])) return false;
    return true;
  }

  bool size(const xml::Node& at, const std::optional<std::string>& value, const char* name) {
    if (!value) return true;
    return mapped(at, name, *value, vocabulary().sizes, "a size");
  }

  // The manners, after the movement they qualify.
  void manners(const xml::Node& at, Attributes& attributes) {
    const auto manner = attributes.get("manner");
    for (std::string_view m : kManners) {
      if (attributes.flag(m) || (manner && *manner == m)) emit(at, "ham" + std::string(m));
    }
    if (manner && std::find(kManners.begin(), kManners.end(), *manner) == kManners.end()) {
      note(at, "manner=\"" + *manner + "\" is left out (fast, slow, tense, rest, halt)");
    }
  }

  bool children(const xml::Node& node) {
    for (const xml::Node& child : node.children) {
      if (!movement(child)) return false;
    }
    return true;
  }

  // A direction, and the second one it lies between when that is given ("a hambetween b").
  bool directions(const xml::Node& node, Attributes& attributes, const std::string& value,
                  std::string_view attribute, std::string_view secondAttribute,
                  std::string_view prefix) {
    const auto second = attributes.get(secondAttribute);
    if (!direction(node, attribute, value, prefix, !second)) return false;
    if (!second) return true;
    emit(node, "hambetween");
    return direction(node, secondAttribute, *second, prefix);
  }

  bool movement(const xml::Node& node) {
    const std::string& name = node.element.name;
    Attributes attributes(node);
    if (name == "directedmotion") {
      const auto to = attributes.get("direction");
      if (!to) return fail(node, "<directedmotion> needs a direction");
      if (!directions(node, attributes, *to, "direction", "second_direction", "hammove")) {
        return false;
      }
      if (!size(node, attributes.get("size"), "size")) return false;
      if (const auto curve = attributes.get("curve")) {
        if (*curve != "u" && *curve != "d" && *curve != "l" && *curve != "r") {
          return fail(node, "curve=\"" + *curve + "\" is not u, d, l or r");
        }
        emit(node, "hamarc" + *curve);
        if (!size(node, attributes.get("curve_size"), "curve_size")) return false;
      }
      if (const auto wave = attributes.get("zigzag_style")) {
        if (!mapped(node, "zigzag_style", *wave, vocabulary().waves, "a zigzag style"))
          return false;
        if (!size(node, attributes.get("zigzag_size"), "zigzag_size")) return false;
      }
      if (!ellipse(node, attributes)) return false;
      if (!sizeChange(node, attributes, "incrdecr")) return false;
      manners(node, attributes);
      attributes.finish(notes_);
      for (const xml::Node& child : node.children) {
        if (!isLocation(child.element.name)) {
          return fail(child, "<directedmotion> holds only the location it goes to");
        }
        if (!location(child)) return false;
      }
      return true;
    }
    if (name == "circularmotion") {
      const auto axis = attributes.get("axis");
      if (!axis) return fail(node, "<circularmotion> needs an axis");
      if (!directions(node, attributes, *axis, "axis", "second_axis", "hamcircle")) return false;
      if (const auto start = attributes.get("start"); start && !clock(node, "start", *start))
        return false;
      if (attributes.flag("clockplus")) emit(node, "hamclockfull");
      if (const auto end = attributes.get("end"); end && !clock(node, "end", *end)) return false;
      if (!size(node, attributes.get("size"), "size")) return false;
      if (!ellipse(node, attributes)) return false;
      if (!sizeChange(node, attributes, "incrdecr")) return false;
      if (const auto wave = attributes.get("zigzag_style")) {
        if (!mapped(node, "zigzag_style", *wave, vocabulary().waves, "a zigzag style"))
          return false;
        if (!size(node, attributes.get("zigzag_size"), "zigzag_size")) return false;
      }
      manners(node, attributes);
      attributes.finish(notes_);
      return leaf(node);
    }
    if (name == "wristmotion") {
      const auto motion = attributes.get("motion");
      const SymbolInfo* info = motion ? symbolByName("ham" + *motion) : nullptr;
      if (!info || info->group != Group::WristMove || *motion == "fingerplay") {
        return fail(node,
                    "<wristmotion> needs a motion: nodding, swinging, twisting, stircw or "
                    "stirccw");
      }
      emitCode(node, info->code);
      if (!size(node, attributes.get("size"), "size")) return false;
      manners(node, attributes);
      attributes.finish(notes_);
      return leaf(node);
    }
    if (name == "fingerplay") {
      emit(node, "hamfingerplay");
      if (!size(node, attributes.get("size"), "size")) return false;
      manners(node, attributes);
      attributes.finish(notes_);
      return leaf(node);
    }
    if (name == "nomotion" || name == "no_motion") {
      emit(node, "hamnomotion");
      manners(node, attributes);
      attributes.finish(notes_);
      return leaf(node);
    }
    if (name == "par_motion" || name == "seq_motion") {
      const bool fused = name == "seq_motion" && attributes.flag("fused");
      if (node.children.empty()) return fail(node, "<" + name + "> holds movements");
      emit(node, name == "par_motion" ? "hamparbegin" : fused ? "hamfusionbegin" : "hamseqbegin");
      if (!children(node)) return false;
      emit(node, name == "par_motion" ? "hamparend" : fused ? "hamfusionend" : "hamseqend");
      manners(node, attributes);
      attributes.finish(notes_);
      return true;
    }
    if (name == "split_motion") {
      if (!split(node, "movements", [this](const xml::Node& n) { return movement(n); })) {
        return false;
      }
      manners(node, attributes);
      attributes.finish(notes_);
      return true;
    }
    if (name == "rpt_motion") {
      const auto repetition = attributes.get("repetition");
      if (!repetition) return fail(node, "<rpt_motion> needs a repetition");
      if (node.children.empty()) return fail(node, "<rpt_motion> holds the movement it repeats");
      const bool several = node.children.size() > 1;
      if (several) emit(node, "hamseqbegin");
      if (!children(node)) return false;
      if (several) emit(node, "hamseqend");
      if (!mapped(node, "repetition", *repetition, vocabulary().repetitions, "a repetition"))
        return false;
      if (const auto second = attributes.get("second_repetition")) {
        if (!mapped(node, "second_repetition", *second, vocabulary().repetitions, "a repetition"))
          return false;
      }
      if (!sizeChange(node, attributes, "repetition_incrdecr")) return false;
      manners(node, attributes);
      if (const auto shift = attributes.get("repetition_baseshift")) {
        if (!direction(node, "repetition_baseshift", *shift, "hammove")) return false;
        if (!size(node, attributes.get("baseshift_size"), "baseshift_size")) return false;
      }
      attributes.finish(notes_);
      return true;
    }
    if (name == "tgt_motion") return target(node, attributes);
    if (isLocation(name)) return location(node);
    if (name == "handconfig" || name == "split_handconfig" || name == "changeposture") {
      return fail(node, "<" + name +
                            "> among the movements belongs in a <tgt_motion> after "
                            "<changeposture/>");
    }
    return fail(node, "<" + name + "> is not a gestural SiGML movement");
  }

  bool leaf(const xml::Node& node) {
    if (!node.children.empty()) {
      return fail(node.children.front(), "<" + node.element.name + "> holds nothing");
    }
    return true;
  }

  bool clock(const xml::Node& at, const char* name, const std::string& value) {
    if (std::find(kPalms.begin(), kPalms.end(), value) == kPalms.end()) {
      return fail(at, std::string(name) + "=\"" + value +
                          "\" is not a clock position (u, ur, r, dr, d, dl, l, ul)");
    }
    emit(at, "hamclock" + value);
    return true;
  }
  // A growing or shrinking size (hamincreasing, hamdecreasing) and how much.
  bool sizeChange(const xml::Node& at, Attributes& attributes, const std::string& name) {
    const auto value = attributes.get(name);
    if (!value) return true;
    if (*value != "increasing" && *value != "decreasing") {
      return fail(at, name + "=\"" + *value + "\" is not increasing or decreasing");
    }
    emit(at, "ham" + *value);
    return size(at, attributes.get(name + "_size"), (name + "_size").c_str());
  }

  bool ellipse(const xml::Node& at, Attributes& attributes) {
    const auto value = attributes.get("ellipse_direction");
    if (!value) return true;
    if (*value != "h" && *value != "v" && *value != "ur" && *value != "ul") {
      return fail(at, "ellipse_direction=\"" + *value + "\" is not h, v, ur or ul");
    }
    emit(at, "hamellipse" + *value);
    return true;
  }

  // tgt_motion: its movement, a change of configuration, the location it ends at.
  bool target(const xml::Node& node, Attributes& attributes) {
    bool changing = false;
    bool emittedManners = false;
    Configuration change;
    const xml::Node* changeAt = nullptr;
    auto endChange = [&](bool locationFollows) -> bool {
      if (!changing) return true;
      changing = false;
      if (change.empty()) return fail(*changeAt, "<changeposture/> needs a <handconfig> after it");
      emit(*changeAt, "hamreplace");
      return configuration(change, *changeAt, true, locationFollows);
    };
    for (const xml::Node& child : node.children) {
      const std::string& name = child.element.name;
      if (name == "changeposture") {
        if (!endChange(false)) return false;
        changing = true;
        change = Configuration{};
        changeAt = &child;
        continue;
      }
      if (name == "handconfig" || name == "split_handconfig") {
        if (!changing)
          return fail(child, "<" + name + "> in a <tgt_motion> follows <changeposture/>");
        if (!collect(child, change)) return false;
        continue;
      }
      if (!endChange(isLocation(name))) return false;
      if (isLocation(name)) {
        if (!location(child)) return false;
        continue;
      }
      if (!movement(child)) return false;
      if (!emittedManners) {
        manners(node, attributes);
        emittedManners = true;
      }
    }
    if (!endChange(false)) return false;
    if (!emittedManners) manners(node, attributes);
    attributes.finish(notes_);
    if (node.children.empty()) return fail(node, "<tgt_motion> is empty");
    return true;
  }

  std::vector<Token>& tokens_;
  std::vector<std::string>& notes_;
  Orientation2 dominantState_, otherState_;
};

}  // namespace

std::vector<XmlElement> nonManualFromGestural(const XmlElement& signNonManual) {
  std::vector<XmlElement> out;
  for (const XmlElement& tier : signNonManual.children) {
    const bool simple =
        !tier.children.empty() && tier.attributes.empty() && tier.text.empty() &&
        std::all_of(tier.children.begin(), tier.children.end(), [&](const XmlElement& e) {
          const NonManualValue* v = nonManualByElement(e.name);
          if (!v || v->tier != tier.name || !e.children.empty() || !e.text.empty()) return false;
          return std::any_of(e.attributes.begin(), e.attributes.end(),
                             [&](const auto& a) { return a.first == v->attribute; }) &&
                 std::none_of(e.attributes.begin(), e.attributes.end(), [&](const auto& a) {
                   return a.first == v->hnmAttribute && v->hnmAttribute != v->attribute;
                 });
        });
    if (!simple) {
      out.push_back(tier);
      continue;
    }
    for (const XmlElement& e : tier.children) {
      const NonManualValue* v = nonManualByElement(e.name);
      XmlElement hnm{std::string(v->hnm), {}, {}, ""};
      for (const auto& [name, value] : e.attributes) {
        hnm.attributes.emplace_back(name == v->attribute ? std::string(v->hnmAttribute) : name,
                                    value);
      }
      out.push_back(std::move(hnm));
    }
  }
  return out;
}

XmlElement gesturalNonManual(const std::vector<XmlElement>& nonManual) {
  XmlElement out{"sign_nonmanual", {}, {}, ""};
  for (const XmlElement& e : nonManual) {
    const NonManualValue* v = nonManualByHnm(e.name);
    const bool convertible = v && e.children.empty() && e.text.empty() &&
                             std::any_of(e.attributes.begin(), e.attributes.end(),
                                         [&](const auto& a) { return a.first == v->hnmAttribute; });
    if (!convertible) {
      out.children.push_back(e);
      continue;
    }
    // Consecutive elements of one tier share it, as they were read.
    if (out.children.empty() || out.children.back().name != v->tier ||
        !out.children.back().attributes.empty() ||
        std::any_of(out.children.back().children.begin(), out.children.back().children.end(),
                    [&](const XmlElement& c) {
                      const NonManualValue* cv = nonManualByElement(c.name);
                      return !cv || cv->tier != v->tier;
                    })) {
      out.children.push_back(XmlElement{std::string(v->tier), {}, {}, ""});
    }
    XmlElement g{std::string(v->element), {}, {}, ""};
    for (const auto& [name, value] : e.attributes) {
      g.attributes.emplace_back(name == v->hnmAttribute ? std::string(v->attribute) : name, value);
    }
    out.children.back().children.push_back(std::move(g));
  }
  return out;
}

std::optional<SyntaxError> readGesturalSign(const xml::Node& node, std::vector<SigmlSign>& signs) {
  auto fail = [](const xml::Node& at, std::string reason) {
    return SyntaxError{at.offset, at.length, "gestural SiGML: " + std::move(reason)};
  };
  SigmlSign sign;
  sign.form = SigmlForm::Gestural;
  for (const auto& [name, value] : node.element.attributes) {
    if (name == "gloss") {
      sign.gloss = value;
    } else {
      sign.notes.push_back("<hamgestural_sign> " + name + "=\"" + value + "\" is left out");
    }
  }
  const xml::Node* manual = nullptr;
  for (const xml::Node& part : node.children) {
    if (part.element.name == "sign_nonmanual") {
      if (sign.hasNonManual) return fail(part, "<sign_nonmanual> comes once per sign");
      sign.hasNonManual = true;
      sign.nonManual = nonManualFromGestural(part.element);
    } else if (part.element.name == "sign_manual") {
      if (manual) return fail(part, "<sign_manual> comes once per sign");
      manual = &part;
    } else {
      return fail(part, "<" + part.element.name + "> does not belong in <hamgestural_sign>");
    }
  }
  if (!manual) return fail(node, "<hamgestural_sign> needs a <sign_manual>");
  // A compound: <sign_manual> of <sign_manual>s, one sign per part.
  std::vector<const xml::Node*> parts;
  const bool compound =
      !manual->children.empty() &&
      std::all_of(manual->children.begin(), manual->children.end(),
                  [](const xml::Node& c) { return c.element.name == "sign_manual"; });
  if (compound) {
    for (const xml::Node& c : manual->children) parts.push_back(&c);
    if (!manual->element.attributes.empty()) {
      sign.notes.push_back("<sign_manual> at offset " + std::to_string(manual->offset) +
                           ": the compound's attributes are left out");
    }
  } else {
    parts.push_back(manual);
  }
  for (std::size_t p = 0; p < parts.size(); ++p) {
    SigmlSign part = p == 0 ? sign : SigmlSign{};
    part.form = SigmlForm::Gestural;
    part.gloss = sign.gloss;
    part.compoundPart = compound ? static_cast<int>(p + 1) : 0;
    Reader reader(part.manual, part.notes);
    if (!reader.manual(*parts[p])) return reader.error;
    if (part.manual.empty()) return fail(*parts[p], "<sign_manual> is empty: no manual part");
    ManualSign structure;
    if (auto error = parseTokens(part.manual, node.offset + node.length, structure)) {
      error->reason =
          "gestural SiGML sign '" + sign.gloss + "': the HamNoSys read from it: " + error->reason;
      return error;
    }
    signs.push_back(std::move(part));
  }
  return std::nullopt;
}

// ---- Writing ----------------------------------------------------------------------------------

namespace {

class Writer {
 public:
  std::optional<std::string> error;

  XmlElement manual(const ManualSign& sign) {
    // Which side of its location each side symbol stands on, in the order of the text (the
    // structure keeps the symbol, not where it was written): after a place, the right.
    for (std::size_t i = 0; i < sign.tokens.size(); ++i) {
      const SymbolInfo* info = symbolByCode(sign.tokens[i].code);
      if (!info || info->group != Group::LocationSide) continue;
      const SymbolInfo* previous = i > 0 ? symbolByCode(sign.tokens[i - 1].code) : nullptr;
      const bool afterPlace =
          previous &&
          (previous->group == Group::Location || previous->group == Group::ArmLocation ||
           previous->group == Group::FingerPart || previous->group == Group::WristPart);
      sidesBefore_.push_back(!afterPlace);
    }
    XmlElement out{"sign_manual", {}, {}, ""};
    if (sign.symmetry == code::kNonDominant) {
      set(out, "nondominant", "true");
    } else if (sign.symmetry == code::kSymmPar || sign.symmetry == code::kSymmLr) {
      set(out, "both_hands", "true");
      if (sign.symmetry == code::kSymmLr) set(out, "lr_symm", "true");
      for (char32_t m : sign.symmetryModifiers) {
        if (m == codeOf("hamalternatingmotion")) set(out, "outofphase", "true");
        if (m == codeOf("hamnonipsi")) set(out, "nonipsi", "true");
      }
    }
    configuration(out.children, &sign.handShape, &sign.orientation, false);
    std::size_t next = 0;
    if (sign.location) out.children.push_back(placeOf(*sign.location, sign.actions, next));
    actions(out.children, sign.actions, next);
    return out;
  }

 private:
  // An attribute once per element: a second value (two curves of one movement) is refused.
  void set(XmlElement& e, std::string name, std::string value) {
    for (const auto& existing : e.attributes) {
      if (existing.first == name) {
        refuse("two values of " + name + " for one <" + e.name + ">");
        return;
      }
    }
    e.attributes.emplace_back(std::move(name), std::move(value));
  }
  void refuse(std::string why) {
    if (!error) error = std::move(why);
  }

  void shapeAttributes(XmlElement& e, const HandShape& shape, const std::string& prefix) {
    const std::string_view base = gesturalOf(vocabulary().handShapes, shape.base);
    set(e, prefix + "handshape", std::string(base));
    const bool cee = base.rfind("cee", 0) == 0;
    if (shape.thumb) {
      const std::string_view thumb = gesturalOf(vocabulary().thumbs, shape.thumb);
      if (cee && thumb != "out") {
        set(e, prefix + "ceeopening",
            std::string(gesturalOf(vocabulary().ceeOpenings, shape.thumb)));
      } else {
        set(e, prefix + "thumbpos", std::string(thumb));
      }
    }
    if (shape.bending)
      set(e, prefix + "mainbend", std::string(gesturalOf(vocabulary().bends, shape.bending)));
    if (!prefix.empty()) {
      if (!shape.details.empty()) refuse("the second hand shape's finger details");
      return;
    }
    // Details: fingers on their own are special fingers; a finger with a bending is bendN.
    std::string special;
    for (std::size_t i = 0; i < shape.details.size(); ++i) {
      const std::string_view digit = gesturalOf(vocabulary().digits, shape.details[i]);
      if (digit.empty()) {
        refuse("the finger detail " + nameOf(shape.details[i]));
        continue;
      }
      const char32_t next = i + 1 < shape.details.size() ? shape.details[i + 1] : 0;
      const char32_t after = i + 2 < shape.details.size() ? shape.details[i + 2] : 0;
      const SymbolInfo* nextInfo = symbolByCode(next);
      if (nextInfo && nextInfo->group == Group::FingerPart &&
          gesturalOf(vocabulary().digits, next).empty() &&
          !gesturalOf(vocabulary().digits, after).empty()) {
        // finger, part, finger: the two in contact.
        set(e, "contactpair",
            std::string(digit) + std::string(gesturalOf(vocabulary().digits, after)));
        set(e, "contactkind", std::string(gesturalOf(vocabulary().handParts, next)));
        i += 2;
        continue;
      }
      if (next && !gesturalOf(vocabulary().bends, next).empty()) {
        set(e, "bend" + std::string(digit), std::string(gesturalOf(vocabulary().bends, next)));
        ++i;
      } else {
        special += digit;
      }
    }
    if (!special.empty()) set(e, "specialfingers", special);
  }

  void shapeValue(XmlElement& e, const HandShapeValue& value) {
    shapeAttributes(e, value.shape, "");
    if (value.between) shapeAttributes(e, *value.between, "second_");
  }
  // A change may leave the finger direction or the palm out (the reader keeps the current one);
  // a sign's first handconfig needs both.
  void orientationValue(XmlElement& e, const Orientation& o, bool change) {
    if (!change && !o.extendedFinger) refuse("an orientation without an extended finger direction");
    if (!change && !o.palm) {
      refuse("an orientation with the palm left out (the first handconfig needs palmor)");
    }
    if (o.extendedFinger) set(e, "extfidir", std::string(suffix(o.extendedFinger, "hamextfinger")));
    if (o.extendedFingerBetween) {
      set(e, "second_extfidir", std::string(suffix(o.extendedFingerBetween, "hamextfinger")));
    }
    if (o.relative) set(e, "rel_palmor", "true");
    if (o.palm) set(e, "palmor", std::string(suffix(o.palm, "hampalm")));
    if (o.palmBetween) set(e, "second_palmor", std::string(suffix(o.palmBetween, "hampalm")));
  }

  // handconfig elements: one for both hands, or split_handconfig.
  template <typename T, typename Fill>
  void handconfig(std::vector<XmlElement>& out, const Hands<T>& hands, Fill fill) {
    if (!hands.nonDominant) {
      XmlElement e{"handconfig", {}, {}, ""};
      fill(e, hands.dominant);
      out.push_back(std::move(e));
      return;
    }
    XmlElement split{"split_handconfig", {}, {}, ""};
    split.children.push_back({"handconfig", {}, {}, ""});
    split.children.push_back({"handconfig", {}, {}, ""});
    fill(split.children[0], hands.dominant);
    fill(split.children[1], *hands.nonDominant);
    out.push_back(std::move(split));
  }
  void configuration(std::vector<XmlElement>& out, const Hands<HandShapeValue>* shape,
                     const Hands<Orientation>* orientation, bool change) {
    if (shape) {
      handconfig(out, *shape, [this](XmlElement& e, const HandShapeValue& v) { shapeValue(e, v); });
    }
    if (orientation) {
      handconfig(out, *orientation, [this, change](XmlElement& e, const Orientation& o) {
        orientationValue(e, o, change);
      });
    }
  }

  static bool isHandPlace(char32_t c) {
    const SymbolInfo* info = symbolByCode(c);
    if (!info) return false;
    if (info->group == Group::FingerPart || info->group == Group::WristPart) return true;
    return info->group == Group::ArmLocation && !gesturalOf(vocabulary().handParts, c).empty();
  }

  // A location_hand from hand places (fingers, then a part).
  void handAttributes(XmlElement& e, const std::vector<char32_t>& places, std::size_t from,
                      std::size_t to, const std::string& prefix) {
    std::string digits;
    for (std::size_t i = from; i < to; ++i) {
      const std::string_view digit = gesturalOf(vocabulary().digits, places[i]);
      if (!digit.empty()) {
        digits += digit;
        continue;
      }
      const std::string_view part = gesturalOf(vocabulary().handParts, places[i]);
      if (part.empty()) {
        refuse("the hand location " + nameOf(places[i]));
        continue;
      }
      if (std::any_of(e.attributes.begin(), e.attributes.end(),
                      [&](const auto& a) { return a.first == prefix + "location"; })) {
        refuse("a hand location of two parts (" + nameOf(places[i]) + ")");
        continue;
      }
      set(e, prefix + "location", std::string(part));
    }
    if (!digits.empty()) set(e, prefix + "digits", digits);
  }

  static std::string sideValue(char32_t side, bool before) {
    const std::string kind = side == codeOf("hamlrbeside") ? "beside" : "at";
    return (before ? "left_" : "right_") + kind;
  }

  // One hand's location: location_bodyarm (with the hand's part inside) or location_hand.
  XmlElement oneLocation(const Location& l) {
    if (l.places.empty()) refuse("a location without a place (a side or a contact alone)");
    std::size_t firstBody = l.places.size();
    for (std::size_t i = 0; i < l.places.size(); ++i) {
      if (!isHandPlace(l.places[i])) {
        firstBody = i;
        break;
      }
    }
    const bool body = firstBody < l.places.size();
    XmlElement e{body ? "location_bodyarm" : "location_hand", {}, {}, ""};
    if (body) {
      if (firstBody + 1 != l.places.size()) refuse("a location of several body places");
      const char32_t place = l.places[firstBody];
      set(e, "location",
          place == code::kNeutralSpace ? std::string("neutralspace")
                                       : std::string(suffix(place, "ham")));
      if (firstBody > 0) {
        XmlElement hand{"location_hand", {}, {}, ""};
        handAttributes(hand, l.places, 0, firstBody, "");
        e.children.push_back(std::move(hand));
      }
      if (!l.between.empty()) {
        if (l.between.size() != 1) refuse("a second location of several places");
        set(e, "second_location", std::string(suffix(l.between.back(), "ham")));
      }
    } else {
      handAttributes(e, l.places, 0, l.places.size(), "");
      if (!l.between.empty()) handAttributes(e, l.between, 0, l.between.size(), "second_");
    }
    if (l.side) {
      const bool before = !sidesBefore_.empty() && sidesBefore_.front();
      if (!sidesBefore_.empty()) sidesBefore_.erase(sidesBefore_.begin());
      set(e, "side", sideValue(l.side, before));
    }
    if (l.contact) set(e, "contact", std::string(suffix(l.contact, "ham")));
    return e;
  }

  // A body place written as the target right after a constellation is where it stands.
  void bodyAfter(XmlElement& constellation, const std::vector<Action>& following,
                 std::size_t& next) {
    if (next < following.size() && following[next].kind == ActionKind::Target &&
        following[next].target && !following[next].target->nonDominant &&
        following[next].symbols.empty() && !following[next].target->dominant.places.empty() &&
        !isHandPlace(following[next].target->dominant.places.front())) {
      constellation.children.push_back(oneLocation(following[next].target->dominant));
      ++next;
    }
  }

  // The element of a location: one hand's, split_location, or a constellation (the hands' parts,
  // then their contact and the body place written as the targets right after them; or their
  // contact alone). `next` is the action after the location and moves past what it used.
  XmlElement placeOf(const Hands<Location>& hands, const std::vector<Action>& following,
                     std::size_t& next) {
    auto contactOnly = [](const Hands<Location>& h) {
      return !h.nonDominant && h.dominant.places.empty() && h.dominant.contact &&
             !h.dominant.side && h.dominant.between.empty();
    };
    if (contactOnly(hands)) {
      XmlElement constellation{"handconstellation", {}, {}, ""};
      set(constellation, "contact", std::string(suffix(hands.dominant.contact, "ham")));
      bodyAfter(constellation, following, next);
      return constellation;
    }
    if (!hands.nonDominant) return oneLocation(hands.dominant);
    const bool handsOnly =
        std::all_of(hands.dominant.places.begin(), hands.dominant.places.end(), isHandPlace) &&
        std::all_of(hands.nonDominant->places.begin(), hands.nonDominant->places.end(),
                    isHandPlace) &&
        !hands.dominant.contact && !hands.nonDominant->contact;
    if (handsOnly && hands.contact) {
      // [ part hamplus part ] contact, the contact read with the bracket.
      XmlElement constellation{"handconstellation", {}, {}, ""};
      set(constellation, "contact", std::string(suffix(hands.contact, "ham")));
      constellation.children.push_back(oneLocation(hands.dominant));
      constellation.children.push_back(oneLocation(*hands.nonDominant));
      bodyAfter(constellation, following, next);
      return constellation;
    }
    if (handsOnly && next < following.size() && following[next].kind == ActionKind::Target &&
        following[next].target && following[next].symbols.empty() &&
        contactOnly(*following[next].target)) {
      XmlElement constellation{"handconstellation", {}, {}, ""};
      set(constellation, "contact",
          std::string(suffix(following[next].target->dominant.contact, "ham")));
      constellation.children.push_back(oneLocation(hands.dominant));
      constellation.children.push_back(oneLocation(*hands.nonDominant));
      ++next;
      bodyAfter(constellation, following, next);
      return constellation;
    }
    XmlElement split{"split_location", {}, {}, ""};
    split.children.push_back(oneLocation(hands.dominant));
    split.children.push_back(oneLocation(*hands.nonDominant));
    return split;
  }

  // Modifier symbols as the attributes of a movement element.
  void modifiers(XmlElement& e, const std::vector<char32_t>& symbols, std::size_t from,
                 const char* prefix) {
    std::string lastKind = "size";
    for (std::size_t i = from; i < symbols.size(); ++i) {
      const char32_t c = symbols[i];
      const SymbolInfo* info = symbolByCode(c);
      if (!info) continue;
      if (c == code::kBetween && i + 1 < symbols.size()) {
        const std::string_view letters = suffix(symbols[i + 1], prefix);
        set(e,
            std::string("second_") +
                (std::string_view(prefix) == "hamcircle" ? "axis" : "direction"),
            std::string(letters));
        ++i;
        continue;
      }
      switch (info->group) {
        case Group::Size: {
          const std::string name = lastKind == "size" ? "size" : lastKind + "_size";
          set(e, name, std::string(gesturalOf(vocabulary().sizes, c)));
          break;
        }
        case Group::Arc:
          set(e, "curve", std::string(suffix(c, "hamarc")));
          lastKind = "curve";
          break;
        case Group::Wave:
          set(e, "zigzag_style", std::string(gesturalOf(vocabulary().waves, c)));
          lastKind = "zigzag";
          break;
        case Group::Ellipse:
          set(e, "ellipse_direction", std::string(suffix(c, "hamellipse")));
          break;
        case Group::SizeChange:
          set(e, "incrdecr", std::string(suffix(c, "ham")));
          lastKind = "incrdecr";
          break;
        case Group::Clock:
          if (c == codeOf("hamclockfull")) {
            set(e, "clockplus", "true");
          } else {
            const bool hasStart = std::any_of(e.attributes.begin(), e.attributes.end(),
                                              [](const auto& a) { return a.first == "start"; });
            set(e, hasStart ? "end" : "start", std::string(suffix(c, "hamclock")));
          }
          break;
        case Group::Manner:
          set(e, std::string(suffix(c, "ham")), "true");
          break;
        default:
          refuse("the movement modifier " + nameOf(c));
          break;
      }
    }
  }

  // A movement with the location it goes to: tgt_motion.
  XmlElement withTarget(XmlElement movement, const std::vector<Action>& list, std::size_t& next) {
    const Action& a = list[next];
    if (!a.target) return movement;
    XmlElement target{"tgt_motion", {}, {}, ""};
    target.children.push_back(std::move(movement));
    std::size_t after = next + 1;
    target.children.push_back(placeOf(*a.target, list, after));
    next = after - 1;
    return target;
  }

  std::optional<XmlElement> action(const std::vector<Action>& list, std::size_t& next) {
    const Action& a = list[next];
    switch (a.kind) {
      case ActionKind::Straight:
      case ActionKind::Circular: {
        const bool straight = a.kind == ActionKind::Straight;
        XmlElement e{straight ? "directedmotion" : "circularmotion", {}, {}, ""};
        set(e, straight ? "direction" : "axis",
            std::string(suffix(a.symbols.front(), straight ? "hammove" : "hamcircle")));
        modifiers(e, a.symbols, 1, straight ? "hammove" : "hamcircle");
        return withTarget(std::move(e), list, next);
      }
      case ActionKind::Wrist: {
        const bool play = a.symbols.front() == codeOf("hamfingerplay");
        XmlElement e{play ? "fingerplay" : "wristmotion", {}, {}, ""};
        if (!play) set(e, "motion", std::string(suffix(a.symbols.front(), "ham")));
        modifiers(e, a.symbols, 1, "ham");
        return withTarget(std::move(e), list, next);
      }
      case ActionKind::NoMotion: {
        XmlElement e{"nomotion", {}, {}, ""};
        modifiers(e, a.symbols, 1, "ham");
        return e;
      }
      case ActionKind::Target: {
        XmlElement target{"tgt_motion", {}, {}, ""};
        if (a.target) {
          std::size_t after = next + 1;
          target.children.push_back(placeOf(*a.target, list, after));
          next = after - 1;
        }
        modifiers(target, a.symbols, 0, "ham");
        return target;
      }
      case ActionKind::Replace: {
        XmlElement target{"tgt_motion", {}, {}, ""};
        target.children.push_back({"changeposture", {}, {}, ""});
        configuration(target.children, a.handShape ? &*a.handShape : nullptr,
                      a.orientation ? &*a.orientation : nullptr, true);
        modifiers(target, a.symbols, 1, "ham");
        return target;
      }
      case ActionKind::Sequence:
      case ActionKind::Fusion:
      case ActionKind::Simultaneous: {
        XmlElement e{a.kind == ActionKind::Simultaneous
                         ? (a.hasPlus ? "split_motion" : "par_motion")
                         : "seq_motion",
                     {},
                     {},
                     ""};
        if (a.kind == ActionKind::Fusion) set(e, "fused", "true");
        if (a.hasPlus) {
          e.children.push_back(group(a.children));
          e.children.push_back(group(a.second));
        } else {
          std::size_t first = 0;
          actions(e.children, a.children, first);
        }
        modifiers(e, a.symbols, 0, "ham");
        return e;
      }
      default:
        refuse(std::string("a ") + std::string(actionKindName(a.kind)) + " action (" +
               (a.symbols.empty() ? std::string() : nameOf(a.symbols.front())) + ")");
        return std::nullopt;
    }
  }

  // One hand's movements of a split_motion: one element, several in a seq_motion.
  XmlElement group(const std::vector<Action>& list) {
    std::vector<XmlElement> elements;
    std::size_t next = 0;
    actions(elements, list, next);
    if (elements.size() == 1) return std::move(elements.front());
    XmlElement seq{"seq_motion", {}, {}, ""};
    seq.children = std::move(elements);
    if (seq.children.empty()) seq.children.push_back({"nomotion", {}, {}, ""});
    return seq;
  }

  void actions(std::vector<XmlElement>& out, const std::vector<Action>& list, std::size_t& next) {
    for (; next < list.size(); ++next) {
      const Action& a = list[next];
      if (a.kind == ActionKind::Repetition) {
        if (out.empty()) {
          refuse("a repetition of nothing");
          continue;
        }
        XmlElement repeat{"rpt_motion", {}, {}, ""};
        std::size_t count = 0;
        for (char32_t c : a.symbols) {
          const std::string_view r = gesturalOf(vocabulary().repetitions, c);
          if (!r.empty()) {
            set(repeat, count++ == 0 ? "repetition" : "second_repetition", std::string(r));
          } else {
            const SymbolInfo* info = symbolByCode(c);
            if (info && info->group == Group::Manner) {
              set(repeat, std::string(suffix(c, "ham")), "true");
            } else if (info && info->group == Group::SizeChange) {
              set(repeat, "repetition_incrdecr", std::string(suffix(c, "ham")));
            } else if (info && info->group == Group::Size &&
                       std::any_of(repeat.attributes.begin(), repeat.attributes.end(),
                                   [](const auto& attribute) {
                                     return attribute.first == "repetition_incrdecr";
                                   })) {
              set(repeat, "repetition_incrdecr_size",
                  std::string(gesturalOf(vocabulary().sizes, c)));
            } else {
              refuse("the repetition modifier " + nameOf(c));
            }
          }
        }
        repeat.children.push_back(std::move(out.back()));
        out.back() = std::move(repeat);
        continue;
      }
      if (a.kind == ActionKind::Target && a.target) {
        target(out, list, next);
        continue;
      }
      if (auto e = action(list, next)) out.push_back(std::move(*e));
    }
  }

  static bool isMovement(const XmlElement& e) {
    return e.name == "directedmotion" || e.name == "circularmotion" || e.name == "wristmotion" ||
           e.name == "fingerplay" || e.name == "nomotion" || e.name == "par_motion" ||
           e.name == "seq_motion" || e.name == "split_motion" || e.name == "rpt_motion";
  }

  // A location among the movements is where the movement before it goes (tgt_motion); the
  // hands' contact alone is a constellation, with the body place written after it.
  void target(std::vector<XmlElement>& out, const std::vector<Action>& list, std::size_t& next) {
    const Action& a = list[next];
    const Hands<Location>& hands = *a.target;
    std::size_t after = next + 1;
    XmlElement place = placeOf(hands, list, after);
    next = after - 1;
    XmlElement* host = nullptr;
    if (!out.empty() && isMovement(out.back())) {
      XmlElement wrapped{"tgt_motion", {}, {}, ""};
      wrapped.children.push_back(std::move(out.back()));
      out.back() = std::move(wrapped);
      host = &out.back();
    } else if (!out.empty() && out.back().name == "tgt_motion" &&
               std::none_of(
                   out.back().children.begin(), out.back().children.end(), [](const XmlElement& c) {
                     return c.name.rfind("location_", 0) == 0 || c.name == "handconstellation" ||
                            c.name == "split_location" || c.name == "changeposture";
                   })) {
      host = &out.back();
    } else {
      out.push_back(XmlElement{"tgt_motion", {}, {}, ""});
      host = &out.back();
    }
    host->children.push_back(std::move(place));
    modifiers(*host, a.symbols, 0, "ham");
  }

  std::vector<bool> sidesBefore_;
};

}  // namespace

Result<std::string> writeGesturalSigml(const SigmlDocument& document) {
  std::string out = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<sigml>\n";
  for (std::size_t s = 0; s < document.signs.size(); ++s) {
    const SigmlSign& sign = document.signs[s];
    // The parts of a compound are written as one sign.
    std::vector<const SigmlSign*> parts{&sign};
    while (sign.compoundPart > 0 && s + 1 < document.signs.size() &&
           document.signs[s + 1].compoundPart == parts.back()->compoundPart + 1 &&
           document.signs[s + 1].gloss == sign.gloss) {
      parts.push_back(&document.signs[++s]);
    }
    XmlElement element{"hamgestural_sign", {{"gloss", sign.gloss}}, {}, ""};
    if (sign.hasNonManual || !sign.nonManual.empty()) {
      element.children.push_back(gesturalNonManual(sign.nonManual));
    }
    std::vector<XmlElement> manuals;
    for (const SigmlSign* part : parts) {
      ManualSign manual;
      if (auto error = parseTokens(part->manual, 0, manual)) {
        return Error{"sign '" + sign.gloss + "': " + error->reason};
      }
      Writer writer;
      manuals.push_back(writer.manual(manual));
      if (writer.error) {
        return Error{"sign '" + sign.gloss + "': gestural SiGML cannot hold " + *writer.error};
      }
    }
    if (manuals.size() == 1) {
      element.children.push_back(std::move(manuals.front()));
    } else {
      element.children.push_back(XmlElement{"sign_manual", {}, std::move(manuals), ""});
    }
    xml::writeElement(out, element, 1);
  }
  out += "</sigml>\n";
  return out;
}

}  // namespace signwright::hamnosys
