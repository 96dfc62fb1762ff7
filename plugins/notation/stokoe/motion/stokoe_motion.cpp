#include <array>

#include <glm/geometric.hpp>

#include "signwright/notation/stokoe/motion.hpp"

namespace signwright::stokoe {
namespace {

// The phonological description this file reads into and writes from (the bridge).
using namespace notation;

// Palm marks as body directions for the right hand.
struct PalmMark {
  char mark;
  glm::vec3 normal;
};
constexpr std::array<PalmMark, 6> kPalmMarks{{{'t', {0, 0, -1}},
                                              {'f', {0, 0, 1}},
                                              {'a', {0, 1, 0}},
                                              {'b', {0, -1, 0}},
                                              {'<', {1, 0, 0}},
                                              {'>', {-1, 0, 0}}}};

struct SigDirection {
  char symbol;
  glm::vec3 direction;
  int repetitions;
};
constexpr std::array<SigDirection, 9> kSigDirections{{{'^', {0, 1, 0}, 1},
                                                      {'v', {0, -1, 0}, 1},
                                                      {'N', {0, 1, 0}, 2},
                                                      {'>', {-1, 0, 0}, 1},
                                                      {'<', {1, 0, 0}, 1},
                                                      {'z', {-1, 0, 0}, 2},
                                                      {'t', {0, 0, -1}, 1},
                                                      {'f', {0, 0, 1}, 1},
                                                      {'I', {0, 0, 1}, 2}}};

// The tab a transcription writes for each location (the inventory's first tab with that word;
// head locations without a tab of their own go to the nearest one).
char tabSymbol(BodyLocation location) {
  std::string_view word;
  switch (location) {
    case BodyLocation::Neutral:
      return 0;
    case BodyLocation::HeadTop:
    case BodyLocation::Forehead:
      word = "forehead";
      break;
    case BodyLocation::Eyes:
    case BodyLocation::Nose:
      word = "nose";
      break;
    case BodyLocation::Ear:
    case BodyLocation::Cheek:
      word = "cheek";
      break;
    case BodyLocation::Mouth:
    case BodyLocation::Chin:
      word = "chin";
      break;
    case BodyLocation::Neck:
      word = "neck";
      break;
    case BodyLocation::Shoulder:
    case BodyLocation::Chest:
    case BodyLocation::Stomach:
    case BodyLocation::BelowStomach:
      word = "chest";
      break;
  }
  for (const SymbolInfo& info : allSymbols()) {
    if (info.category == "tab" && info.location == word) return info.text[0];
  }
  return 0;
}

}  // namespace

std::string tabOfLocation(BodyLocation location) {
  const char symbol = tabSymbol(location);
  return symbol ? std::string(1, symbol) : std::string();
}

Result<SignDescription> describe(std::string_view text, const notation::HandShapeCatalog& catalog) {
  Text parsed;
  if (auto error = parse(text, parsed)) {
    return Error{"offset " + std::to_string(error->offset) + ": " + error->reason};
  }
  SignDescription description;
  description.system = "stokoe";
  description.text = std::string(text);
  const Syllable& first = parsed.signs.front().syllables.front();
  if (parsed.signs.size() > 1 || parsed.signs.front().syllables.size() > 1) {
    description.notes.push_back("only the first syllable is seeded");
  }
  auto readDez = [&](const Dez& dez, HandDescription& hand) {
    hand.handShapeCode = std::string(1, dez.shape) + dez.diacritics;
    if (!catalog.byCode("stokoe", hand.handShapeCode) && !dez.diacritics.empty() &&
        catalog.byCode("stokoe", std::string(1, dez.shape))) {
      description.notes.push_back("dez " + hand.handShapeCode + " seeded as " +
                                  std::string(1, dez.shape));
      hand.handShapeCode = std::string(1, dez.shape);
    }
    for (char mark : dez.orientation) {
      for (const PalmMark& palm : kPalmMarks) {
        if (palm.mark == mark) hand.palmNormal = palm.normal;
      }
      if (mark == '^') hand.fingerDirection = glm::vec3(0, 1, 0);
      if (mark == 'v') hand.fingerDirection = glm::vec3(0, -1, 0);
    }
    // Fingers point up unless the palm faces up or down: then they point out.
    if (!hand.fingerDirection) {
      const bool horizontalPalm = hand.palmNormal && std::abs(hand.palmNormal->y) > 0.5f;
      hand.fingerDirection = horizontalPalm ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    }
  };
  readDez(first.dez.front(), description.dominant);
  if (first.tab.hand) {
    HandDescription base;
    readDez(*first.tab.hand, base);
    base.location = BodyLocation::Neutral;
    description.nonDominant = base;
    description.dominant.location = BodyLocation::Neutral;
  } else {
    const SymbolInfo* tab = findSymbol("tab", first.tab.symbol ? first.tab.symbol : 'Q');
    if (auto location = notation::parseLocation(tab->location)) {
      description.dominant.location = *location;
    } else {
      description.notes.push_back("tab " + tab->name + " seeded as neutral space");
    }
  }
  if (first.dez.size() == 2) {
    HandDescription other;
    readDez(first.dez[1], other);
    other.location = description.dominant.location;
    description.nonDominant = other;
  }
  for (std::size_t g = 0; g < first.sig.size(); ++g) {
    for (const SigSymbol& symbol : first.sig[g]) {
      Movement movement;
      bool known = false;
      for (const SigDirection& d : kSigDirections) {
        if (d.symbol == symbol.symbol) {
          movement.direction = d.direction;
          movement.repetitions = d.repetitions;
          known = true;
        }
      }
      if (symbol.diacritics.find('.') != std::string::npos) movement.repetitions = 2;
      if (known) {
        description.movements.push_back(movement);
      } else if (symbol.symbol == 'x') {
        if (g == 0) {
          description.dominant.contact = description.dominant.location != BodyLocation::Neutral;
        } else {
          movement.kind = MovementKind::Contact;
          description.movements.push_back(movement);
        }
      } else if (symbol.symbol == '@') {
        movement.kind = MovementKind::Circular;
        movement.direction = glm::vec3(0, 0, 1);
        description.movements.push_back(movement);
      } else if (symbol.symbol == 's' || symbol.symbol == 'b' || symbol.symbol == 'w' ||
                 symbol.symbol == 'n') {
        movement.kind = MovementKind::Wrist;
        description.movements.push_back(movement);
      } else if (symbol.symbol != ')') {
        description.notes.push_back("sig " + findSymbol("sig", symbol.symbol)->name +
                                    " is not seeded");
      }
    }
  }
  return description;
}

Result<std::string> write(const SignDescription& description) {
  if (description.dominant.handShapeCode.empty()) {
    return Error{
        "no hand shape to write: the lexicon has no hand configuration with a stokoe code"};
  }
  std::string text;
  if (description.nonDominant && description.dominant.location == BodyLocation::Neutral &&
      !description.nonDominant->handShapeCode.empty()) {
    text += description.nonDominant->handShapeCode;  // a base hand as tab
    text += '-';
  } else {
    text += tabOfLocation(description.dominant.location);
  }
  text += '/';
  text += description.dominant.handShapeCode;
  if (description.dominant.palmNormal) {
    char best = 't';
    float bestDot = -2.0f;
    for (const PalmMark& palm : kPalmMarks) {
      const float d = glm::dot(palm.normal, *description.dominant.palmNormal);
      if (d > bestDot) {
        bestDot = d;
        best = palm.mark;
      }
    }
    text += best;
  }
  text += '/';
  std::string sig;
  if (description.dominant.contact) sig += 'x';
  for (const Movement& movement : description.movements) {
    std::string symbol;
    switch (movement.kind) {
      case MovementKind::Straight: {
        char best = '^';
        float bestDot = -2.0f;
        for (const SigDirection& d : kSigDirections) {
          if (d.repetitions != 1) continue;
          const float dot = glm::dot(d.direction, movement.direction);
          if (dot > bestDot) {
            bestDot = dot;
            best = d.symbol;
          }
        }
        symbol = std::string(1, best);
        break;
      }
      case MovementKind::Circular:
        symbol = "@";
        break;
      case MovementKind::Wrist:
        symbol = "w";
        break;
      case MovementKind::Contact:
        symbol = "x";
        break;
    }
    if (movement.repetitions > 1) symbol += '.';
    if (!sig.empty()) sig += ',';
    sig += symbol;
  }
  if (sig.empty()) sig = ")";  // no movement: the dez is at the tab
  return text + sig;
}

}  // namespace signwright::stokoe
