// The wireframe style: the meshes' hidden surfaces, then their triangles' edges over them.
#include <epoxy/gl.h>
#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "renderer_impl.hpp"

namespace signwright::render {

void GlRenderer::Impl::drawWireframeBox(ContextResources& gl, const plugin::Scene& scene,
                                        const ViewSetup& setup) {
  Program& program = gl.wireframe;
  setCommon(program, setup);
  const glm::vec3 box = encodeSrgb(glm::vec3(scene.environment.colour));
  glUniform1i(program["uUseVertexColour"], 0);
  glUniform3f(program["uColour"], box.x, box.y, box.z);
  drawBox(gl.box);
}

void GlRenderer::Impl::drawWireframe(ContextResources& gl, const plugin::Scene& scene,
                                     const PosedEntry& entry, const ViewSetup& setup,
                                     bool boxDrawn) {
  Program& program = gl.wireframe;
  if (scene.environment.visible && !boxDrawn) {
    drawWireframeBox(gl, scene, setup);
  } else {
    setCommon(program, setup);
  }
  // Hidden surfaces first (pushed back a little), then the edges on top.
  const glm::vec3 hidden = glm::mix(setup.background, glm::vec3(1.0f), 0.55f);
  glUniform1i(program["uUseVertexColour"], 0);
  glUniform3f(program["uColour"], hidden.x, hidden.y, hidden.z);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  drawSurfaces(gl, program, entry, setup.viewProjection);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glUniform1i(program["uUseVertexColour"], 1);
  glUniform1f(program["uDarken"], 0.55f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glDepthFunc(GL_LEQUAL);
  drawSurfaces(gl, program, entry, setup.viewProjection);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDepthFunc(GL_LESS);
}

}  // namespace signwright::render
