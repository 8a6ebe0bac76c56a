#include "sim/render/gl_api.hpp"

#include <cstdio>
#include <stdexcept>

namespace navbox::sim {

void throw_on_gl_error(const char* what) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", error);
  throw std::runtime_error(std::string("OpenGL: ") + what + " failed (GL error " + code + ")");
}

}  // namespace navbox::sim
