// Builds a Wavefront OBJ scene of named objects made of textured boxes,
// grids and cylinders, and writes it with its MTL. Texture coordinates are
// world-scaled (a material's texture covers texture_size_m on every face),
// so texels have the same size on every surface. Positions in N (z up) [m].
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace navbox::sim {

struct ObjMaterial {
  std::string name;
  std::string texture_file;  ///< relative to the OBJ's folder
  double texture_size_m = 2.0;
  double grey = 1.0;         ///< Kd
};

class ObjWriter {
 public:
  explicit ObjWriter(std::vector<ObjMaterial> materials) : materials_(std::move(materials)) {}

  /// Starts a new object ("o name"); the shapes after it belong to it.
  void object(const std::string& name);
  /// An axis-aligned box, each face a grid of cells no larger than cell_m.
  void box(const Eigen::Vector3d& min_m, const Eigen::Vector3d& max_m, const std::string& material, double cell_m);
  /// A rectangle corner + s·edge_u + t·edge_v (s, t ∈ [0, 1]) in nu × nv cells.
  void grid(const Eigen::Vector3d& corner_m, const Eigen::Vector3d& edge_u_m, const Eigen::Vector3d& edge_v_m,
            int nu, int nv, const std::string& material);
  /// A vertical cylinder (closed) of radius r from z0 to z1 with `sides` facets.
  void cylinder(const Eigen::Vector2d& centre_xy_m, double radius_m, double z0_m, double z1_m, int sides,
                const std::string& material);

  [[nodiscard]] std::size_t triangle_count() const { return triangles_; }
  /// Writes <stem>.obj and <stem>.mtl into folder.
  void write(const std::filesystem::path& folder, const std::string& stem, const std::string& header) const;

 private:
  const ObjMaterial& material(const std::string& name) const;
  /// A quad a b c d (counter-clockwise seen from outside), texture coordinates
  /// projected on the quad's plane along its own axes.
  void quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
            const std::string& material);

  std::vector<ObjMaterial> materials_;
  std::string body_;
  std::string current_material_;
  std::size_t vertices_ = 0, texcoords_ = 0, triangles_ = 0;
};

}  // namespace navbox::sim
