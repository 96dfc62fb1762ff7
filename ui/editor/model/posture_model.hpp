#pragma once
// What the posture panels' models share (hand configuration, body posture, facial signals): the
// document whose current posture they edit, the lexicon session, `changed` with every change of
// that posture, and drags merged into one undo step.

#include <QObject>

namespace signwright::editor {

class EditorDocument;
class LexiconSession;

class PostureModel : public QObject {
  Q_OBJECT

 public:
  // A drag: the edits between these merge into one undo step.
  void beginInteraction();
  void endInteraction();

 signals:
  void changed();

 protected:
  // `session` may be null (no lexicon).
  PostureModel(EditorDocument& document, LexiconSession* session, QObject* parent);

  EditorDocument& document_;
  LexiconSession* session_;
};

}  // namespace signwright::editor
