#include "sim/scenes/generator/obj_writer.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>

namespace navbox::sim {

namespace {

std::string vertex_line(const Eigen::Vector3d& p) {
  char line[96];
  std::snprintf(line, sizeof line, "v %.4f %.4f %.4f\n", p.x(), p.y(), p.z());
  return line;
}

std::string texcoord_line(double u, double v) {
  char line[64];
  std::snprintf(line, sizeof line, "vt %.5f %.5f\n", u, v);
  return line;
}

std::string diffuse_line(double grey) {
  char line[64];
  std::snprintf(line, sizeof line, "Kd %.3f %.3f %.3f\n", grey, grey, grey);
  return line;
}

}  // namespace

const ObjMaterial& ObjWriter::material(const std::string& name) const {
  for (const ObjMaterial& m : materials_) {
    if (m.name == name) return m;
  }
  throw std::invalid_argument("scene generator: unknown material " + name);
}

void ObjWriter::object(const std::string& name) {
  body_ += "o " + name + "\n";
  current_material_.clear();
}

void ObjWriter::quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& d, const std::string& material_name) {
  const ObjMaterial& m = material(material_name);
  if (current_material_ != material_name) {
    body_ += "usemtl " + material_name + "\n";
    current_material_ = material_name;
  }
  // World-scaled texture axes in the quad's plane: along a→b and the normal × that.
  const Eigen::Vector3d e_u = (b - a).normalized();
  const Eigen::Vector3d normal = (b - a).cross(d - a).normalized();
  const Eigen::Vector3d e_v = normal.cross(e_u);
  for (const Eigen::Vector3d* p : {&a, &b, &c, &d}) {
    body_ += vertex_line(*p);
    // Planar coordinates from the world origin, so neighbouring quads continue the texture.
    body_ += texcoord_line(p->dot(e_u) / m.texture_size_m, p->dot(e_v) / m.texture_size_m);
  }
  const std::size_t v = vertices_, t = texcoords_;
  char faces[160];
  std::snprintf(faces, sizeof faces, "f %zu/%zu %zu/%zu %zu/%zu\nf %zu/%zu %zu/%zu %zu/%zu\n", v + 1, t + 1, v + 2,
                t + 2, v + 3, t + 3, v + 1, t + 1, v + 3, t + 3, v + 4, t + 4);
  body_ += faces;
  vertices_ += 4;
  texcoords_ += 4;
  triangles_ += 2;
}

void ObjWriter::grid(const Eigen::Vector3d& corner_m, const Eigen::Vector3d& edge_u_m, const Eigen::Vector3d& edge_v_m,
                     int nu, int nv, const std::string& material_name) {
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const auto p = [&](int a, int b) {
        return Eigen::Vector3d(corner_m + edge_u_m * (static_cast<double>(a) / nu) + edge_v_m * (static_cast<double>(b) / nv));
      };
      quad(p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1), material_name);
    }
  }
}

void ObjWriter::box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const std::string& material_name, double cell_m) {
  const Eigen::Vector3d size = hi - lo;
  const auto cells = [&](double length) { return std::max(1, static_cast<int>(std::ceil(length / cell_m - 1e-9))); };
  const Eigen::Vector3d ex(size.x(), 0, 0), ey(0, size.y(), 0), ez(0, 0, size.z());
  const int nx = cells(size.x()), ny = cells(size.y()), nz = cells(size.z());
  grid(lo, ey, ex, ny, nx, material_name);                               // bottom (normal -z)
  grid(Eigen::Vector3d(lo.x(), lo.y(), hi.z()), ex, ey, nx, ny, material_name);  // top
  grid(lo, ex, ez, nx, nz, material_name);                               // y = lo (normal -y)
  grid(Eigen::Vector3d(hi.x(), hi.y(), lo.z()), -ex, ez, nx, nz, material_name);  // y = hi
  grid(Eigen::Vector3d(lo.x(), hi.y(), lo.z()), -ey, ez, ny, nz, material_name);  // x = lo (normal -x)
  grid(Eigen::Vector3d(hi.x(), lo.y(), lo.z()), ey, ez, ny, nz, material_name);   // x = hi
}

void ObjWriter::cylinder(const Eigen::Vector2d& c, double r, double z0, double z1, int sides,
                         const std::string& material_name) {
  const auto rim = [&](int k, double z) {
    const double a = 2.0 * std::numbers::pi * k / sides;
    return Eigen::Vector3d(c.x() + r * std::cos(a), c.y() + r * std::sin(a), z);
  };
  for (int k = 0; k < sides; ++k) quad(rim(k, z0), rim(k + 1, z0), rim(k + 1, z1), rim(k, z1), material_name);
  // Caps as quads fanned from the centre (degenerate last corner = centre).
  const Eigen::Vector3d bottom(c.x(), c.y(), z0), top(c.x(), c.y(), z1);
  for (int k = 0; k < sides; k += 2) {
    quad(top, rim(k, z1), rim(k + 1, z1), rim(k + 2, z1), material_name);
    quad(bottom, rim(k + 2, z0), rim(k + 1, z0), rim(k, z0), material_name);
  }
}

void ObjWriter::write(const std::filesystem::path& folder, const std::string& stem, const std::string& header) const {
  std::ofstream obj(folder / (stem + ".obj"));
  obj << header << "mtllib " << stem << ".mtl\n" << body_;
  std::ofstream mtl(folder / (stem + ".mtl"));
  mtl << header;
  for (const ObjMaterial& m : materials_) {
    mtl << "newmtl " << m.name << "\n" << diffuse_line(m.grey) << "map_Kd "
        << m.texture_file << "\n";
  }
  if (!obj || !mtl) throw std::runtime_error("scene generator: cannot write " + (folder / stem).string());
}

}  // namespace navbox::sim
