#include "hand_configuration_panel.hpp"

#include <QBuffer>
#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

#include "dof_labels.hpp"
#include "hand_configuration_model.hpp"
#include "value_controls.hpp"

namespace signwright::editor {

namespace {

// Columns of the whole-hand table: the three flexion joints, the base abduction.
constexpr int kTableColumns = 4;

// The DOF in row `digit`, column `column` of the table.
Dof tableDof(Side side, Digit digit, int column) {
  const DigitControls controls = digitControls(side, digit);
  return column < 3 ? controls.flexion[static_cast<std::size_t>(column)] : controls.baseAbduction;
}

}  // namespace

HandConfigurationPanel::HandConfigurationPanel(HandConfigurationModel& model, QWidget* parent)
    : EditorPanel(parent), model_(model) {
  auto* layout = new QHBoxLayout(this);

  // Hand and digit choice.
  auto* choice = new QVBoxLayout;
  handBox_ = new QGroupBox(this);
  auto* handLayout = new QVBoxLayout(handBox_);
  auto* sideGroup = new QButtonGroup(this);
  for (Side side : {Side::Right, Side::Left}) {
    auto* button = new QRadioButton(handBox_);
    sides_[sideIndex(side)] = button;
    sideGroup->addButton(button);
    handLayout->addWidget(button);
    connect(button, &QRadioButton::toggled, this, [this, side](bool on) {
      if (on) model_.setSide(side);
    });
  }
  choice->addWidget(handBox_);
  digitBox_ = new QGroupBox(this);
  auto* digitLayout = new QVBoxLayout(digitBox_);
  auto* digitGroup = new QButtonGroup(this);
  for (std::size_t d = 0; d < kDigitCount; ++d) {
    auto* button = new QRadioButton(digitBox_);
    digits_[d] = button;
    digitGroup->addButton(button);
    digitLayout->addWidget(button);
    connect(button, &QRadioButton::toggled, this, [this, d](bool on) {
      if (on) model_.setDigit(static_cast<Digit>(d));
    });
  }
  choice->addWidget(digitBox_);
  choice->addStretch();
  layout->addLayout(choice);

  // The joints of the chosen digit.
  jointsBox_ = new QGroupBox(this);
  auto* joints = new QHBoxLayout(jointsBox_);
  const DigitControls controls = model_.controls();
  for (std::size_t j = 0; j < 3; ++j) {
    flexion_[j] = new DofControl(DofControl::Kind::Dial, controls.flexion[j], jointsBox_);
    joints->addWidget(flexion_[j]);
  }
  baseAbduction_ =
      new DofControl(DofControl::Kind::VerticalSlider, controls.baseAbduction, jointsBox_);
  joints->addWidget(baseAbduction_);
  middleAbduction_ = new DofControl(DofControl::Kind::VerticalSlider,
                                    thumbDof(Side::Right, ThumbDof::McpAA), jointsBox_);
  joints->addWidget(middleAbduction_);
  for (DofControl* control :
       {flexion_[0], flexion_[1], flexion_[2], baseAbduction_, middleAbduction_}) {
    connect(control, &DofControl::valueEdited, this,
            [this](Dof dof, float value) { model_.setValue(dof, value); });
    // One drag of a dial is one undo step.
    connect(control, &DofControl::interactionStarted, &model_,
            &HandConfigurationModel::beginInteraction);
    connect(control, &DofControl::interactionFinished, &model_,
            &HandConfigurationModel::endInteraction);
  }
  layout->addWidget(jointsBox_, 2);

  // The whole hand: every digit's joints, with the ones that followed the last edit lit.
  wholeHandBox_ = new QGroupBox(this);
  auto* wholeHand = new QVBoxLayout(wholeHandBox_);
  table_ = new QTableWidget(static_cast<int>(kDigitCount), kTableColumns, wholeHandBox_);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->setFocusPolicy(Qt::NoFocus);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  for (int row = 0; row < table_->rowCount(); ++row) {
    for (int column = 0; column < kTableColumns; ++column) {
      auto* item = new QTableWidgetItem;
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(row, column, item);
    }
  }
  wholeHand->addWidget(table_);
  followed_ = new QLabel(wholeHandBox_);
  followed_->setWordWrap(true);
  followed_->setMinimumHeight(followed_->fontMetrics().height() * 2);
  wholeHand->addWidget(followed_);
  layout->addWidget(wholeHandBox_, 2);

  // Constraint switches and saving.
  auto* right = new QVBoxLayout;
  constraintsBox_ = new QGroupBox(this);
  auto* constraintLayout = new QVBoxLayout(constraintsBox_);
  for (ConstraintGroup group : allConstraintGroups()) {
    auto* box = new QCheckBox(constraintsBox_);
    constraints_[static_cast<std::size_t>(group) - 1] = box;
    constraintLayout->addWidget(box);
    connect(box, &QCheckBox::clicked, this,
            [this, group](bool on) { model_.setConstraintGroupOn(group, on); });
  }
  right->addWidget(constraintsBox_);
  saveBox_ = new QGroupBox(this);
  auto* saveLayout = new QGridLayout(saveBox_);
  nameLabel_ = new QLabel(saveBox_);
  name_ = new QLineEdit(saveBox_);
  nameLabel_->setBuddy(name_);
  notationLabel_ = new QLabel(saveBox_);
  notationSystem_ = new QComboBox(saveBox_);
  for (const char* system : {"stokoe", "hamnosys", "signwriting"}) {
    notationSystem_->addItem(QString::fromLatin1(system), QString::fromLatin1(system));
  }
  notationCode_ = new QLineEdit(saveBox_);
  notationLabel_->setBuddy(notationCode_);
  save_ = new QPushButton(saveBox_);
  saveLayout->addWidget(nameLabel_, 0, 0);
  saveLayout->addWidget(name_, 0, 1, 1, 2);
  saveLayout->addWidget(notationLabel_, 1, 0);
  saveLayout->addWidget(notationSystem_, 1, 1);
  saveLayout->addWidget(notationCode_, 1, 2);
  saveLayout->addWidget(save_, 2, 0, 1, 3);
  connect(save_, &QPushButton::clicked, this, &HandConfigurationPanel::save);
  connect(name_, &QLineEdit::returnPressed, this, &HandConfigurationPanel::save);
  right->addWidget(saveBox_);
  right->addStretch();
  layout->addLayout(right, 1);

  sides_[0]->setChecked(true);
  digits_[static_cast<std::size_t>(model_.digit())]->setChecked(true);
  connect(&model_, &HandConfigurationModel::changed, this, &HandConfigurationPanel::refresh);
  retranslate();
  refresh();
}

void HandConfigurationPanel::setIconRenderer(
    std::function<QImage(const HandConfiguration&)> renderer) {
  iconRenderer_ = std::move(renderer);
}

QRadioButton* HandConfigurationPanel::digitButton(Digit digit) const {
  return digits_[static_cast<std::size_t>(digit)];
}

QRadioButton* HandConfigurationPanel::sideButton(Side side) const {
  return sides_[sideIndex(side)];
}

QCheckBox* HandConfigurationPanel::constraintSwitch(ConstraintGroup group) const {
  return constraints_[static_cast<std::size_t>(group) - 1];
}

void HandConfigurationPanel::retranslate() {
  handBox_->setTitle(tr("Hand"));
  sides_[0]->setText(tr("&Right"));
  sides_[1]->setText(tr("&Left"));
  digitBox_->setTitle(tr("Thumb/Finger"));
  for (std::size_t d = 0; d < kDigitCount; ++d)
    digits_[d]->setText(digitLabel(static_cast<Digit>(d)));
  wholeHandBox_->setTitle(tr("Whole hand (joints that followed are highlighted)"));
  table_->setHorizontalHeaderLabels(
      {tr("Base joint"), tr("Middle joint"), tr("End joint"), tr("Spread")});
  QStringList rows;
  for (std::size_t d = 0; d < kDigitCount; ++d) rows << digitLabel(static_cast<Digit>(d));
  table_->setVerticalHeaderLabels(rows);
  table_->setToolTip(
      tr("Every joint of the chosen hand. When you move one joint, the constraint "
         "solver moves others so that the hand stays natural; those light up."));
  constraintsBox_->setTitle(tr("Natural hand constraints"));
  for (ConstraintGroup group : allConstraintGroups()) {
    QCheckBox* box = constraintSwitch(group);
    box->setText(constraintGroupLabel(group));
    box->setToolTip(constraintGroupDescription(group) + QStringLiteral("\n") +
                    tr("Switch off for a deliberately unnatural hand that a sign needs."));
  }
  saveBox_->setTitle(tr("Save to the lexicon"));
  nameLabel_->setText(tr("&Name:"));
  name_->setToolTip(
      tr("The hand shape's name in the lexicon; an existing shape of that name is "
         "replaced (Undo brings it back)."));
  notationLabel_->setText(tr("N&otation:"));
  notationCode_->setPlaceholderText(tr("code, optional"));
  notationSystem_->setToolTip(tr("The notation system the code is written in."));
  save_->setText(tr("&Save hand shape"));
  save_->setToolTip(
      tr("Stores the chosen hand's configuration in the lexicon (as a right hand; "
         "the left hand is its mirror)."));
  refresh();
}

void HandConfigurationPanel::refresh() {
  const Side side = model_.side();
  const Digit digit = model_.digit();
  const DigitControls controls = model_.controls();
  jointsBox_->setTitle(tr("%1 hand, %2").arg(sideLabel(side), digitLabel(digit).toLower()));
  static const char* kFingerJoints[3] = {QT_TR_NOOP("Base joint (MCP)"),
                                         QT_TR_NOOP("Middle joint (PIP)"),
                                         QT_TR_NOOP("End joint (DIP)")};
  static const char* kThumbJoints[3] = {QT_TR_NOOP("Base joint (CMC)"),
                                        QT_TR_NOOP("Middle joint (MCP)"),
                                        QT_TR_NOOP("End joint (IP)")};
  for (std::size_t j = 0; j < 3; ++j) {
    flexion_[j]->setDof(controls.flexion[j]);
    flexion_[j]->setTitle(tr(digit == Digit::Thumb ? kThumbJoints[j] : kFingerJoints[j]) +
                          QStringLiteral("\n") + tr("bend"));
    flexion_[j]->setValue(model_.value(controls.flexion[j]));
  }
  baseAbduction_->setDof(controls.baseAbduction);
  baseAbduction_->setTitle(tr("Base joint\nside to side"));
  baseAbduction_->setValue(model_.value(controls.baseAbduction));
  middleAbduction_->setTitle(tr("Middle joint\nside to side"));
  if (controls.middleAbduction) {
    middleAbduction_->setDof(*controls.middleAbduction);
    middleAbduction_->setValue(model_.value(*controls.middleAbduction));
    middleAbduction_->setEnabled(true);
    middleAbduction_->setNote(QString());
  } else {
    middleAbduction_->setEnabled(false);
    middleAbduction_->setNote(tr("thumb only"));
  }

  // The whole hand, and what followed.
  const auto& followed = model_.followed();
  for (std::size_t d = 0; d < kDigitCount; ++d) {
    for (int column = 0; column < kTableColumns; ++column) {
      const Dof dof = tableDof(side, static_cast<Digit>(d), column);
      QTableWidgetItem* item = table_->item(static_cast<int>(d), column);
      item->setText(dofValueText(dof, model_.value(dof)));
      item->setToolTip(dofTooltip(dof));
      const bool moved = std::any_of(followed.begin(), followed.end(),
                                     [&](const FollowedJoint& f) { return f.dof == dof; });
      const bool active = static_cast<Digit>(d) == digit;
      item->setBackground(moved    ? QColor(0xff, 0xd8, 0x9e)
                          : active ? palette().alternateBase().color()
                                   : QColor(Qt::transparent));
      QFont font = item->font();
      font.setBold(moved);
      item->setFont(font);
    }
  }
  if (followed.empty()) {
    followed_->setText(tr("Move a joint: the joints that follow it light up here."));
  } else {
    QStringList parts;
    for (const FollowedJoint& f : followed) {
      parts << tr("%1 %2 → %3 (%4)")
                   .arg(dofLabelWithoutSide(f.dof), dofValueText(f.dof, f.before),
                        dofValueText(f.dof, f.after), constraintGroupLabel(f.group).toLower());
    }
    followed_->setText(tr("Followed: %1").arg(parts.join(QStringLiteral("; "))));
  }
  for (ConstraintGroup group : allConstraintGroups()) {
    QCheckBox* box = constraintSwitch(group);
    const QSignalBlocker blocker(box);
    box->setChecked(model_.constraintGroupOn(group));
  }
  const QString shape = model_.handShapeName(side);
  name_->setPlaceholderText(shape.isEmpty() ? tr("e.g. bent-V") : shape);
}

void HandConfigurationPanel::save() {
  std::vector<lexicon::Notation> notations;
  if (!notationCode_->text().trimmed().isEmpty()) {
    notations.push_back({notationSystem_->currentData().toString().toStdString(),
                         notationCode_->text().trimmed().toStdString()});
  }
  std::vector<std::uint8_t> png;
  if (iconRenderer_) {
    HandConfiguration angles{};
    const Side side = model_.side();
    for (std::size_t i = 0; i < kHandDofCount; ++i) {
      angles[i] = model_.value(static_cast<Dof>(index(handFirstDof(side)) + i));
    }
    const QImage icon = iconRenderer_(angles);
    if (!icon.isNull()) {
      QByteArray bytes;
      QBuffer buffer(&bytes);
      buffer.open(QIODevice::WriteOnly);
      icon.save(&buffer, "PNG");
      png.assign(bytes.begin(), bytes.end());
    }
  }
  // An empty name saves over the lexicon shape the hand came from.
  const QString name =
      name_->text().trimmed().isEmpty() ? model_.handShapeName(model_.side()) : name_->text();
  if (Status saved = model_.saveToLexicon(name, notations, png); !saved) {
    emit message(
        tr("The hand shape was not saved: %1").arg(QString::fromStdString(saved.error().message)));
    return;
  }
  emit message(tr("Saved the hand shape \"%1\" to the lexicon.").arg(name.trimmed()));
}

}  // namespace signwright::editor
