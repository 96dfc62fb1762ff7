#include "posture_model.hpp"

#include "editor_document.hpp"

namespace signwright::editor {

PostureModel::PostureModel(EditorDocument& document, LexiconSession* session, QObject* parent)
    : QObject(parent), document_(document), session_(session) {
  connect(&document_, &EditorDocument::postureChanged, this, &PostureModel::changed);
}

void PostureModel::beginInteraction() {
  document_.beginInteraction();
}

void PostureModel::endInteraction() {
  document_.endInteraction();
}

}  // namespace signwright::editor
