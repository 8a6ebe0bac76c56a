// Camera frame of the simulated navigation box and the camera pose in N.
//
// Default extrinsics (CameraExtrinsics of rt_core/estimation/inputs.hpp):
// the (left) camera's optical centre 0.1 m in front of the IMU along body x,
// looking forward, in the usual optical convention:
//   camera z (optical axis) = body  x  (forward)
//   camera x (image right)  = body -y  (body y points left)
//   camera y (image down)   = body -z  (body z points up)
// so C_body_cam = [x_c y_c z_c] = [[0,0,1],[-1,0,0],[0,-1,0]].
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/world/truth_state.hpp"
#include "rt_core/estimation/inputs.hpp"

namespace navbox::sim {

inline estimation::CameraExtrinsics default_camera_extrinsics() {
  Eigen::Matrix3d c_body_cam;
  c_body_cam.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);
  c_body_cam.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
  c_body_cam.col(2) = Eigen::Vector3d(1.0, 0.0, 0.0);
  estimation::CameraExtrinsics e;
  e.p_body_cam = Eigen::Vector3d(0.1, 0.0, 0.0);
  e.q_body_cam = Eigen::Quaterniond(c_body_cam);
  return e;
}

/// Pose of the camera C in N.
struct CameraPose {
  Eigen::Vector3d p_nav_cam_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_nav_cam = Eigen::Quaterniond::Identity();  ///< rotates C vectors into N
};

inline CameraPose camera_pose(const TruthState& body, const estimation::CameraExtrinsics& e) {
  CameraPose c;
  c.p_nav_cam_m = body.p_nav_body_m + body.q_nav_body * e.p_body_cam;
  c.q_nav_cam = (body.q_nav_body * e.q_body_cam).normalized();
  return c;
}

/// Pose of b expressed in a: p_a_b = C_nav_aᵀ (p_nav_b - p_nav_a), q_a_b = q_nav_a⁻¹ q_nav_b.
inline CameraPose relative_pose(const CameraPose& a, const CameraPose& b) {
  CameraPose r;
  r.p_nav_cam_m = a.q_nav_cam.conjugate() * (b.p_nav_cam_m - a.p_nav_cam_m);
  r.q_nav_cam = (a.q_nav_cam.conjugate() * b.q_nav_cam).normalized();
  return r;
}

}  // namespace navbox::sim
