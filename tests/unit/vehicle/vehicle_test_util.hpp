// Helpers of the simulated-vehicle tests: option sets, Euler angles of the
// truth, and a position hold on the truth (a test stand-in for the real
// position controller, so the autopilot and the physics can be exercised in
// a hover; it uses the control_types conventions: thrust along body z,
// Z-Y-X Euler command).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/vehicle/simulated_quadrotor.hpp"
#include "sim/world/gravity.hpp"
#include "rt_core/control/control_types.hpp"

namespace navbox::sim::test {

/// Released at rest at height z_m with the rotors at hover; the autopilot's
/// IMU ideal unless told otherwise.
inline SimulatedQuadrotorOptions airborne_options(double z_m = 10.0, bool ideal_imu = true) {
  SimulatedQuadrotorOptions o;
  o.initial_p_nav_m = Eigen::Vector3d(0.0, 0.0, z_m);
  o.initial_rotor_hover_fraction = 1.0;
  if (ideal_imu) o.autopilot.imu = AutopilotImuOptions::ideal();
  return o;
}

inline control::AttitudeThrustCommand command(double roll_rad, double pitch_rad,
                                              double yaw_rate_radps, double thrust_fraction) {
  control::AttitudeThrustCommand c;
  c.roll_rad = roll_rad;
  c.pitch_rad = pitch_rad;
  c.yaw_rate_radps = yaw_rate_radps;
  c.thrust_fraction = thrust_fraction;
  return c;
}

inline control::EulerZyx euler_of(const Eigen::Quaterniond& q) {
  return control::euler_zyx(q.toRotationMatrix());
}

/// Angle between the body z axis and N's z axis [rad].
inline double tilt_rad(const Eigen::Quaterniond& q_nav_body) {
  const Eigen::Vector3d z = q_nav_body * Eigen::Vector3d::UnitZ();
  return std::atan2(z.head<2>().norm(), z.z());
}

/// PD position hold on the true state: a_d = Kp (p_ref − p) − Kd v, thrust
/// vector m (a_d − g) → roll, pitch (yaw frame), collective fraction, P on yaw.
class TruthHoverHold {
 public:
  TruthHoverHold(const QuadrotorParameters& vehicle, const Eigen::Vector3d& p_ref_nav_m,
                 double kp_per_s2 = 4.0, double kd_per_s = 3.0)
      : vehicle_(vehicle), p_ref_(p_ref_nav_m), kp_(kp_per_s2), kd_(kd_per_s) {}

  control::AttitudeThrustCommand operator()(const TruthState& s) const {
    const Eigen::Vector3d a_d = kp_ * (p_ref_ - s.p_nav_body_m) - kd_ * s.v_nav_body_mps;
    const Eigen::Vector3d f_nav = vehicle_.mass_kg * (a_d - g_nav_mps2());
    const control::EulerZyx e = euler_of(s.q_nav_body);
    const double cy = std::cos(e.yaw_rad), sy = std::sin(e.yaw_rad);
    const Eigen::Vector3d f_yaw(cy * f_nav.x() + sy * f_nav.y(), -sy * f_nav.x() + cy * f_nav.y(),
                                f_nav.z());
    const Eigen::Vector3d u = f_yaw.normalized();
    // z_body = (sθ cφ, −sφ, cθ cφ) in the yaw frame (control_types.hpp).
    return command(std::asin(std::clamp(-u.y(), -1.0, 1.0)), std::atan2(u.x(), u.z()),
                   -1.0 * control::wrap_pi(e.yaw_rad), f_nav.norm() / vehicle_.max_thrust_n);
  }

 private:
  QuadrotorParameters vehicle_;
  Eigen::Vector3d p_ref_;
  double kp_, kd_;
};

}  // namespace navbox::sim::test
