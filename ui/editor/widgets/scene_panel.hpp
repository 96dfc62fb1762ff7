#pragma once
// The scene panel (a view of SceneModel): each view's camera (focus, orbit, zoom), the background
// colour, the room, the character from the pool of avatars, the render style, and recording the
// gesture or the sign as a numbered PNG image sequence.

#include <QImage>

#include <functional>

#include "editor_panel.hpp"
#include "scene_model.hpp"
#include "scene_settings.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace signwright::editor {

class SceneModel;

class ScenePanel : public EditorPanel {
  Q_OBJECT

 public:
  // Renders one frame of a recording at a size in pixels.
  using FrameRenderer = std::function<Result<QImage>(const Posture&, const OrbitCamera&, int, int)>;

  explicit ScenePanel(SceneModel& model, QWidget* parent = nullptr);
  void setFrameRenderer(FrameRenderer renderer);

  // Records synchronously into `directory` (tests and scripts); the button records in steps.
  Status record(const QString& directory);
  QLineEdit* directoryEdit() const { return directory_; }
  QPushButton* recordButton() const { return record_; }

 private:
  void retranslate() override;
  void refresh();
  ViewId chosenView() const;
  void chooseBackground();
  void recordInSteps();
  void recordStep();

  SceneModel& model_;
  FrameRenderer frames_;
  QGroupBox* cameraBox_ = nullptr;
  QGroupBox* lookBox_ = nullptr;
  QGroupBox* recordBox_ = nullptr;
  QLabel* viewLabel_ = nullptr;
  QComboBox* view_ = nullptr;
  QLabel* focusLabel_ = nullptr;
  QComboBox* focus_ = nullptr;
  QLabel* yawLabel_ = nullptr;
  QDoubleSpinBox* yaw_ = nullptr;
  QLabel* pitchLabel_ = nullptr;
  QDoubleSpinBox* pitch_ = nullptr;
  QLabel* distanceLabel_ = nullptr;
  QDoubleSpinBox* distance_ = nullptr;
  QPushButton* resetCamera_ = nullptr;
  QLabel* mouseHelp_ = nullptr;
  QPushButton* background_ = nullptr;
  QCheckBox* room_ = nullptr;
  QLabel* characterLabel_ = nullptr;
  QComboBox* character_ = nullptr;
  QLabel* styleLabel_ = nullptr;
  QComboBox* style_ = nullptr;
  QLabel* sourceLabel_ = nullptr;
  QComboBox* source_ = nullptr;
  QLabel* fpsLabel_ = nullptr;
  QDoubleSpinBox* fps_ = nullptr;
  QLabel* sizeLabel_ = nullptr;
  QSpinBox* width_ = nullptr;
  QSpinBox* height_ = nullptr;
  QLabel* directoryLabel_ = nullptr;
  QLineEdit* directory_ = nullptr;
  QPushButton* browse_ = nullptr;
  QPushButton* record_ = nullptr;
  QProgressBar* progress_ = nullptr;
  RecordingPlan recording_;
  std::size_t recordingNext_ = 0;
  OrbitCamera recordingCamera_;
  QString recordingDirectory_;
};

}  // namespace signwright::editor
