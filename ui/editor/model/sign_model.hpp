#pragma once
// The sign panel's model: composing a sign (word item) from the current posture (holds and
// movements), the current gesture, lexicon gestures and other signs, in the Movement-Hold model;
// its gloss, sign language, keywords and related words; saving it to the lexicon and finding signs
// by keyword. Every change is a command on the document's stack.
//
// Keywords and related words ride along in the sign document's metadata in the lexicon
// interchange form ("keywords": ["learn"], "related": [{"word": "study", "relation": "related"}]),
// so they are saved with the session and undone with the rest of the sign.

#include <QObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

#include "signwright/kernel/result.hpp"
#include "signwright/kernel/sign_document.hpp"
#include "signwright/lexicon/lexicon.hpp"

namespace signwright::editor {

class EditorDocument;
class GestureModel;
class LexiconSession;

struct RelatedWord {
  QString word;
  lexicon::WordRelation relation = lexicon::WordRelation::Related;
  bool operator==(const RelatedWord&) const = default;
};

class SignModel : public QObject {
  Q_OBJECT

 public:
  SignModel(EditorDocument& document, GestureModel& gestures, LexiconSession* session,
            QObject* parent = nullptr);

  const SignDocument& sign() const;
  QString gloss() const;
  void setGloss(const QString& gloss);
  QString language() const;
  void setLanguage(const QString& code);
  QStringList keywords() const;
  void setKeywords(const QStringList& words);
  std::vector<RelatedWord> relatedWords() const;
  void setRelatedWords(const std::vector<RelatedWord>& words);
  // The sign written in SignWriting (FSW or SWU), "" when it has none. It rides along in the
  // metadata's "notations" ({"signwriting": "M518x529..."}), which the lexicon stores as the
  // sign's notations. Undoable.
  QString signWriting() const;
  void setSignWriting(const QString& text);

  // ---- Composition -------------------------------------------------------------------------
  // A hold of the current posture for `seconds`.
  void addHold(double seconds);
  // A movement from where the sign is to the current posture, taking `seconds`.
  void addMovement(double seconds);
  // The current gesture, inline.
  void addCurrentGesture();
  void addLexiconGesture(const QString& name);
  void addLexiconSign(const QString& gloss, const QString& language);
  void removePart(std::size_t index);
  void movePart(std::size_t from, std::size_t to);
  // "Hold 'palm' 0.25 s", "Movement 0.45 s", "Gesture 'wave'", "Sign WE (ase)".
  QString partSummary(std::size_t index) const;
  void newSign();

  // The flattened sign with its Movement-Hold segments, or why it cannot be flattened.
  const Result<SignTimeline>& timeline() const;
  // "H 0.00–0.25 s · M 0.25–0.70 s · H 0.70–0.90 s"
  QString segmentSummary() const;
  // Plays the flattened sign in the views.
  Status play();

  // ---- Lexicon ----------------------------------------------------------------------------
  // Saves the sign (replacing the sign of the same gloss and language). Undoable.
  Status saveToLexicon();
  std::vector<lexicon::SearchHit> search(const QString& query, std::size_t limit = 30) const;
  std::vector<lexicon::Completion> complete(const QString& prefix, std::size_t limit = 10) const;
  // The SignWriting of a lexicon sign, "" when it has none (or the sign is not there).
  QString lexiconSignWriting(std::int64_t signId) const;
  void choose(std::int64_t completionId);
  // Opens a lexicon sign in the composer. Undoable.
  Status openSign(std::int64_t signId);

  // The lexicon entry the current sign saves as.
  lexicon::SignEntry entry() const;

 signals:
  void changed();

 private:
  void edit(SignDocument sign, const QString& text);
  void append(SignPart part, const QString& text);

  EditorDocument& document_;
  GestureModel& gestures_;
  LexiconSession* session_;
  mutable std::optional<Result<SignTimeline>> timeline_;
};

QString wordRelationLabel(lexicon::WordRelation relation);

}  // namespace signwright::editor
