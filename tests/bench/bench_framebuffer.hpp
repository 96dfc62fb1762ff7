#pragma once
// An offscreen framebuffer with one RGBA8 colour renderbuffer, for the benchmarks that draw
// (bench_render, bench_avatar_file); made and deleted in the current OpenGL context.
#include <epoxy/gl.h>

namespace signwright::bench {

struct Framebuffer {
  GLuint framebuffer = 0, colour = 0;
  Framebuffer(int width, int height) {
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glGenRenderbuffers(1, &colour);
    glBindRenderbuffer(GL_RENDERBUFFER, colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  }
  ~Framebuffer() {
    glDeleteRenderbuffers(1, &colour);
    glDeleteFramebuffers(1, &framebuffer);
  }
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
};

}  // namespace signwright::bench
