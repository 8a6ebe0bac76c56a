// The attitude autopilot behind the CAN link (Paper 3 §4.5: "Attitude
// stabilization and control is achieved by the Asctec Autopilot board using a
// PD Euler angle controller, which uses its own IMU and attitude estimate";
// Paper 2 §2.2: "a PD attitude controller in a 1 kHz control loop"). Each
// cycle, on the command u = [φ_d, θ_d, r_d, T] (control::AttitudeThrustCommand):
//   1. sample its own IMU (autopilot_imu.hpp) on the held signals of the tick
//      that just ended, update its complementary filter
//      (complementary_attitude_filter.hpp) → Euler estimate (φ̂, θ̂) (Z-Y-X);
//   2. PD on Euler roll and pitch, D on the measured body rate, P on yaw rate:
//        τx = Jx (Kp (φ_d − φ̂) − Kd p_meas)
//        τy = Jy (Kp (θ_d − θ̂) − Kd q_meas)
//        τz = Jz  Kr (r_d − r_meas)
//      collective thrust T·max_thrust (no tilt compensation: the position
//      controller sends the thrust it wants along body z);
//   3. mix to four rotor thrust commands with saturation (motor_mixer.hpp).
// No integrator: the PD cannot track perfectly and accepts no rate
// feed-forward, and its own estimate differs from the fusion's — what the
// thesis' roll/pitch integrators compensate.
//
// Gains: Kp = 300 1/s², Kd = 28 1/s (ωn = 17.3 rad/s, ζ = 0.81 for the rigid
// body alone; with the 30 ms motor lag, τm s³ + s² + Kd s + Kp has its roots
// at −15.2 and −9.1 ± 24.0i: a 0.2 rad roll step rises (10–90 %) in ~0.1 s
// with a few percent overshoot and stays within 5 % after ~0.35 s; measured
// figures in the README), Kr = 5 1/s. Command limits are the protocol's
// ranges (drivers/autopilot_can/PROTOCOL.md): |φ|, |θ| ≤ 0.785 rad,
// |r| ≤ 3.14 rad/s, T ∈ [0, 1]. A command with a non-finite field is
// replaced by the previous command (counted); out-of-range fields are
// clamped (counted).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "sim/vehicle/autopilot_imu.hpp"
#include "sim/vehicle/complementary_attitude_filter.hpp"
#include "sim/vehicle/motor_mixer.hpp"
#include "sim/vehicle/quadrotor_parameters.hpp"
#include "sim/world/truth_state.hpp"
#include "rt_core/control/control_types.hpp"

namespace navbox::sim {

struct AttitudeAutopilotGains {
  double roll_pitch_kp_per_s2 = 300.0;
  double roll_pitch_kd_per_s = 28.0;
  double yaw_rate_kp_per_s = 5.0;
  double max_tilt_rad = 0.785;
  double max_yaw_rate_radps = 3.14;
  [[nodiscard]] bool valid() const;
};

struct AttitudeAutopilotOptions {
  AttitudeAutopilotGains gains;
  AutopilotImuOptions imu;
  ComplementaryFilterOptions filter;
};

struct AttitudeAutopilotCounters {
  std::uint64_t cycles = 0;
  std::uint64_t non_finite_commands = 0;  ///< replaced by the previous command
  std::uint64_t clamped_commands = 0;     ///< some field out of range, clamped
  std::uint64_t mixer_saturated = 0;      ///< cycles with any mixer limit hit
  std::uint64_t yaw_limited = 0;          ///< cycles with yaw authority cut
};

class AttitudeAutopilot {
 public:
  /// q_nav_body_initial: the vehicle's attitude at power-up (the filter starts
  /// converged on it). Invalid gains fall back to the defaults
  /// (options_valid() false).
  AttitudeAutopilot(const AttitudeAutopilotOptions& options, const QuadrotorParameters& vehicle,
                    double rate_hz, const Eigen::Quaterniond& q_nav_body_initial,
                    std::uint64_t seed);

  /// One 1 kHz cycle: the rotor thrust commands [N] for the coming tick.
  const Eigen::Vector4d& update(const control::AttitudeThrustCommand& command,
                                const HeldImuSignals& last_tick);

  /// Its own attitude estimate (of its IMU frame, which it takes for the body).
  [[nodiscard]] const Eigen::Quaterniond& q_nav_estimate() const { return filter_.q_nav_ap(); }
  [[nodiscard]] const control::EulerZyx& euler_estimate() const { return euler_estimate_; }
  /// The command flown in the last cycle (after the NaN hold and clamping).
  [[nodiscard]] const control::AttitudeThrustCommand& command() const { return command_; }
  [[nodiscard]] const Eigen::Vector3d& torque_demand_nm() const { return torque_demand_nm_; }
  [[nodiscard]] double collective_demand_n() const { return collective_demand_n_; }
  [[nodiscard]] const Eigen::Vector4d& motor_command_n() const { return motor_command_n_; }
  [[nodiscard]] const MixerSaturation& last_saturation() const { return saturation_; }
  [[nodiscard]] const AutopilotImuSample& last_imu_sample() const { return imu_sample_; }
  [[nodiscard]] const AutopilotImu& imu() const { return imu_; }
  [[nodiscard]] const ComplementaryAttitudeFilter& filter() const { return filter_; }
  [[nodiscard]] const XMixer& mixer() const { return mixer_; }
  [[nodiscard]] const AttitudeAutopilotGains& gains() const { return gains_; }
  [[nodiscard]] const AttitudeAutopilotCounters& counters() const { return counters_; }
  [[nodiscard]] bool options_valid() const {
    return gains_valid_ && imu_.options_valid() && filter_.options_valid();
  }

 private:
  control::AttitudeThrustCommand sanitize(const control::AttitudeThrustCommand& c);

  AttitudeAutopilotGains gains_;
  bool gains_valid_;
  Eigen::Vector3d inertia_kgm2_;
  double max_thrust_n_;
  double dt_s_;
  AutopilotImu imu_;
  ComplementaryAttitudeFilter filter_;
  XMixer mixer_;
  control::AttitudeThrustCommand command_{};
  control::EulerZyx euler_estimate_{};
  AutopilotImuSample imu_sample_{};
  Eigen::Vector3d torque_demand_nm_ = Eigen::Vector3d::Zero();
  double collective_demand_n_ = 0.0;
  Eigen::Vector4d motor_command_n_ = Eigen::Vector4d::Zero();
  MixerSaturation saturation_{};
  AttitudeAutopilotCounters counters_{};
};

}  // namespace navbox::sim
