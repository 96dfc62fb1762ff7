#include "signwright/renderer_gl/gl_renderer.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "shader_sources.hpp"
#include "signwright/kernel/plugin/plugin_interface.hpp"
#include "signwright/renderer_gl/contours.hpp"
#include "signwright/renderer_gl/posed_body.hpp"

namespace signwright::render {
namespace {

// ---- Small GL helpers --------------------------------------------------------------------------

std::string glErrorText(GLenum error) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "OpenGL error 0x%04x", static_cast<unsigned>(error));
  return buffer;
}

float encodeSrgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
glm::vec3 encodeSrgb(glm::vec3 c) {
  return {encodeSrgb(c.x), encodeSrgb(c.y), encodeSrgb(c.z)};
}

Result<GLuint> compile(GLenum type, std::string_view source, const char* name) {
  const GLuint shader = glCreateShader(type);
  const GLchar* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    return Error{std::string("shader ") + name + " does not compile: " + log};
  }
  return shader;
}

struct Program {
  GLuint id = 0;
  std::map<std::string, GLint, std::less<>> uniforms;
  GLint operator[](std::string_view name) {
    auto found = uniforms.find(name);
    if (found != uniforms.end()) return found->second;
    const GLint location = glGetUniformLocation(id, std::string(name).c_str());
    uniforms.emplace(std::string(name), location);
    return location;
  }
};

Result<Program> link(std::string_view vertexSource, std::string_view fragmentSource,
                     const char* name) {
  auto vertex = compile(GL_VERTEX_SHADER, vertexSource, name);
  if (!vertex.ok()) return vertex.error();
  auto fragment = compile(GL_FRAGMENT_SHADER, fragmentSource, name);
  if (!fragment.ok()) {
    glDeleteShader(*vertex);
    return fragment.error();
  }
  Program program;
  program.id = glCreateProgram();
  glAttachShader(program.id, *vertex);
  glAttachShader(program.id, *fragment);
  glBindAttribLocation(program.id, 0, "inPosition");
  glBindAttribLocation(program.id, 1, "inNormal");
  glBindAttribLocation(program.id, 2, "inColour");
  glBindAttribLocation(program.id, 3, "inLit");
  glBindAttribLocation(program.id, 4, "inShade");
  glLinkProgram(program.id);
  glDeleteShader(*vertex);
  glDeleteShader(*fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetProgramInfoLog(program.id, sizeof log, nullptr, log);
    glDeleteProgram(program.id);
    return Error{std::string("program ") + name + " does not link: " + log};
  }
  return program;
}

// The context current on this thread, as a key: EGL's, else GLX's (looked up at run time so that
// the renderer needs no X11 headers), else null.
void* currentContextKey() {
  if (void* egl = eglGetCurrentContext(); egl != EGL_NO_CONTEXT) return egl;
  using GetCurrent = void* (*)();
  static const auto glx = reinterpret_cast<GetCurrent>(dlsym(RTLD_DEFAULT, "glXGetCurrentContext"));
  return glx != nullptr ? glx() : nullptr;
}

// ---- GPU-side objects ------------------------------------------------------------------------

// The buffers of a whole level of detail: its meshes' vertices one after another in one buffer
// and the triangles that face the camera in another (both rewritten every pose, with one upload
// each), so that a scene is drawn with a few draw calls (llvmpipe spends tens of microseconds on
// each call and upload); or the environment box's.
struct MeshBuffers {
  GLuint vao = 0, dynamicBuffer = 0, colourBuffer = 0, indexBuffer = 0;
  GLuint toneBuffer = 0;   // the outline's two tones per vertex (attributes 3 and 4)
  GLsizei indexCount = 0;  // the environment box's (a level draws its parts)
  std::size_t vertexCount = 0;
  std::uint64_t generation = 0;
  // Where each mesh's indices are (this pose's), and its material (0 cloth, 1 skin, 2 eye).
  struct Part {
    GLsizei firstIndex = 0, indexCount = 0;
    int material = 0;
  };
  std::vector<Part> parts;
};

struct Framebuffer {
  GLuint framebuffer = 0;
  GLuint colour = 0;  // renderbuffer (multisampled, readback) or texture (outline)
  GLuint depth = 0;   // renderbuffer
  int width = 0, height = 0, samples = 0;
};

void destroy(Framebuffer& f, bool textures) {
  if (f.framebuffer) glDeleteFramebuffers(1, &f.framebuffer);
  if (textures) {
    if (f.colour) glDeleteTextures(1, &f.colour);
  } else if (f.colour) {
    glDeleteRenderbuffers(1, &f.colour);
  }
  if (f.depth) glDeleteRenderbuffers(1, &f.depth);
  f = Framebuffer{};
}

struct ContextResources {
  void* key = nullptr;
  GLuint sentinel = 0;  // a buffer that exists while these objects do
  Program lifelike, outlineFill, outlineLines, outlineResolve, wireframe;
  GLuint emptyVao = 0;
  GLuint lineVao = 0, lineBuffer = 0;  // the outline's segments, two points each
  GLuint lineCorners = 0;              // the six corner indices of a segment's two triangles
  MeshBuffers box;
  std::map<std::uint64_t, MeshBuffers> meshes;  // per posed id
  Framebuffer multisampled, outline, readback;
  int maxSamples = 1;

