#pragma once
// The facial signals panel's model: one of the six basic expressions with its degree, head nod,
// tilt and turn, gaze, and the eye and mouth features (feature ids the avatar gives shapes to).
// Applying and saving lexicon facial signals. Every change is a command on the document's stack.

#include <QString>

#include <optional>

#include "posture_model.hpp"
#include "signwright/kernel/dof.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/lexicon/entries.hpp"

namespace signwright::editor {

class EditorDocument;
class LexiconSession;

// The head DOFs a facial signal may carry.
inline constexpr Dof kHeadDofs[5] = {Dof::head_nodA, Dof::head_tiltA, Dof::head_turnA,
                                     Dof::head_gazeTurnA, Dof::head_gazeRaiseA};
// The feature fields: right eye, left eye, mouth.
inline constexpr Field kFeatureFields[3] = {Field::head_rEyeID, Field::head_lEyeID,
                                            Field::head_mouthID};

QString expressionLabel(lexicon::FacialExpression expression);

class FacialSignalModel : public PostureModel {
  Q_OBJECT

 public:
  FacialSignalModel(EditorDocument& document, LexiconSession* session, QObject* parent = nullptr);

  std::optional<lexicon::FacialExpression> expression() const;
  // None clears the expression; choosing one starts at full degree when none was set.
  void setExpression(std::optional<lexicon::FacialExpression> expression);
  float degree() const;
  void setDegree(float degree);

  float headValue(Dof dof) const;
  void setHeadValue(Dof dof, float value);
  std::int64_t feature(Field field) const;
  void setFeature(Field field, std::int64_t id);

  // The current posture's facial signal as a lexicon entry named `name`.
  lexicon::FacialSignalEntry currentSignal(const QString& name) const;
  void applySignal(const lexicon::FacialSignalEntry& entry);
  Status saveToLexicon(const QString& name);
};

}  // namespace signwright::editor
