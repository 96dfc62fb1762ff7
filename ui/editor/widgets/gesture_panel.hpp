#pragma once
// The gesture panel (a view of GestureModel): the posture sequence slider (keyframes marked) with
// the time field and an info line; posture number, import from the lexicon, replace, delete,
// insert at a time; Display ON/OFF playback at a speed; promote the current in-between; the
// gesture's name, saving and loading it.

#include <QHash>
#include <QImage>
#include <QSlider>
#include <QWidget>

#include <functional>
#include <vector>

#include "editor_panel.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace signwright::editor {

class GestureModel;
class LexiconSession;

// A time slider in milliseconds that marks the keyframes.
class TimelineSlider : public QSlider {
  Q_OBJECT

 public:
  explicit TimelineSlider(QWidget* parent = nullptr);
  void setKeyframeTimes(std::vector<double> seconds);

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<double> keyframes_;
};

class GesturePanel : public EditorPanel {
  Q_OBJECT

 public:
  GesturePanel(GestureModel& model, LexiconSession* session, QWidget* parent = nullptr);
  // Renders the thumbnails of the sequence's postures (optional).
  void setThumbnailRenderer(std::function<QImage(const Posture&)> renderer);

  TimelineSlider* timeline() const { return timeline_; }
  QDoubleSpinBox* timeField() const { return time_; }
  QDoubleSpinBox* insertTimeField() const { return insertTime_; }
  QSpinBox* postureNumber() const { return number_; }
  QPushButton* insertButton() const { return insert_; }
  QPushButton* replaceButton() const { return replace_; }
  QPushButton* deleteButton() const { return delete_; }
  QPushButton* promoteButton() const { return promote_; }
  QPushButton* displayButton() const { return display_; }
  QLabel* infoLine() const { return info_; }
  QListWidget* keyframeList() const { return keyframes_; }
  // True while thumbnails are still being rendered.
  bool thumbnailsPending() const;

 private:
  void retranslate() override;
  void refresh();
  void refreshLexicon();
  void report(const Status& status, const QString& done);
  void refreshKeyframes();
  void renderNextThumbnail();

  GestureModel& model_;
  LexiconSession* session_;
  QGroupBox* sequenceBox_ = nullptr;
  QGroupBox* editBox_ = nullptr;
  QGroupBox* playBox_ = nullptr;
  QGroupBox* lexiconBox_ = nullptr;
  TimelineSlider* timeline_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  QDoubleSpinBox* time_ = nullptr;
  QLabel* info_ = nullptr;
  QListWidget* keyframes_ = nullptr;
  std::function<QImage(const Posture&)> thumbnails_;
  QHash<QByteArray, QImage> rendered_;  // by posture content
  QLabel* postureLabel_ = nullptr;
  QLabel* numberLabel_ = nullptr;
  QSpinBox* number_ = nullptr;
  QComboBox* postures_ = nullptr;
  QPushButton* import_ = nullptr;
  QPushButton* replace_ = nullptr;
  QPushButton* delete_ = nullptr;
  QLabel* insertLabel_ = nullptr;
  QDoubleSpinBox* insertTime_ = nullptr;
  QPushButton* insert_ = nullptr;
  QPushButton* promote_ = nullptr;
  QPushButton* display_ = nullptr;
  QLabel* speedLabel_ = nullptr;
  QDoubleSpinBox* speed_ = nullptr;
  QLabel* nameLabel_ = nullptr;
  QLineEdit* name_ = nullptr;
  QPushButton* save_ = nullptr;
  QComboBox* gestures_ = nullptr;
  QPushButton* load_ = nullptr;
  QPushButton* new_ = nullptr;
};

}  // namespace signwright::editor