  void release() {
    for (auto& entry : meshes) releaseMesh(entry.second);
    meshes.clear();
    releaseMesh(box);
    for (Program* program : {&lifelike, &outlineFill, &outlineLines, &outlineResolve, &wireframe}) {
      if (program->id) glDeleteProgram(program->id);
      *program = Program{};
    }
    for (GLuint* vao : {&emptyVao, &lineVao}) {
      if (*vao) glDeleteVertexArrays(1, vao);
      *vao = 0;
    }
    for (GLuint* buffer : {&lineBuffer, &lineCorners}) {
      if (*buffer) glDeleteBuffers(1, buffer);
      *buffer = 0;
    }
    destroy(multisampled, false);
    destroy(outline, true);
    destroy(readback, false);
    if (sentinel) glDeleteBuffers(1, &sentinel);
    sentinel = 0;
  }
  static void releaseMesh(MeshBuffers& mesh) {
    if (mesh.vao) glDeleteVertexArrays(1, &mesh.vao);
    GLuint buffers[4] = {mesh.dynamicBuffer, mesh.colourBuffer, mesh.indexBuffer, mesh.toneBuffer};
    glDeleteBuffers(4, buffers);
    mesh = MeshBuffers{};
  }
};

int materialOf(const std::string& material) {
  if (material == "skin") return 1;
  if (material == "eye") return 2;
  return 0;
}

glm::vec4 defaultColour(int material) {
  switch (material) {
    case 1:
      return {0.62f, 0.42f, 0.32f, 1.0f};
    case 2:
      return {0.8f, 0.8f, 0.78f, 1.0f};
    default:
      return {0.35f, 0.36f, 0.40f, 1.0f};
  }
}

// The outline style's two tones of each vertex colour, lighter than life, lit and in shade, sRGB
// in bytes: attributes 3 and 4 of the bound vertex array. Made once, where the colours are
// (encoding them per vertex or fragment every frame cost llvmpipe a fifth of a thumbnail's fill).
void uploadOutlineTones(GLuint& buffer, std::span<const glm::vec4> colours) {
  std::vector<std::uint8_t> tones(colours.size() * 8);
  auto byte = [](float c) {
    return static_cast<std::uint8_t>(std::lround(encodeSrgb(c) * 255.0f));
  };
  for (std::size_t v = 0; v < colours.size(); ++v) {
    const glm::vec3 light = glm::mix(glm::vec3(colours[v]), glm::vec3(1.0f), 0.30f);
    for (int c = 0; c < 3; ++c) {
      tones[v * 8 + static_cast<std::size_t>(c)] = byte(light[c]);
      tones[v * 8 + 4 + static_cast<std::size_t>(c)] = byte(light[c] * 0.80f);
    }
    tones[v * 8 + 3] = tones[v * 8 + 7] = 255;
  }
  if (!buffer) glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(tones.size()), tones.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, 8, nullptr);
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 4, GL_UNSIGNED_BYTE, GL_TRUE, 8, reinterpret_cast<const void*>(4));
}

// Vertex arrays: attribute 0 position, 1 normal (interleaved, rewritten every frame), 2 colour,
// 3 and 4 the outline's tones.
void makeMeshBuffers(MeshBuffers& mesh, const plugin::LevelOfDetail& level) {
  std::size_t vertices = 0;
  for (const plugin::SkinnedMesh& source : level.meshes) vertices += source.positions.size();
  std::vector<glm::vec4> colours;
  colours.reserve(vertices);
  for (const plugin::SkinnedMesh& source : level.meshes) {
    MeshBuffers::Part part;
    part.material = materialOf(source.material);
    mesh.parts.push_back(part);
    if (source.colours.empty()) {
      colours.insert(colours.end(), source.positions.size(), defaultColour(part.material));
    } else {
      colours.insert(colours.end(), source.colours.begin(), source.colours.end());
    }
  }
  glGenVertexArrays(1, &mesh.vao);
  glBindVertexArray(mesh.vao);
  glGenBuffers(1, &mesh.dynamicBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.dynamicBuffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices * 6 * sizeof(float)), nullptr,
               GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glGenBuffers(1, &mesh.colourBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.colourBuffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(colours.size() * sizeof(glm::vec4)),
               colours.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
  uploadOutlineTones(mesh.toneBuffer, colours);
  // The index buffer is the vertex array's; each pose fills it with the triangles facing the
  // camera.
  glGenBuffers(1, &mesh.indexBuffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indexBuffer);
  mesh.vertexCount = vertices;
  glBindVertexArray(0);
}

// The environment box's inner faces (wound to face inward), coloured per face.
void makeBox(MeshBuffers& box, const plugin::EnvironmentBox& environment) {
  const glm::vec3 a = environment.minimum, b = environment.maximum;
  const glm::vec3 c(environment.colour);
  struct Face {
    glm::vec3 corner, u, v, normal;
    float shade;
  };
  const glm::vec3 size = b - a;
  // u x v is the inward normal, so the inner faces are the front faces.
  const Face faces[6] = {
      {a, {0, 0, size.z}, {size.x, 0, 0}, {0, 1, 0}, 0.90f},                 // floor
      {{a.x, b.y, a.z}, {size.x, 0, 0}, {0, 0, size.z}, {0, -1, 0}, 1.05f},  // ceiling
      {a, {size.x, 0, 0}, {0, size.y, 0}, {0, 0, 1}, 1.00f},                 // back (-Z)
      {{a.x, a.y, b.z}, {0, size.y, 0}, {size.x, 0, 0}, {0, 0, -1}, 1.00f},  // front (+Z)
      {a, {0, size.y, 0}, {0, 0, size.z}, {1, 0, 0}, 0.97f},                 // -X wall
      {{b.x, a.y, a.z}, {0, 0, size.z}, {0, size.y, 0}, {-1, 0, 0}, 0.97f},  // +X wall
  };
  std::vector<float> vertices;
  std::vector<glm::vec4> colours;
  std::vector<std::uint32_t> indices;
  for (const Face& face : faces) {
    const auto base = static_cast<std::uint32_t>(colours.size());
    const glm::vec3 corners[4] = {face.corner, face.corner + face.u, face.corner + face.u + face.v,
                                  face.corner + face.v};
    for (const glm::vec3& p : corners) {
      vertices.insert(vertices.end(), {p.x, p.y, p.z, face.normal.x, face.normal.y, face.normal.z});
      colours.emplace_back(glm::min(c * face.shade, glm::vec3(1.0f)), 1.0f);
    }
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  if (!box.vao) {
    glGenVertexArrays(1, &box.vao);
    glGenBuffers(1, &box.dynamicBuffer);
    glGenBuffers(1, &box.colourBuffer);
    glGenBuffers(1, &box.indexBuffer);
  }
  glBindVertexArray(box.vao);
  glBindBuffer(GL_ARRAY_BUFFER, box.dynamicBuffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
               vertices.data(), GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindBuffer(GL_ARRAY_BUFFER, box.colourBuffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(colours.size() * sizeof(glm::vec4)),
               colours.data(), GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
  uploadOutlineTones(box.toneBuffer, colours);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, box.indexBuffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * 4), indices.data(),
               GL_DYNAMIC_DRAW);
  box.indexCount = static_cast<GLsizei>(indices.size());
  glBindVertexArray(0);
}

Status checkFramebuffer(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%s framebuffer is incomplete (0x%04x)", what,
                  static_cast<unsigned>(status));
    return Error{buffer};
  }
  return {};
}

