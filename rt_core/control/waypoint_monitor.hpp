// Waypoint monitor of the reference generator (Paper 3 §4.5, Fig. 11): "a
// waypoint is reached when the estimated position has been within a radius of
// tolerance from the waypoint for a minimum amount of time". The time inside
// counts from the first sample inside the radius; leaving the radius starts
// it again. With dwell 0 the first sample inside reaches the waypoint.
// Header-only, no allocation.
#pragma once

#include <Eigen/Core>

namespace navbox::control {

class WaypointMonitor {
 public:
  /// Forget the time inside (a new target).
  void reset() {
    inside_ = false;
    reached_ = false;
    time_inside_s_ = 0.0;
  }

  /// One sample of the estimate; true once the target is reached (and from
  /// then on until reset()). dt_s > 0, radius_m > 0, dwell_s >= 0.
  bool update(const Eigen::Vector3d& p_estimate_nav_m, const Eigen::Vector3d& target_nav_m,
              double radius_m, double dwell_s, double dt_s) {
    if (reached_) return true;
    if ((p_estimate_nav_m - target_nav_m).norm() > radius_m) {
      inside_ = false;
      time_inside_s_ = 0.0;
      return false;
    }
    if (inside_) {
      time_inside_s_ += dt_s;
    } else {
      inside_ = true;
      time_inside_s_ = 0.0;
    }
    // A relative tolerance so that n periods of dt make n * dt despite rounding.
    reached_ = time_inside_s_ >= dwell_s * (1.0 - 1e-9);
    return reached_;
  }

  [[nodiscard]] bool reached() const { return reached_; }
  [[nodiscard]] bool inside() const { return inside_; }
  [[nodiscard]] double time_inside_s() const { return time_inside_s_; }

 private:
  bool inside_ = false;
  bool reached_ = false;
  double time_inside_s_ = 0.0;
};

}  // namespace navbox::control
