#include "sim/scenes/generator/scene_layouts.hpp"

#include <string>

namespace navbox::sim {

namespace {

std::vector<ObjMaterial> materials(SceneTexturing t) {
  const bool poor = t == SceneTexturing::kPoor;
  const auto texture = [&](const char* file) { return std::string("textures/") + (poor ? "low_texture.png" : file); };
  return {{.name = "floor", .texture_file = texture("concrete.png"), .texture_size_m = 2.0, .grey = 1.0},
          {.name = "wall", .texture_file = texture("plaster.png"), .texture_size_m = 2.5, .grey = 1.0},
          {.name = "ceiling", .texture_file = texture("ceiling.png"), .texture_size_m = 3.0, .grey = 1.0},
          {.name = "crate", .texture_file = texture("crate.png"), .texture_size_m = 1.0, .grey = 1.0},
          {.name = "pillar", .texture_file = texture("stone.png"), .texture_size_m = 1.0, .grey = 1.0},
          {.name = "panel", .texture_file = texture("speckle.png"), .texture_size_m = 1.5, .grey = 1.0}};
}

/// Floor, ceiling and four walls of the box [lo, hi], facing inwards.
void enclosure(ObjWriter& w, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell_m) {
  const Eigen::Vector3d s = hi - lo;
  const Eigen::Vector3d ex(s.x(), 0, 0), ey(0, s.y(), 0), ez(0, 0, s.z());
  const auto n = [&](double length) { return std::max(1, static_cast<int>(std::ceil(length / cell_m - 1e-9))); };
  w.object("floor");
  w.grid(lo, ex, ey, n(s.x()), n(s.y()), "floor");
  w.object("ceiling");
  w.grid(Eigen::Vector3d(lo.x(), lo.y(), hi.z()), ey, ex, n(s.y()), n(s.x()), "ceiling");
  w.object("wall_x_min");
  w.grid(lo, ez, ey, n(s.z()), n(s.y()), "wall");
  w.object("wall_x_max");
  w.grid(Eigen::Vector3d(hi.x(), lo.y(), lo.z()), ey, ez, n(s.y()), n(s.z()), "wall");
  w.object("wall_y_min");
  w.grid(lo, ex, ez, n(s.x()), n(s.z()), "wall");
  w.object("wall_y_max");
  w.grid(Eigen::Vector3d(lo.x(), hi.y(), lo.z()), ez, ex, n(s.z()), n(s.x()), "wall");
}

void crate(ObjWriter& w, const std::string& name, double x, double y, double size_x, double size_y, double height) {
  w.object(name);
  w.box({x - size_x / 2, y - size_y / 2, 0.0}, {x + size_x / 2, y + size_y / 2, height}, "crate", 1.0);
}

void pillar(ObjWriter& w, const std::string& name, double x, double y, double radius, double height) {
  w.object(name);
  w.cylinder({x, y}, radius, 0.0, height, 16, "pillar");
}

}  // namespace

ObjWriter room_scene(SceneTexturing texturing) {
  ObjWriter w(materials(texturing));
  enclosure(w, {-2.0, -2.5, 0.0}, {5.0, 4.5, 3.0}, 1.0);
  // Clutter in the corners and along the walls, clear of the 2 m square.
  crate(w, "crate_far_right", 4.2, -1.7, 0.8, 0.8, 0.8);
  crate(w, "crate_far_right_top", 4.2, -1.7, 0.5, 0.5, 1.3);
  crate(w, "crate_far_left", 4.3, 3.8, 0.9, 0.7, 1.0);
  crate(w, "crate_near_left", -1.4, 3.9, 0.8, 0.8, 0.6);
  crate(w, "crate_near_right", -1.3, -1.9, 0.9, 0.8, 1.2);
  pillar(w, "pillar_far", 4.3, 1.0, 0.2, 3.0);
  pillar(w, "pillar_left", 1.0, 4.0, 0.2, 3.0);
  pillar(w, "pillar_right", 1.0, -2.0, 0.2, 3.0);
  w.object("panel_far_wall");
  w.grid({4.99, -0.5, 0.6}, {0, 1.6, 0}, {0, 0, 1.2}, 1, 1, "panel");
  return w;
}

ObjWriter corridor_window_scene(const ObstacleCourse& window_course, SceneTexturing texturing) {
  ObjWriter w(materials(texturing));
  enclosure(w, {-3.0, -4.0, 0.0}, {11.0, 4.0, 3.5}, 1.75);
  // The mission's obstacles, exactly: the corridor's walls and the window's frame.
  for (std::size_t k = 0; k < window_course.boxes().size(); ++k) {
    const ObstacleBox& b = window_course.boxes()[k];
    w.object("obstacle_" + std::to_string(k));
    w.box(b.min_m, b.max_m, "wall", 1.5);
  }
  crate(w, "crate_start_left", -2.2, 2.8, 0.9, 0.9, 0.9);
  crate(w, "crate_start_right", -2.3, -3.0, 0.8, 1.0, 1.2);
  crate(w, "crate_end", 10.2, 0.4, 0.9, 0.9, 1.0);
  crate(w, "crate_end_top", 10.2, 0.4, 0.5, 0.5, 1.5);
  pillar(w, "pillar_end_right", 9.6, -1.6, 0.25, 3.5);
  pillar(w, "pillar_end_left", 9.4, 2.2, 0.25, 3.5);
  w.object("panel_end_wall");
  w.grid({10.99, -1.0, 0.5}, {0, 2.0, 0}, {0, 0, 1.5}, 1, 1, "panel");
  return w;
}

}  // namespace navbox::sim
