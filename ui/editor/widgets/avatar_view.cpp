#include "avatar_view.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QToolTip>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "camera_math.hpp"
#include "dof_labels.hpp"
#include "editor_document.hpp"
#include "gesture_model.hpp"
#include "hand_configuration_model.hpp"
#include "offscreen_renderer.hpp"
#include "plugin_services.hpp"
#include "scene_model.hpp"
#include "signwright/kernel/hand_constraint_solver.hpp"

namespace signwright::editor {

namespace {

// How near the pointer must come to a joint to grab it, device-independent pixels.
constexpr float kPickRadius = 14.0f;

std::optional<std::string> keyName(int key) {
  switch (key) {
    case Qt::Key_Up:
      return "up";
    case Qt::Key_Down:
      return "down";
    case Qt::Key_PageUp:
      return "pageup";
    case Qt::Key_PageDown:
      return "pagedown";
    case Qt::Key_Left:
      return "left";
    case Qt::Key_Right:
      return "right";
    case Qt::Key_Tab:
      return "tab";
    case Qt::Key_Backtab:
      return "backtab";
    case Qt::Key_Home:
      return "home";
    default:
      return std::nullopt;
  }
}

std::string point(const QPointF& position) {
  return std::to_string(position.x()) + " " + std::to_string(position.y());
}

}  // namespace

AvatarView::AvatarView(ViewId view, PluginServices* services, EditorDocument& document,
                       GestureModel& gestures, SceneModel& scene, QWidget* parent)
    : QWidget(parent),
      view_(view),
      services_(services),
      document_(document),
      gestures_(gestures),
      scene_(scene) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 160);
  surface_ = new AvatarSurface(*this);
  container_ = QWidget::createWindowContainer(surface_, this);
  container_->setFocusPolicy(Qt::StrongFocus);
  setFocusProxy(container_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(container_);

  if (services_ != nullptr) {
    auto input = MouseKeyboardInput::open(*services_);
    if (input.ok()) {
      input_ = std::move(input).value();
    } else {
      inputProblem_ = QString::fromStdString(input.error().message);
    }
  }
  refine_.setSingleShot(true);
  refine_.setInterval(ViewPacer::kContinuousMs + 20);
  connect(&refine_, &QTimer::timeout, this, [this] {
    if (pacer_ != nullptr && pacer_->pacing()) {
      refine_.start();
    } else {
      requestFrame();
    }
  });
  connect(surface_, &QOpenGLWindow::frameSwapped, this, [this] {
    ++frames_;
    emit framePresented();
  });
  connect(&gestures_, &GestureModel::displayPostureChanged, this, &AvatarView::requestFrame);
  connect(&scene_, &SceneModel::changed, this, &AvatarView::requestFrame);
  connect(&scene_, &SceneModel::cameraChanged, this, [this](ViewId changed) {
    if (changed == view_) requestFrame();
  });
  retranslate();
}

AvatarSurface::AvatarSurface(AvatarView& view)
    : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate), view_(view) {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  // The renderer anti-aliases by itself (it draws into a multisampled framebuffer of its own).
  format.setSamples(0);
  setFormat(format);
  toolTipTimer_.setSingleShot(true);
  toolTipTimer_.setInterval(700);
  connect(&toolTipTimer_, &QTimer::timeout, this,
          [this] { QToolTip::showText(mapToGlobal(toolTipAt_), view_.toolTip(), &view_); });
}

void AvatarSurface::initializeGL() {
  view_.initializeGL();
}

void AvatarSurface::paintGL() {
  view_.paintGL();
}

