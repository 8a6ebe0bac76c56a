#include "sim/render/gl_framebuffer.hpp"

#include <stdexcept>
#include <string>

#include "sim/render/gl_api.hpp"

namespace navbox::sim {

GlFramebuffer::GlFramebuffer(int width_px, int height_px) : width_px_(width_px), height_px_(height_px) {
  glGenRenderbuffers(1, &colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_R8, width_px, height_px);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width_px, height_px);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("OpenGL: framebuffer " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                             " (R8 + DEPTH32F) incomplete, status " + std::to_string(status));
  }
  throw_on_gl_error("framebuffer creation");
}

GlFramebuffer::~GlFramebuffer() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteRenderbuffers(1, &depth_);
  glDeleteRenderbuffers(1, &colour_);
}

void GlFramebuffer::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_); }

void GlFramebuffer::read_colour(int x, int y, int w, int h, std::uint8_t* out) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, w, h, GL_RED, GL_UNSIGNED_BYTE, out);
}

void GlFramebuffer::read_depth(int x, int y, int w, int h, float* out) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(x, y, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, out);
}

}  // namespace navbox::sim
