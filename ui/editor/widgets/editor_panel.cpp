#include "editor_panel.hpp"

#include <QEvent>

namespace signwright::editor {

EditorPanel::EditorPanel(QWidget* parent) : QWidget(parent) {}

void EditorPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace signwright::editor
