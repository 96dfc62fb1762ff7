#pragma once
// A 3D view of the avatar: the main view or a hand view (its camera follows the palm). It draws
// through the renderer plugin into its QOpenGLWidget context. The mouse and keyboard go through the
// mouse and keyboard input device plugin: drag a joint to turn it within its limits; arrows, Tab
// and Page Up/Down select and step joints. Dragging empty space orbits the camera, the right button
// pans, the wheel zooms, a double click resets the camera.

#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QString>

#include <memory>
#include <optional>

#include "mouse_keyboard_input.hpp"
#include "scene_settings.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/plugin/renderer.hpp"

namespace signwright::editor {

class EditorDocument;
class GestureModel;
class PluginServices;
class SceneModel;

class AvatarView : public QOpenGLWidget {
  Q_OBJECT

 public:
  AvatarView(ViewId view, PluginServices* services, EditorDocument& document,
             GestureModel& gestures, SceneModel& scene, QWidget* parent = nullptr);
  ~AvatarView() override;

  ViewId viewId() const { return view_; }
  // Frames presented since the view was made, and whether one has been.
  quint64 framesPresented() const { return frames_; }
  // Why the view cannot draw the avatar ("" when it can).
  QString problem() const { return problem_; }
  std::optional<Dof> selectedDof() const { return input_ ? input_->selected() : std::nullopt; }
  // Sends event lines to the input device as the mouse and keys would (for tests and scripts).
  void sendInput(const std::vector<std::string>& lines);
  // Where a canonical joint appears in the view (device-independent pixels), if in front.
  std::optional<QPointF> jointPosition(CanonicalJoint joint) const;
  void retranslate();

 signals:
  void framePresented();
  void selectionChanged(const QString& description);
  void message(const QString& text);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  bool event(QEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void handle(const std::vector<InputEvent>& events);
  void releaseGraphics();
  plugin::Camera currentCamera() const;
  QString title() const;

  ViewId view_;
  PluginServices* services_;
  EditorDocument& document_;
  GestureModel& gestures_;
  SceneModel& scene_;
  std::shared_ptr<plugin::Renderer> renderer_;  // shared by the views (PluginServices)
  std::unique_ptr<MouseKeyboardInput> input_;
  QString problem_;
  QString inputProblem_;
  quint64 frames_ = 0;
  enum class Drag { None, Joint, Orbit, Pan } drag_ = Drag::None;
  QPointF lastPointer_;
};

}  // namespace signwright::editor
