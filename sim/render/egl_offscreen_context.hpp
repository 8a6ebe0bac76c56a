// An OpenGL 3.3 core context with no window and no display server: Mesa's
// EGL surfaceless platform (llvmpipe on a machine without a GPU, or when
// LIBGL_ALWAYS_SOFTWARE=1). The context is current on the constructing thread
// and drawing goes into framebuffer objects (gl_framebuffer.hpp).
#pragma once

#include <stdexcept>
#include <string>

namespace navbox::sim {

/// The EGL surfaceless platform or an OpenGL 3.3 core context is not
/// available on this machine.
class RenderUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EglOffscreenContext {
 public:
  /// Throws RenderUnavailable with the failing EGL call and its error code.
  EglOffscreenContext();
  ~EglOffscreenContext();
  EglOffscreenContext(const EglOffscreenContext&) = delete;
  EglOffscreenContext& operator=(const EglOffscreenContext&) = delete;

  /// Makes the context current on the calling thread (a context is current
  /// on one thread at a time).
  void make_current() const;
  /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  [[nodiscard]] std::string renderer_description() const;

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

}  // namespace navbox::sim
