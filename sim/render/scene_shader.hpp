// The shader program that draws a scene: positions in N go through one
// clip-from-N matrix (camera pose and projection, pinhole_projection.hpp);
// each fragment is the material's albedo texture (trilinear, anisotropic
// where the driver has it) times its grey factor, written to the R8 target.
#pragma once

#include <Eigen/Core>

namespace navbox::sim {

class SceneShader {
 public:
  /// Needs a current context; throws std::runtime_error with the compiler's
  /// log if a stage does not compile or the program does not link.
  SceneShader();
  ~SceneShader();
  SceneShader(const SceneShader&) = delete;
  SceneShader& operator=(const SceneShader&) = delete;

  void use() const;
  void set_clip_from_nav(const Eigen::Matrix4f& clip_from_nav) const;
  void set_albedo_scale(float scale) const;

  /// Vertex attribute locations (SceneVertex: position, texture coordinates).
  static constexpr unsigned kPositionAttribute = 0;
  static constexpr unsigned kUvAttribute = 1;

 private:
  unsigned program_ = 0;
  int clip_from_nav_location_ = -1, albedo_scale_location_ = -1;
};

}  // namespace navbox::sim
