#include "gesture_panel.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

#include "gesture_model.hpp"
#include "lexicon_session.hpp"

namespace signwright::editor {

namespace {

int milliseconds(double seconds) {
  return static_cast<int>(std::lround(seconds * 1000.0));
}

constexpr int kThumbnailSize = 72;

// What a thumbnail depends on: the posture's values.
QByteArray postureKey(const Posture& posture) {
  QByteArray key(reinterpret_cast<const char*>(posture.dofs.data()),
                 static_cast<qsizetype>(sizeof(float) * posture.dofs.size()));
  key.append(reinterpret_cast<const char*>(posture.fields.data()),
             static_cast<qsizetype>(sizeof(std::int64_t) * posture.fields.size()));
  return key;
}

}  // namespace

TimelineSlider::TimelineSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {
  setMinimumHeight(34);
  setTickPosition(QSlider::NoTicks);
}

void TimelineSlider::setKeyframeTimes(std::vector<double> seconds) {
  keyframes_ = std::move(seconds);
  update();
}

void TimelineSlider::paintEvent(QPaintEvent* event) {
  QSlider::paintEvent(event);
  QStyleOptionSlider option;
  initStyleOption(&option);
  const QRect groove =
      style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
  const QRect handle =
      style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
  const int span = groove.width() - handle.width();
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(0x2f, 0x6f, 0xd0));
  for (double time : keyframes_) {
    const int x = groove.left() + handle.width() / 2 +
                  QStyle::sliderPositionFromValue(minimum(), maximum(), milliseconds(time), span);
    QPolygon mark;
    mark << QPoint(x - 5, height() - 1) << QPoint(x + 5, height() - 1) << QPoint(x, height() - 8);
    painter.drawPolygon(mark);
  }
}

