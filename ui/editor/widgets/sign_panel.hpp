#pragma once
// The sign panel (a view of SignModel): gloss, sign language, keywords and related words; the
// parts of the sign with its Movement-Hold segments (holds and movements of the current posture,
// the current gesture, lexicon gestures and signs); playing it; saving it to the lexicon; finding
// signs by keyword (with autocomplete) and opening them. The sign's SignWriting is drawn as it is
// edited, and the signs found show theirs as thumbnails (SignWritingPictures).

#include "editor_panel.hpp"
#include "signwright/kernel/result.hpp"

class QComboBox;
class QCompleter;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QStringListModel;

namespace signwright::editor {

class LexiconSession;
class SignModel;
class SignWritingPictures;

class SignPanel : public EditorPanel {
  Q_OBJECT

 public:
  // `pictures` may be null: the SignWriting is then shown as text only.
  SignPanel(SignModel& model, LexiconSession* session, SignWritingPictures* pictures = nullptr,
            QWidget* parent = nullptr);

  QLineEdit* glossEdit() const { return gloss_; }
  QComboBox* languageBox() const { return language_; }
  QLineEdit* keywordsEdit() const { return keywords_; }
  QLineEdit* relatedWordEdit() const { return relatedWord_; }
  QComboBox* relationBox() const { return relation_; }
  QPushButton* addRelatedButton() const { return addRelated_; }
  QListWidget* relatedList() const { return related_; }
  QListWidget* partsList() const { return parts_; }
  QPushButton* addHoldButton() const { return addHold_; }
  QPushButton* addMovementButton() const { return addMovement_; }
  QPushButton* addGestureButton() const { return addGesture_; }
  QPushButton* saveButton() const { return save_; }
  QLineEdit* searchEdit() const { return search_; }
  QPushButton* searchButton() const { return searchButton_; }
  QListWidget* resultsList() const { return results_; }
  QLabel* segmentsLabel() const { return segments_; }
  QLineEdit* signWritingEdit() const { return signWriting_; }
  // The drawn SignWriting (a pixmap), or why it cannot be drawn (text).
  QLabel* signWritingPicture() const { return signWritingPicture_; }

  // Height in pixels of the search results' SignWriting thumbnails.
  static constexpr int kThumbnailHeight = 48;

 private:
  void retranslate() override;
  void refresh();
  void refreshLexicon();
  void runSearch();
  void report(const Status& status, const QString& done);
  void showSignWriting(const QString& text);

  SignModel& model_;
  LexiconSession* session_;
  SignWritingPictures* pictures_;
  QGroupBox* wordsBox_ = nullptr;
  QGroupBox* partsBox_ = nullptr;
  QGroupBox* findBox_ = nullptr;
  QLabel* glossLabel_ = nullptr;
  QLineEdit* gloss_ = nullptr;
  QLabel* languageLabel_ = nullptr;
  QComboBox* language_ = nullptr;
  QLabel* keywordsLabel_ = nullptr;
  QLineEdit* keywords_ = nullptr;
  QLabel* relatedLabel_ = nullptr;
  QListWidget* related_ = nullptr;
  QLineEdit* relatedWord_ = nullptr;
  QComboBox* relation_ = nullptr;
  QPushButton* addRelated_ = nullptr;
  QPushButton* removeRelated_ = nullptr;
  QLabel* signWritingLabel_ = nullptr;
  QLineEdit* signWriting_ = nullptr;
  QLabel* signWritingPicture_ = nullptr;
  QListWidget* parts_ = nullptr;
  QDoubleSpinBox* duration_ = nullptr;
  QLabel* durationLabel_ = nullptr;
  QPushButton* addHold_ = nullptr;
  QPushButton* addMovement_ = nullptr;
  QPushButton* addGesture_ = nullptr;
  QComboBox* lexiconGestures_ = nullptr;
  QPushButton* addLexiconGesture_ = nullptr;
  QPushButton* removePart_ = nullptr;
  QPushButton* moveUp_ = nullptr;
  QPushButton* moveDown_ = nullptr;
  QLabel* segments_ = nullptr;
  QPushButton* play_ = nullptr;
  QPushButton* save_ = nullptr;
  QPushButton* newSign_ = nullptr;
  QLineEdit* search_ = nullptr;
  QPushButton* searchButton_ = nullptr;
  QListWidget* results_ = nullptr;
  QPushButton* open_ = nullptr;
  QPushButton* addAsPart_ = nullptr;
  QCompleter* completer_ = nullptr;
  QStringListModel* completions_ = nullptr;
};

}  // namespace signwright::editor