bool AvatarSurface::event(QEvent* event) {
  // The window's input is the view's (the window covers it).
  switch (event->type()) {
    case QEvent::MouseButtonPress:
      toolTipTimer_.stop();
      QToolTip::hideText();
      view_.mousePressEvent(static_cast<QMouseEvent*>(event));
      return true;
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->buttons() == Qt::NoButton) {
        toolTipAt_ = mouse->position().toPoint();
        toolTipTimer_.start();
      }
      view_.mouseMoveEvent(mouse);
      return true;
    }
    case QEvent::MouseButtonRelease:
      view_.mouseReleaseEvent(static_cast<QMouseEvent*>(event));
      return true;
    case QEvent::MouseButtonDblClick:
      view_.mouseDoubleClickEvent(static_cast<QMouseEvent*>(event));
      return true;
    case QEvent::Wheel:
      view_.wheelEvent(static_cast<QWheelEvent*>(event));
      return true;
    case QEvent::Leave:
      toolTipTimer_.stop();
      break;
    case QEvent::KeyPress:
      // Tab, arrows and the other joint keys; the rest (menu shortcuts) is the window's.
      if (view_.event(event) && event->isAccepted()) return true;
      break;
    default:
      break;
  }
  return QOpenGLWindow::event(event);
}

std::size_t AvatarView::levelToDraw(const plugin::BodyModel& model, const plugin::Camera& camera,
                                    int pixelHeight) {
  lastLevel_ = plugin::kAutomaticLevelOfDetail;
  // While the main view draws frame after frame, a hand view draws the level whose edges cover up
  // to two and a half times the pixels the automatic choice allows (in the editor's hand views
  // the light level instead of the fine one: slightly simpler silhouettes and nails while the hand
  // moves), and the automatic level again once the changes stop. The hand views then share the
  // main view's posed body instead of skinning and setting up a fine one of their own.
  if (view_ == ViewId::Main || pacer_ == nullptr || !pacer_->pacing()) return lastLevel_;
  auto spacings = spacings_.of(model);
  if (!spacings.ok()) return lastLevel_;
  const float perMetre = plugin::pixelsPerMetre(camera, pixelHeight);
  const std::size_t automatic = plugin::chooseLevelOfDetail(*spacings, perMetre);
  const std::size_t moving =
      plugin::chooseLevelOfDetail(*spacings, perMetre, 2.5f * plugin::kLevelOfDetailPixels);
  if (moving == automatic) return lastLevel_;
  refine_.start();
  lastLevel_ = moving;
  return moving;
}

void AvatarView::requestFrame() {
  if (pacer_ != nullptr) {
    pacer_->request(this);
  } else {
    drawFrame();
  }
}

void AvatarView::drawFrame() {
  if (surface_ != nullptr) surface_->update();
}

ViewPacer::ViewPacer(AvatarView* mainView, std::vector<AvatarView*> handViews, QObject* parent)
    : QObject(parent), main_(mainView), hands_(std::move(handViews)) {
  endOfPass_.setSingleShot(true);
  endOfPass_.setInterval(0);
  connect(&endOfPass_, &QTimer::timeout, this, &ViewPacer::endPass);
  wait_.setSingleShot(true);
  wait_.setInterval(kMostWaitMs);
  connect(&wait_, &QTimer::timeout, this, [this] { releaseWaiting(); });
}

bool ViewPacer::continuous() const {
  return sinceMainFrame_.isValid() && sinceMainFrame_.elapsed() < kContinuousMs;
}

void ViewPacer::release(AvatarView* view) {
  if (view == main_) sinceMainFrame_.start();
  waiting_.erase(std::remove(waiting_.begin(), waiting_.end(), view), waiting_.end());
  view->drawFrame();
}

void ViewPacer::releaseWaiting() {
  const std::vector<AvatarView*> all = waiting_;
  for (AvatarView* view : all) release(view);
  wait_.stop();
}

// The hand view whose turn it is, `view` taking it: the next turn is the other's.
void ViewPacer::takeTurn(AvatarView* view) {
  const auto at = std::find(hands_.begin(), hands_.end(), view);
  turn_ = (static_cast<std::size_t>(at - hands_.begin()) + 1) % hands_.size();
  pass_ = Pass::TurnTaken;
  release(view);
}

