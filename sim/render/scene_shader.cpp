#include "sim/render/scene_shader.hpp"

#include <stdexcept>
#include <string>

#include "sim/render/gl_api.hpp"

namespace navbox::sim {

namespace {

constexpr const char* kVertexSource = R"(#version 330 core
layout(location = 0) in vec3 p_nav_m;
layout(location = 1) in vec2 uv;
uniform mat4 clip_from_nav;
out vec2 v_uv;
void main() {
  v_uv = uv;
  gl_Position = clip_from_nav * vec4(p_nav_m, 1.0);
}
)";

constexpr const char* kFragmentSource = R"(#version 330 core
in vec2 v_uv;
uniform sampler2D albedo;
uniform float albedo_scale;
layout(location = 0) out float radiance;
void main() {
  radiance = texture(albedo, v_uv).r * albedo_scale;
}
)";

unsigned compile(GLenum stage, const char* source, const char* name) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("OpenGL: the scene's ") + name + " shader does not compile: " + log);
  }
  return shader;
}

}  // namespace

SceneShader::SceneShader() {
  const unsigned vertex = compile(GL_VERTEX_SHADER, kVertexSource, "vertex");
  const unsigned fragment = compile(GL_FRAGMENT_SHADER, kFragmentSource, "fragment");
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    glDeleteProgram(program_);
    throw std::runtime_error(std::string("OpenGL: the scene's shader program does not link: ") + log);
  }
  clip_from_nav_location_ = glGetUniformLocation(program_, "clip_from_nav");
  albedo_scale_location_ = glGetUniformLocation(program_, "albedo_scale");
  glUseProgram(program_);
  glUniform1i(glGetUniformLocation(program_, "albedo"), 0);
  throw_on_gl_error("scene shader");
}

SceneShader::~SceneShader() { glDeleteProgram(program_); }

void SceneShader::use() const { glUseProgram(program_); }

void SceneShader::set_clip_from_nav(const Eigen::Matrix4f& clip_from_nav) const {
  glUniformMatrix4fv(clip_from_nav_location_, 1, GL_FALSE, clip_from_nav.data());  // column-major, as Eigen
}

void SceneShader::set_albedo_scale(float scale) const { glUniform1f(albedo_scale_location_, scale); }

}  // namespace navbox::sim