GesturePanel::GesturePanel(GestureModel& model, LexiconSession* session, QWidget* parent)
    : EditorPanel(parent), model_(model), session_(session) {
  auto* layout = new QVBoxLayout(this);

  sequenceBox_ = new QGroupBox(this);
  auto* sequence = new QGridLayout(sequenceBox_);
  timeline_ = new TimelineSlider(sequenceBox_);
  timeLabel_ = new QLabel(sequenceBox_);
  time_ = new QDoubleSpinBox(sequenceBox_);
  time_->setDecimals(2);
  time_->setSingleStep(1.0 / 24.0);
  time_->setSuffix(QStringLiteral(" s"));
  time_->setKeyboardTracking(false);
  timeLabel_->setBuddy(time_);
  info_ = new QLabel(sequenceBox_);
  info_->setWordWrap(true);
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  sequence->addWidget(timeline_, 0, 0);
  sequence->addWidget(timeLabel_, 0, 1);
  sequence->addWidget(time_, 0, 2);
  sequence->addWidget(info_, 1, 0, 1, 3);
  keyframes_ = new QListWidget(sequenceBox_);
  keyframes_->setViewMode(QListView::IconMode);
  keyframes_->setFlow(QListView::LeftToRight);
  keyframes_->setWrapping(false);
  keyframes_->setMovement(QListView::Static);
  keyframes_->setIconSize({kThumbnailSize, kThumbnailSize});
  keyframes_->setGridSize({kThumbnailSize + 26, kThumbnailSize + 26});
  keyframes_->setFixedHeight(kThumbnailSize + 44);
  keyframes_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  sequence->addWidget(keyframes_, 2, 0, 1, 3);
  sequence->setColumnStretch(0, 1);
  connect(keyframes_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    const int key = keyframes_->row(item);
    const auto& keys = model_.gesture().keyframes;
    if (key >= 0 && static_cast<std::size_t>(key) < keys.size()) {
      model_.scrubTo(keys[static_cast<std::size_t>(key)].time);
    }
  });
  layout->addWidget(sequenceBox_);
  connect(timeline_, &QSlider::valueChanged, this,
          [this](int ms) { model_.scrubTo(static_cast<double>(ms) / 1000.0); });
  connect(time_, &QDoubleSpinBox::valueChanged, this,
          [this](double seconds) { model_.scrubTo(seconds); });

  auto* row = new QHBoxLayout;
  editBox_ = new QGroupBox(this);
  auto* edit = new QGridLayout(editBox_);
  numberLabel_ = new QLabel(editBox_);
  number_ = new QSpinBox(editBox_);
  numberLabel_->setBuddy(number_);
  postureLabel_ = new QLabel(editBox_);
  postures_ = new QComboBox(editBox_);
  postureLabel_->setBuddy(postures_);
  postures_->setMinimumContentsLength(14);
  import_ = new QPushButton(editBox_);
  replace_ = new QPushButton(editBox_);
  delete_ = new QPushButton(editBox_);
  insertLabel_ = new QLabel(editBox_);
  insertTime_ = new QDoubleSpinBox(editBox_);
  insertTime_->setDecimals(2);
  insertTime_->setRange(0.0, 600.0);
  insertTime_->setSuffix(QStringLiteral(" s"));
  insertLabel_->setBuddy(insertTime_);
  insert_ = new QPushButton(editBox_);
  promote_ = new QPushButton(editBox_);
  edit->addWidget(postureLabel_, 0, 0);
  edit->addWidget(postures_, 0, 1);
  edit->addWidget(import_, 0, 2);
  edit->addWidget(numberLabel_, 1, 0);
  edit->addWidget(number_, 1, 1);
  edit->addWidget(replace_, 1, 2);
  edit->addWidget(delete_, 1, 3);
  edit->addWidget(insertLabel_, 2, 0);
  edit->addWidget(insertTime_, 2, 1);
  edit->addWidget(insert_, 2, 2);
  edit->addWidget(promote_, 2, 3);
  row->addWidget(editBox_, 3);
  connect(number_, &QSpinBox::valueChanged, this, [this](int number) {
    const auto& keyframes = model_.gesture().keyframes;
    if (number >= 1 && static_cast<std::size_t>(number) <= keyframes.size()) {
      model_.scrubTo(keyframes[static_cast<std::size_t>(number - 1)].time);
    }
  });
  connect(import_, &QPushButton::clicked, this, [this] {
    if (session_ == nullptr || postures_->currentIndex() < 0) return;
    const auto chosen = static_cast<std::size_t>(postures_->currentData().toULongLong());
    if (chosen < session_->postures().size()) model_.importPosture(session_->postures()[chosen]);
  });
  connect(replace_, &QPushButton::clicked, this, [this] {
    const int number = number_->value();
    report(model_.replaceKeyframe(static_cast<std::size_t>(number - 1)),
           tr("Posture %1 now holds the current posture.").arg(number));
  });
  connect(delete_, &QPushButton::clicked, this, [this] {
    const int number = number_->value();
    report(model_.deleteKeyframe(static_cast<std::size_t>(number - 1)),
           tr("Deleted posture %1.").arg(number));
  });
  connect(insert_, &QPushButton::clicked, this, [this] {
    const double at = insertTime_->value();
    report(model_.insertCurrentPosture(at),
           tr("Inserted the current posture at %1 s.").arg(at, 0, 'f', 2));
  });
  connect(promote_, &QPushButton::clicked, this, [this] {
    const double at = model_.time();
    report(model_.promote(), tr("The posture at %1 s is now a keyframe.").arg(at, 0, 'f', 2));
  });

  playBox_ = new QGroupBox(this);
  auto* play = new QGridLayout(playBox_);
  display_ = new QPushButton(playBox_);
  display_->setCheckable(true);
  speedLabel_ = new QLabel(playBox_);
  speed_ = new QDoubleSpinBox(playBox_);
  speed_->setRange(0.1, 4.0);
  speed_->setSingleStep(0.25);
  speed_->setValue(1.0);
  speed_->setPrefix(QStringLiteral("× "));
  speedLabel_->setBuddy(speed_);
  play->addWidget(display_, 0, 0, 1, 2);
  play->addWidget(speedLabel_, 1, 0);
  play->addWidget(speed_, 1, 1);
  row->addWidget(playBox_, 1);
  connect(display_, &QPushButton::toggled, this, [this](bool on) { model_.setPlaying(on); });
  connect(speed_, &QDoubleSpinBox::valueChanged, this,
          [this](double factor) { model_.setSpeed(factor); });
  connect(&model_, &GestureModel::playingChanged, this, [this](bool on) {
    const QSignalBlocker blocker(display_);
    display_->setChecked(on);
    retranslate();
  });

  lexiconBox_ = new QGroupBox(this);
  auto* lexicon = new QGridLayout(lexiconBox_);
  nameLabel_ = new QLabel(lexiconBox_);
  name_ = new QLineEdit(lexiconBox_);
  nameLabel_->setBuddy(name_);
  save_ = new QPushButton(lexiconBox_);
  gestures_ = new QComboBox(lexiconBox_);
  gestures_->setMinimumContentsLength(12);
  load_ = new QPushButton(lexiconBox_);
  new_ = new QPushButton(lexiconBox_);
  lexicon->addWidget(nameLabel_, 0, 0);
  lexicon->addWidget(name_, 0, 1);
  lexicon->addWidget(save_, 0, 2);
  lexicon->addWidget(gestures_, 1, 0, 1, 2);
  lexicon->addWidget(load_, 1, 2);
  lexicon->addWidget(new_, 2, 2);
  row->addWidget(lexiconBox_, 2);
  connect(save_, &QPushButton::clicked, this, [this] {
    report(model_.saveToLexicon(name_->text()),
           tr("Saved the gesture \"%1\" to the lexicon.").arg(name_->text().trimmed()));
  });
  connect(load_, &QPushButton::clicked, this, [this] {
    if (gestures_->currentIndex() < 0) return;
    const QString name = gestures_->currentText();
    report(model_.loadFromLexicon(name), tr("Loaded the gesture \"%1\".").arg(name));
  });
  connect(new_, &QPushButton::clicked, this, [this] { model_.newGesture(); });
  layout->addLayout(row);
  layout->addStretch();

  if (session_ != nullptr) {
    connect(session_, &LexiconSession::changed, this, [this](lexicon::EntryKind kind) {
      if (kind == lexicon::EntryKind::Posture || kind == lexicon::EntryKind::Gesture)
        refreshLexicon();
    });
  }
  connect(&model_, &GestureModel::changed, this, &GesturePanel::refresh);
  retranslate();
  refresh();
  refreshLexicon();
}

