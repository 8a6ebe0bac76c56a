// A textured triangle scene in the navigation frame N (z up, metres), as the
// renderer draws it: non-indexed triangles grouped by material, each material
// a grey albedo texture (8-bit, top row first) times a grey factor, and the
// named objects of the file with their bounds (to compare a scene with the
// obstacles a mission knows).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace navbox::sim {

struct SceneVertex {
  float p_nav_m[3];
  float uv[2];  ///< texture coordinates, v = 0 at the texture's top row (OBJ's vt flipped)
};

struct SceneMaterial {
  std::string name;
  std::string texture_path;  ///< empty: a uniform albedo
  cv::Mat albedo;            ///< CV_8UC1; 1×1 for a uniform albedo
  float albedo_scale = 1.0F; ///< the MTL's diffuse colour (Kd), as grey
};

/// Triangles [first_vertex, first_vertex + vertex_count) drawn with one material.
struct MaterialRange {
  std::size_t material = 0;
  std::size_t first_vertex = 0;
  std::size_t vertex_count = 0;
};

struct SceneObject {
  std::string name;
  Eigen::AlignedBox3d bounds_nav_m;
  std::size_t triangle_count = 0;
};

struct SceneMesh {
  std::vector<SceneVertex> vertices;  ///< three per triangle, sorted by material
  std::vector<MaterialRange> ranges;
  std::vector<SceneMaterial> materials;
  std::vector<SceneObject> objects;

  [[nodiscard]] std::size_t triangle_count() const { return vertices.size() / 3; }
};

}  // namespace navbox::sim
