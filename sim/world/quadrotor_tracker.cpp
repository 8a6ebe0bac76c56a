#include "sim/world/quadrotor_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "rt_core/math/rotation.hpp"

namespace navbox::sim {

Eigen::Quaterniond attitude_from_thrust_and_yaw(const Eigen::Vector3d& thrust_dir_nav,
                                                double yaw_rad) {
  const Eigen::Vector3d x_c(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d y_d = thrust_dir_nav.cross(x_c).normalized();
  const Eigen::Vector3d x_d = y_d.cross(thrust_dir_nav);
  Eigen::Matrix3d c_nav_desired;
  c_nav_desired.col(0) = x_d;
  c_nav_desired.col(1) = y_d;
  c_nav_desired.col(2) = thrust_dir_nav;
  return Eigen::Quaterniond(c_nav_desired).normalized();
}

HeldImuSignals QuadrotorTracker::command(const TruthState& s, const TrackingReference& ref,
                                         double dt_s) {
  const QuadrotorTrackerGains& k = gains_;
  const Eigen::Vector3d g = g_nav_mps2();

  // Desired acceleration with saturation.
  Eigen::Vector3d a_d = ref.a_nav_mps2 + k.kp_per_s2 * (ref.p_nav_m - s.p_nav_body_m) +
                        k.kd_per_s * (ref.v_nav_mps - s.v_nav_body_mps);
  const double speed = s.v_nav_body_mps.norm();
  if (speed > k.speed_guard_mps) {
    a_d -= (k.speed_guard_gain_per_s * (speed - k.speed_guard_mps) / speed) * s.v_nav_body_mps;
  }
  const double a_h = a_d.head<2>().norm();
  if (a_h > k.max_horizontal_accel_mps2) a_d.head<2>() *= k.max_horizontal_accel_mps2 / a_h;
  a_d.z() = std::clamp(a_d.z(), -k.max_down_accel_mps2, k.max_up_accel_mps2);

  // Thrust vector, tilt limited.
  Eigen::Vector3d thrust_nav = a_d - g;
  if (k.max_tilt_rad != cached_tilt_rad_) {
    cached_tilt_rad_ = k.max_tilt_rad;
    cached_tan_tilt_ = std::tan(k.max_tilt_rad);
  }
  const double max_h = thrust_nav.z() * cached_tan_tilt_;
  const double t_h = thrust_nav.head<2>().norm();
  if (t_h > max_h) thrust_nav.head<2>() *= max_h / t_h;
  const Eigen::Vector3d z_d = thrust_nav.normalized();

  const Eigen::Quaterniond q_nav_desired = attitude_from_thrust_and_yaw(z_d, ref.yaw_rad);
  const Eigen::Quaterniond q_body_desired = s.q_nav_body.conjugate() * q_nav_desired;

  Eigen::Vector3d omega = k.attitude_gain_per_s * math::rotation_vector_from_quat(q_body_desired);
  if (have_prev_) {
    const Eigen::Vector3d omega_desired = math::rotation_vector_from_quat(Eigen::Quaterniond(
                                              q_nav_desired_prev_.conjugate() * q_nav_desired)) /
                                          dt_s;
    omega += q_body_desired * omega_desired;
  }
  q_nav_desired_prev_ = q_nav_desired;
  have_prev_ = true;
  const double rate = omega.norm();
  if (rate > k.max_rate_radps) omega *= k.max_rate_radps / rate;

  const Eigen::Vector3d body_z_nav = s.q_nav_body * Eigen::Vector3d::UnitZ();
  const double thrust =
      std::clamp(thrust_nav.dot(body_z_nav), k.min_thrust_mps2, k.max_thrust_mps2);
  return HeldImuSignals{omega, Eigen::Vector3d(0.0, 0.0, thrust)};
}

}  // namespace navbox::sim
