// The OpenGL core entry points, as libOpenGL (GLVND) exports them: link
// OpenGL::OpenGL and OpenGL::EGL, never libGL. Included only by the
// renderer's own .cpp files.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

namespace navbox::sim {

/// Throws std::runtime_error naming `what` if the GL error flag is set.
void throw_on_gl_error(const char* what);

}  // namespace navbox::sim