Status ensureMultisampled(Framebuffer& f, int width, int height, int samples) {
  if (f.framebuffer && f.width == width && f.height == height && f.samples == samples) return {};
  destroy(f, false);
  glGenFramebuffers(1, &f.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, f.framebuffer);
  glGenRenderbuffers(1, &f.colour);
  glBindRenderbuffer(GL_RENDERBUFFER, f.colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, f.colour);
  glGenRenderbuffers(1, &f.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, f.depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, f.depth);
  f.width = width;
  f.height = height;
  f.samples = samples;
  return checkFramebuffer("the multisampled");
}

// Grows only: a batch uses the corner it needs (the edge pass reads within each cell).
Status ensureOutline(Framebuffer& f, int width, int height) {
  if (f.framebuffer && f.width >= width && f.height >= height) return {};
  width = std::max(width, f.width);
  height = std::max(height, f.height);
  destroy(f, true);
  glGenFramebuffers(1, &f.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, f.framebuffer);
  auto texture = [&](GLuint& name, GLint format, GLenum type) {
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, format, width, height, 0, GL_RGBA, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  };
  texture(f.colour, GL_RGBA8, GL_UNSIGNED_BYTE);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, f.colour, 0);
  glGenRenderbuffers(1, &f.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, f.depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, f.depth);
  glBindTexture(GL_TEXTURE_2D, 0);
  f.width = width;
  f.height = height;
  return checkFramebuffer("the outline");
}

Status ensureReadback(Framebuffer& f, int width, int height) {
  if (f.framebuffer && f.width == width && f.height == height) return {};
  destroy(f, false);
  glGenFramebuffers(1, &f.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, f.framebuffer);
  glGenRenderbuffers(1, &f.colour);
  glBindRenderbuffer(GL_RENDERBUFFER, f.colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, f.colour);
  f.width = width;
  f.height = height;
  return checkFramebuffer("the readback");
}

struct ViewSetup {
  glm::mat4 view{1.0f};
  glm::mat4 viewProjection{1.0f};
  glm::vec3 viewUp{0.0f, 1.0f, 0.0f};
  glm::vec3 background{1.0f};  // sRGB
};

// The outline's line width in target pixels: 1 on thumbnails (where a hand is a few pixels
// across and wider lines would fill it in), 1.5 from about 300 pixels on, wider on large images.
float outlineLineWidth(const plugin::RenderTarget& target) {
  const float size = static_cast<float>(std::max(target.width, target.height));
  return std::clamp(size / 200.0f, 1.0f, 1.5f) * std::max(1.0f, size / 900.0f);
}

// How far a thinned contour may stray from the mesh's on screen, in target pixels.
constexpr float kContourTolerancePixels = 0.3f;

// A posed body per (model, level), the most recently used first; a few are kept.
struct PosedEntry {
  const plugin::BodyModel* model = nullptr;
  std::size_t level = 0;
  std::uint64_t id = 0;
  std::unique_ptr<PosedBody> posed;
  // The outline's connectivity of each mesh, for the level of detail of `contourGeneration`.
  std::vector<ContourMesh> contours;
  std::uint64_t contourGeneration = 0;
};
constexpr std::size_t kPosedCacheSize = 4;

}  // namespace

struct GlRenderer::Impl {
  GlRendererOptions options;
  std::vector<PosedEntry> posed;
  std::uint64_t nextPosedId = 1;
  std::vector<std::unique_ptr<ContextResources>> contexts;

