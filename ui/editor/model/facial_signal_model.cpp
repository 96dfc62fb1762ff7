#include "facial_signal_model.hpp"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

#include "dof_labels.hpp"
#include "editor_document.hpp"
#include "lexicon_session.hpp"

namespace signwright::editor {

QString expressionLabel(lexicon::FacialExpression expression) {
  switch (expression) {
    case lexicon::FacialExpression::Anger:
      return QCoreApplication::translate("FacialSignalModel", "Anger");
    case lexicon::FacialExpression::Disgust:
      return QCoreApplication::translate("FacialSignalModel", "Disgust");
    case lexicon::FacialExpression::Fear:
      return QCoreApplication::translate("FacialSignalModel", "Fear");
    case lexicon::FacialExpression::Happiness:
      return QCoreApplication::translate("FacialSignalModel", "Happiness");
    case lexicon::FacialExpression::Sadness:
      return QCoreApplication::translate("FacialSignalModel", "Sadness");
    case lexicon::FacialExpression::Surprise:
      return QCoreApplication::translate("FacialSignalModel", "Surprise");
  }
  return {};
}

FacialSignalModel::FacialSignalModel(EditorDocument& document, LexiconSession* session,
                                     QObject* parent)
    : PostureModel(document, session, parent) {}

std::optional<lexicon::FacialExpression> FacialSignalModel::expression() const {
  const std::int64_t id = document_.posture()[Field::head_facialID];
  if (id < 1 || id > 6) return std::nullopt;
  return static_cast<lexicon::FacialExpression>(id);
}

void FacialSignalModel::setExpression(std::optional<lexicon::FacialExpression> expression) {
  Posture posture = document_.posture();
  posture[Field::head_facialID] = expression ? static_cast<std::int64_t>(*expression) : 0;
  if (!expression) {
    posture[Dof::head_facialDegree] = 0.0f;
  } else if (posture[Dof::head_facialDegree] <= 0.0f) {
    posture[Dof::head_facialDegree] = 1.0f;
  }
  document_.editPosture(
      posture, expression ? QCoreApplication::translate("FacialSignalModel", "Expression: %1")
                                .arg(expressionLabel(*expression))
                          : QCoreApplication::translate("FacialSignalModel", "No expression"));
}

float FacialSignalModel::degree() const {
  return document_.posture()[Dof::head_facialDegree];
}

void FacialSignalModel::setDegree(float degree) {
  if (!std::isfinite(degree)) return;
  Posture posture = document_.posture();
  const DofInfo& info = dofInfo(Dof::head_facialDegree);
  posture[Dof::head_facialDegree] = std::clamp(degree, info.min, info.max);
  document_.editPosture(posture,
                        QCoreApplication::translate("FacialSignalModel", "Expression degree %1")
                            .arg(static_cast<double>(posture[Dof::head_facialDegree]), 0, 'f', 2),
                        static_cast<int>(index(Dof::head_facialDegree)) + 1);
}

float FacialSignalModel::headValue(Dof dof) const {
  return document_.posture()[dof];
}

void FacialSignalModel::setHeadValue(Dof dof, float value) {
  if (!std::isfinite(value)) return;
  Posture posture = document_.posture();
  const DofInfo& info = dofInfo(dof);
  posture[dof] = std::clamp(value, info.min, info.max);
  document_.editPosture(posture,
                        QCoreApplication::translate("FacialSignalModel", "Set %1 to %2")
                            .arg(dofLabel(dof), dofValueText(dof, posture[dof])),
                        static_cast<int>(index(dof)) + 1);
}

std::int64_t FacialSignalModel::feature(Field field) const {
  return document_.posture()[field];
}

void FacialSignalModel::setFeature(Field field, std::int64_t id) {
  Posture posture = document_.posture();
  const FieldInfo& info = fieldInfo(field);
  posture[field] = std::clamp(id, info.min, info.max);
  QString what;
  switch (field) {
    case Field::head_rEyeID:
      what = QCoreApplication::translate("FacialSignalModel", "Right eye and brow shape %1");
      break;
    case Field::head_lEyeID:
      what = QCoreApplication::translate("FacialSignalModel", "Left eye and brow shape %1");
      break;
    default:
      what = QCoreApplication::translate("FacialSignalModel", "Mouth shape %1");
      break;
  }
  document_.editPosture(posture, what.arg(posture[field]));
}

lexicon::FacialSignalEntry FacialSignalModel::currentSignal(const QString& name) const {
  const Posture& posture = document_.posture();
  lexicon::FacialSignalEntry entry;
  entry.name = name.trimmed().toStdString();
  entry.expression = expression();
  entry.degree = entry.expression ? posture[Dof::head_facialDegree] : 1.0f;
  entry.rEyeId = posture[Field::head_rEyeID];
  entry.lEyeId = posture[Field::head_lEyeID];
  entry.mouthId = posture[Field::head_mouthID];
  for (Dof dof : kHeadDofs) {
    if (posture[dof] != 0.0f) entry.head.emplace_back(dof, posture[dof]);
  }
  entry.info.source = "Signwright editor";
  return entry;
}

void FacialSignalModel::applySignal(const lexicon::FacialSignalEntry& entry) {
  Posture posture = document_.posture();
  for (Dof dof : kHeadDofs) posture[dof] = 0.0f;  // the signal's head movement replaces the old
  entry.applyTo(posture);
  document_.editPosture(
      posture, QCoreApplication::translate("FacialSignalModel", "Use the facial signal \"%1\"")
                   .arg(QString::fromStdString(entry.name)));
}

Status FacialSignalModel::saveToLexicon(const QString& name) {
  if (session_ == nullptr) return Error{"no lexicon is open"};
  if (name.trimmed().isEmpty()) return Error{"a facial signal needs a name"};
  return session_->saveFacialSignal(document_, currentSignal(name));
}

}  // namespace signwright::editor