void ViewPacer::request(AvatarView* view) {
  // The views' requests for one change come in one pass of the event loop, the hand views' before
  // or after the main view's.
  if (!endOfPass_.isActive()) endOfPass_.start();
  if (view == main_) {
    const bool drawing = continuous();
    release(main_);
    if (!waiting_.empty()) wait_.start();
    paced_ = drawing;
    if (!drawing) {
      // The first frame after a rest: every view draws now.
      pass_ = Pass::AllNow;
      releaseWaiting();
      return;
    }
    pass_ = Pass::TurnOpen;
    // The hand whose turn it is draws with this frame (the other one if only it waits).
    for (std::size_t k = 0; k < hands_.size(); ++k) {
      AvatarView* hand = hands_[(turn_ + k) % hands_.size()];
      if (std::find(waiting_.begin(), waiting_.end(), hand) != waiting_.end()) {
        takeTurn(hand);
        break;
      }
    }
    return;
  }
  const bool turnIsOthers =
      std::find(waiting_.begin(), waiting_.end(), hands_[turn_]) != waiting_.end() &&
      hands_[turn_] != view;
  if (pass_ == Pass::AllNow || (pass_ == Pass::TurnOpen && !turnIsOthers)) {
    if (pass_ == Pass::TurnOpen) {
      takeTurn(view);
    } else {
      release(view);
    }
    return;
  }
  if (std::find(waiting_.begin(), waiting_.end(), view) == waiting_.end()) {
    waiting_.push_back(view);
  }
}

void ViewPacer::endPass() {
  // A hand view's request without the main view's draws at once unless the main view is drawing
  // frame after frame; a hand view that waits draws with the main view's next frame, or when the
  // main view has drawn nothing for kMostWaitMs.
  if (pass_ == Pass::None && !continuous()) releaseWaiting();
  pass_ = Pass::None;
  if (waiting_.empty()) {
    wait_.stop();
  } else if (!wait_.isActive()) {
    wait_.start();  // restarted by every frame of the main view
  }
}

AvatarView::~AvatarView() {
  releaseGraphics();
}

void AvatarView::releaseGraphics() {
  if (!renderer_) return;
  surface_->makeCurrent();
  renderer_->releaseGraphicsResources();
  surface_->doneCurrent();
  renderer_.reset();
}

QString AvatarView::title() const {
  switch (view_) {
    case ViewId::Main:
      return tr("Avatar");
    case ViewId::RightHand:
      return tr("Right hand");
    case ViewId::LeftHand:
      return tr("Left hand");
  }
  return {};
}

void AvatarView::retranslate() {
  QString tip = tr("%1\nDrag a joint to turn it; drag elsewhere to orbit; right button pans; "
                   "wheel zooms; double click resets the camera.\nArrow keys: Left/Right choose a "
                   "joint, Tab its next motion, Up/Down turn it (Shift: finely), Page Up/Down "
                   "coarsely, Home back to zero.")
                    .arg(title());
  if (!inputProblem_.isEmpty()) {
    tip += QStringLiteral("\n") + tr("Joint dragging is off: %1").arg(inputProblem_);
  }
  setToolTip(tip);
  setAccessibleName(title());
  requestFrame();
}

void AvatarView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void AvatarView::initializeGL() {
  // The context is new (first show, or the widget moved to another window): the old renderer's
  // objects went with the old context.
  connect(surface_->context(), &QOpenGLContext::aboutToBeDestroyed, this,
          &AvatarView::releaseGraphics, Qt::UniqueConnection);
  renderer_.reset();
  problem_.clear();
  if (services_ == nullptr) {
    problem_ = tr("No plugins are loaded.");
    return;
  }
  auto renderer = services_->viewRenderer();
  if (!renderer.ok()) {
    problem_ = QString::fromStdString(renderer.error().message);
    return;
  }
  renderer_ = std::move(renderer).value();
}

plugin::Camera AvatarView::currentCamera() const {
  return rendererCamera(scene_.camera(view_), jointWorldPositions(gestures_.displayPosture()));
}

