#pragma once
// What the editor's panels share: a message for the window's status bar, and their texts set
// again when the language changes.

#include <QString>
#include <QWidget>

class QEvent;

namespace signwright::editor {

class EditorPanel : public QWidget {
  Q_OBJECT

 public:
  explicit EditorPanel(QWidget* parent = nullptr);

 signals:
  void message(const QString& text);

 protected:
  void changeEvent(QEvent* event) override;
  // Sets the panel's texts in the current language.
  virtual void retranslate() = 0;
};

}  // namespace signwright::editor
