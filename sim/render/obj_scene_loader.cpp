#include "sim/render/obj_scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/imgcodecs.hpp>
#include <tiny_obj_loader.h>

namespace navbox::sim {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& reason) {
  throw SceneLoadError("scene " + file.string() + ": " + reason);
}

/// One triangle corner before sorting by material.
struct Corner {
  SceneVertex vertex;
  std::size_t material;
};

SceneMaterial load_material(const tinyobj::material_t& m, const std::filesystem::path& folder,
                            const std::filesystem::path& obj_path) {
  SceneMaterial out;
  out.name = m.name;
  out.albedo_scale = static_cast<float>((m.diffuse[0] + m.diffuse[1] + m.diffuse[2]) / 3.0);
  if (m.diffuse_texname.empty()) {
    out.albedo = cv::Mat(1, 1, CV_8UC1, cv::Scalar(255));
    return out;
  }
  const std::filesystem::path texture = folder / m.diffuse_texname;
  out.texture_path = texture.string();
  if (!std::filesystem::is_regular_file(texture)) {
    fail(obj_path, "material '" + m.name + "': texture " + texture.string() + " not found");
  }
  out.albedo = cv::imread(texture.string(), cv::IMREAD_GRAYSCALE);
  if (out.albedo.empty()) {
    fail(obj_path, "material '" + m.name + "': texture " + texture.string() + " cannot be read as an image");
  }
  return out;
}

}  // namespace

SceneMesh load_obj_scene(const std::filesystem::path& obj_path) {
  if (!std::filesystem::is_regular_file(obj_path)) fail(obj_path, "file not found");
  const std::filesystem::path folder = obj_path.parent_path();

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = folder.string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(obj_path.string(), config)) fail(obj_path, "not a valid OBJ file: " + reader.Error());
  if (!reader.Warning().empty()) fail(obj_path, reader.Warning());

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  SceneMesh mesh;
  for (const tinyobj::material_t& m : reader.GetMaterials()) mesh.materials.push_back(load_material(m, folder, obj_path));
  const std::size_t default_material = mesh.materials.size();
  bool default_used = false;

  const auto n_positions = static_cast<int>(attrib.vertices.size() / 3);
  const auto n_texcoords = static_cast<int>(attrib.texcoords.size() / 2);
  std::vector<Corner> corners;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    SceneObject object{.name = shape.name, .bounds_nav_m = {}, .triangle_count = 0};
    const auto& indices = shape.mesh.indices;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      if (shape.mesh.num_face_vertices[f] != 3) fail(obj_path, "object '" + shape.name + "': a face is not a triangle");
      const int material_id = shape.mesh.material_ids[f];
      const std::size_t material =
          material_id < 0 ? default_material : static_cast<std::size_t>(material_id);
      default_used = default_used || material_id < 0;
      const bool textured = material != default_material && !mesh.materials[material].texture_path.empty();
      for (std::size_t k = 0; k < 3; ++k) {
        const tinyobj::index_t& idx = indices[3 * f + k];
        if (idx.vertex_index < 0 || idx.vertex_index >= n_positions) {
          fail(obj_path, "object '" + shape.name + "': a face names vertex " + std::to_string(idx.vertex_index + 1) +
                             " of " + std::to_string(n_positions));
        }
        Corner c{.vertex = {}, .material = material};
        for (int a = 0; a < 3; ++a) {
          const float x = attrib.vertices[3 * static_cast<std::size_t>(idx.vertex_index) + static_cast<std::size_t>(a)];
          if (!std::isfinite(x)) fail(obj_path, "object '" + shape.name + "': a vertex is not finite");
          c.vertex.p_nav_m[a] = x;
        }
        if (idx.texcoord_index >= n_texcoords) {
          fail(obj_path, "object '" + shape.name + "': a face names texture coordinate " +
                             std::to_string(idx.texcoord_index + 1) + " of " + std::to_string(n_texcoords));
        }
        if (idx.texcoord_index >= 0) {
          const auto t = 2 * static_cast<std::size_t>(idx.texcoord_index);
          c.vertex.uv[0] = attrib.texcoords[t];
          c.vertex.uv[1] = 1.0F - attrib.texcoords[t + 1];
        } else if (textured) {
          fail(obj_path, "object '" + shape.name + "': a face of textured material '" +
                             mesh.materials[material].name + "' has no texture coordinates");
        } else {
          c.vertex.uv[0] = c.vertex.uv[1] = 0.0F;
        }
        object.bounds_nav_m.extend(Eigen::Vector3f(c.vertex.p_nav_m).cast<double>());
        corners.push_back(c);
      }
      ++object.triangle_count;
    }
    if (object.triangle_count > 0) mesh.objects.push_back(object);
  }
  if (corners.empty()) fail(obj_path, "no triangles");
  if (default_used) {
    mesh.materials.push_back({.name = "(default)", .texture_path = {},
                              .albedo = cv::Mat(1, 1, CV_8UC1, cv::Scalar(180)), .albedo_scale = 1.0F});
  }

  // Sort by material (stable: triangles keep their order), three corners at a time.
  std::vector<std::size_t> triangles(corners.size() / 3);
  std::iota(triangles.begin(), triangles.end(), std::size_t{0});
  std::stable_sort(triangles.begin(), triangles.end(),
                   [&](std::size_t a, std::size_t b) { return corners[3 * a].material < corners[3 * b].material; });
  mesh.vertices.reserve(corners.size());
  for (const std::size_t t : triangles) {
    const std::size_t material = corners[3 * t].material;
    if (mesh.ranges.empty() || mesh.ranges.back().material != material) {
      mesh.ranges.push_back({.material = material, .first_vertex = mesh.vertices.size(), .vertex_count = 0});
    }
    for (std::size_t k = 0; k < 3; ++k) mesh.vertices.push_back(corners[3 * t + k].vertex);
    mesh.ranges.back().vertex_count += 3;
  }
  return mesh;
}

}  // namespace navbox::sim
