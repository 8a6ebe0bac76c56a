// Scenes from Wavefront OBJ files with their MTL materials and textures
// (map_Kd, read as grey), loaded with tinyobjloader. Positions are in the
// navigation frame N (z up, metres). Everything is read and checked here, so a
// renderer built on the result never meets a missing file.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "sim/render/scene_mesh.hpp"

namespace navbox::sim {

/// A scene file that cannot be used: the message names the file and the reason.
class SceneLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads an OBJ scene. Throws SceneLoadError when the OBJ, its MTL or a
/// texture is missing or unreadable, when the OBJ is malformed (a face index
/// out of range, a face without texture coordinates on a textured material,
/// a non-finite coordinate), or when it holds no triangle.
[[nodiscard]] SceneMesh load_obj_scene(const std::filesystem::path& obj_path);

}  // namespace navbox::sim