  PosedEntry& posedFor(const plugin::BodyModel* model, std::size_t level) {
    for (std::size_t i = 0; i < posed.size(); ++i) {
      if (posed[i].model == model && posed[i].level == level) {
        std::rotate(posed.begin(), posed.begin() + static_cast<std::ptrdiff_t>(i),
                    posed.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        return posed.front();
      }
    }
    if (posed.size() == kPosedCacheSize) posed.pop_back();
    PosedEntry entry{model, level, nextPosedId++, std::make_unique<PosedBody>(), {}, 0};
    posed.insert(posed.begin(), std::move(entry));
    return posed.front();
  }

  Result<ContextResources*> resources() {
    void* key = currentContextKey();
    if (key == nullptr) return Error{"no OpenGL context is current on this thread"};
    for (auto it = contexts.begin(); it != contexts.end(); ++it) {
      if ((*it)->key != key) continue;
      // A context destroyed and another made at the same address: its objects are gone.
      if (glIsBuffer((*it)->sentinel)) return it->get();
      contexts.erase(it);
      break;
    }
    if (epoxy_gl_version() < 33) {
      return Error{"the current OpenGL context is version " +
                   std::to_string(epoxy_gl_version() / 10) + "." +
                   std::to_string(epoxy_gl_version() % 10) + "; the renderer needs 3.3 core"};
    }
    auto made = std::make_unique<ContextResources>();
    made->key = key;
    auto lifelike = link(shaders::surfaceVertex(), shaders::lifelikeFragment(), "lifelike");
    if (!lifelike.ok()) return lifelike.error();
    made->lifelike = std::move(lifelike).value();
    auto fill = link(shaders::outlineFillVertex(), shaders::outlineFillFragment(), "outline fill");
    if (!fill.ok()) return fill.error();
    made->outlineFill = std::move(fill).value();
    auto lines =
        link(shaders::outlineLinesVertex(), shaders::outlineLinesFragment(), "outline lines");
    if (!lines.ok()) return lines.error();
    made->outlineLines = std::move(lines).value();
    auto resolve =
        link(shaders::fullscreenVertex(), shaders::outlineResolveFragment(), "outline resolve");
    if (!resolve.ok()) return resolve.error();
    made->outlineResolve = std::move(resolve).value();
    auto wire = link(shaders::surfaceVertex(), shaders::wireframeFragment(), "wireframe");
    if (!wire.ok()) return wire.error();
    made->wireframe = std::move(wire).value();
    glGenVertexArrays(1, &made->emptyVao);
    // The segments: per instance, the start (attribute 0) and end (attribute 1) of one segment.
    glGenVertexArrays(1, &made->lineVao);
    glGenBuffers(1, &made->lineBuffer);
    glBindVertexArray(made->lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, made->lineBuffer);
    for (GLuint attribute : {0u, 1u}) {
      glEnableVertexAttribArray(attribute);
      glVertexAttribDivisor(attribute, 1);
    }
    // Indexed, so that the four corners are shaded once each, not six times.
    const std::uint8_t corners[6] = {0, 1, 2, 2, 1, 3};
    glGenBuffers(1, &made->lineCorners);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, made->lineCorners);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glGenBuffers(1, &made->sentinel);
    glBindBuffer(GL_ARRAY_BUFFER, made->sentinel);  // a name is a buffer once bound
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glGetIntegerv(GL_MAX_SAMPLES, &made->maxSamples);
    contexts.push_back(std::move(made));
    return contexts.back().get();
  }

  Status draw(const plugin::Scene& scene, const plugin::RenderTarget& target);
  Status drawMany(std::span<const plugin::Scene> scenes,
                  std::span<const plugin::RenderTarget> targets);

 private:
  // Poses the scene's body and writes its vertices into the mesh buffers (made when the level of
  // detail is new). The vertex data is consumed when a draw call is made, so the next scene may
  // overwrite the buffers right after drawing. With a `grid` (a single-sampled view), triangles
  // that cover none of its samples are left out of the index buffer too.
  Result<PosedEntry*> poseAndUpload(ContextResources& gl, const plugin::Scene& scene,
                                    std::size_t level, const SampleGrid* grid = nullptr);
  // The scene's level of detail; an automatic one from the body's size in a framebuffer
  // `pixelHeight` pixels tall.
  Result<std::size_t> levelFor(const plugin::Scene& scene, int pixelHeight);
  // Frees the buffers of posed bodies that left the cache.
  void forgetStale(ContextResources& gl);
  Status drawOutlines(ContextResources& gl, std::span<const plugin::Scene> scenes,
                      std::span<const plugin::RenderTarget> targets);
  Status drawShaded(ContextResources& gl, const plugin::Scene& scene,
                    const plugin::RenderTarget& target);
  // Draws the posed meshes that can be in view (a hand close-up leaves the head and the other
  // hand out: most of the fine level's triangles).
  void drawSurfaces(ContextResources& gl, Program& program, const PosedEntry& entry,
                    const glm::mat4& viewProjection);

  std::vector<float> interleaved_;
  std::vector<std::uint32_t> facing_;  // this pose's triangles that face the camera
  std::vector<glm::vec3> projected_;   // a mesh's vertices in window coordinates
  // The outline's batch: segments (two points each), each scene's (first, count) and view.
  std::vector<glm::vec3> segments_;
  std::vector<std::pair<std::size_t, std::size_t>> segmentRanges_;
  std::vector<ViewSetup> setups_;
  plugin::LevelOfDetailSpacings spacings_;
};

