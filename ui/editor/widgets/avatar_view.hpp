#pragma once
// A 3D view of the avatar: the main view or a hand view (its camera follows the palm). It draws
// through the renderer plugin into a native OpenGL window of its own (a QOpenGLWindow in a window
// container), which the display shows as it is: a QOpenGLWidget's frame would be drawn once more
// into the whole main window with every frame, which with software OpenGL took longer than
// drawing the avatar. The mouse and keyboard go through the mouse and keyboard input device
// plugin: drag a joint to turn it within its limits; arrows, Tab and Page Up/Down select and step
// joints. Dragging empty space orbits the camera, the right button pans, the wheel zooms, a double
// click resets the camera.

#include <QElapsedTimer>
#include <QOpenGLWindow>
#include <QString>
#include <QTimer>
#include <QWidget>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mouse_keyboard_input.hpp"
#include "scene_settings.hpp"
#include "signwright/kernel/canonical_body.hpp"
#include "signwright/kernel/plugin/renderer.hpp"

namespace signwright::editor {

class EditorDocument;
class GestureModel;
class PluginServices;
class SceneModel;
class AvatarView;

// The native window an AvatarView draws into; its input goes to the view.
class AvatarSurface : public QOpenGLWindow {
  Q_OBJECT

 public:
  explicit AvatarSurface(AvatarView& view);

 protected:
  void initializeGL() override;
  void paintGL() override;
  bool event(QEvent* event) override;

 private:
  AvatarView& view_;
  QTimer toolTipTimer_;  // a window has no tool tips of its own: the view's, after a rest
  QPoint toolTipAt_;
};

// Paces the hand views behind the main view. While the main view draws frame after frame (a dial
// or a joint dragged, a gesture played), the two hand views take turns: each draws every other
// frame of the main view, so that the main view keeps its frame rate where drawing is slow
// (software OpenGL). A request that waits is drawn with the next frame of the main view, or when
// the main view has drawn nothing for kMostWaitMs, so every view ends on the last posture. When
// the main view is not drawing, a hand view draws at once.
class ViewPacer : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMostWaitMs = 100;
  // A frame of the main view within this time of the one before counts as continuous drawing.
  static constexpr int kContinuousMs = 250;

  ViewPacer(AvatarView* mainView, std::vector<AvatarView*> handViews, QObject* parent = nullptr);
  // A view asks for a frame. The main view's request decides at once (its frame, and the hand
  // view's whose turn it is); a hand view's request after the main view's in the same pass of the
  // event loop may take the turn, one without it waits or (the main view at rest) draws at the
  // end of the pass.
  void request(AvatarView* view);
  // Whether the main view draws frame after frame (its last frame within kContinuousMs).
  bool continuous() const;
  // Whether the hand views are paced: the main view's last two frames came within kContinuousMs
  // of each other, and the last within kContinuousMs of now.
  bool pacing() const { return paced_ && continuous(); }

 private:
  enum class Pass { None, AllNow, TurnOpen, TurnTaken };  // this pass's decision
  void release(AvatarView* view);
  void releaseWaiting();
  void takeTurn(AvatarView* view);
  void endPass();

  AvatarView* main_;
  std::vector<AvatarView*> hands_;
  std::vector<AvatarView*> waiting_;
  std::size_t turn_ = 0;
  Pass pass_ = Pass::None;
  bool paced_ = false;
  QElapsedTimer sinceMainFrame_;
  QTimer endOfPass_, wait_;
};

class AvatarView : public QWidget {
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
  // Asks for a new frame (the view's QWidget::update() repaints the container only), through the
  // pacer when there is one.
  void requestFrame();
  void setPacer(ViewPacer* pacer) { pacer_ = pacer; }
  // Asks for a new frame now, past the pacer.
  void drawFrame();
  // The level of detail of the last frame: plugin::kAutomaticLevelOfDetail, or the coarser one a
  // hand view draws while the main view draws frame after frame (see paintGL).
  std::size_t lastLevelOfDetail() const { return lastLevel_; }

 signals:
  void framePresented();
  void selectionChanged(const QString& description);
  void message(const QString& text);

 protected:
  friend class AvatarSurface;
  void initializeGL();
  void paintGL();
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
  std::size_t levelToDraw(const plugin::BodyModel& model, const plugin::Camera& camera,
                          int pixelHeight);
  QString title() const;

  ViewId view_;
  AvatarSurface* surface_ = nullptr;  // owned by its container widget
  ViewPacer* pacer_ = nullptr;
  // The body model's levels' vertex spacings (for the level a hand view draws while the posture
  // changes).
  plugin::LevelOfDetailSpacings spacings_;
  std::size_t lastLevel_ = static_cast<std::size_t>(-1);
  QTimer refine_;  // draws the automatic level again once the changes stop
  QWidget* container_ = nullptr;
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
