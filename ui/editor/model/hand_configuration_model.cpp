#include "hand_configuration_model.hpp"

#include <QCoreApplication>

#include <cmath>

#include "dof_labels.hpp"
#include "editor_document.hpp"
#include "lexicon_session.hpp"

namespace signwright::editor {

namespace {

Field handIdField(Side side) {
  return side == Side::Right ? Field::rHand_ID : Field::lHand_ID;
}

bool isHandDof(Dof dof, Side side) {
  const std::size_t first = index(handFirstDof(side));
  return index(dof) >= first && index(dof) < first + kHandDofCount;
}

}  // namespace

DigitControls digitControls(Side side, Digit digit) {
  DigitControls controls;
  if (digit == Digit::Thumb) {
    controls.flexion = {thumbDof(side, ThumbDof::CmcFE), thumbDof(side, ThumbDof::McpFE),
                        thumbDof(side, ThumbDof::IpFE)};
    controls.baseAbduction = thumbDof(side, ThumbDof::CmcAA);
    controls.middleAbduction = thumbDof(side, ThumbDof::McpAA);
  } else {
    controls.flexion = {fingerDof(side, digit, FingerDof::McpFE),
                        fingerDof(side, digit, FingerDof::PipFE),
                        fingerDof(side, digit, FingerDof::DipFE)};
    controls.baseAbduction = fingerDof(side, digit, FingerDof::McpAA);
  }
  return controls;
}

QString jointLabel(Dof dof) {
  return dofLabelWithoutSide(dof);
}

const HandConstraintOptions& HandConfigurationModel::solverOptions() {
  static const HandConstraintOptions options;
  return options;
}

HandConfigurationModel::HandConfigurationModel(EditorDocument& document, LexiconSession* session,
                                               QObject* parent)
    : PostureModel(document, session, parent) {}

void HandConfigurationModel::setSide(Side side) {
  if (side == side_) return;
  side_ = side;
  followed_.clear();
  emit changed();
}

void HandConfigurationModel::setDigit(Digit digit) {
  if (digit == digit_) return;
  digit_ = digit;
  followed_.clear();
  emit changed();
}

float HandConfigurationModel::value(Dof dof) const {
  return document_.posture()[dof];
}

void HandConfigurationModel::setValue(Dof dof, float value) {
  if (!std::isfinite(value)) return;
  Posture posture = document_.posture();
  const Posture before = posture;
  posture[dof] = value;
  HandConstraintContext context;
  solvePosture(posture, solverOptions(), dof, &context);
  // A hand changed joint by joint is no longer the lexicon shape it came from.
  for (Side side : {Side::Right, Side::Left}) {
    if (isHandDof(dof, side)) posture[handIdField(side)] = 0;
  }
  // The last adjustment of each passive joint says where it ended and why.
  followed_.clear();
  for (const ConstraintAdjustment& adjustment : context.adjustments()) {
    if (adjustment.dof == dof) continue;
    auto existing = std::find_if(followed_.begin(), followed_.end(),
                                 [&](const FollowedJoint& f) { return f.dof == adjustment.dof; });
    if (existing == followed_.end()) {
      followed_.push_back(
          {adjustment.dof, before[adjustment.dof], posture[adjustment.dof], adjustment.group});
    } else {
      existing->after = posture[adjustment.dof];
      existing->group = adjustment.group;
    }
  }
  std::erase_if(followed_,
                [](const FollowedJoint& f) { return std::abs(f.after - f.before) < 1e-3f; });
  document_.editPosture(posture,
                        QCoreApplication::translate("HandConfigurationModel", "Set %1 to %2")
                            .arg(dofLabel(dof), dofValueText(dof, posture[dof])),
                        static_cast<int>(index(dof)) + 1);
  emit changed();
}

bool HandConfigurationModel::constraintGroupOn(ConstraintGroup group) const {
  const std::uint32_t enabled = enabledConstraintGroups(document_.posture(), solverOptions());
  return (enabled & constraintBit(group)) != 0;
}

void HandConfigurationModel::setConstraintGroupOn(ConstraintGroup group, bool on) {
  Posture posture = document_.posture();
  if (on) {
    posture.constraintsOff &= ~constraintBit(group);
    // Back on, the group applies at once: the hands are made natural again.
    solvePosture(posture, solverOptions());
  } else {
    posture.constraintsOff |= constraintBit(group);
  }
  followed_.clear();
  document_.editPosture(
      posture, (on ? QCoreApplication::translate("HandConfigurationModel", "Switch on \"%1\"")
                   : QCoreApplication::translate("HandConfigurationModel", "Switch off \"%1\""))
                   .arg(constraintGroupLabel(group)));
}

void HandConfigurationModel::applyHandShape(Side side,
                                            const lexicon::HandConfigurationEntry& entry) {
  Posture posture = document_.posture();
  applyHandConfiguration(posture, side, entry.angles);
  posture[handIdField(side)] = entry.id;
  followed_.clear();
  document_.editPosture(
      posture,
      QCoreApplication::translate("HandConfigurationModel", "Give the %1 hand the shape \"%2\"")
          .arg(sideLabel(side).toLower(), QString::fromStdString(entry.name)));
}

Status HandConfigurationModel::saveToLexicon(const QString& name,
                                             const std::vector<lexicon::Notation>& notations,
                                             const std::vector<std::uint8_t>& iconPng) {
  if (session_ == nullptr) return Error{"no lexicon is open"};
  const QString trimmed = name.trimmed();
  if (trimmed.isEmpty()) return Error{"a hand shape needs a name"};
  lexicon::HandConfigurationEntry entry;
  entry.name = trimmed.toStdString();
  entry.angles = handConfiguration(document_.posture(), side_);
  entry.notations = notations;
  entry.icon = iconPng;
  entry.info.source = "Signwright editor";
  return session_->saveHandConfiguration(document_, entry);
}

QString HandConfigurationModel::handShapeName(Side side) const {
  const std::int64_t id = document_.posture()[handIdField(side)];
  if (id == 0 || session_ == nullptr) return {};
  const auto entry = session_->handConfiguration(id);
  return entry ? QString::fromStdString(entry->name) : QString();
}

}  // namespace signwright::editor