namespace {

ViewSetup viewFor(const plugin::Scene& scene, int width, int height) {
  const plugin::Camera& camera = scene.camera;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  ViewSetup setup;
  setup.view = glm::lookAt(camera.position, camera.target, camera.up);
  glm::mat4 projection;
  if (camera.orthographic) {
    const float h = 0.5f * camera.orthographicHeight;
    projection = glm::ortho(-h * aspect, h * aspect, -h, h, camera.nearPlane, camera.farPlane);
  } else {
    projection = glm::perspective(glm::radians(camera.verticalFieldOfView), aspect,
                                  camera.nearPlane, camera.farPlane);
  }
  setup.viewProjection = projection * setup.view;
  setup.viewUp = glm::normalize(glm::mat3(setup.view) * glm::vec3(0, 1, 0));
  setup.background = encodeSrgb(glm::vec3(scene.backgroundColour));
  return setup;
}

void setCommon(Program& program, const ViewSetup& setup) {
  glUseProgram(program.id);
  glUniformMatrix4fv(program["uViewProjection"], 1, GL_FALSE, glm::value_ptr(setup.viewProjection));
  glUniformMatrix4fv(program["uView"], 1, GL_FALSE, glm::value_ptr(setup.view));
}

void drawBox(const MeshBuffers& box) {
  glBindVertexArray(box.vao);
  glDrawElements(GL_TRIANGLES, box.indexCount, GL_UNSIGNED_INT, nullptr);
}

void resetState(const plugin::RenderTarget& target) {
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glViewport(target.x, target.y, target.width, target.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
}

// The outline style's first pass lays the scenes of a batch out side by side in one framebuffer
// (rows of cells, each uScale x its target), so that all of them are drawn before any line is:
// every switch between drawing into a texture and reading it makes llvmpipe finish all queued
// work first. A batch wider or taller than this starts a second framebuffer's worth.
constexpr int kOutlineAtlasLimit = 2048;

struct Cell {
  int x = 0, y = 0, width = 0, height = 0;
};

}  // namespace

namespace {

// Whether a world-space box lies wholly outside one plane of the view volume.
bool outsideView(const glm::mat4& viewProjection, glm::vec3 minimum, glm::vec3 maximum) {
  glm::vec4 corners[8];
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 p((i & 1) ? maximum.x : minimum.x, (i & 2) ? maximum.y : minimum.y,
                      (i & 4) ? maximum.z : minimum.z);
    corners[i] = viewProjection * glm::vec4(p, 1.0f);
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (float side : {-1.0f, 1.0f}) {
      bool allOutside = true;
      for (const glm::vec4& c : corners) allOutside = allOutside && side * c[axis] > c.w;
      if (allOutside) return true;
    }
  }
  return false;
}

}  // namespace

void GlRenderer::Impl::drawSurfaces(ContextResources& gl, Program& program, const PosedEntry& entry,
                                    const glm::mat4& viewProjection) {
  const auto meshes = entry.posed->meshes();
  const MeshBuffers& buffers = gl.meshes[entry.id];
  const bool perMaterial = program["uMaterial"] >= 0;
  glBindVertexArray(buffers.vao);
  // Runs of neighbouring meshes in view (of one material, where the program needs it) in one
  // draw call each.
  std::size_t m = 0;
  while (m < meshes.size()) {
    if (outsideView(viewProjection, meshes[m].minimum, meshes[m].maximum)) {
      ++m;
      continue;
    }
    const MeshBuffers::Part& first = buffers.parts[m];
    GLsizei count = first.indexCount;
    std::size_t next = m + 1;
    while (next < meshes.size() &&
           (!perMaterial || buffers.parts[next].material == first.material) &&
           !outsideView(viewProjection, meshes[next].minimum, meshes[next].maximum)) {
      count += buffers.parts[next].indexCount;
      ++next;
    }
    if (perMaterial) glUniform1i(program["uMaterial"], first.material);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first.firstIndex) *
                                                 sizeof(std::uint32_t)));
    m = next;
  }
}

Result<std::size_t> GlRenderer::Impl::levelFor(const plugin::Scene& scene, int pixelHeight) {
  if (scene.levelOfDetail != plugin::kAutomaticLevelOfDetail) return scene.levelOfDetail;
  auto spacings = spacings_.of(*scene.bodyModel);
  if (!spacings.ok()) return spacings.error();
  return plugin::chooseLevelOfDetail(*spacings, plugin::pixelsPerMetre(scene.camera, pixelHeight));
}

Result<PosedEntry*> GlRenderer::Impl::poseAndUpload(ContextResources& gl,
                                                    const plugin::Scene& scene, std::size_t level,
                                                    const SampleGrid* grid) {
  PosedEntry& entry = posedFor(scene.bodyModel, level);
  if (Status posedOk = entry.posed->pose(*scene.bodyModel, level, *scene.posture); !posedOk) {
    return posedOk.error();
  }
  MeshBuffers& buffers = gl.meshes[entry.id];
  if (buffers.generation != entry.posed->generation()) {
    ContextResources::releaseMesh(buffers);
    makeMeshBuffers(buffers, entry.posed->level());
    buffers.generation = entry.posed->generation();
  }
  interleaved_.resize(buffers.vertexCount * 6);
  facing_.clear();
  ContourView view;
  view.eye = scene.camera.position;
  view.forward = glm::normalize(scene.camera.target - scene.camera.position);
  view.orthographic = scene.camera.orthographic;
  std::size_t at = 0;
  const auto meshes = entry.posed->meshes();
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const PosedBody::Mesh& mesh = meshes[m];
    const auto base = static_cast<std::uint32_t>(at / 6);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v, at += 6) {
      std::memcpy(&interleaved_[at], &mesh.positions[v], sizeof(glm::vec3));
      std::memcpy(&interleaved_[at + 3], &mesh.normals[v], sizeof(glm::vec3));
    }
    MeshBuffers::Part& part = buffers.parts[m];
    part.firstIndex = static_cast<GLsizei>(facing_.size());
    const std::span<const std::uint32_t> indices = entry.posed->level().meshes[m].indices;
    if (grid != nullptr) {
      appendSampledTriangles(mesh.positions, indices, view, *grid, base, projected_, facing_);
    } else {
      appendFacingTriangles(mesh.positions, indices, view, base, facing_);
    }
    part.indexCount = static_cast<GLsizei>(facing_.size()) - part.firstIndex;
  }
  // New storage for the buffers (the old may still be read by queued draws), then the data.
  glBindBuffer(GL_ARRAY_BUFFER, buffers.dynamicBuffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved_.size() * sizeof(float)),
               interleaved_.data(), GL_STREAM_DRAW);
  glBindVertexArray(buffers.vao);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(facing_.size() * sizeof(std::uint32_t)), facing_.data(),
               GL_STREAM_DRAW);
  glBindVertexArray(0);
  return &entry;
}

