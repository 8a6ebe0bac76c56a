// Force -> attitude and thrust for the autopilot (Paper 3 §4.5: "the position
// controller calculates a desired force f on the quadrotor in the fixed world
// frame. This must be converted to a valid attitude and thrust input
// u = [phi, theta, r, T]").
//
// The thrust acts along body z. With the autopilot's Z-Y-X convention
// (control_types.hpp, C_nav_body = Rz(yaw) Ry(pitch) Rx(roll)) the body z axis
// expressed in the yaw frame Y (N rotated by the current yaw about z) is
//   Ry(theta) Rx(phi) e_z = (cos(phi) sin(theta), -sin(phi), cos(phi) cos(theta)),
// so for a force f_Y = Rz(yaw)^T f_N:
//   theta = atan2(f_Y,x, f_Y,z),  phi = atan2(-f_Y,y, sqrt(f_Y,x^2 + f_Y,z^2)),
//   T = |f|,
// which is exact: rotation_zyx(phi, theta, yaw) e_z T == f (any f != 0; phi
// in [-pi/2, pi/2]). The tilt of the thrust axis from N's z is
// acos(cos(phi) cos(theta)).
//
// Also here: the yaw-frame helpers the reference switch needs (a switch that
// the controller and the reference generator follow must rotate about N's z
// only, or gravity would leave the z axis the controller compensates).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "rt_core/control/control_types.hpp"

namespace navbox::control {

/// Roll and pitch (Z-Y-X, relative to the yaw frame) and thrust magnitude.
struct AttitudeFromForce {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double thrust_n = 0.0;
};

/// Body z axis (unit) in the yaw frame for the given roll and pitch.
inline Eigen::Vector3d thrust_axis_yaw_frame(double roll_rad, double pitch_rad) {
  const double cr = std::cos(roll_rad);
  return {cr * std::sin(pitch_rad), -std::sin(roll_rad), cr * std::cos(pitch_rad)};
}

/// Angle between the thrust axis of (roll, pitch) and N's z axis.
inline double tilt_of(double roll_rad, double pitch_rad) {
  return std::acos(std::clamp(std::cos(roll_rad) * std::cos(pitch_rad), -1.0, 1.0));
}

/// Attitude whose thrust axis is along f_yaw_n (a force already in the yaw
/// frame). A zero force gives a level attitude and zero thrust.
inline AttitudeFromForce attitude_from_force_yaw_frame(const Eigen::Vector3d& f_yaw_n) {
  AttitudeFromForce a;
  a.thrust_n = f_yaw_n.norm();
  if (!(a.thrust_n > 0.0)) return AttitudeFromForce{};
  const double xz = std::hypot(f_yaw_n.x(), f_yaw_n.z());
  a.pitch_rad = std::atan2(f_yaw_n.x(), f_yaw_n.z());
  a.roll_rad = std::atan2(-f_yaw_n.y(), xz);
  return a;
}

/// f_nav_n into the yaw frame of yaw_rad, then attitude_from_force_yaw_frame.
inline AttitudeFromForce attitude_from_force(const Eigen::Vector3d& f_nav_n, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const Eigen::Vector3d f_yaw(c * f_nav_n.x() + s * f_nav_n.y(), -s * f_nav_n.x() + c * f_nav_n.y(),
                              f_nav_n.z());
  return attitude_from_force_yaw_frame(f_yaw);
}

/// Limits the tilt of (roll, pitch) to max_tilt_rad, keeping the direction in
/// which the thrust axis leans (the horizontal part of the axis is scaled).
/// Returns true when it had to limit. Requires 0 < max_tilt_rad < pi/2.
inline bool limit_tilt(double& roll_rad, double& pitch_rad, double max_tilt_rad) {
  const Eigen::Vector3d axis = thrust_axis_yaw_frame(roll_rad, pitch_rad);
  if (axis.z() >= std::cos(max_tilt_rad)) return false;
  const double horizontal = std::hypot(axis.x(), axis.y());
  Eigen::Vector3d limited(0.0, 0.0, std::cos(max_tilt_rad));
  if (horizontal > 0.0) {
    const double scale = std::sin(max_tilt_rad) / horizontal;
    limited.x() = axis.x() * scale;
    limited.y() = axis.y() * scale;
  }
  const AttitudeFromForce a = attitude_from_force_yaw_frame(limited);
  roll_rad = a.roll_rad;
  pitch_rad = a.pitch_rad;
  return true;
}

/// True for a finite proper rotation about N's z axis (yaw-only or identity
/// reference switch), to 1e-9.
inline bool is_yaw_rotation(const Eigen::Matrix3d& r) {
  if (!r.allFinite()) return false;
  constexpr double kTol = 1e-9;
  if (std::abs(r(2, 2) - 1.0) > kTol || std::abs(r(0, 2)) > kTol || std::abs(r(1, 2)) > kTol ||
      std::abs(r(2, 0)) > kTol || std::abs(r(2, 1)) > kTol) {
    return false;
  }
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > kTol) return false;
  return r.determinant() > 0.0;
}

/// Yaw of a rotation about z (atan2 of its first column).
inline double yaw_of_rotation(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

}  // namespace navbox::control