void AvatarView::paintGL() {
  const Posture& posture = gestures_.displayPosture();
  const SceneSettings& settings = scene_.scene();
  const qreal ratio = surface_->devicePixelRatio();
  const int pixelWidth = static_cast<int>(std::lround(surface_->width() * ratio));
  const int pixelHeight = static_cast<int>(std::lround(surface_->height() * ratio));
  const QRect rect(0, 0, surface_->width(), surface_->height());
  QString trouble = problem_;
  // The renderer's GL calls run inside the painter's native painting, so that Qt's paint engine
  // sets its own state up again afterwards for the overlay.
  QPainter painter(surface_);
  if (renderer_) {
    const auto bodyModel = services_->bodyModel(settings.character);
    if (!bodyModel) {
      trouble = services_->bodyModelProblem();
    } else {
      const plugin::Camera camera = currentCamera();
      const plugin::Scene scene = makeScene(bodyModel.get(), posture, camera, settings,
                                            levelToDraw(*bodyModel, camera, pixelHeight));
      const plugin::RenderTarget target{surface_->defaultFramebufferObject(), 0, 0, pixelWidth,
                                        pixelHeight};
      painter.beginNativePainting();
      const Status drawn = renderer_->draw(scene, target);
      painter.endNativePainting();
      if (!drawn) trouble = QString::fromStdString(drawn.error().message);
    }
  }
  if (!trouble.isEmpty() || !renderer_) {
    painter.fillRect(rect, QColor::fromRgbF(settings.background[0], settings.background[1],
                                            settings.background[2]));
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(rect.adjusted(12, 28, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                     tr("The avatar cannot be drawn.\n%1").arg(trouble));
  }
  painter.setRenderHint(QPainter::Antialiasing);
  // The selected joint: a ring where it is.
  if (const auto dof = selectedDof()) {
    if (const auto joint = jointOfDof(*dof)) {
      if (const auto where = jointPosition(*joint)) {
        painter.setPen(QPen(QColor(0xe0, 0x6c, 0x00), 2.0));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(*where, 9.0, 9.0);
      }
    }
  }
  // The view's name, on a small plate so it reads on any background.
  const QString name = title();
  const QRectF plate(6, 6, painter.fontMetrics().horizontalAdvance(name) + 12,
                     painter.fontMetrics().height() + 6);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(255, 255, 255, 200));
  painter.drawRoundedRect(plate, 4, 4);
  painter.setPen(QColor(0x20, 0x24, 0x2c));
  painter.drawText(plate, Qt::AlignCenter, name);
}

std::optional<QPointF> AvatarView::jointPosition(CanonicalJoint joint) const {
  const auto joints = jointWorldPositions(gestures_.displayPosture());
  const plugin::Camera camera = rendererCamera(scene_.camera(view_), joints);
  const float w = static_cast<float>(width());
  const float h = static_cast<float>(height());
  const auto where =
      projectToView(viewProjection(camera, w / std::max(1.0f, h)), joints[index(joint)], w, h);
  if (!where) return std::nullopt;
  return QPointF(where->x, where->y);
}

void AvatarView::sendInput(const std::vector<std::string>& lines) {
  if (!input_) return;
  auto events = input_->send(lines);
  if (!events.ok()) {
    emit message(QString::fromStdString(events.error().message));
    return;
  }
  handle(events.value());
}

void AvatarView::handle(const std::vector<InputEvent>& events) {
  for (const InputEvent& event : events) {
    switch (event.phase) {
      case InputPhase::Select:
        if (event.dof) {
          const Posture& posture = document_.posture();
          emit selectionChanged(
              tr("Selected: %1, %2 (Up/Down or drag to turn it)")
                  .arg(dofLabel(*event.dof), dofValueText(*event.dof, posture[*event.dof])));
        } else {
          emit selectionChanged(QString());
        }
        requestFrame();
        break;
      case InputPhase::DragBegin:
        if (gestures_.playing()) gestures_.setPlaying(false);
        document_.beginInteraction();
        break;
      case InputPhase::Drag:
      case InputPhase::DragEnd:
      case InputPhase::Step:
      case InputPhase::Reset: {
        if (!event.dof) break;
        if (gestures_.playing()) gestures_.setPlaying(false);
        Posture posture = document_.posture();
        if (Status applied = input_->apply(event, posture); !applied) {
          emit message(QString::fromStdString(applied.error().message));
          break;
        }
        solvePosture(posture, HandConfigurationModel::solverOptions(), *event.dof);
        const bool drag = event.phase == InputPhase::Drag || event.phase == InputPhase::DragEnd;
        document_.editPosture(
            posture,
            tr("Turn %1 to %2")
                .arg(dofLabel(*event.dof), dofValueText(*event.dof, posture[*event.dof])),
            drag ? static_cast<int>(index(*event.dof)) + 1 : 0);
        emit selectionChanged(tr("Selected: %1, %2")
                                  .arg(dofLabel(*event.dof),
                                       dofValueText(*event.dof, document_.posture()[*event.dof])));
        if (event.phase == InputPhase::DragEnd) document_.endInteraction();
        break;
      }
    }
  }
}

