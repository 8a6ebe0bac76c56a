// Path interpolation of the reference generator (Paper 3 §4.5, Fig. 11): the
// path is a straight line between two waypoints, and the interpolation point
// p_i moves along it with the speed
//   v(|x~|) = sat((1 - |x~| / R)^2) v_max,  v = 0 for |x~| >= R,
// where x~ is the position tracking error (reference minus estimate): near
// full speed close to the trajectory, and the reference waits for a vehicle
// that lost track (Paper 3: "Once the error reaches the threshold R and above,
// the reference stops"). The point stops at the segment's end.
// Header-only, no allocation.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace navbox::control {

/// The speed law above; radius_m > 0, v_max_mps >= 0.
inline double interpolation_speed_mps(double error_norm_m, double radius_m, double v_max_mps) {
  if (!(error_norm_m < radius_m)) return 0.0;  // also a NaN error: wait
  const double s = 1.0 - error_norm_m / radius_m;
  return std::clamp(s * s, 0.0, 1.0) * v_max_mps;
}

/// Largest speed along `direction` (unit) whose vertical part stays within
/// max_vertical_speed_mps (take-off, landing, climbs).
inline double vertical_limited_speed_mps(double speed_mps, const Eigen::Vector3d& direction,
                                         double max_vertical_speed_mps) {
  const double vz = std::abs(direction.z()) * speed_mps;
  return vz > max_vertical_speed_mps ? max_vertical_speed_mps / std::abs(direction.z()) : speed_mps;
}

class PathInterpolator {
 public:
  /// At p, no segment left to fly.
  void reset(const Eigen::Vector3d& p_nav_m) {
    start_nav_m_ = end_nav_m_ = point_nav_m_ = p_nav_m;
    direction_.setZero();
    length_m_ = arc_m_ = 0.0;
  }

  /// A new segment from the current point to end_nav_m.
  void start_segment(const Eigen::Vector3d& end_nav_m) {
    start_nav_m_ = point_nav_m_;
    end_nav_m_ = end_nav_m;
    length_m_ = (end_nav_m_ - start_nav_m_).norm();
    direction_ = length_m_ > 0.0 ? Eigen::Vector3d((end_nav_m_ - start_nav_m_) / length_m_)
                                 : Eigen::Vector3d::Zero();
    arc_m_ = 0.0;
    if (length_m_ == 0.0) point_nav_m_ = end_nav_m_;
  }

  /// Move by speed_mps * dt_s along the segment (not past its end); returns
  /// the distance moved.
  double advance(double speed_mps, double dt_s) {
    const double step_m = std::clamp(speed_mps * dt_s, 0.0, length_m_ - arc_m_);
    arc_m_ += step_m;
    point_nav_m_ =
        arc_m_ >= length_m_ ? end_nav_m_ : Eigen::Vector3d(start_nav_m_ + arc_m_ * direction_);
    return step_m;
  }

  /// Reference switch: points x' = R^T (x - p_ref), the direction R^T d.
  void change_frame(const Eigen::Matrix3d& r_apply, const Eigen::Vector3d& p_ref_nav_m) {
    start_nav_m_ = r_apply.transpose() * (start_nav_m_ - p_ref_nav_m);
    end_nav_m_ = r_apply.transpose() * (end_nav_m_ - p_ref_nav_m);
    point_nav_m_ = r_apply.transpose() * (point_nav_m_ - p_ref_nav_m);
    direction_ = r_apply.transpose() * direction_;
  }

  [[nodiscard]] const Eigen::Vector3d& point_nav_m() const { return point_nav_m_; }
  [[nodiscard]] const Eigen::Vector3d& segment_start_nav_m() const { return start_nav_m_; }
  [[nodiscard]] const Eigen::Vector3d& segment_end_nav_m() const { return end_nav_m_; }
  [[nodiscard]] const Eigen::Vector3d& direction() const { return direction_; }
  [[nodiscard]] bool at_end() const { return arc_m_ >= length_m_; }
  [[nodiscard]] double remaining_m() const { return length_m_ - arc_m_; }

 private:
  Eigen::Vector3d start_nav_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_nav_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_nav_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_ = Eigen::Vector3d::Zero();
  double length_m_ = 0.0;
  double arc_m_ = 0.0;
};

}  // namespace navbox::control
