// A SceneMesh uploaded to the GPU once: one vertex buffer for all triangles
// and one mipmapped R8 texture per material (trilinear filtering, anisotropic
// up to max_anisotropy where the driver offers it, repeat wrapping). Drawing
// issues one call per material range and allocates nothing.
#pragma once

#include <cstddef>
#include <vector>

#include "sim/render/scene_mesh.hpp"

namespace navbox::sim {

class SceneShader;

class GlSceneMesh {
 public:
  /// Needs a current context. max_anisotropy ≤ 1 turns anisotropic filtering off.
  GlSceneMesh(const SceneMesh& mesh, float max_anisotropy);
  ~GlSceneMesh();
  GlSceneMesh(const GlSceneMesh&) = delete;
  GlSceneMesh& operator=(const GlSceneMesh&) = delete;

  /// Draws every triangle with the shader in use (its clip matrix set).
  void draw(const SceneShader& shader) const;
  /// The anisotropy the textures were given (1: none).
  [[nodiscard]] float anisotropy() const { return anisotropy_; }

 private:
  struct Range {
    unsigned texture;
    float albedo_scale;
    int first_vertex, vertex_count;
  };
  unsigned vertex_array_ = 0, vertex_buffer_ = 0;
  std::vector<unsigned> textures_;
  std::vector<Range> ranges_;
  float anisotropy_ = 1.0F;
};

}  // namespace navbox::sim