void AvatarView::mousePressEvent(QMouseEvent* event) {
  lastPointer_ = event->position();
  setFocus(Qt::MouseFocusReason);
  if (event->button() == Qt::LeftButton) {
    const auto joints = jointWorldPositions(gestures_.displayPosture());
    const float w = static_cast<float>(width());
    const float h = static_cast<float>(height());
    const auto picked =
        input_ ? pickJoint(viewProjection(currentCamera(), w / std::max(1.0f, h)), joints,
                           {static_cast<float>(event->position().x()),
                            static_cast<float>(event->position().y())},
                           w, h, kPickRadius)
               : std::nullopt;
    if (picked) {
      drag_ = Drag::Joint;
      std::vector<std::string> lines;
      // Keep the DOF already chosen (with Tab) when the same joint is grabbed again.
      const auto selected = selectedDof();
      if (!selected || jointOfDof(*selected) != picked->joint) {
        lines.push_back("select " + dofDisplayPath(picked->dof));
      }
      lines.push_back("press " + point(event->position()));
      sendInput(lines);
    } else {
      drag_ = Drag::Orbit;
    }
  } else if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
    drag_ = Drag::Pan;
  }
  event->accept();
}

void AvatarView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF delta = event->position() - lastPointer_;
  lastPointer_ = event->position();
  switch (drag_) {
    case Drag::Joint:
      sendInput({"move " + point(event->position())});
      break;
    case Drag::Orbit:
      scene_.orbit(view_, static_cast<float>(-delta.x() * 0.4),
                   static_cast<float>(delta.y() * 0.4));
      break;
    case Drag::Pan: {
      // The focus point moves with the pointer: a pixel is the view's height in metres at the
      // focus distance divided by its height in pixels.
      const OrbitCamera& camera = scene_.camera(view_);
      const float metresPerPixel = 2.0f * camera.distance *
                                   std::tan(glm::radians(camera.verticalFieldOfView) / 2.0f) /
                                   static_cast<float>(std::max(1, height()));
      scene_.pan(view_, static_cast<float>(-delta.x()) * metresPerPixel,
                 static_cast<float>(delta.y()) * metresPerPixel);
      break;
    }
    case Drag::None:
      break;
  }
  event->accept();
}

void AvatarView::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ == Drag::Joint) sendInput({"release " + point(event->position())});
  drag_ = Drag::None;
  event->accept();
}

void AvatarView::mouseDoubleClickEvent(QMouseEvent* event) {
  scene_.resetCamera(view_);
  event->accept();
}

void AvatarView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  scene_.zoom(view_, static_cast<float>(std::pow(0.9, steps)));
  event->accept();
}

bool AvatarView::event(QEvent* event) {
  // Tab and Shift+Tab choose the next motion of the selected joint instead of moving the focus.
  if (event->type() == QEvent::KeyPress && input_) {
    auto* key = static_cast<QKeyEvent*>(event);
    if ((key->key() == Qt::Key_Tab || key->key() == Qt::Key_Backtab) && selectedDof()) {
      keyPressEvent(key);
      return true;
    }
  }
  return QWidget::event(event);
}

void AvatarView::keyPressEvent(QKeyEvent* event) {
  const auto name = keyName(event->key());
  if (!name || !input_) {
    QWidget::keyPressEvent(event);
    return;
  }
  const bool shift = (event->modifiers() & Qt::ShiftModifier) && event->key() != Qt::Key_Backtab;
  sendInput({"key " + *name + (shift ? " shift" : "")});
  event->accept();
}

}  // namespace signwright::editor
