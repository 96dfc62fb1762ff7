#pragma once
// Pictures made without a window: hand-shape icons, posture thumbnails and recorded image
// sequences. It owns an offscreen OpenGL 3.3 core context and one renderer made in it; the
// renderer's GL objects are released with that context current before it goes.

#include <QImage>
#include <QString>
#include <QSurfaceFormat>

#include <memory>

#include "scene_settings.hpp"
#include "signwright/kernel/plugin/renderer.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

class QOffscreenSurface;
class QOpenGLContext;

namespace signwright::editor {

class PluginServices;

class OffscreenRenderer {
 public:
  // Needs a QGuiApplication. Fails when there is no renderer or no GL context can be made.
  static Result<std::unique_ptr<OffscreenRenderer>> create(PluginServices& services);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  Result<QImage> render(const plugin::Scene& scene, int width, int height);

  // A scene for `posture` seen through `camera` with the document's scene settings (background,
  // room, character, style); the body model comes from the services. By default the renderer
  // takes the level of detail that suits the picture's size.
  Result<QImage> renderPosture(const Posture& posture, const OrbitCamera& camera,
                               const SceneSettings& settings, int width, int height,
                               std::size_t levelOfDetail = plugin::kAutomaticLevelOfDetail);

  // The right hand of a posture whose right hand has `configuration`, the icon camera.
  Result<QImage> renderHandShape(const HandConfiguration& configuration,
                                 const SceneSettings& settings, int size);

 private:
  OffscreenRenderer(PluginServices& services, std::unique_ptr<QOffscreenSurface> surface,
                    std::unique_ptr<QOpenGLContext> context,
                    plugin::PluginPtr<plugin::Renderer> renderer);

  PluginServices& services_;
  std::unique_ptr<QOffscreenSurface> surface_;
  std::unique_ptr<QOpenGLContext> context_;
  plugin::PluginPtr<plugin::Renderer> renderer_;
};

// The scene the views and the offscreen renderer draw, for a body model and settings.
plugin::Scene makeScene(const plugin::BodyModel* bodyModel, const Posture& posture,
                        const plugin::Camera& camera, const SceneSettings& settings,
                        std::size_t levelOfDetail);

// The OpenGL the editor asks for: 3.3 core with a depth buffer.
QSurfaceFormat editorGlFormat();

// What the editor sets before making its QApplication: pass-through high-DPI scaling, shared GL
// contexts, editorGlFormat() as the default format. The GUI tests and benchmarks call it too.
void prepareEditorApplication();

// The lowest level of detail a body model offers (for small pictures).
std::size_t coarsestLevelOfDetail(const plugin::BodyModel& bodyModel);

}  // namespace signwright::editor