void GlRenderer::Impl::forgetStale(ContextResources& gl) {
  for (auto it = gl.meshes.begin(); it != gl.meshes.end();) {
    const bool live = std::any_of(posed.begin(), posed.end(),
                                  [&](const PosedEntry& e) { return e.id == it->first; });
    if (live) {
      ++it;
    } else {
      ContextResources::releaseMesh(it->second);
      it = gl.meshes.erase(it);
    }
  }
}

Status GlRenderer::Impl::drawMany(std::span<const plugin::Scene> scenes,
                                  std::span<const plugin::RenderTarget> targets) {
  while (glGetError() != GL_NO_ERROR) {
  }
  auto context = resources();
  if (!context.ok()) return context.error();
  ContextResources& gl = **context;
  // Every target must be usable before anything is drawn.
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (i > 0 && targets[i].framebuffer == targets[i - 1].framebuffer) continue;
    glBindFramebuffer(GL_FRAMEBUFFER, targets[i].framebuffer);
    if (Status complete = checkFramebuffer("the target"); !complete) {
      if (targets.size() == 1) return complete;
      return Error{"scenes[" + std::to_string(i) + "]: " + complete.error().message};
    }
  }
  // Runs of outline scenes are drawn together; the other styles one by one.
  Status status;
  std::size_t i = 0;
  while (i < scenes.size() && status) {
    const std::string& style = scenes[i].style.empty() ? kLifelikeStyle : scenes[i].style;
    if (style == kOutlineStyle) {
      std::size_t end = i + 1;
      while (end < scenes.size() && scenes[end].style == kOutlineStyle) ++end;
      status = drawOutlines(gl, scenes.subspan(i, end - i), targets.subspan(i, end - i));
      i = end;
    } else {
      status = drawShaded(gl, scenes[i], targets[i]);
      ++i;
    }
  }
  forgetStale(gl);
  resetState(targets[std::min(i, targets.size()) - 1]);
  if (!status) return status;
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) return Error{glErrorText(error)};
  return {};
}

Status GlRenderer::Impl::draw(const plugin::Scene& scene, const plugin::RenderTarget& target) {
  return drawMany(std::span(&scene, 1), std::span(&target, 1));
}

