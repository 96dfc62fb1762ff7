#pragma once
// View > Avatar: the characters of the body model plugins, the avatar files of the user's avatar
// folder (docs/avatars.md) and Open... for any .vrm, .glb or .gltf file. The chosen avatar is the
// scene's character, and it is remembered per lexicon. A file that cannot be read or is not a
// humanoid is refused with the reason in a message box, and the avatar stays the one it was.

#include <QMenu>
#include <QString>

namespace signwright::editor {

class EditorDocument;
class PluginServices;
class SceneModel;

class AvatarMenu : public QMenu {
  Q_OBJECT

 public:
  // `lexiconPath`: the lexicon the choice is remembered for.
  AvatarMenu(PluginServices* services, SceneModel& scene, QString lexiconPath,
             QWidget* parent = nullptr);

  // Makes `file` the avatar; false, after saying why in a message box, when it cannot be used.
  bool openFile(const QString& file);
  // Makes the character `id` (a body model's "<plugin>#<variant>", or "file:<path>") the avatar.
  void choose(const QString& id);
  // The avatar remembered for the lexicon, or "" for none.
  QString remembered() const;
  // The settings key the choice is kept under for `lexiconPath`.
  static QString settingsKey(const QString& lexiconPath);

  void retranslate();

 private:
  void rebuild();

  PluginServices* services_;
  SceneModel& scene_;
  QString lexiconPath_;
  QAction* open_ = nullptr;
};

}  // namespace signwright::editor
