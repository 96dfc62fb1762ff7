#include "offscreen_renderer.hpp"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>

#include <cmath>

#include "camera_math.hpp"
#include "plugin_services.hpp"
#include "signwright/app/render_session.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::editor {

QSurfaceFormat editorGlFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  return format;
}

void prepareEditorApplication() {
  QGuiApplication::setHighDpiScaleFactorRoundingPolicy(
      Qt::HighDpiScaleFactorRoundingPolicy::PassThrough);
  QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QSurfaceFormat::setDefaultFormat(editorGlFormat());
  // A view's next frame right after the events that asked for it: Qt otherwise waits up to 5 ms
  // of idle time first where the display gives no frame timing (X11 without a compositor), a
  // sixth of a frame while a dial is dragged. A value set in the environment is kept.
  if (!qEnvironmentVariableIsSet("QT_QPA_UPDATE_IDLE_TIME")) {
    qputenv("QT_QPA_UPDATE_IDLE_TIME", "0");
  }
}

plugin::Scene makeScene(const plugin::BodyModel* bodyModel, const Posture& posture,
                        const plugin::Camera& camera, const SceneSettings& settings,
                        std::size_t levelOfDetail) {
  app::SceneLook look;
  look.style = settings.renderStyle;
  look.background = {app::srgbToLinear(settings.background[0]),
                     app::srgbToLinear(settings.background[1]),
                     app::srgbToLinear(settings.background[2]), 1.0f};
  look.room = settings.showRoom;
  look.levelOfDetail = levelOfDetail;
  return app::composeScene(bodyModel, posture, camera, look);
}

std::size_t coarsestLevelOfDetail(const plugin::BodyModel& bodyModel) {
  const std::size_t count = bodyModel.levelOfDetailCount();
  return count == 0 ? 0 : count - 1;
}

Result<std::unique_ptr<OffscreenRenderer>> OffscreenRenderer::create(PluginServices& services) {
  auto renderer = services.createRenderer();
  if (!renderer.ok()) return renderer.error();
  auto context = std::make_unique<QOpenGLContext>();
  context->setFormat(editorGlFormat());
  if (!context->create()) return Error{"cannot create an OpenGL 3.3 context for pictures"};
  auto surface = std::make_unique<QOffscreenSurface>();
  surface->setFormat(context->format());
  surface->create();
  if (!surface->isValid()) return Error{"cannot create an offscreen surface for pictures"};
  return std::unique_ptr<OffscreenRenderer>(new OffscreenRenderer(
      services, std::move(surface), std::move(context), std::move(renderer).value()));
}

OffscreenRenderer::OffscreenRenderer(PluginServices& services,
                                     std::unique_ptr<QOffscreenSurface> surface,
                                     std::unique_ptr<QOpenGLContext> context,
                                     plugin::PluginPtr<plugin::Renderer> renderer)
    : services_(services),
      surface_(std::move(surface)),
      context_(std::move(context)),
      renderer_(std::move(renderer)) {}

OffscreenRenderer::~OffscreenRenderer() {
  if (context_ && context_->makeCurrent(surface_.get())) {
    renderer_->releaseGraphicsResources();
    context_->doneCurrent();
  }
  renderer_.reset();
}

Result<QImage> OffscreenRenderer::render(const plugin::Scene& scene, int width, int height) {
  if (!context_->makeCurrent(surface_.get()))
    return Error{"cannot make the picture context current"};
  auto image = renderer_->drawImage(scene, width, height);
  context_->doneCurrent();
  if (!image.ok()) return image.error();
  const plugin::Image& pixels = image.value();
  QImage result(pixels.rgba.data(), pixels.width, pixels.height, pixels.width * 4,
                QImage::Format_RGBA8888);
  return result.copy();  // the pixels belong to `image`
}

Result<QImage> OffscreenRenderer::renderPosture(const Posture& posture, const OrbitCamera& camera,
                                                const SceneSettings& settings, int width,
                                                int height, std::size_t levelOfDetail) {
  const auto bodyModel = services_.bodyModel(settings.character);
  if (!bodyModel) return Error{services_.bodyModelProblem().toStdString()};
  OrbitCamera framed = camera;
  const plugin::Camera view = rendererCamera(framed, jointWorldPositions(posture));
  const std::size_t level = levelOfDetail == plugin::kAutomaticLevelOfDetail
                                ? levelOfDetail
                                : std::min(levelOfDetail, coarsestLevelOfDetail(*bodyModel));
  return render(makeScene(bodyModel.get(), posture, view, settings, level), width, height);
}

Result<QImage> OffscreenRenderer::renderHandShape(const HandConfiguration& configuration,
                                                  const SceneSettings& settings, int size) {
  // The right arm held up in front of the chest with the palm toward the viewer (as hand-shape
  // charts show them), so that every finger shows: forearm bent up and pronated.
  Posture posture = Posture::neutral();
  posture[Dof::rShoulder_swingA] = 20.0f;
  posture[Dof::rForearm_bendA] = 110.0f;
  posture[Dof::rForearm_rotateA] = 80.0f;
  applyHandConfiguration(posture, Side::Right, configuration);
  fillComputedFields(posture);
  OrbitCamera camera = OrbitCamera::forView(ViewId::RightHand);
  camera.yaw = 0.0f;
  camera.pitch = 0.0f;
  camera.distance = 0.46f;
  // The middle of the hand is above the palm centre, half way to the fingertips.
  camera.offset = {-0.015f, 0.05f, 0.0f};
  SceneSettings iconSettings = settings;
  iconSettings.showRoom = false;
  const auto bodyModel = services_.bodyModel(settings.character);
  if (!bodyModel) return Error{services_.bodyModelProblem().toStdString()};
  return renderPosture(posture, camera, iconSettings, size, size);
}

}  // namespace signwright::editor
