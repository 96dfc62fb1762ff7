#pragma once
// The hand configuration panel (a view of HandConfigurationModel): hand and thumb/finger choice,
// three flexion dials, the base-joint abduction slider and the middle-joint abduction slider (thumb
// only; greyed for fingers), exact numeric inputs, a table of the whole hand in which the joints
// that followed the last edit light up, the constraint group switches, and saving to the lexicon.

#include <array>
#include <functional>

#include "editor_panel.hpp"
#include "signwright/kernel/constraint_groups.hpp"
#include "signwright/kernel/posture.hpp"

class QButtonGroup;
class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QTableWidget;

namespace signwright::editor {

class DofControl;
class HandConfigurationModel;

class HandConfigurationPanel : public EditorPanel {
  Q_OBJECT

 public:
  explicit HandConfigurationPanel(HandConfigurationModel& model, QWidget* parent = nullptr);

  // Renders an icon for a hand shape being saved (a PNG-able image); optional.
  void setIconRenderer(std::function<QImage(const HandConfiguration&)> renderer);

  // The controls, for tests and for the keyboard focus chain.
  DofControl* flexionControl(int joint) const { return flexion_[static_cast<std::size_t>(joint)]; }
  DofControl* baseAbductionControl() const { return baseAbduction_; }
  DofControl* middleAbductionControl() const { return middleAbduction_; }
  QRadioButton* digitButton(Digit digit) const;
  QRadioButton* sideButton(Side side) const;
  QCheckBox* constraintSwitch(ConstraintGroup group) const;
  QTableWidget* handTable() const { return table_; }
  QLabel* followedLabel() const { return followed_; }
  QLineEdit* nameEdit() const { return name_; }
  QPushButton* saveButton() const { return save_; }

 private:
  void retranslate() override;
  void refresh();
  void save();

  HandConfigurationModel& model_;
  std::function<QImage(const HandConfiguration&)> iconRenderer_;
  QGroupBox* handBox_ = nullptr;
  QGroupBox* digitBox_ = nullptr;
  QGroupBox* jointsBox_ = nullptr;
  QGroupBox* wholeHandBox_ = nullptr;
  QGroupBox* constraintsBox_ = nullptr;
  QGroupBox* saveBox_ = nullptr;
  std::array<QRadioButton*, 2> sides_{};
  std::array<QRadioButton*, kDigitCount> digits_{};
  std::array<DofControl*, 3> flexion_{};
  DofControl* baseAbduction_ = nullptr;
  DofControl* middleAbduction_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* followed_ = nullptr;
  std::array<QCheckBox*, kConstraintGroupCount> constraints_{};
  QLabel* nameLabel_ = nullptr;
  QLineEdit* name_ = nullptr;
  QLabel* notationLabel_ = nullptr;
  QComboBox* notationSystem_ = nullptr;
  QLineEdit* notationCode_ = nullptr;
  QPushButton* save_ = nullptr;
};

}  // namespace signwright::editor
