#include "scene_panel.hpp"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTimer>

#include "scene_model.hpp"

namespace signwright::editor {

namespace {

QString frameFile(const QString& directory, std::size_t frame) {
  return QDir(directory).filePath(
      QStringLiteral("frame_%1.png").arg(frame, 5, 10, QLatin1Char('0')));
}

}  // namespace

ScenePanel::ScenePanel(SceneModel& model, QWidget* parent) : EditorPanel(parent), model_(model) {
  auto* layout = new QHBoxLayout(this);

  cameraBox_ = new QGroupBox(this);
  auto* camera = new QGridLayout(cameraBox_);
  viewLabel_ = new QLabel(cameraBox_);
  view_ = new QComboBox(cameraBox_);
  for (int i = 1; i <= 3; ++i) view_->addItem(QString(), i);
  viewLabel_->setBuddy(view_);
  focusLabel_ = new QLabel(cameraBox_);
  focus_ = new QComboBox(cameraBox_);
  for (int i = 1; i <= 4; ++i) focus_->addItem(QString(), i);
  focusLabel_->setBuddy(focus_);
  yawLabel_ = new QLabel(cameraBox_);
  yaw_ = new QDoubleSpinBox(cameraBox_);
  yaw_->setRange(-180.0, 180.0);
  yaw_->setWrapping(true);
  yaw_->setSuffix(QStringLiteral("°"));
  yawLabel_->setBuddy(yaw_);
  pitchLabel_ = new QLabel(cameraBox_);
  pitch_ = new QDoubleSpinBox(cameraBox_);
  pitch_->setRange(-85.0, 85.0);
  pitch_->setSuffix(QStringLiteral("°"));
  pitchLabel_->setBuddy(pitch_);
  distanceLabel_ = new QLabel(cameraBox_);
  distance_ = new QDoubleSpinBox(cameraBox_);
  distance_->setRange(0.15, 12.0);
  distance_->setDecimals(2);
  distance_->setSingleStep(0.1);
  distance_->setSuffix(QStringLiteral(" m"));
  distanceLabel_->setBuddy(distance_);
  resetCamera_ = new QPushButton(cameraBox_);
  mouseHelp_ = new QLabel(cameraBox_);
  mouseHelp_->setWordWrap(true);
  camera->addWidget(viewLabel_, 0, 0);
  camera->addWidget(view_, 0, 1);
  camera->addWidget(focusLabel_, 1, 0);
  camera->addWidget(focus_, 1, 1);
  camera->addWidget(yawLabel_, 2, 0);
  camera->addWidget(yaw_, 2, 1);
  camera->addWidget(pitchLabel_, 3, 0);
  camera->addWidget(pitch_, 3, 1);
  camera->addWidget(distanceLabel_, 4, 0);
  camera->addWidget(distance_, 4, 1);
  camera->addWidget(resetCamera_, 5, 0, 1, 2);
  camera->addWidget(mouseHelp_, 6, 0, 1, 2);
  layout->addWidget(cameraBox_, 1);
  connect(view_, &QComboBox::activated, this, &ScenePanel::refresh);
  auto setCamera = [this] {
    OrbitCamera next = model_.camera(chosenView());
    next.focus = static_cast<OrbitCamera::Focus>(focus_->currentData().toInt());
    next.yaw = static_cast<float>(yaw_->value());
    next.pitch = static_cast<float>(pitch_->value());
    next.distance = static_cast<float>(distance_->value());
    model_.setCamera(chosenView(), next);
  };
  connect(focus_, &QComboBox::activated, this, setCamera);
  for (QDoubleSpinBox* box : {yaw_, pitch_, distance_}) {
    connect(box, &QDoubleSpinBox::valueChanged, this, setCamera);
  }
  connect(resetCamera_, &QPushButton::clicked, this, [this] { model_.resetCamera(chosenView()); });

  lookBox_ = new QGroupBox(this);
  auto* look = new QGridLayout(lookBox_);
  background_ = new QPushButton(lookBox_);
  room_ = new QCheckBox(lookBox_);
  characterLabel_ = new QLabel(lookBox_);
  character_ = new QComboBox(lookBox_);
  characterLabel_->setBuddy(character_);
  styleLabel_ = new QLabel(lookBox_);
  style_ = new QComboBox(lookBox_);
  styleLabel_->setBuddy(style_);
  look->addWidget(background_, 0, 0, 1, 2);
  look->addWidget(room_, 1, 0, 1, 2);
  look->addWidget(characterLabel_, 2, 0);
  look->addWidget(character_, 2, 1);
  look->addWidget(styleLabel_, 3, 0);
  look->addWidget(style_, 3, 1);
  look->setRowStretch(4, 1);
  layout->addWidget(lookBox_, 1);
  connect(background_, &QPushButton::clicked, this, &ScenePanel::chooseBackground);
  connect(room_, &QCheckBox::clicked, this, [this](bool on) { model_.setShowRoom(on); });
  connect(character_, &QComboBox::activated, this,
          [this] { model_.setCharacter(character_->currentData().toString()); });
  connect(style_, &QComboBox::activated, this,
          [this] { model_.setRenderStyle(style_->currentData().toString()); });

  recordBox_ = new QGroupBox(this);
  auto* record = new QGridLayout(recordBox_);
  sourceLabel_ = new QLabel(recordBox_);
  source_ = new QComboBox(recordBox_);
  source_->addItem(QString(), static_cast<int>(RecordingSource::Gesture));
  source_->addItem(QString(), static_cast<int>(RecordingSource::Sign));
  sourceLabel_->setBuddy(source_);
  fpsLabel_ = new QLabel(recordBox_);
  fps_ = new QDoubleSpinBox(recordBox_);
  fps_->setRange(1.0, 120.0);
  fps_->setValue(24.0);
  fpsLabel_->setBuddy(fps_);
  sizeLabel_ = new QLabel(recordBox_);
  width_ = new QSpinBox(recordBox_);
  height_ = new QSpinBox(recordBox_);
  width_->setRange(16, 4096);
  height_->setRange(16, 4096);
  width_->setValue(640);
  height_->setValue(480);
  sizeLabel_->setBuddy(width_);
  directoryLabel_ = new QLabel(recordBox_);
  directory_ = new QLineEdit(recordBox_);
  directoryLabel_->setBuddy(directory_);
  browse_ = new QPushButton(recordBox_);
  record_ = new QPushButton(recordBox_);
  progress_ = new QProgressBar(recordBox_);
  progress_->setVisible(false);
  record->addWidget(sourceLabel_, 0, 0);
  record->addWidget(source_, 0, 1, 1, 2);
  record->addWidget(fpsLabel_, 1, 0);
  record->addWidget(fps_, 1, 1, 1, 2);
  record->addWidget(sizeLabel_, 2, 0);
  record->addWidget(width_, 2, 1);
  record->addWidget(height_, 2, 2);
  record->addWidget(directoryLabel_, 3, 0);
  record->addWidget(directory_, 3, 1);
  record->addWidget(browse_, 3, 2);
  record->addWidget(record_, 4, 0, 1, 3);
  record->addWidget(progress_, 5, 0, 1, 3);
  record->setRowStretch(6, 1);
  layout->addWidget(recordBox_, 1);
  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString chosen =
        QFileDialog::getExistingDirectory(this, tr("Record into"), directory_->text());
    if (!chosen.isEmpty()) directory_->setText(chosen);
  });
  connect(record_, &QPushButton::clicked, this, &ScenePanel::recordInSteps);

  connect(&model_, &SceneModel::changed, this, &ScenePanel::refresh);
  connect(&model_, &SceneModel::cameraChanged, this, [this](ViewId view) {
    if (view == chosenView()) refresh();
  });
  retranslate();
}