Status GlRenderer::Impl::drawOutlines(ContextResources& gl, std::span<const plugin::Scene> scenes,
                                      std::span<const plugin::RenderTarget> targets) {
  const int scale = std::clamp(options.outlineScale, 1, 4);
  std::size_t begin = 0;
  std::vector<Cell> cells;
  while (begin < scenes.size()) {
    // Shelf packing: cells left to right, a new row when the row is full, a new batch when the
    // framebuffer is. A cell larger than the limit is a batch of its own.
    cells.clear();
    int x = 0, y = 0, rowHeight = 0, width = 0, height = 0;
    std::size_t end = begin;
    for (; end < scenes.size(); ++end) {
      const int w = targets[end].width * scale, h = targets[end].height * scale;
      if (x > 0 && x + w > kOutlineAtlasLimit) {
        y += rowHeight;
        x = 0;
        rowHeight = 0;
      }
      if (end > begin && y + h > kOutlineAtlasLimit) break;
      cells.push_back({x, y, w, h});
      x += w;
      rowHeight = std::max(rowHeight, h);
      width = std::max(width, x);
      height = std::max(height, y + rowHeight);
    }
    if (Status made = ensureOutline(gl.outline, width, height); !made) return made;

    // First pass: every scene's fills and lines in its cell, with nothing read back in between
    // (a framebuffer read makes llvmpipe finish all queued work first).
    glBindFramebuffer(GL_FRAMEBUFFER, gl.outline.framebuffer);
    const GLenum colourBuffer = GL_COLOR_ATTACHMENT0;
    glDrawBuffers(1, &colourBuffer);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
    glDepthFunc(GL_LEQUAL);
    // One clear of the whole framebuffer (llvmpipe clears whole tiles without shading them, while
    // a scissored clear draws a quad): the colour too when every scene of the batch has the same
    // background, as thumbnails do; else each cell is cleared to its own.
    bool oneBackground = true;
    for (std::size_t i = begin + 1; i < end; ++i) {
      oneBackground = oneBackground && scenes[i].backgroundColour == scenes[begin].backgroundColour;
    }
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    const float farthest = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &farthest);
    if (oneBackground) {
      const glm::vec3 c = encodeSrgb(glm::vec3(scenes[begin].backgroundColour));
      const float background[4] = {c.x, c.y, c.z, 1.0f};
      glClearBufferfv(GL_COLOR, 0, background);
    }
    glEnable(GL_SCISSOR_TEST);
    segments_.clear();
    segmentRanges_.clear();
    setups_.clear();
    for (std::size_t i = begin; i < end; ++i) {
      const plugin::Scene& scene = scenes[i];
      const Cell& cell = cells[i - begin];
      // The level that suits the target's size: supersampling smooths lines, it does not call
      // for finer meshes.
      auto level = levelFor(scene, targets[i].height);
      if (!level.ok()) return level.error();
      setups_.push_back(viewFor(scene, targets[i].width, targets[i].height));
      const ViewSetup& setup = setups_.back();
      // The cell is single-sampled: triangles between its pixel centres draw nothing.
      const SampleGrid grid{setup.viewProjection, glm::vec2(cell.width, cell.height)};
      auto entry =
          poseAndUpload(gl, scene, *level, options.cullSamplelessTriangles ? &grid : nullptr);
      if (!entry.ok()) return entry.error();
      if (scene.environment.visible) makeBox(gl.box, scene.environment);
      glViewport(cell.x, cell.y, cell.width, cell.height);
      glScissor(cell.x, cell.y, cell.width, cell.height);
      if (!oneBackground) {
        const float background[4] = {setup.background.x, setup.background.y, setup.background.z,
                                     1.0f};
        glClearBufferfv(GL_COLOR, 0, background);
      }
      // Fills pushed back, the more the steeper they are seen (as they are beside a contour), so
      // that the lines on them win the depth test where the surface turns away.
      glEnable(GL_DEPTH_TEST);
      glDepthMask(GL_TRUE);
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(8.0f, 2.0f);
      setCommon(gl.outlineFill, setup);
      drawSurfaces(gl, gl.outlineFill, **entry, setup.viewProjection);
      // The box last: where the body covers it, the depth test skips its fragments.
      if (scene.environment.visible) drawBox(gl.box);
      glDisable(GL_POLYGON_OFFSET_FILL);
      // The contours of the meshes in view, and the box's edges.
      const std::size_t first = segments_.size();
      ContourView view;
      view.eye = scene.camera.position;
      view.forward = glm::normalize(scene.camera.target - scene.camera.position);
      view.orthographic = scene.camera.orthographic;
      view.viewProjection = setup.viewProjection;
      view.viewportPixels = glm::vec2(targets[i].width, targets[i].height);
      view.tolerancePixels = kContourTolerancePixels;
      PosedEntry& posedEntry = **entry;
      const PosedBody& body = *posedEntry.posed;
      const auto meshes = body.meshes();
      if (posedEntry.contourGeneration != body.generation()) {
        posedEntry.contours.clear();
        for (const plugin::SkinnedMesh& mesh : body.level().meshes) {
          posedEntry.contours.emplace_back(mesh.indices);
        }
        posedEntry.contourGeneration = body.generation();
      }
      for (std::size_t m = 0; m < meshes.size(); ++m) {
        if (outsideView(setup.viewProjection, meshes[m].minimum, meshes[m].maximum)) continue;
        posedEntry.contours[m].appendContours(meshes[m].positions, meshes[m].normals, view,
                                              segments_);
      }
      if (scene.environment.visible) {
        appendBoxEdges(scene.environment.minimum, scene.environment.maximum, segments_);
      }
      segmentRanges_.emplace_back(first / 2, (segments_.size() - first) / 2);
    }

    // Then the lines of every scene over its fills: depth-tested, not written.
    glBindVertexArray(gl.lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, gl.lineBuffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(segments_.size() * sizeof(glm::vec3)),
                 segments_.data(), GL_STREAM_DRAW);
    Program& lines = gl.outlineLines;
    glUseProgram(lines.id);
    glUniform3f(lines["uLineColour"], 0.08f, 0.08f, 0.10f);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_MIN);
    for (std::size_t i = begin; i < end; ++i) {
      const Cell& cell = cells[i - begin];
      const auto [firstSegment, count] = segmentRanges_[i - begin];
      if (count == 0) continue;
      glViewport(cell.x, cell.y, cell.width, cell.height);
      glScissor(cell.x, cell.y, cell.width, cell.height);
      glUniformMatrix4fv(lines["uViewProjection"], 1, GL_FALSE,
                         glm::value_ptr(setups_[i - begin].viewProjection));
      glUniform2f(lines["uHalfViewport"], 0.5f * static_cast<float>(cell.width),
                  0.5f * static_cast<float>(cell.height));
      const float halfWidth = 0.5f * static_cast<float>(scale) * outlineLineWidth(targets[i]);
      glUniform1f(lines["uHalfWidth"], halfWidth);
      // The pull towards the camera: one half width, as a fraction of the view's height.
      const plugin::Camera& camera = scenes[i].camera;
      const float pullFraction = halfWidth / static_cast<float>(cell.height);
      if (camera.orthographic) {
        const glm::vec3 pull = glm::normalize(camera.position - camera.target) * pullFraction *
                               camera.orthographicHeight;
        glUniform1f(lines["uPull"], 0.0f);
        glUniform3f(lines["uPullVector"], pull.x, pull.y, pull.z);
      } else {
        glUniform1f(lines["uPull"], pullFraction * 2.0f *
                                        std::tan(glm::radians(camera.verticalFieldOfView) / 2.0f));
        glUniform3f(lines["uPullVector"], 0.0f, 0.0f, 0.0f);
      }
      glUniform3fv(lines["uEye"], 1, glm::value_ptr(camera.position));
      const auto offset = static_cast<std::uintptr_t>(firstSegment * 2 * sizeof(glm::vec3));
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 2 * sizeof(glm::vec3),
                            reinterpret_cast<const void*>(offset));
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 2 * sizeof(glm::vec3),
                            reinterpret_cast<const void*>(offset + sizeof(glm::vec3)));
      // Two indexed triangles an instance (instanced four-corner strips lose segments on
      // llvmpipe).
      glDrawElementsInstanced(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, nullptr,
                              static_cast<GLsizei>(count));
    }
    glDisable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glDepthMask(GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);

    // Second pass: each cell into its target. At 1x a copy into a single-sampled target: llvmpipe
    // copies a blit between framebuffers of one format without drawing, which took a thumbnail
    // batch about a tenth less time than drawing each cell into its target. Else each cell is
    // averaged down into its target.
    Program& resolve = gl.outlineResolve;
    bool resolveReady = false;
    GLint targetSamples = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const plugin::RenderTarget& target = targets[i];
      const Cell& cell = cells[i - begin];
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
      if (i == begin || target.framebuffer != targets[i - 1].framebuffer) {
        glGetIntegerv(GL_SAMPLE_BUFFERS, &targetSamples);
      }
      if (scale == 1 && targetSamples == 0) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.outline.framebuffer);
        glBlitFramebuffer(cell.x, cell.y, cell.x + cell.width, cell.y + cell.height, target.x,
                          target.y, target.x + target.width, target.y + target.height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
        continue;
      }
      if (!resolveReady) {
        glUseProgram(resolve.id);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, gl.outline.colour);
        glUniform1i(resolve["uColour"], 0);
        glUniform1i(resolve["uScale"], scale);
        glBindVertexArray(gl.emptyVao);
        resolveReady = true;
      }
      glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
      glViewport(target.x, target.y, target.width, target.height);
      glUniform2f(resolve["uOrigin"], static_cast<float>(target.x), static_cast<float>(target.y));
      glUniform2i(resolve["uCellOrigin"], cell.x, cell.y);
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    begin = end;
  }
  return {};
}

