#pragma once
// Autosave: while the document has changes that are not in its file, a copy is written every
// `interval` (again at every interval, also without a new edit) into the autosave folder
// (<data>/signwright/autosave). Each document of a running editor has a copy of its own,
// <started>-<pid>-<n>.session.json, with a lock file beside it (<started>-<pid>-<n>.lock) that the
// editor holds for as long as it runs. Saving the document or closing it cleanly removes the
// editor's own copy and nothing else.
//
// A copy whose lock no running editor holds was left by an editor that ended without closing (a
// crash, kill -9, a power cut). The next editor on the same lexicon takes its lock (so no third
// editor offers it at the same time) and offers it; the copy stays until the user restores or
// discards it. Copies of other lexicons are left alone for an editor on their lexicon.

#include <QDateTime>
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>

#include <chrono>
#include <memory>
#include <vector>

#include "signwright/kernel/result.hpp"

namespace signwright::editor {

class EditorDocument;

class Autosave : public QObject {
  Q_OBJECT

 public:
  // `folder`: where the copies live; `lexicon`: the path of the lexicon this editor works on
  // ("" without one), recorded in the copy.
  Autosave(EditorDocument& document, QString folder, QString lexicon, QObject* parent = nullptr);
  ~Autosave() override;

  static QString defaultFolder();
  const QString& folder() const { return folder_; }
  // This editor's own copy (it exists only while there are unsaved changes).
  const QString& path() const { return path_; }
  void setInterval(std::chrono::milliseconds interval);

  // Writes this editor's copy now when the document has changes that are not in its file.
  Status saveNow();
  // Forgets this editor's own copy (after a save, a clean close, or a new document).
  void discard();

  // ---- Copies left by editors that ended without closing ----
  // Whether one is waiting for the user's decision (found by findRecoverable()).
  bool hasRecoverable() const { return !recoverable_.empty(); }
  // Looks in the folder for copies of this lexicon whose editor is gone and takes their locks;
  // newest first. Answers how many wait.
  std::size_t findRecoverable();
  // The copy offered now (the newest waiting); empty when none waits.
  QString offeredPath() const;
  QDateTime offeredTime() const;
  // Loads the offered copy into the document (which is then unsaved), writes it as this editor's
  // own copy, and only then removes the old one.
  Status recover();
  // Removes the offered copy: the user does not want it.
  void discardOffered();

 signals:
  void saved(const QString& path);
  void failed(const QString& message);

 private:
  struct Waiting {
    QString copy;
    QDateTime written;
    std::unique_ptr<QLockFile> lock;  // held while it waits
  };
  void dropOffered();

  EditorDocument& document_;
  QString folder_;
  QString lexicon_;
  QString path_;
  std::unique_ptr<QLockFile> lock_;
  QTimer timer_;
  std::vector<Waiting> recoverable_;
};

}  // namespace signwright::editor
