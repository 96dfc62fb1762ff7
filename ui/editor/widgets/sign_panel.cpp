#include "sign_panel.hpp"

#include <QAbstractItemView>
#include <QComboBox>
#include <QCompleter>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPixmap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStringListModel>
#include <QVBoxLayout>

#include "lexicon_session.hpp"
#include "sign_model.hpp"
#include "signwriting_pictures.hpp"

namespace signwright::editor {

namespace {

// The sign's SignWriting is drawn at 2 pixels per FSW unit (a typical sign is then about 140 px
// high), at most this high.
constexpr double kPictureScale = 2.0;
constexpr int kPictureMaxHeight = 220;

constexpr lexicon::WordRelation kRelations[] = {
    lexicon::WordRelation::Related, lexicon::WordRelation::Synonym, lexicon::WordRelation::Antonym,
    lexicon::WordRelation::Compound};

}  // namespace

SignPanel::SignPanel(SignModel& model, LexiconSession* session, SignWritingPictures* pictures,
                     QWidget* parent)
    : EditorPanel(parent), model_(model), session_(session), pictures_(pictures) {
  auto* layout = new QHBoxLayout(this);

  // What the sign is called and how it is found.
  wordsBox_ = new QGroupBox(this);
  auto* wordsLayout = new QGridLayout(wordsBox_);
  glossLabel_ = new QLabel(wordsBox_);
  gloss_ = new QLineEdit(wordsBox_);
  glossLabel_->setBuddy(gloss_);
  languageLabel_ = new QLabel(wordsBox_);
  language_ = new QComboBox(wordsBox_);
  language_->setEditable(true);
  languageLabel_->setBuddy(language_);
  keywordsLabel_ = new QLabel(wordsBox_);
  keywords_ = new QLineEdit(wordsBox_);
  keywordsLabel_->setBuddy(keywords_);
  relatedLabel_ = new QLabel(wordsBox_);
  related_ = new QListWidget(wordsBox_);
  related_->setMaximumHeight(90);
  relatedWord_ = new QLineEdit(wordsBox_);
  relatedLabel_->setBuddy(relatedWord_);
  relation_ = new QComboBox(wordsBox_);
  for (lexicon::WordRelation relation : kRelations) {
    relation_->addItem(QString(), static_cast<int>(relation));
  }
  addRelated_ = new QPushButton(wordsBox_);
  removeRelated_ = new QPushButton(wordsBox_);
  wordsLayout->addWidget(glossLabel_, 0, 0);
  wordsLayout->addWidget(gloss_, 0, 1, 1, 3);
  wordsLayout->addWidget(languageLabel_, 1, 0);
  wordsLayout->addWidget(language_, 1, 1, 1, 3);
  wordsLayout->addWidget(keywordsLabel_, 2, 0);
  wordsLayout->addWidget(keywords_, 2, 1, 1, 3);
  wordsLayout->addWidget(relatedLabel_, 3, 0);
  wordsLayout->addWidget(relatedWord_, 3, 1);
  wordsLayout->addWidget(relation_, 3, 2);
  wordsLayout->addWidget(addRelated_, 3, 3);
  wordsLayout->addWidget(related_, 4, 1, 1, 2);
  wordsLayout->addWidget(removeRelated_, 4, 3, Qt::AlignTop);
  signWritingLabel_ = new QLabel(wordsBox_);
  signWriting_ = new QLineEdit(wordsBox_);
  signWritingLabel_->setBuddy(signWriting_);
  signWritingPicture_ = new QLabel(wordsBox_);
  signWritingPicture_->setAlignment(Qt::AlignCenter);
  signWritingPicture_->setMinimumHeight(kPictureMaxHeight / 2);
  signWritingPicture_->setWordWrap(true);
  wordsLayout->addWidget(signWritingLabel_, 5, 0);
  wordsLayout->addWidget(signWriting_, 5, 1, 1, 3);
  wordsLayout->addWidget(signWritingPicture_, 6, 0, 1, 4);
  layout->addWidget(wordsBox_, 3);
  connect(gloss_, &QLineEdit::editingFinished, this, [this] { model_.setGloss(gloss_->text()); });
  connect(language_, &QComboBox::activated, this, [this] {
    model_.setLanguage(language_->currentData().isValid() ? language_->currentData().toString()
                                                          : language_->currentText());
  });
  connect(keywords_, &QLineEdit::editingFinished, this,
          [this] { model_.setKeywords(keywords_->text().split(QLatin1Char(','))); });
  // The picture follows the text as it is typed; the sign takes it when the editing is done.
  connect(signWriting_, &QLineEdit::textEdited, this, &SignPanel::showSignWriting);
  connect(signWriting_, &QLineEdit::editingFinished, this,
          [this] { model_.setSignWriting(signWriting_->text()); });
  auto addRelated = [this] {
    const QString word = relatedWord_->text().trimmed();
    if (word.isEmpty()) return;
    auto words = model_.relatedWords();
    words.push_back({word, static_cast<lexicon::WordRelation>(relation_->currentData().toInt())});
    model_.setRelatedWords(words);
    relatedWord_->clear();
  };
  connect(addRelated_, &QPushButton::clicked, this, addRelated);
  connect(relatedWord_, &QLineEdit::returnPressed, this, addRelated);
  connect(removeRelated_, &QPushButton::clicked, this, [this] {
    const int row = related_->currentRow();
    auto words = model_.relatedWords();
    if (row < 0 || static_cast<std::size_t>(row) >= words.size()) return;
    words.erase(words.begin() + row);
    model_.setRelatedWords(words);
  });

  // The parts.
  partsBox_ = new QGroupBox(this);
  auto* parts = new QGridLayout(partsBox_);
  parts_ = new QListWidget(partsBox_);
  durationLabel_ = new QLabel(partsBox_);
  duration_ = new QDoubleSpinBox(partsBox_);
  duration_->setRange(0.01, 10.0);
  duration_->setDecimals(2);
  duration_->setSingleStep(0.05);
  duration_->setValue(0.3);
  duration_->setSuffix(QStringLiteral(" s"));
  durationLabel_->setBuddy(duration_);
  addHold_ = new QPushButton(partsBox_);
  addMovement_ = new QPushButton(partsBox_);
  addGesture_ = new QPushButton(partsBox_);
  lexiconGestures_ = new QComboBox(partsBox_);
  addLexiconGesture_ = new QPushButton(partsBox_);
  removePart_ = new QPushButton(partsBox_);
  moveUp_ = new QPushButton(partsBox_);
  moveDown_ = new QPushButton(partsBox_);
  segments_ = new QLabel(partsBox_);
  segments_->setWordWrap(true);
  play_ = new QPushButton(partsBox_);
  parts->addWidget(parts_, 0, 0, 5, 2);
  parts->addWidget(durationLabel_, 0, 2);
  parts->addWidget(duration_, 0, 3);
  parts->addWidget(addHold_, 1, 2);
  parts->addWidget(addMovement_, 1, 3);
  parts->addWidget(addGesture_, 2, 2, 1, 2);
  parts->addWidget(lexiconGestures_, 3, 2);
  parts->addWidget(addLexiconGesture_, 3, 3);
  parts->addWidget(removePart_, 4, 2);
  auto* moves = new QHBoxLayout;
  moves->addWidget(moveUp_);
  moves->addWidget(moveDown_);
  parts->addLayout(moves, 4, 3);
  parts->addWidget(segments_, 5, 0, 1, 3);
  parts->addWidget(play_, 5, 3);
  layout->addWidget(partsBox_, 4);
  connect(addHold_, &QPushButton::clicked, this, [this] { model_.addHold(duration_->value()); });
  connect(addMovement_, &QPushButton::clicked, this,
          [this] { model_.addMovement(duration_->value()); });
  connect(addGesture_, &QPushButton::clicked, this, [this] { model_.addCurrentGesture(); });
  connect(addLexiconGesture_, &QPushButton::clicked, this, [this] {
    if (lexiconGestures_->currentIndex() >= 0)
      model_.addLexiconGesture(lexiconGestures_->currentText());
  });
  connect(removePart_, &QPushButton::clicked, this, [this] {
    if (parts_->currentRow() >= 0)
      model_.removePart(static_cast<std::size_t>(parts_->currentRow()));
  });
  connect(moveUp_, &QPushButton::clicked, this, [this] {
    const int row = parts_->currentRow();
    if (row > 0) {
      model_.movePart(static_cast<std::size_t>(row), static_cast<std::size_t>(row - 1));
      parts_->setCurrentRow(row - 1);
    }
  });
  connect(moveDown_, &QPushButton::clicked, this, [this] {
    const int row = parts_->currentRow();
    if (row >= 0 && row + 1 < parts_->count()) {
      model_.movePart(static_cast<std::size_t>(row), static_cast<std::size_t>(row + 1));
      parts_->setCurrentRow(row + 1);
    }
  });
  connect(play_, &QPushButton::clicked, this, [this] { report(model_.play(), QString()); });

  // Saving and finding.
  findBox_ = new QGroupBox(this);
  auto* find = new QGridLayout(findBox_);
  save_ = new QPushButton(findBox_);
  newSign_ = new QPushButton(findBox_);
  search_ = new QLineEdit(findBox_);
  search_->setClearButtonEnabled(true);
  searchButton_ = new QPushButton(findBox_);
  results_ = new QListWidget(findBox_);
  results_->setIconSize(QSize(kThumbnailHeight * 2, kThumbnailHeight));
  open_ = new QPushButton(findBox_);
  addAsPart_ = new QPushButton(findBox_);
  find->addWidget(save_, 0, 0);
  find->addWidget(newSign_, 0, 1);
  find->addWidget(search_, 1, 0);
  find->addWidget(searchButton_, 1, 1);
  find->addWidget(results_, 2, 0, 1, 2);
  find->addWidget(open_, 3, 0);
  find->addWidget(addAsPart_, 3, 1);
  layout->addWidget(findBox_, 3);
  connect(save_, &QPushButton::clicked, this, [this] {
    // A gloss or keyword still being typed counts.
    model_.setGloss(gloss_->text());
    model_.setKeywords(keywords_->text().split(QLatin1Char(',')));
    report(model_.saveToLexicon(),
           tr("Saved the sign %1 (%2) to the lexicon.").arg(model_.gloss(), model_.language()));
  });
  connect(newSign_, &QPushButton::clicked, this, [this] { model_.newSign(); });
  completions_ = new QStringListModel(this);
  completer_ = new QCompleter(completions_, this);
  completer_->setCaseSensitivity(Qt::CaseInsensitive);
  completer_->setCompletionMode(QCompleter::UnfilteredPopupCompletion);
  search_->setCompleter(completer_);
  connect(search_, &QLineEdit::textEdited, this, [this](const QString& text) {
    QStringList words;
    for (const lexicon::Completion& completion : model_.complete(text)) {
      words << QString::fromStdString(completion.text);
    }
    completions_->setStringList(words);
  });
  connect(completer_, qOverload<const QString&>(&QCompleter::activated), this,
          [this](const QString& text) {
            // Choosing a completion teaches the ranking.
            for (const lexicon::Completion& completion : model_.complete(text)) {
              if (QString::fromStdString(completion.text) == text) {
                model_.choose(completion.id);
                break;
              }
            }
            runSearch();
          });
  connect(searchButton_, &QPushButton::clicked, this, &SignPanel::runSearch);
  connect(search_, &QLineEdit::returnPressed, this, &SignPanel::runSearch);
  auto openCurrent = [this] {
    QListWidgetItem* item = results_->currentItem();
    if (item == nullptr) return;
    report(model_.openSign(item->data(Qt::UserRole).toLongLong()),
           tr("Opened %1.").arg(item->data(Qt::UserRole + 1).toString()));
  };
  connect(open_, &QPushButton::clicked, this, openCurrent);
  // Activation is a double click (or a single click where the platform says so) or Enter.
  connect(results_, &QListWidget::itemActivated, this, openCurrent);
  connect(addAsPart_, &QPushButton::clicked, this, [this] {
    QListWidgetItem* item = results_->currentItem();
    if (item == nullptr) return;
    model_.addLexiconSign(item->data(Qt::UserRole + 1).toString(),
                          item->data(Qt::UserRole + 2).toString());
  });

  if (session_ != nullptr) {
    connect(session_, &LexiconSession::changed, this, [this](lexicon::EntryKind kind) {
      if (kind == lexicon::EntryKind::Gesture || kind == lexicon::EntryKind::Sign) refreshLexicon();
    });
  }
  connect(&model_, &SignModel::changed, this, &SignPanel::refresh);
  refreshLexicon();
  retranslate();
  refresh();
}

void SignPanel::report(const Status& status, const QString& done) {
  if (!status) {
    emit message(QString::fromStdString(status.error().message));
  } else if (!done.isEmpty()) {
    emit message(done);
  }
}

void SignPanel::retranslate() {
  wordsBox_->setTitle(tr("Sign"));
  glossLabel_->setText(tr("&Gloss:"));
  gloss_->setPlaceholderText(tr("e.g. LEARN"));
  gloss_->setToolTip(tr("The sign's gloss: its name, by convention in capitals."));
  languageLabel_->setText(tr("Sign &language:"));
  language_->setToolTip(
      tr("The sign language the sign belongs to (an ISO 639-3 code such as ase)."));
  keywordsLabel_->setText(tr("&Keywords:"));
  keywords_->setPlaceholderText(tr("words to find it by, separated by commas"));
  keywords_->setToolTip(tr("Translations and words to find the sign by."));
  relatedLabel_->setText(tr("&Related word:"));
  relatedWord_->setPlaceholderText(tr("a related word"));
  for (int i = 0; i < relation_->count(); ++i) {
    relation_->setItemText(
        i, wordRelationLabel(static_cast<lexicon::WordRelation>(relation_->itemData(i).toInt())));
  }
  relation_->setToolTip(tr("How the word relates to the sign."));
  signWritingLabel_->setText(tr("Sign&Writing:"));
  signWriting_->setPlaceholderText(
      tr("Formal SignWriting, e.g. M518x529S14c20481x471S27106503x489"));
  signWriting_->setToolTip(
      tr("The sign in SignWriting (FSW or SWU), drawn below with the Sutton SignWriting fonts."));
  addRelated_->setText(tr("&Add"));
  removeRelated_->setText(tr("Remove"));
  partsBox_->setTitle(tr("Parts (Movement-Hold)"));
  parts_->setToolTip(
      tr("The sign's parts in order. A hold keeps a posture; a movement goes from "
         "where the sign is to a new posture."));
  durationLabel_->setText(tr("D&uration:"));
  addHold_->setText(tr("Add &hold"));
  addHold_->setToolTip(tr("Holds the current posture for the duration."));
  addMovement_->setText(tr("Add &movement"));
  addMovement_->setToolTip(
      tr("Moves from where the sign is to the current posture in the duration."));
  addGesture_->setText(tr("Add the current &gesture"));
  addGesture_->setToolTip(tr("Adds the gesture of the Gesture tab as it is now."));
  lexiconGestures_->setToolTip(tr("Gestures in the lexicon."));
  addLexiconGesture_->setText(tr("Add gesture"));
  removePart_->setText(tr("Remove part"));
  moveUp_->setText(tr("Up"));
  moveDown_->setText(tr("Down"));
  play_->setText(tr("&Play sign"));
  play_->setToolTip(
      tr("Plays the whole sign in the views; press Display in the Gesture tab to stop."));
  findBox_->setTitle(tr("Lexicon"));
  save_->setText(tr("&Save sign"));
  save_->setToolTip(
      tr("Stores the sign with its keywords and related words in the lexicon "
         "(a sign of the same gloss and language is replaced; Undo brings it back)."));
  newSign_->setText(tr("New sign"));
  search_->setPlaceholderText(tr("find signs by keyword or gloss"));
  search_->setToolTip(tr("Type a keyword, gloss or related word; suggestions appear as you type."));
  searchButton_->setText(tr("&Find"));
  open_->setText(tr("&Open"));
  open_->setToolTip(tr("Opens the chosen sign here, to play or change it."));
  addAsPart_->setText(tr("Add as part"));
  addAsPart_->setToolTip(tr("Adds the chosen sign as a part of this sign."));
  refresh();
}

void SignPanel::refresh() {
  if (!gloss_->hasFocus()) gloss_->setText(model_.gloss());
  {
    const QSignalBlocker blocker(language_);
    const int found = language_->findData(model_.language());
    if (found >= 0) {
      language_->setCurrentIndex(found);
    } else {
      language_->setEditText(model_.language());
    }
  }
  if (!keywords_->hasFocus()) keywords_->setText(model_.keywords().join(QStringLiteral(", ")));
  if (!signWriting_->hasFocus()) signWriting_->setText(model_.signWriting());
  showSignWriting(signWriting_->hasFocus() ? signWriting_->text() : model_.signWriting());
  related_->clear();
  for (const RelatedWord& word : model_.relatedWords()) {
    related_->addItem(tr("%1 (%2)").arg(word.word, wordRelationLabel(word.relation)));
  }
  const int selected = parts_->currentRow();
  parts_->clear();
  for (std::size_t i = 0; i < model_.sign().parts.size(); ++i) {
    parts_->addItem(tr("%1. %2").arg(i + 1).arg(model_.partSummary(i)));
  }
  if (selected >= 0 && selected < parts_->count()) parts_->setCurrentRow(selected);
  const auto& timeline = model_.timeline();
  if (timeline.ok()) {
    segments_->setText(tr("Segments: %1 · %2 s")
                           .arg(model_.segmentSummary())
                           .arg(timeline.value().duration(), 0, 'f', 2));
    segments_->setStyleSheet(QString());
  } else {
    segments_->setText(
        model_.sign().parts.empty()
            ? tr("Add a hold, a movement or a gesture to start the sign.")
            : tr("Cannot play yet: %1").arg(QString::fromStdString(timeline.error().message)));
    segments_->setStyleSheet(model_.sign().parts.empty() ? QString()
                                                         : QStringLiteral("color: #a33;"));
  }
  play_->setEnabled(timeline.ok());
}

void SignPanel::showSignWriting(const QString& text) {
  signWritingPicture_->setToolTip(text);
  if (text.trimmed().isEmpty()) {
    signWritingPicture_->setPixmap(QPixmap());
    signWritingPicture_->setText(tr("No SignWriting yet."));
    signWritingPicture_->setStyleSheet(QString());
    return;
  }
  if (pictures_ == nullptr) {
    signWritingPicture_->setPixmap(QPixmap());
    signWritingPicture_->setText(text);
    return;
  }
  const auto picture = pictures_->picture(text, kPictureScale, kPictureMaxHeight);
  if (picture.ok()) {
    signWritingPicture_->setStyleSheet(QString());
    signWritingPicture_->setPixmap(QPixmap::fromImage(picture.value()));
  } else {
    signWritingPicture_->setPixmap(QPixmap());
    signWritingPicture_->setText(
        tr("Cannot draw the SignWriting: %1").arg(QString::fromStdString(picture.error().message)));
    signWritingPicture_->setStyleSheet(QStringLiteral("color: #a33;"));
  }
}

void SignPanel::refreshLexicon() {
  lexiconGestures_->clear();
  if (session_ == nullptr) return;
  for (const std::string& name : session_->gestureNames()) {
    lexiconGestures_->addItem(QString::fromStdString(name));
  }
  const QString current = model_.language();
  const QSignalBlocker blocker(language_);
  language_->clear();
  for (const lexicon::SignLanguage& language : session_->signLanguages()) {
    language_->addItem(tr("%1 (%2)").arg(QString::fromStdString(language.name),
                                         QString::fromStdString(language.code)),
                       QString::fromStdString(language.code));
  }
  const int found = language_->findData(current);
  if (found >= 0)
    language_->setCurrentIndex(found);
  else
    language_->setEditText(current);
}

void SignPanel::runSearch() {
  // The suggestions have done their job once the search runs.
  completer_->popup()->hide();
  results_->clear();
  const auto hits = model_.search(search_->text());
  for (const lexicon::SearchHit& hit : hits) {
    auto* item = new QListWidgetItem(
        tr("%1 (%2)").arg(QString::fromStdString(hit.gloss), QString::fromStdString(hit.language)),
        results_);
    item->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(hit.signId));
    item->setData(Qt::UserRole + 1, QString::fromStdString(hit.gloss));
    item->setData(Qt::UserRole + 2, QString::fromStdString(hit.language));
    const QString signWriting = model_.lexiconSignWriting(hit.signId);
    item->setData(Qt::UserRole + 3, signWriting);
    if (pictures_ != nullptr && !signWriting.isEmpty()) {
      if (auto thumbnail = pictures_->picture(signWriting, 1.0, kThumbnailHeight); thumbnail.ok()) {
        item->setIcon(QPixmap::fromImage(thumbnail.value()));
      }
      item->setToolTip(signWriting);
    }
  }
  if (hits.empty() && !search_->text().trimmed().isEmpty()) {
    emit message(tr("No sign matches \"%1\".").arg(search_->text().trimmed()));
  } else if (!hits.empty()) {
    results_->setCurrentRow(0);
  }
}

}  // namespace signwright::editor
