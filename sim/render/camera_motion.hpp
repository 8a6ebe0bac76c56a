// The camera's motion over one exposure, for motion blur: the left camera's
// pose in N at the exposure's start and end (the pose navbox-rt-sim
// publishes on rt/navbox/sim_camera_pose is the start), and how many
// sub-renders average the exposure (1: none, a still image at the start).
#pragma once

#include <Eigen/Geometry>

namespace navbox::sim {

struct CameraMotion {
  Eigen::Isometry3d T_nav_cam_start = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_nav_cam_end = Eigen::Isometry3d::Identity();
  int sub_exposures = 1;

  /// A still camera.
  static CameraMotion still(const Eigen::Isometry3d& T_nav_cam) { return {T_nav_cam, T_nav_cam, 1}; }

  /// The pose a fraction a ∈ [0, 1] through the exposure: position linear,
  /// orientation by slerp.
  [[nodiscard]] Eigen::Isometry3d at(double a) const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    const Eigen::Quaterniond q0(T_nav_cam_start.linear()), q1(T_nav_cam_end.linear());
    t.linear() = q0.slerp(a, q1).toRotationMatrix();
    t.translation() = (1.0 - a) * T_nav_cam_start.translation() + a * T_nav_cam_end.translation();
    return t;
  }
};

}  // namespace navbox::sim
