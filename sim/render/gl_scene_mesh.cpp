#include "sim/render/gl_scene_mesh.hpp"

#include <algorithm>
#include <cstddef>
#include <string_view>

#include "sim/render/gl_api.hpp"
#include "sim/render/scene_shader.hpp"

namespace navbox::sim {

namespace {

bool has_extension(std::string_view name) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e != nullptr && name == e) return true;
  }
  return false;
}

unsigned upload_texture(const cv::Mat& albedo, float anisotropy) {
  unsigned texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(albedo.step[0]));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, albedo.cols, albedo.rows, 0, GL_RED, GL_UNSIGNED_BYTE, albedo.data);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  if (anisotropy > 1.0F) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy);
  return texture;
}

}  // namespace

GlSceneMesh::GlSceneMesh(const SceneMesh& mesh, float max_anisotropy) {
  if (max_anisotropy > 1.0F &&
      (has_extension("GL_ARB_texture_filter_anisotropic") || has_extension("GL_EXT_texture_filter_anisotropic"))) {
    float driver_max = 1.0F;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &driver_max);
    anisotropy_ = std::min(max_anisotropy, driver_max);
  }
  for (const SceneMaterial& m : mesh.materials) textures_.push_back(upload_texture(m.albedo, anisotropy_));
  for (const MaterialRange& r : mesh.ranges) {
    ranges_.push_back({.texture = textures_[r.material],
                       .albedo_scale = mesh.materials[r.material].albedo_scale,
                       .first_vertex = static_cast<int>(r.first_vertex),
                       .vertex_count = static_cast<int>(r.vertex_count)});
  }

  glGenVertexArrays(1, &vertex_array_);
  glBindVertexArray(vertex_array_);
  glGenBuffers(1, &vertex_buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(SceneVertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  constexpr auto stride = static_cast<GLsizei>(sizeof(SceneVertex));
  glEnableVertexAttribArray(SceneShader::kPositionAttribute);
  glVertexAttribPointer(SceneShader::kPositionAttribute, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(SceneVertex, p_nav_m)));
  glEnableVertexAttribArray(SceneShader::kUvAttribute);
  glVertexAttribPointer(SceneShader::kUvAttribute, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(SceneVertex, uv)));
  throw_on_gl_error("scene upload");
}

GlSceneMesh::~GlSceneMesh() {
  glDeleteBuffers(1, &vertex_buffer_);
  glDeleteVertexArrays(1, &vertex_array_);
  glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
}

void GlSceneMesh::draw(const SceneShader& shader) const {
  glBindVertexArray(vertex_array_);
  glActiveTexture(GL_TEXTURE0);
  for (const Range& r : ranges_) {
    glBindTexture(GL_TEXTURE_2D, r.texture);
    shader.set_albedo_scale(r.albedo_scale);
    glDrawArrays(GL_TRIANGLES, r.first_vertex, r.vertex_count);
  }
}

}  // namespace navbox::sim
