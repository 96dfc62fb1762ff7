#include "signwright/notation/signwriting/hand_shapes.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/hand_constraint_solver.hpp"

namespace signwright::signwriting {
namespace detail {
std::string_view iswa2010HandsJsonText();  // generated from data/iswa2010_hands.json
}

namespace {

using Json = nlohmann::json;

constexpr std::array<std::string_view, 4> kFingerNames{"index", "middle", "ring", "pinky"};
constexpr std::array<std::string_view, 6> kThumbJoints{"cmcFE", "cmcAA", "cmcTwist",
                                                       "mcpFE", "mcpAA", "ipFE"};

// Position of a joint of the right hand inside a HandConfiguration.
std::size_t slot(Dof dof) {
  return index(dof) - index(handFirstDof(Side::Right));
}
Dof fingerJoint(std::size_t finger, FingerDof joint) {
  return fingerDof(Side::Right, static_cast<Digit>(finger + 1), joint);
}

struct FingerAngles {
  float mcp = 0.0f, pip = 0.0f, dip = 0.0f;
};

struct Tables {
  std::map<std::string, FingerAngles, std::less<>> fingerStates;
  std::map<std::string, std::array<float, 6>, std::less<>> thumbStates;
  std::array<float, 4> spread{};
  std::array<float, 2> crossedAbduction{}, crossedTwist{};  // index, middle
};

std::string path(std::string_view base, std::size_t i, std::string_view member) {
  return std::string(base) + "[" + std::to_string(i) + "]." + std::string(member);
}

}  // namespace

bool solveHandShape(HandConfiguration& angles, ThumbContacts contacts) {
  Posture posture = Posture::neutral();
  applyHandConfiguration(posture, Side::Right, angles);
  HandConstraintSolver solver;
  solver.dofs = posture.dofs;
  solver.side = Side::Right;
  solver.thumbContacts = contacts;
  if (!solver.Run()) return false;
  angles = handConfiguration(posture, Side::Right);
  return true;
}

Result<std::vector<IswaHandShape>> parseIswaHandShapes(std::string_view text) {
  const Json document = Json::parse(text, nullptr, false);
  if (document.is_discarded() || !document.is_object()) return Error{"not a JSON object"};
  if (document.value("format", "") != "signwright.iswa-hands/1") {
    return Error{"format: expected \"signwright.iswa-hands/1\""};
  }
  std::string problems;
  auto problem = [&](const std::string& what) {
    if (!problems.empty()) problems += "\n";
    problems += what;
  };
  auto number = [&](const Json& object, std::string_view key, const std::string& where) {
    const auto it = object.find(key);
    if (it == object.end() || !it->is_number()) {
      problem(where + "." + std::string(key) + ": expected a number of degrees");
      return 0.0f;
    }
    return it->get<float>();
  };
  Tables tables;
  const Json& fingerStates = document.value("fingerStates", Json::object());
  for (const auto& [name, angles] : fingerStates.items()) {
    const std::string where = "fingerStates." + name;
    tables.fingerStates[name] = {number(angles, "mcpFE", where), number(angles, "pipFE", where),
                                 number(angles, "dipFE", where)};
  }
  const Json& thumbStates = document.value("thumbStates", Json::object());
  for (const auto& [name, angles] : thumbStates.items()) {
    std::array<float, 6> joints{};
    for (std::size_t j = 0; j < kThumbJoints.size(); ++j) {
      joints[j] = number(angles, kThumbJoints[j], "thumbStates." + name);
    }
    tables.thumbStates[name] = joints;
  }
  const Json& spread = document.value("spread", Json::object());
  for (std::size_t f = 0; f < kFingerNames.size(); ++f) {
    tables.spread[f] = number(spread, kFingerNames[f], "spread");
  }
  const Json& crossed = document.value("crossed", Json::object());
  for (std::size_t f = 0; f < 2; ++f) {
    const std::string where = "crossed." + std::string(kFingerNames[f]);
    const Json& finger = crossed.value(std::string(kFingerNames[f]), Json::object());
    tables.crossedAbduction[f] = number(finger, "mcpAA", where);
    tables.crossedTwist[f] = number(finger, "mcpTwist", where);
  }

  std::vector<IswaHandShape> shapes;
  const Json& hands = document.value("hands", Json::array());
  if (!hands.is_array()) return Error{"hands: expected an array"};
  for (std::size_t i = 0; i < hands.size(); ++i) {
    const Json& hand = hands[i];
    IswaHandShape shape;
    const std::string key = hand.value("base", "");
    const unsigned long base =
        key.size() == 4 && key[0] == 'S' ? std::strtoul(key.c_str() + 1, nullptr, 16) : 0;
    const auto expected = static_cast<unsigned long>(kFirstHandBase + i);
    if (base != expected) {
      char wanted[8];
      std::snprintf(wanted, sizeof wanted, "S%03lx", expected);
      problem(path("hands", i, "base") + ": expected " + wanted + ", found \"" + key + "\"");
      continue;
    }
    shape.base = static_cast<std::uint16_t>(base);
    shape.iswaId = hand.value("iswaId", "");
    // Category 01 (hands), group, base within the group, variation: "01-GG-BBB-VV".
    const bool idWellFormed = shape.iswaId.size() == 12 && shape.iswaId.starts_with("01-") &&
                              shape.iswaId[5] == '-' && shape.iswaId[9] == '-';
    if (!idWellFormed) {
      problem(path("hands", i, "iswaId") + ": expected an ISWA 2010 hand symbol ID (01-GG-BBB-VV)");
    }
    shape.name = hand.value("name", "");
    if (shape.name.empty()) problem(path("hands", i, "name") + ": the chart's name is missing");
    const bool spreadFingers = hand.value("spread", false);
    for (std::size_t f = 0; f < kFingerNames.size(); ++f) {
      const std::string state = hand.value(std::string(kFingerNames[f]), "");
      const auto it = tables.fingerStates.find(state);
      if (it == tables.fingerStates.end()) {
        problem(path("hands", i, kFingerNames[f]) + ": \"" + state + "\" is not a finger state");
        continue;
      }
      shape.angles[slot(fingerJoint(f, FingerDof::McpFE))] = it->second.mcp;
      shape.angles[slot(fingerJoint(f, FingerDof::PipFE))] = it->second.pip;
      shape.angles[slot(fingerJoint(f, FingerDof::DipFE))] = it->second.dip;
      // Only a finger that is not folded into the palm shows its spread.
      if (spreadFingers && state != "closed") {
        shape.angles[slot(fingerJoint(f, FingerDof::McpAA))] = tables.spread[f];
      }
    }
    if (hand.value("crossed", false)) {
      for (std::size_t f = 0; f < 2; ++f) {
        shape.angles[slot(fingerJoint(f, FingerDof::McpAA))] = tables.crossedAbduction[f];
        shape.angles[slot(fingerJoint(f, FingerDof::McpTwist))] = tables.crossedTwist[f];
      }
    }
    const std::string thumb = hand.value("thumb", "");
    const auto thumbIt = tables.thumbStates.find(thumb);
    if (thumbIt == tables.thumbStates.end()) {
      problem(path("hands", i, "thumb") + ": \"" + thumb + "\" is not a thumb state");
    } else {
      for (std::size_t j = 0; j < kThumbJoints.size(); ++j) {
        shape.angles[slot(thumbDof(Side::Right, static_cast<ThumbDof>(j)))] = thumbIt->second[j];
      }
    }
    if (hand.contains("touches")) {
      const std::string finger = hand.value("touches", "");
      bool known = false;
      for (std::size_t f = 0; f < kFingerNames.size(); ++f) {
        if (finger == kFingerNames[f]) {
          shape.contacts = thumbContactBit(static_cast<Digit>(f + 1));
          known = true;
        }
      }
      if (!known) problem(path("hands", i, "touches") + ": \"" + finger + "\" is not a finger");
    }
    // The shape as the hand can take it: the kernel's constraint solver, with the contact.
    if (!solveHandShape(shape.angles, shape.contacts)) {
      problem(path("hands", i, "base") + ": the hand constraint solver refused the shape");
      continue;
    }
    shapes.push_back(std::move(shape));
  }
  if (problems.empty() && shapes.size() != kHandBaseCount) {
    problem("hands: expected " + std::to_string(kHandBaseCount) + " hand bases, found " +
            std::to_string(shapes.size()));
  }
  if (!problems.empty()) return Error{problems};
  return shapes;
}

std::span<const IswaHandShape> iswaHandShapes() {
  // The table is part of the program: a malformed one is a build defect, found by the tests.
  static const std::vector<IswaHandShape> shapes = [] {
    auto parsed = parseIswaHandShapes(detail::iswa2010HandsJsonText());
    if (!parsed) std::abort();
    return std::move(*parsed);
  }();
  return shapes;
}

const IswaHandShape* iswaHandShape(std::uint16_t base) {
  if (base < kFirstHandBase || base > kLastHandBase) return nullptr;
  return &iswaHandShapes()[base - kFirstHandBase];
}

}  // namespace signwright::signwriting
