// Noise parameters of the simulated IMU, as continuous-time densities.
//
// Model per axis, sampled at rate r with period dt = 1/r:
//   measured_k = true_k + b_k + n_k,  n_k ~ N(0, (density · sqrt(r))²)
//   b_k = b_{k-1} + w_k,              w_k ~ N(0, (bias_rw · sqrt(dt))²)
//   b_0 ~ N(0, bias_init_sigma²)
// so the per-sample white-noise std is density · sqrt(rate).
#pragma once

namespace navbox::sim {

struct ImuNoise {
  double gyro_noise_density_radps_per_rthz = 0.0;  ///< rad/s/√Hz (= rad/√s)
  double accel_noise_density_mps2_per_rthz = 0.0;  ///< m/s²/√Hz (= m/s/√s)
  double gyro_bias_rw_radps_per_rts = 0.0;         ///< rad/s/√s
  double accel_bias_rw_mps2_per_rts = 0.0;         ///< m/s²/√s
  double gyro_bias_init_sigma_radps = 0.0;
  double accel_bias_init_sigma_mps2 = 0.0;

  /// ADIS16407 (the thesis' IMU family; Paper 3 §5.1 "noise parameters
  /// available from the datasheet of our real IMU"). See imu_noise.cpp.
  static ImuNoise adis16407();
  /// ADIS16470 (the rpi-cm4 board's IMU). See imu_noise.cpp.
  static ImuNoise adis16470();

  /// Paper 4 Table 1 (24 h simulation): per-sample std at 180 Hz converted to
  /// densities, with a small bias random walk. See imu_noise.cpp.
  static ImuNoise paper4_table1();

  /// No noise and no bias: the IMU reports the truth.
  static ImuNoise none() { return {}; }
};

}  // namespace navbox::sim