Status GlRenderer::Impl::drawShaded(ContextResources& gl, const plugin::Scene& scene,
                                    const plugin::RenderTarget& target) {
  auto level = levelFor(scene, target.height);
  if (!level.ok()) return level.error();
  auto posedEntry = poseAndUpload(gl, scene, *level);
  if (!posedEntry.ok()) return posedEntry.error();
  const PosedEntry& entry = **posedEntry;
  if (scene.environment.visible) makeBox(gl.box, scene.environment);
  const ViewSetup setup = viewFor(scene, target.width, target.height);
  const std::string& style = scene.style.empty() ? kLifelikeStyle : scene.style;

  const int samples = std::clamp(options.samples, 1, std::max(1, gl.maxSamples));
  if (Status made = ensureMultisampled(gl.multisampled, target.width, target.height, samples);
      !made) {
    return made;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, gl.multisampled.framebuffer);
  glViewport(0, 0, target.width, target.height);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glDisable(GL_BLEND);
  glClearColor(setup.background.x, setup.background.y, setup.background.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  if (style == kLifelikeStyle) {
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
  } else {
    Program& program = gl.wireframe;
    setCommon(program, setup);
    if (scene.environment.visible) {
      const glm::vec3 box = encodeSrgb(glm::vec3(scene.environment.colour));
      glUniform1i(program["uUseVertexColour"], 0);
      glUniform3f(program["uColour"], box.x, box.y, box.z);
      drawBox(gl.box);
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
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.multisampled.framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
  glBlitFramebuffer(0, 0, target.width, target.height, target.x, target.y, target.x + target.width,
                    target.y + target.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  return {};
}

GlRenderer::GlRenderer(GlRendererOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
}

GlRenderer::~GlRenderer() = default;

std::vector<plugin::RenderStyle> GlRenderer::doStyles() const noexcept {
  return {
      {kLifelikeStyle, "Life-like", "Lit, smooth surfaces with soft skin and highlights"},
      {kOutlineStyle, "Outline", "Flat fills with contour lines: fast and readable as thumbnails"},
      {kWireframeStyle, "Wireframe", "The triangles of the meshes over hidden surfaces"},
  };
}

Status GlRenderer::doDraw(const plugin::Scene& scene, const plugin::RenderTarget& target) noexcept {
  return plugin::guarded("draw", [&]() -> Status { return impl_->draw(scene, target); });
}

Status GlRenderer::doDrawMany(std::span<const plugin::Scene> scenes,
                              std::span<const plugin::RenderTarget> targets) noexcept {
  return plugin::guarded("drawMany", [&]() -> Status { return impl_->drawMany(scenes, targets); });
}

Result<plugin::Image> GlRenderer::doDrawImage(const plugin::Scene& scene, int width,
                                              int height) noexcept {
  return plugin::guarded("drawImage", [&]() -> Result<plugin::Image> {
    auto context = impl_->resources();
    if (!context.ok()) return context.error();
    ContextResources& gl = **context;
    GLint previousDraw = 0, previousRead = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
    if (Status made = ensureReadback(gl.readback, width, height); !made) return made.error();
    plugin::RenderTarget target;
    target.framebuffer = gl.readback.framebuffer;
    target.width = width;
    target.height = height;
    if (Status drawn = impl_->draw(scene, target); !drawn) return drawn.error();
    plugin::Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.readback.framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL rows run from the bottom; images from the top.
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    std::vector<std::uint8_t> swap(row);
    for (int y = 0; y < height / 2; ++y) {
      std::uint8_t* a = image.rgba.data() + static_cast<std::size_t>(y) * row;
      std::uint8_t* b = image.rgba.data() + static_cast<std::size_t>(height - 1 - y) * row;
      std::memcpy(swap.data(), a, row);
      std::memcpy(a, b, row);
      std::memcpy(b, swap.data(), row);
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousDraw));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead));
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) return Error{glErrorText(error)};
    return image;
  });
}

void GlRenderer::doReleaseGraphicsResources() noexcept {
  void* key = currentContextKey();
  if (key == nullptr) return;
  for (auto it = impl_->contexts.begin(); it != impl_->contexts.end(); ++it) {
    if ((*it)->key != key) continue;
    if (glIsBuffer((*it)->sentinel)) (*it)->release();
    impl_->contexts.erase(it);
    return;
  }
}

}  // namespace signwright::render
