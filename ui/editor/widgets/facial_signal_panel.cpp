#include "facial_signal_panel.hpp"

#include <QButtonGroup>
#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>
#include <iterator>
#include <span>
#include <utility>

#include "dof_labels.hpp"
#include "facial_signal_model.hpp"
#include "lexicon_session.hpp"
#include "signwright/kernel/facial_features.hpp"
#include "value_controls.hpp"

namespace signwright::editor {

FacialSignalPanel::FacialSignalPanel(FacialSignalModel& model, LexiconSession* session,
                                     QWidget* parent)
    : EditorPanel(parent), model_(model), session_(session) {
  auto* layout = new QHBoxLayout(this);

  expressionBox_ = new QGroupBox(this);
  auto* expressionLayout = new QGridLayout(expressionBox_);
  expressionGroup_ = new QButtonGroup(this);
  expressionGroup_->setExclusive(true);
  for (int id = 0; id < 7; ++id) {
    auto* button = new QPushButton(expressionBox_);
    button->setCheckable(true);
    expressions_[static_cast<std::size_t>(id)] = button;
    expressionGroup_->addButton(button, id);
    expressionLayout->addWidget(button, id / 2, id % 2);
  }
  connect(expressionGroup_, &QButtonGroup::idClicked, this, [this](int id) {
    model_.setExpression(id == 0 ? std::nullopt
                                 : std::optional(static_cast<lexicon::FacialExpression>(id)));
  });
  degree_ =
      new DofControl(DofControl::Kind::HorizontalSlider, Dof::head_facialDegree, expressionBox_);
  expressionLayout->addWidget(degree_, 4, 0, 1, 2);
  connect(degree_, &DofControl::valueEdited, this,
          [this](Dof, float value) { model_.setDegree(value); });
  connect(degree_, &DofControl::interactionStarted, &model_, &FacialSignalModel::beginInteraction);
  connect(degree_, &DofControl::interactionFinished, &model_, &FacialSignalModel::endInteraction);
  layout->addWidget(expressionBox_, 2);

  headBox_ = new QGroupBox(this);
  auto* headLayout = new QHBoxLayout(headBox_);
  for (Dof dof : kHeadDofs) {
    auto* control = new DofControl(DofControl::Kind::VerticalSlider, dof, headBox_);
    head_.push_back(control);
    headLayout->addWidget(control);
    connect(control, &DofControl::valueEdited, this,
            [this](Dof changed, float value) { model_.setHeadValue(changed, value); });
    connect(control, &DofControl::interactionStarted, &model_,
            &FacialSignalModel::beginInteraction);
    connect(control, &DofControl::interactionFinished, &model_, &FacialSignalModel::endInteraction);
  }
  layout->addWidget(headBox_, 3);

  // Eye, brow and mouth features as named components (signwright/kernel/facial_features.hpp):
  // each eye a brow and a lid, the mouth its lips, opening and cheeks.
  featuresBox_ = new QGroupBox(this);
  auto* featureLayout = new QGridLayout(featuresBox_);
  auto addChoice = [&](QComboBox*& combo, QLabel*& label, int count, int row, int column) {
    label = new QLabel(featuresBox_);
    combo = new QComboBox(featuresBox_);
    for (int i = 0; i < count; ++i) combo->addItem(QString(), i);
    label->setBuddy(combo);
    featureLayout->addWidget(label, row, column);
    featureLayout->addWidget(combo, row + 1, column);
    connect(combo, &QComboBox::activated, this, &FacialSignalPanel::featureChosen);
  };
  for (std::size_t i = 0; i < 3; ++i) {
    featureLabels_[i] = new QLabel(featuresBox_);
    codes_[i] = new QLabel(featuresBox_);
    featureLayout->addWidget(featureLabels_[i], static_cast<int>(3 * i), 0, 1, 3);
    featureLayout->addWidget(codes_[i], static_cast<int>(3 * i), 2, Qt::AlignRight);
  }
  for (std::size_t eye = 0; eye < 2; ++eye) {
    const int row = static_cast<int>(3 * eye) + 1;
    addChoice(brows_[eye], browLabels_[eye], static_cast<int>(kBrowNames.size()), row, 0);
    addChoice(lids_[eye], lidLabels_[eye], static_cast<int>(kLidNames.size()), row, 1);
  }
  addChoice(lips_, lipsLabel_, static_cast<int>(kLipsNames.size()), 7, 0);
  addChoice(opening_, openingLabel_, static_cast<int>(kOpeningNames.size()), 7, 1);
  addChoice(cheeks_, cheeksLabel_, static_cast<int>(kCheeksNames.size()), 7, 2);
  featureLayout->setRowStretch(9, 1);
  layout->addWidget(featuresBox_, 3);

  lexiconBox_ = new QGroupBox(this);
  auto* lexiconLayout = new QGridLayout(lexiconBox_);
  lexiconSignals_ = new QListWidget(lexiconBox_);
  use_ = new QPushButton(lexiconBox_);
  nameLabel_ = new QLabel(lexiconBox_);
  name_ = new QLineEdit(lexiconBox_);
  nameLabel_->setBuddy(name_);
  save_ = new QPushButton(lexiconBox_);
  lexiconLayout->addWidget(lexiconSignals_, 0, 0, 1, 2);
  lexiconLayout->addWidget(use_, 1, 0, 1, 2);
  lexiconLayout->addWidget(nameLabel_, 2, 0);
  lexiconLayout->addWidget(name_, 2, 1);
  lexiconLayout->addWidget(save_, 3, 0, 1, 2);
  auto useCurrent = [this] {
    QListWidgetItem* item = lexiconSignals_->currentItem();
    if (item == nullptr || session_ == nullptr) return;
    const auto row = static_cast<std::size_t>(item->data(Qt::UserRole).toULongLong());
    if (row < session_->facialSignals().size()) model_.applySignal(session_->facialSignals()[row]);
  };
  connect(use_, &QPushButton::clicked, this, useCurrent);
  connect(lexiconSignals_, &QListWidget::itemDoubleClicked, this, useCurrent);
  connect(save_, &QPushButton::clicked, this, [this] {
    if (Status saved = model_.saveToLexicon(name_->text()); !saved) {
      emit message(tr("The facial signal was not saved: %1")
                       .arg(QString::fromStdString(saved.error().message)));
      return;
    }
    emit message(tr("Saved the facial signal \"%1\" to the lexicon.").arg(name_->text().trimmed()));
  });
  layout->addWidget(lexiconBox_, 2);

  if (session_ != nullptr) {
    connect(session_, &LexiconSession::changed, this, [this](lexicon::EntryKind kind) {
      if (kind == lexicon::EntryKind::FacialSignal) refreshSignals();
    });
  }
  connect(&model_, &FacialSignalModel::changed, this, &FacialSignalPanel::refresh);
  retranslate();
  refresh();
  refreshSignals();
}

void FacialSignalPanel::retranslate() {
  expressionBox_->setTitle(tr("Expression"));
  expressions_[0]->setText(tr("None"));
  expressions_[0]->setToolTip(tr("A neutral face."));
  const std::vector<plugin::FacialChoice> kernel = plugin::canonicalFacialChoices();
  for (int id = 1; id < 7; ++id) {
    QPushButton* button = expressions_[static_cast<std::size_t>(id)];
    const plugin::FacialChoice* described = choice(plugin::FacialPart::Expression, id);
    QString text = expressionLabel(static_cast<lexicon::FacialExpression>(id));
    if (described && described->name != kernel[static_cast<std::size_t>(id)].name)
      text = QString::fromStdString(described->name);
    QString tip = tr("One of the six basic expressions; set how strongly with Degree.");
    if (described && !described->shown) {
      text = tr("%1 (not shown)").arg(text);
      tip += QLatin1Char(' ') + tr("This avatar does not show it; it is stored, and other avatars "
                                   "show it.");
    }
    button->setText(text);
    button->setToolTip(tip);
  }
  degree_->setTitle(tr("Degree (1 = full)"));
  headBox_->setTitle(tr("Head and gaze"));
  static const char* kHeadTitles[5] = {QT_TR_NOOP("Nod"), QT_TR_NOOP("Tilt"), QT_TR_NOOP("Turn"),
                                       QT_TR_NOOP("Gaze left/right"), QT_TR_NOOP("Gaze up/down")};
  for (std::size_t i = 0; i < head_.size(); ++i) head_[i]->setTitle(tr(kHeadTitles[i]));
  featuresBox_->setTitle(tr("Eye, brow and mouth features"));
  featureLabels_[0]->setText(tr("<b>Right eye</b>"));
  featureLabels_[1]->setText(tr("<b>Left eye</b>"));
  featureLabels_[2]->setText(tr("<b>Mouth</b>"));
  // The components' names in the kernel's order (kBrowNames, kLidNames, ...).
  static const char* kBrows[] = {QT_TR_NOOP("Neutral"), QT_TR_NOOP("Raised"),
                                 QT_TR_NOOP("Furrowed")};
  static const char* kLids[] = {QT_TR_NOOP("Open"), QT_TR_NOOP("Wide"), QT_TR_NOOP("Squint"),
                                QT_TR_NOOP("Closed")};
  static const char* kLips[] = {QT_TR_NOOP("Neutral"), QT_TR_NOOP("Rounded (oo)"),
                                QT_TR_NOOP("Stretched"), QT_TR_NOOP("Pressed (mm)")};
  static const char* kOpenings[] = {QT_TR_NOOP("Closed"), QT_TR_NOOP("Half open"),
                                    QT_TR_NOOP("Wide open (cha)")};
  static const char* kCheeks[] = {QT_TR_NOOP("Neutral"), QT_TR_NOOP("Puffed")};
  static_assert(std::size(kBrows) == kBrowNames.size() && std::size(kLids) == kLidNames.size() &&
                std::size(kLips) == kLipsNames.size() &&
                std::size(kOpenings) == kOpeningNames.size() &&
                std::size(kCheeks) == kCheeksNames.size());
  auto name = [this](QComboBox* combo, plugin::FacialPart part, const char* const* names,
                     std::span<const std::string_view> kernelNames) {
    for (int i = 0; i < combo->count(); ++i) {
      combo->setItemText(i,
                         choiceText(part, i, names[i], kernelNames[static_cast<std::size_t>(i)]));
    }
  };
  for (std::size_t eye = 0; eye < 2; ++eye) {
    name(brows_[eye], plugin::FacialPart::Brow, kBrows, kBrowNames);
    name(lids_[eye], plugin::FacialPart::Lid, kLids, kLidNames);
    browLabels_[eye]->setText(tr("Brow:"));
    lidLabels_[eye]->setText(tr("Eyelid:"));
    brows_[eye]->setToolTip(tr("Raised brows mark yes/no questions, furrowed brows wh-questions."));
    lids_[eye]->setToolTip(tr("How open the eye is."));
  }
  name(lips_, plugin::FacialPart::Lips, kLips, kLipsNames);
  name(opening_, plugin::FacialPart::Opening, kOpenings, kOpeningNames);
  name(cheeks_, plugin::FacialPart::Cheeks, kCheeks, kCheeksNames);
  lipsLabel_->setText(tr("Lips:"));
  openingLabel_->setText(tr("Opening:"));
  cheeksLabel_->setText(tr("Cheeks:"));
  lips_->setToolTip(tr("The shape of the lips (mouth morphemes such as oo, mm)."));
  opening_->setToolTip(tr("How far the jaw drops."));
  cheeks_->setToolTip(tr("Puffed cheeks (for example for large or heavy things)."));
  refresh();
  lexiconBox_->setTitle(tr("Facial signals in the lexicon"));
  use_->setText(tr("&Use"));
  use_->setToolTip(
      tr("Gives the face the chosen signal's expression, features and head movement."));
  nameLabel_->setText(tr("&Name:"));
  save_->setText(tr("&Save facial signal"));
  save_->setToolTip(
      tr("Stores the current expression, features and head movement in the lexicon."));
}

void FacialSignalPanel::refresh() {
  const auto expression = model_.expression();
  {
    const QSignalBlocker blocker(expressionGroup_);
    expressions_[expression ? static_cast<std::size_t>(*expression) : 0]->setChecked(true);
  }
  degree_->setValue(model_.degree());
  degree_->setEnabled(expression.has_value());
  for (DofControl* control : head_) control->setValue(model_.headValue(control->dof()));
  auto show = [](QComboBox* combo, int index, bool known) {
    const QSignalBlocker blocker(combo);
    combo->setCurrentIndex(known ? index : -1);
  };
  for (std::size_t eye = 0; eye < 2; ++eye) {
    const std::int64_t code = model_.feature(kFeatureFields[eye]);
    const auto feature = decodeEyeFeature(code);
    show(brows_[eye], feature ? static_cast<int>(feature->brow) : 0, feature.has_value());
    show(lids_[eye], feature ? static_cast<int>(feature->lid) : 0, feature.has_value());
    codes_[eye]->setText(codeText(code, feature.has_value()));
  }
  const std::int64_t mouthCode = model_.feature(kFeatureFields[2]);
  const auto mouth = decodeMouthFeature(mouthCode);
  show(lips_, mouth ? static_cast<int>(mouth->lips) : 0, mouth.has_value());
  show(opening_, mouth ? static_cast<int>(mouth->opening) : 0, mouth.has_value());
  show(cheeks_, mouth ? static_cast<int>(mouth->cheeks) : 0, mouth.has_value());
  codes_[2]->setText(codeText(mouthCode, mouth.has_value()));
}

void FacialSignalPanel::setFacialChoices(std::vector<plugin::FacialChoice> choices) {
  choices_ = std::move(choices);
  retranslate();
}

const plugin::FacialChoice* FacialSignalPanel::choice(plugin::FacialPart part, int value) const {
  for (const plugin::FacialChoice& c : choices_) {
    if (c.part == part && c.value == value) return &c;
  }
  return nullptr;
}

QString FacialSignalPanel::choiceText(plugin::FacialPart part, int value, const char* kernelText,
                                      std::string_view kernelName) const {
  const plugin::FacialChoice* described = choice(part, value);
  QString text = described && described->name != kernelName
                     ? QString::fromStdString(described->name)
                     : tr(kernelText);
  if (described && !described->shown) text = tr("%1 (not shown)").arg(text);
  return text;
}

QString FacialSignalPanel::codeText(std::int64_t code, bool known) const {
  const QString number = QString::number(code);
  return known ? tr("code %1").arg(number) : tr("the body model's own code %1").arg(number);
}

void FacialSignalPanel::featureChosen() {
  // A component chosen where the code was a body model's own starts from neutral.
  auto index = [](QComboBox* combo) { return std::max(combo->currentIndex(), 0); };
  for (std::size_t eye = 0; eye < 2; ++eye) {
    const EyeFeature feature{static_cast<Brow>(index(brows_[eye])),
                             static_cast<Lid>(index(lids_[eye]))};
    if (decodeEyeFeature(model_.feature(kFeatureFields[eye])) != feature) {
      model_.setFeature(kFeatureFields[eye], encodeEyeFeature(feature));
    }
  }
  const MouthFeature mouth{static_cast<Lips>(index(lips_)),
                           static_cast<MouthOpening>(index(opening_)),
                           static_cast<Cheeks>(index(cheeks_))};
  if (decodeMouthFeature(model_.feature(kFeatureFields[2])) != mouth) {
    model_.setFeature(kFeatureFields[2], encodeMouthFeature(mouth));
  }
}

void FacialSignalPanel::refreshSignals() {
  lexiconSignals_->clear();
  if (session_ == nullptr) return;
  const auto& entries = session_->facialSignals();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& entry = entries[i];
    QString text = QString::fromStdString(entry.name);
    if (entry.expression) text += QStringLiteral(" (%1)").arg(expressionLabel(*entry.expression));
    auto* item = new QListWidgetItem(text, lexiconSignals_);
    item->setData(Qt::UserRole, QVariant::fromValue<qulonglong>(i));
    item->setToolTip(QString::fromStdString(entry.info.description));
  }
}

}  // namespace signwright::editor
