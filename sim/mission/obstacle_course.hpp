// The obstacles of a mission and the clearance of the vehicle to them, in
// truth (Paper 3 §5.4: "a 1.8 m wide corridor and a 1.25 m window" for a
// vehicle 0.77 m across). Obstacles are axis-aligned boxes in N; the vehicle is
// a box of half-extents (r, r, h) around its true position (r = half the
// tip-to-tip size, h = half its height). The clearance is the smallest
// distance between the vehicle box and any obstacle box (negative: overlap,
// i.e. a collision; then the depth of the smallest overlap axis).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace navbox::sim {

struct ObstacleBox {
  Eigen::Vector3d min_m, max_m;
};

struct VehicleEnvelope {
  double half_size_m = 0.385;   ///< 0.77 m tip to tip (Paper 3 §5.4)
  double half_height_m = 0.12;  ///< frame, legs and the navigation box
};

class ObstacleCourse {
 public:
  void add(const ObstacleBox& box) { boxes_.push_back(box); }
  [[nodiscard]] bool empty() const { return boxes_.empty(); }
  [[nodiscard]] const std::vector<ObstacleBox>& boxes() const { return boxes_; }

  /// Signed clearance of the vehicle at p_nav_m (+inf without obstacles).
  [[nodiscard]] double clearance_m(const Eigen::Vector3d& p_nav_m, const VehicleEnvelope& v) const {
    const Eigen::Vector3d half(v.half_size_m, v.half_size_m, v.half_height_m);
    double best = std::numeric_limits<double>::infinity();
    for (const ObstacleBox& b : boxes_) {
      // Gap per axis between [p - half, p + half] and [min, max]; > 0 separated.
      const Eigen::Vector3d gap = ((b.min_m - (p_nav_m + half)).cwiseMax(p_nav_m - half - b.max_m));
      const double separated = gap.cwiseMax(0.0).norm();
      best = std::min(best, separated > 0.0 ? separated : gap.maxCoeff());
    }
    return best;
  }

  /// Corridor of inner width w along +x from x0 to x1 (walls 0.1 m thick, 3 m
  /// high), and a wall across it at x_window with a square window of side s
  /// centred at height z_window (Paper 3 §5.4, Fig. 19).
  static ObstacleCourse corridor_with_window(double x0, double x1, double width_m, double x_window,
                                             double window_m, double z_window) {
    ObstacleCourse c;
    const double t = 0.1, h = 3.0, y = width_m / 2.0, s = window_m / 2.0;
    c.add({{x0, y, 0.0}, {x1, y + t, h}});                                   // left wall
    c.add({{x0, -y - t, 0.0}, {x1, -y, h}});                                  // right wall
    const double xa = x_window - t / 2.0, xb = x_window + t / 2.0;
    c.add({{xa, -y, 0.0}, {xb, y, z_window - s}});                           // below the window
    c.add({{xa, -y, z_window + s}, {xb, y, h}});                             // above
    c.add({{xa, -y, z_window - s}, {xb, -s, z_window + s}});                 // right of it
    c.add({{xa, s, z_window - s}, {xb, y, z_window + s}});                   // left of it
    return c;
  }

 private:
  std::vector<ObstacleBox> boxes_;
};

}  // namespace navbox::sim