void GesturePanel::report(const Status& status, const QString& done) {
  emit message(status ? done : QString::fromStdString(status.error().message));
}

void GesturePanel::retranslate() {
  sequenceBox_->setTitle(tr("Posture sequence"));
  timeline_->setToolTip(
      tr("Drag to look at any moment of the gesture: the keyframes (marked "
         "below) and the in-betweens the editor interpolates. Arrow keys step "
         "a millisecond, Page Up/Down a tenth of a second."));
  timeLabel_->setText(tr("&Time:"));
  time_->setToolTip(tr("The time shown, in seconds (type 3.12 to go to 3.12 s)."));
  editBox_->setTitle(tr("Edit the sequence"));
  import_->setText(tr("&Import posture"));
  import_->setToolTip(
      tr("Makes the chosen lexicon posture the current posture; then Insert or "
         "Replace puts it into the gesture."));
  postureLabel_->setText(tr("&From the lexicon:"));
  keyframes_->setToolTip(tr("The postures of the gesture at their times. Click one to show it."));
  postures_->setToolTip(tr("Postures in the lexicon."));
  numberLabel_->setText(tr("Posture &#:"));
  number_->setToolTip(
      tr("Which posture of the sequence to replace or delete (1 is the first). "
         "Choosing one shows it."));
  replace_->setText(tr("&Replace posture %1").arg(number_->value()));
  replace_->setToolTip(tr("Puts the current posture in place of posture #."));
  delete_->setText(tr("&Delete posture %1").arg(number_->value()));
  delete_->setToolTip(tr("Takes posture # out of the gesture (the last one stays)."));
  insertLabel_->setText(tr("at &@:"));
  insertTime_->setToolTip(tr("The time at which Insert puts the current posture, in seconds."));
  insert_->setText(tr("&Insert posture in the gesture"));
  insert_->setToolTip(tr("Adds the current posture to the gesture at the @ time."));
  promote_->setText(tr("&Promote in-between"));
  promote_->setToolTip(
      tr("Makes the posture shown between two keyframes (after your edits) a "
         "keyframe at the current time."));
  playBox_->setTitle(tr("Display"));
  display_->setText(model_.playing() ? tr("Display: ON") : tr("Display: OFF"));
  display_->setToolTip(
      tr("Plays the gesture over and over in the views at 24 frames per second "
         "times the speed. Turn it off to stop at the current moment."));
  speedLabel_->setText(tr("&Speed:"));
  speed_->setToolTip(tr("1 plays in real time; 0.5 at half speed."));
  lexiconBox_->setTitle(tr("Gesture in the lexicon"));
  nameLabel_->setText(tr("&Name:"));
  save_->setText(tr("&Save gesture"));
  save_->setToolTip(tr("Stores the gesture in the lexicon under this name (Undo takes it back)."));
  load_->setText(tr("&Load"));
  load_->setToolTip(
      tr("Replaces the gesture by the chosen lexicon gesture (Undo brings yours back)."));
  new_->setText(tr("&New gesture"));
  new_->setToolTip(tr("Starts again from two neutral postures at 0 and 2 seconds."));
}

