// The life-like style: lit, smooth surfaces, a soft shadow on the floor, the environment box.
#include <epoxy/gl.h>
#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "renderer_impl.hpp"

namespace signwright::render {

void GlRenderer::Impl::drawLifelike(ContextResources& gl, const plugin::Scene& scene,
                                    const PosedEntry& entry, const ViewSetup& setup) {
  Program& program = gl.lifelike;
  setCommon(program, setup);
  glUniform3fv(program["uViewUp"], 1, glm::value_ptr(setup.viewUp));
  glUniform1f(program["uFloorY"], scene.environment.minimum.y);
  const glm::vec3 centre = scene.posture->center();
  glUniform3f(program["uShadow"], centre.x, centre.z, 0.38f);
  drawSurfaces(gl, program, entry, setup.viewProjection);
  // The box last: where the body covers it, the depth test skips its fragments.
  if (scene.environment.visible) {
    glUniform1i(program["uMaterial"], 3);
    drawBox(gl.box);
  }
}

}  // namespace signwright::render