void ScenePanel::setFrameRenderer(FrameRenderer renderer) {
  frames_ = std::move(renderer);
}

ViewId ScenePanel::chosenView() const {
  return static_cast<ViewId>(view_->currentData().toInt());
}

void ScenePanel::retranslate() {
  cameraBox_->setTitle(tr("Cameras"));
  viewLabel_->setText(tr("&View:"));
  view_->setItemText(0, tr("Main view"));
  view_->setItemText(1, tr("Right hand view"));
  view_->setItemText(2, tr("Left hand view"));
  focusLabel_->setText(tr("&Looks at:"));
  focus_->setItemText(0, tr("the body"));
  focus_->setItemText(1, tr("the head"));
  focus_->setItemText(2, tr("the right hand"));
  focus_->setItemText(3, tr("the left hand"));
  yawLabel_->setText(tr("&Orbit:"));
  yaw_->setToolTip(tr("Turns the camera around what it looks at; 0° looks at the signer's front."));
  pitchLabel_->setText(tr("&Height:"));
  pitch_->setToolTip(tr("Raises the camera above (or lowers it below) what it looks at."));
  distanceLabel_->setText(tr("&Zoom (distance):"));
  resetCamera_->setText(tr("&Reset camera"));
  mouseHelp_->setText(
      tr("In a view: drag empty space to orbit, right-drag to move the focus, wheel "
         "to zoom, double-click to reset."));
  lookBox_->setTitle(tr("Look"));
  background_->setText(tr("&Background colour…"));
  room_->setText(tr("Show the &room"));
  room_->setToolTip(tr("A floor and walls around the signer make depth easier to read."));
  characterLabel_->setText(tr("&Character:"));
  character_->setToolTip(tr("The avatar that signs: every body model plugin's characters."));
  styleLabel_->setText(tr("Render &style:"));
  recordBox_->setTitle(tr("Record an image sequence"));
  sourceLabel_->setText(tr("&What:"));
  source_->setItemText(0, tr("the gesture"));
  source_->setItemText(1, tr("the sign"));
  fpsLabel_->setText(tr("&Frames per second:"));
  sizeLabel_->setText(tr("Si&ze (pixels):"));
  directoryLabel_->setText(tr("&Folder:"));
  directory_->setPlaceholderText(tr("where the frame_00000.png files go"));
  browse_->setText(tr("Browse…"));
  record_->setText(tr("Re&cord"));
  record_->setToolTip(tr("Renders every frame of the main view's camera into numbered PNG files."));
  refresh();
}