void GesturePanel::refresh() {
  const Gesture& gesture = model_.gesture();
  std::vector<double> times;
  for (const Keyframe& keyframe : gesture.keyframes) times.push_back(keyframe.time);
  {
    const QSignalBlocker blockTimeline(timeline_);
    const QSignalBlocker blockTime(time_);
    const QSignalBlocker blockNumber(number_);
    timeline_->setRange(milliseconds(gesture.startTime()), milliseconds(gesture.endTime()));
    timeline_->setSingleStep(1);
    timeline_->setPageStep(100);
    timeline_->setValue(milliseconds(model_.time()));
    timeline_->setKeyframeTimes(times);
    time_->setRange(gesture.startTime(), gesture.endTime());
    time_->setValue(model_.time());
    number_->setRange(1, static_cast<int>(gesture.keyframes.size()));
    const int key = model_.keyframeAtTime();
    if (key >= 0) number_->setValue(key + 1);
  }
  if (!insertTime_->hasFocus()) insertTime_->setValue(model_.time());
  info_->setText(model_.infoLine());
  replace_->setText(tr("&Replace posture %1").arg(number_->value()));
  delete_->setText(tr("&Delete posture %1").arg(number_->value()));
  refreshKeyframes();
  promote_->setEnabled(model_.keyframeAtTime() < 0);
  if (name_->text().isEmpty() && !gesture.name.empty())
    name_->setText(QString::fromStdString(gesture.name));
}

void GesturePanel::refreshLexicon() {
  postures_->clear();
  gestures_->clear();
  if (session_ == nullptr) return;
  const auto& postures = session_->postures();
  for (std::size_t i = 0; i < postures.size(); ++i) {
    postures_->addItem(QString::fromStdString(postures[i].name),
                       QVariant::fromValue<qulonglong>(i));
  }
  for (const std::string& name : session_->gestureNames())
    gestures_->addItem(QString::fromStdString(name));
}

void GesturePanel::setThumbnailRenderer(std::function<QImage(const Posture&)> renderer) {
  thumbnails_ = std::move(renderer);
  refreshKeyframes();
}

void GesturePanel::refreshKeyframes() {
  const auto& keys = model_.gesture().keyframes;
  const int current = model_.keyframeAtTime();
  while (keyframes_->count() > static_cast<int>(keys.size()))
    delete keyframes_->takeItem(keyframes_->count() - 1);
  bool missing = false;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    QListWidgetItem* item = keyframes_->item(static_cast<int>(i));
    if (item == nullptr) item = new QListWidgetItem(keyframes_);
    item->setText(tr("%1 · %2 s").arg(i + 1).arg(keys[i].time, 0, 'f', 2));
    const auto found = rendered_.constFind(postureKey(keys[i].posture));
    if (found != rendered_.constEnd()) {
      item->setIcon(QPixmap::fromImage(*found));
    } else {
      item->setIcon(QIcon());
      missing = true;
    }
    item->setSelected(static_cast<int>(i) == current);
  }
  if (missing && thumbnails_) QTimer::singleShot(0, this, &GesturePanel::renderNextThumbnail);
}

bool GesturePanel::thumbnailsPending() const {
  if (!thumbnails_) return false;
  const auto& keys = model_.gesture().keyframes;
  return std::any_of(keys.begin(), keys.end(), [this](const Keyframe& key) {
    return !rendered_.contains(postureKey(key.posture));
  });
}

void GesturePanel::renderNextThumbnail() {
  // One thumbnail per turn of the event loop keeps the window responsive.
  for (const Keyframe& key : model_.gesture().keyframes) {
    const QByteArray content = postureKey(key.posture);
    if (rendered_.contains(content)) continue;
    if (rendered_.size() > 256) rendered_.clear();  // a long session's old versions
    rendered_.insert(content, thumbnails_(key.posture));
    refreshKeyframes();
    return;
  }
}

}  // namespace signwright::editor
