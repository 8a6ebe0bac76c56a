// The autopilot's own IMU (Paper 3 §4.5: the AscTec autopilot "uses its own
// IMU and attitude estimate"; Paper 2 Table 2: ADXRS610 gyroscopes, MXR9500M
// accelerometers), sampled at the autopilot rate on the vehicle's held IMU
// signals of the tick that just ended (ω_B, f_B of TruthState):
//   gyro_A  = C_A_B ω_B + b_g + n_g,   n_g ~ N(0, (density·√rate)²), b_g const
//   accel_A = C_A_B f_B + n_a
// C_A_B is the mounting of the autopilot board relative to the body (the
// navigation box IMU): `misalignment` are the Z-Y-X Euler angles of C_A_B,
// i.e. the body attitude the autopilot flies when it believes it is level —
// the constant error the position controller's roll/pitch integrators absorb
// (Paper 3 §4.5). b_g is the residual gyro bias after the autopilot's
// start-up calibration, drawn once from the seed.
//
// Defaults (per axis):
//   gyro noise 0.05 °/s/√Hz        ADXRS610 data sheet rate noise density
//   accel noise 0.2 mg/√Hz         modelling assumption of the order of the
//                                  MXR9500M thermal accelerometer
//   gyro bias σ 0.05 °/s           modelling assumption: residual after a
//                                  standstill calibration at power-up
//   misalignment roll 1°, pitch −0.5°  modelling assumption (~1°, board mount)
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <numbers>
#include <random>

#include "sim/world/unit_normal.hpp"
#include "rt_core/control/control_types.hpp"

namespace navbox::sim {

struct AutopilotImuOptions {
  double gyro_noise_density_radps_per_rthz = 0.05 * std::numbers::pi / 180.0;
  double accel_noise_density_mps2_per_rthz = 0.2e-3 * 9.80665;
  double gyro_bias_sigma_radps = 0.05 * std::numbers::pi / 180.0;
  control::EulerZyx misalignment{.roll_rad = 1.0 * std::numbers::pi / 180.0,
                                 .pitch_rad = -0.5 * std::numbers::pi / 180.0,
                                 .yaw_rad = 0.0};

  /// No noise, no bias, no misalignment: the autopilot sees the truth.
  static AutopilotImuOptions ideal() {
    AutopilotImuOptions o;
    o.gyro_noise_density_radps_per_rthz = 0.0;
    o.accel_noise_density_mps2_per_rthz = 0.0;
    o.gyro_bias_sigma_radps = 0.0;
    o.misalignment = {};
    return o;
  }
  [[nodiscard]] bool valid() const;
};

/// One sample in the autopilot IMU frame A.
struct AutopilotImuSample {
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
};

class AutopilotImu {
 public:
  /// Invalid options (negative or non-finite figures) fall back to the
  /// defaults; options_valid() then reports false.
  AutopilotImu(const AutopilotImuOptions& options, double rate_hz, std::uint64_t seed);

  AutopilotImuSample measure(const Eigen::Vector3d& omega_body_radps,
                             const Eigen::Vector3d& f_body_mps2);

  [[nodiscard]] const Eigen::Vector3d& gyro_bias_radps() const { return gyro_bias_radps_; }
  /// C_A_B: body vectors into the autopilot IMU frame.
  [[nodiscard]] const Eigen::Matrix3d& c_ap_body() const { return c_ap_body_; }
  [[nodiscard]] const AutopilotImuOptions& options() const { return options_; }
  [[nodiscard]] bool options_valid() const { return options_valid_; }

 private:
  Eigen::Vector3d gaussian3(double sigma);

  AutopilotImuOptions options_;
  bool options_valid_;
  double gyro_sigma_radps_;
  double accel_sigma_mps2_;
  Eigen::Matrix3d c_ap_body_;
  std::mt19937_64 rng_;
  UnitNormal normal_;
  Eigen::Vector3d gyro_bias_radps_ = Eigen::Vector3d::Zero();
};

}  // namespace navbox::sim