void ScenePanel::refresh() {
  const OrbitCamera& camera = model_.camera(chosenView());
  {
    const QSignalBlocker a(focus_), b(yaw_), c(pitch_), d(distance_);
    focus_->setCurrentIndex(focus_->findData(static_cast<int>(camera.focus)));
    yaw_->setValue(camera.yaw);
    pitch_->setValue(camera.pitch);
    distance_->setValue(camera.distance);
  }
  const QColor colour = model_.background();
  background_->setStyleSheet(
      QStringLiteral("QPushButton { border-left: 18px solid %1; padding-left: 6px; }")
          .arg(colour.name()));
  background_->setToolTip(tr("Background %1").arg(colour.name()));
  {
    const QSignalBlocker blocker(room_);
    room_->setChecked(model_.showRoom());
  }
  {
    const QSignalBlocker blocker(character_);
    character_->clear();
    for (const Choice& choice : model_.characters()) {
      character_->addItem(choice.name, choice.id);
      character_->setItemData(character_->count() - 1, choice.description, Qt::ToolTipRole);
    }
    const int found = character_->findData(model_.character());
    character_->setCurrentIndex(found >= 0 ? found : 0);
    character_->setEnabled(character_->count() > 0);
  }
  {
    const QSignalBlocker blocker(style_);
    style_->clear();
    for (const Choice& choice : model_.styles()) {
      style_->addItem(choice.name, choice.id);
      style_->setItemData(style_->count() - 1, choice.description, Qt::ToolTipRole);
    }
    const int found = style_->findData(model_.renderStyle());
    style_->setCurrentIndex(found >= 0 ? found : 0);
    style_->setEnabled(style_->count() > 0);
  }
  record_->setEnabled(static_cast<bool>(frames_));
}

void ScenePanel::chooseBackground() {
  const QColor chosen = QColorDialog::getColor(model_.background(), this, tr("Background colour"));
  if (chosen.isValid()) model_.setBackground(chosen);
}

Status ScenePanel::record(const QString& directory) {
  if (!frames_) return Error{tr("No renderer is available for recording.").toStdString()};
  if (directory.trimmed().isEmpty())
    return Error{tr("Choose a folder to record into.").toStdString()};
  if (!QDir().mkpath(directory)) return Error{tr("Cannot create %1.").arg(directory).toStdString()};
  auto plan = model_.planRecording(static_cast<RecordingSource>(source_->currentData().toInt()),
                                   fps_->value());
  if (!plan.ok()) return plan.error();
  const OrbitCamera camera = model_.camera(ViewId::Main);
  for (std::size_t i = 0; i < plan.value().postures.size(); ++i) {
    auto image = frames_(plan.value().postures[i], camera, width_->value(), height_->value());
    if (!image.ok()) return image.error();
    if (!image.value().save(frameFile(directory, i), "PNG")) {
      return Error{tr("Cannot write %1.").arg(frameFile(directory, i)).toStdString()};
    }
  }
  return {};
}

void ScenePanel::recordInSteps() {
  const QString directory = directory_->text().trimmed();
  if (directory.isEmpty() || !QDir().mkpath(directory)) {
    emit message(tr("Choose a folder to record into."));
    return;
  }
  auto plan = model_.planRecording(static_cast<RecordingSource>(source_->currentData().toInt()),
                                   fps_->value());
  if (!plan.ok()) {
    emit message(QString::fromStdString(plan.error().message));
    return;
  }
  // One frame per event loop turn, so the window stays responsive and shows the progress.
  recording_ = std::move(plan).value();
  recordingNext_ = 0;
  recordingCamera_ = model_.camera(ViewId::Main);
  recordingDirectory_ = directory;
  progress_->setRange(0, static_cast<int>(recording_.postures.size()));
  progress_->setValue(0);
  progress_->setVisible(true);
  record_->setEnabled(false);
  QTimer::singleShot(0, this, &ScenePanel::recordStep);
}

void ScenePanel::recordStep() {
  const std::size_t total = recording_.postures.size();
  auto finish = [this](const QString& text) {
    progress_->setVisible(false);
    record_->setEnabled(true);
    recording_ = {};
    emit message(text);
  };
  if (recordingNext_ >= total) {
    finish(tr("Recorded %n frame(s) into %1.", nullptr, static_cast<int>(total))
               .arg(recordingDirectory_));
    return;
  }
  const QString file = frameFile(recordingDirectory_, recordingNext_);
  auto image = frames_(recording_.postures[recordingNext_], recordingCamera_, width_->value(),
                       height_->value());
  if (!image.ok()) {
    finish(QString::fromStdString(image.error().message));
    return;
  }
  if (!image.value().save(file, "PNG")) {
    finish(tr("Cannot write %1.").arg(file));
    return;
  }
  ++recordingNext_;
  progress_->setValue(static_cast<int>(recordingNext_));
  QTimer::singleShot(0, this, &ScenePanel::recordStep);
}

}  // namespace signwright::editor
