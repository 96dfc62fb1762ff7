#pragma once
// The hand configuration panel's model: which hand and which digit the controls act on, the joint
// values, and the edits. A joint the user dials is the solver's active DOF: it keeps its value as
// far as the constraints allow and the passive joints follow (hand_constraint_solver.hpp). Every
// change is one command on the document's stack; a dial drag merges into one.

#include <QString>

#include <array>
#include <optional>
#include <vector>

#include "posture_model.hpp"
#include "signwright/kernel/constraint_groups.hpp"
#include "signwright/kernel/dof.hpp"
#include "signwright/kernel/hand_constraint_solver.hpp"
#include "signwright/lexicon/entries.hpp"

namespace signwright::editor {

class EditorDocument;
class LexiconSession;

// The DOFs the panel's controls drive for one digit.
struct DigitControls {
  // The three flexion dials, from the base joint to the tip: thumb CMC, MCP, IP; a finger's MCP,
  // PIP, DIP.
  std::array<Dof, 3> flexion{};
  Dof baseAbduction{};                 // thumb cmcAA, a finger's mcpAA
  std::optional<Dof> middleAbduction;  // thumb mcpAA only; fingers have none
};
DigitControls digitControls(Side side, Digit digit);

// One joint the solver moved that the user did not touch.
struct FollowedJoint {
  Dof dof{};
  float before = 0.0f;
  float after = 0.0f;
  ConstraintGroup group = ConstraintGroup::StaticLimits;
};

class HandConfigurationModel : public PostureModel {
  Q_OBJECT

 public:
  HandConfigurationModel(EditorDocument& document, LexiconSession* session,
                         QObject* parent = nullptr);

  Side side() const { return side_; }
  void setSide(Side side);
  Digit digit() const { return digit_; }
  void setDigit(Digit digit);
  DigitControls controls() const { return digitControls(side_, digit_); }

  float value(Dof dof) const;
  // Sets one joint, solving the hand with it active. During an interaction (a dial drag) the
  // edits merge into one command.
  void setValue(Dof dof, float value);
  // What the last setValue made the other joints do (for the panel's "followed" line).
  const std::vector<FollowedJoint>& followed() const { return followed_; }
  // Whether a constraint group applies to the posture (Posture::constraintsOff). Undoable.
  bool constraintGroupOn(ConstraintGroup group) const;
  void setConstraintGroupOn(ConstraintGroup group, bool on);

  // Gives `side` the hand shape of a lexicon entry (a right hand, mirrored for the left). Undoable.
  void applyHandShape(Side side, const lexicon::HandConfigurationEntry& entry);
  // Saves the chosen hand's configuration to the lexicon as `name` (replacing an entry of that
  // name). Undoable.
  Status saveToLexicon(const QString& name, const std::vector<lexicon::Notation>& notations,
                       const std::vector<std::uint8_t>& iconPng = {});

  // The name of the lexicon hand shape the chosen hand carries (rHand.ID / lHand.ID), or "".
  QString handShapeName(Side side) const;

  static const HandConstraintOptions& solverOptions();

 private:
  Side side_ = Side::Right;
  Digit digit_ = Digit::Index;
  std::vector<FollowedJoint> followed_;
};

// "index MCP flexion" for people.
QString jointLabel(Dof dof);

}  // namespace signwright::editor
