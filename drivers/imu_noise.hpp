// The noise of an IMU part as its data sheet gives it, converted to the
// continuous-time densities a filter and a simulation use. Each IMU driver's
// folder has its part's figures (adis16407_noise.hpp, adis16470_noise.hpp).
//
// Model per axis, sampled at rate r with period dt = 1/r:
//   measured_k = true_k + b_k + n_k,  n_k ~ N(0, (density · sqrt(r))²)
//   b_k = b_{k-1} + w_k,              w_k ~ N(0, (bias_rw · sqrt(dt))²)
//   b_0 ~ N(0, bias_init_sigma²)
// so the per-sample white-noise std is density · sqrt(rate).
#pragma once

#include <numbers>

namespace navbox::drivers {

/// The units data sheets give noise in.
namespace datasheet_units {
inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kStandardGravity_mps2 = 9.80665;  ///< data-sheet "g"
inline constexpr double kSqrtSecondsPerHour = 60.0;       ///< √3600 s
}  // namespace datasheet_units

struct ImuNoise {
  double gyro_noise_density_radps_per_rthz = 0.0;  ///< rad/s/√Hz (= rad/√s)
  double accel_noise_density_mps2_per_rthz = 0.0;  ///< m/s²/√Hz (= m/s/√s)
  double gyro_bias_rw_radps_per_rts = 0.0;         ///< rad/s/√s
  double accel_bias_rw_mps2_per_rts = 0.0;         ///< m/s²/√s
  double gyro_bias_init_sigma_radps = 0.0;         ///< after the start-up bias calibration
  double accel_bias_init_sigma_mps2 = 0.0;
};

}  // namespace navbox::drivers
