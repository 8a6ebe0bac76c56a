#include "sim/vehicle/attitude_autopilot.hpp"

#include <algorithm>
#include <cmath>

namespace navbox::sim {
namespace {

bool pos(double x) { return std::isfinite(x) && x > 0.0; }
bool nonneg(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace

bool AttitudeAutopilotGains::valid() const {
  return nonneg(roll_pitch_kp_per_s2) && nonneg(roll_pitch_kd_per_s) && nonneg(yaw_rate_kp_per_s) &&
         pos(max_tilt_rad) && max_tilt_rad < 1.5 && pos(max_yaw_rate_radps);
}

AttitudeAutopilot::AttitudeAutopilot(const AttitudeAutopilotOptions& options,
                                     const QuadrotorParameters& vehicle, double rate_hz,
                                     const Eigen::Quaterniond& q_nav_body_initial,
                                     std::uint64_t seed)
    : gains_(options.gains.valid() ? options.gains : AttitudeAutopilotGains{}),
      gains_valid_(options.gains.valid()),
      inertia_kgm2_(vehicle.inertia_kgm2),
      max_thrust_n_(vehicle.max_thrust_n),
      dt_s_(1.0 / rate_hz),
      imu_(options.imu, rate_hz, seed),
      filter_(options.filter),
      mixer_(vehicle.arm_length_m, vehicle.yaw_moment_per_thrust_m, vehicle.motor_max_thrust_n()) {
  // C_nav_A = C_nav_B C_A_Bᵀ: its IMU frame's attitude, converged at power-up.
  const Eigen::Quaterniond q_ap_body(imu_.c_ap_body());
  filter_.reset(q_nav_body_initial * q_ap_body.conjugate());
  euler_estimate_ = filter_.euler();
}

control::AttitudeThrustCommand AttitudeAutopilot::sanitize(
    const control::AttitudeThrustCommand& c) {
  if (!std::isfinite(c.roll_rad) || !std::isfinite(c.pitch_rad) ||
      !std::isfinite(c.yaw_rate_radps) || !std::isfinite(c.thrust_fraction)) {
    ++counters_.non_finite_commands;
    return command_;
  }
  control::AttitudeThrustCommand out;
  out.roll_rad = std::clamp(c.roll_rad, -gains_.max_tilt_rad, gains_.max_tilt_rad);
  out.pitch_rad = std::clamp(c.pitch_rad, -gains_.max_tilt_rad, gains_.max_tilt_rad);
  out.yaw_rate_radps =
      std::clamp(c.yaw_rate_radps, -gains_.max_yaw_rate_radps, gains_.max_yaw_rate_radps);
  out.thrust_fraction = std::clamp(c.thrust_fraction, 0.0, 1.0);
  if (out.roll_rad != c.roll_rad || out.pitch_rad != c.pitch_rad ||
      out.yaw_rate_radps != c.yaw_rate_radps || out.thrust_fraction != c.thrust_fraction) {
    ++counters_.clamped_commands;
  }
  return out;
}

const Eigen::Vector4d& AttitudeAutopilot::update(const control::AttitudeThrustCommand& command,
                                                 const HeldImuSignals& last_tick) {
  ++counters_.cycles;
  command_ = sanitize(command);

  imu_sample_ = imu_.measure(last_tick.omega_body_radps, last_tick.f_body_mps2);
  filter_.update(imu_sample_, dt_s_);
  euler_estimate_ = filter_.euler();

  const Eigen::Vector3d& rate = imu_sample_.gyro_radps;
  const double kp = gains_.roll_pitch_kp_per_s2, kd = gains_.roll_pitch_kd_per_s;
  const double e_roll = control::wrap_pi(command_.roll_rad - euler_estimate_.roll_rad);
  const double e_pitch = control::wrap_pi(command_.pitch_rad - euler_estimate_.pitch_rad);
  torque_demand_nm_.x() = inertia_kgm2_.x() * (kp * e_roll - kd * rate.x());
  torque_demand_nm_.y() = inertia_kgm2_.y() * (kp * e_pitch - kd * rate.y());
  torque_demand_nm_.z() =
      inertia_kgm2_.z() * gains_.yaw_rate_kp_per_s * (command_.yaw_rate_radps - rate.z());
  collective_demand_n_ = command_.thrust_fraction * max_thrust_n_;

  motor_command_n_ = mixer_.mix(collective_demand_n_, torque_demand_nm_, &saturation_);
  if (saturation_.any()) ++counters_.mixer_saturated;
  if (saturation_.yaw_scaled) ++counters_.yaw_limited;
  return motor_command_n_;
}

}  // namespace navbox::sim
