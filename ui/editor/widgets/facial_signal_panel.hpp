#pragma once
// The facial signals panel (a view of FacialSignalModel): the six basic expressions with their
// degree, head nod/tilt/turn, gaze, eye-and-brow and mouth features, lexicon facial signals to use,
// and saving the current one. The expressions and feature components are the choices the avatar's
// body model describes (plugin::FacialChoice): its names, and which of them it shows.

#include <array>
#include <cstdint>
#include <vector>

#include "editor_panel.hpp"
#include "signwright/kernel/plugin/body_model.hpp"

class QButtonGroup;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QComboBox;

namespace signwright::editor {

class DofControl;
class FacialSignalModel;
class LexiconSession;

class FacialSignalPanel : public EditorPanel {
  Q_OBJECT

 public:
  FacialSignalPanel(FacialSignalModel& model, LexiconSession* session, QWidget* parent = nullptr);

  QPushButton* expressionButton(int id) const { return expressions_[static_cast<std::size_t>(id)]; }
  DofControl* degreeControl() const { return degree_; }
  // The feature components: brow and lid of each eye (0 right, 1 left), the mouth's lips,
  // opening and cheeks; each lists the kernel's components in order.
  QComboBox* browChoice(int eye) const { return brows_[static_cast<std::size_t>(eye)]; }
  QComboBox* lidChoice(int eye) const { return lids_[static_cast<std::size_t>(eye)]; }
  QComboBox* lipsChoice() const { return lips_; }
  QComboBox* openingChoice() const { return opening_; }
  QComboBox* cheeksChoice() const { return cheeks_; }

  // The avatar's facial choices (BodyModel::facialChoices()); the kernel's, all shown, until set.
  // What the posture stores is the same whatever the avatar: only the names and the marks of
  // choices the avatar does not show change.
  void setFacialChoices(std::vector<plugin::FacialChoice> choices);

 private:
  void retranslate() override;
  void refresh();
  void refreshSignals();
  void featureChosen();
  QString codeText(std::int64_t code, bool known) const;
  // A choice's text: the translated kernel name, or the body model's own name, marked when the
  // avatar does not show it.
  QString choiceText(plugin::FacialPart part, int value, const char* kernelText,
                     std::string_view kernelName) const;
  const plugin::FacialChoice* choice(plugin::FacialPart part, int value) const;

  std::vector<plugin::FacialChoice> choices_ = plugin::canonicalFacialChoices();

  FacialSignalModel& model_;
  LexiconSession* session_;
  QGroupBox* expressionBox_ = nullptr;
  QGroupBox* headBox_ = nullptr;
  QGroupBox* featuresBox_ = nullptr;
  QGroupBox* lexiconBox_ = nullptr;
  QButtonGroup* expressionGroup_ = nullptr;
  std::array<QPushButton*, 7> expressions_{};  // none, then facialID 1..6
  DofControl* degree_ = nullptr;
  std::vector<DofControl*> head_;
  std::array<QLabel*, 3> featureLabels_{};  // right eye, left eye, mouth
  std::array<QLabel*, 3> codes_{};          // the code each makes
  std::array<QComboBox*, 2> brows_{}, lids_{};
  std::array<QLabel*, 2> browLabels_{}, lidLabels_{};
  QComboBox* lips_ = nullptr;
  QComboBox* opening_ = nullptr;
  QComboBox* cheeks_ = nullptr;
  QLabel* lipsLabel_ = nullptr;
  QLabel* openingLabel_ = nullptr;
  QLabel* cheeksLabel_ = nullptr;
  QListWidget* lexiconSignals_ = nullptr;
  QPushButton* use_ = nullptr;
  QLabel* nameLabel_ = nullptr;
  QLineEdit* name_ = nullptr;
  QPushButton* save_ = nullptr;
};

}  // namespace signwright::editor
