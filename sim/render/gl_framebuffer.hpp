// The offscreen target of the renderer: a framebuffer object with an 8-bit
// grey colour renderbuffer (GL_R8, the image) and a 32-bit float depth
// renderbuffer (GL_DEPTH_COMPONENT32F, the depth of every pixel). Read-back
// returns rows in GL order, the bottom row of the framebuffer first.
#pragma once

#include <cstdint>

namespace navbox::sim {

class GlFramebuffer {
 public:
  /// Needs a current context; throws std::runtime_error if it is incomplete.
  GlFramebuffer(int width_px, int height_px);
  ~GlFramebuffer();
  GlFramebuffer(const GlFramebuffer&) = delete;
  GlFramebuffer& operator=(const GlFramebuffer&) = delete;

  void bind() const;
  [[nodiscard]] int width_px() const { return width_px_; }
  [[nodiscard]] int height_px() const { return height_px_; }

  /// The rectangle (x, y, w, h) of the colour buffer into out (w·h bytes, rows packed).
  void read_colour(int x, int y, int w, int h, std::uint8_t* out) const;
  /// The rectangle's depth-buffer values (window depth in [0, 1]) into out (w·h floats).
  void read_depth(int x, int y, int w, int h, float* out) const;

 private:
  int width_px_, height_px_;
  unsigned framebuffer_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace navbox::sim
