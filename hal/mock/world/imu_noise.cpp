#include "hal/mock/world/imu_noise.hpp"

#include <cmath>
#include <numbers>

namespace navbox::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kStandardGravity_mps2 = 9.80665;  // datasheet "g"
constexpr double kSqrtSecondsPerHour = 60.0;       // √3600 s

}  // namespace

ImuNoise ImuNoise::adis16407() {
  // ADIS16407 data sheet (Analog Devices, Rev. A, 2011), typical values:
  //   gyro  angle random walk        2.0 °/√h
  //   gyro  in-run bias stability    0.007 °/s (1σ, Allan minimum)
  //   accel velocity random walk     0.2 m/s/√h
  //   accel in-run bias stability    0.2 mg (1σ)
  // The same sheet lists rate/accel "noise density" (~0.044-0.05 °/s/√Hz,
  // ~0.5 mg/√Hz) measured on the raw 330 Hz output; the white-noise level a
  // filter sees is the random-walk figure (Allan deviation at 1 s), used here.
  //
  // Conversions:
  //   ARW 2.0 °/√h   → 2.0 · (π/180) / 60      = 5.818e-4 rad/s/√Hz
  //   VRW 0.2 m/s/√h → 0.2 / 60                = 3.333e-3 m/s²/√Hz
  //   bias random-walk density = in-run bias stability / √(100 s)
  //   (modelling assumption: the bias wanders by about its stability figure
  //    over ~100 s, the correlation time scale of the Allan minimum)
  //     gyro  0.007 °/s = 1.2217e-4 rad/s → 1.2217e-5 rad/s/√s
  //     accel 0.2 mg    = 1.9613e-3 m/s²  → 1.9613e-4 m/s²/√s
  //   initial bias (modelling assumption, not a datasheet figure: residual
  //   after the start-up bias calibration at standstill; the raw initial bias
  //   error of the sheet is ±3 °/s, ±50 mg):
  //     gyro  0.01 °/s = 1.745e-4 rad/s: what 10 s of standstill averaging
  //           leaves with the ARW above (5.818e-4 / sqrt(10 s) = 1.84e-4)
  //     accel 2 mg = 1.961e-2 m/s²
  ImuNoise n;
  n.gyro_noise_density_radps_per_rthz = 2.0 * kDegToRad / kSqrtSecondsPerHour;
  n.accel_noise_density_mps2_per_rthz = 0.2 / kSqrtSecondsPerHour;
  n.gyro_bias_rw_radps_per_rts = 0.007 * kDegToRad / std::sqrt(100.0);
  n.accel_bias_rw_mps2_per_rts = 0.2e-3 * kStandardGravity_mps2 / std::sqrt(100.0);
  n.gyro_bias_init_sigma_radps = 0.01 * kDegToRad;
  n.accel_bias_init_sigma_mps2 = 2e-3 * kStandardGravity_mps2;
  return n;
}

ImuNoise ImuNoise::adis16470() {
  // ADIS16470 data sheet (Analog Devices, Rev. C), typical values:
  //   gyro  angle random walk        0.34 °/√h
  //   gyro  in-run bias stability    8 °/h
  //   accel velocity random walk     0.037 m/s/√h
  //   accel in-run bias stability    13 µg
  // Converted as for the ADIS16407 above (the random-walk figures as white
  // noise, the bias stability reached over ~100 s as the bias random walk):
  //   ARW 0.34 °/√h    → 0.34 · (π/180) / 60 = 9.890e-5 rad/s/√Hz
  //   VRW 0.037 m/s/√h → 0.037 / 60          = 6.167e-4 m/s²/√Hz
  //   gyro  8 °/h = 3.879e-5 rad/s  → 3.879e-6 rad/s/√s
  //   accel 13 µg = 1.275e-4 m/s²   → 1.275e-5 m/s²/√s
  //   initial bias (modelling assumption, as above): gyro 0.002 °/s, what 10 s
  //   of standstill averaging leaves with this ARW (9.89e-5 / √10 = 3.1e-5
  //   rad/s = 0.0018 °/s); accel 2 mg, the levelling-limited residual.
  ImuNoise n;
  n.gyro_noise_density_radps_per_rthz = 0.34 * kDegToRad / kSqrtSecondsPerHour;
  n.accel_noise_density_mps2_per_rthz = 0.037 / kSqrtSecondsPerHour;
  n.gyro_bias_rw_radps_per_rts = 8.0 / 3600.0 * kDegToRad / std::sqrt(100.0);
  n.accel_bias_rw_mps2_per_rts = 13e-6 * kStandardGravity_mps2 / std::sqrt(100.0);
  n.gyro_bias_init_sigma_radps = 0.002 * kDegToRad;
  n.accel_bias_init_sigma_mps2 = 2e-3 * kStandardGravity_mps2;
  return n;
}

ImuNoise ImuNoise::paper4_table1() {
  // Paper 4 Table 1 (24 h simulation, IMU at 180 Hz):
  //   acceleration std. dev. 1e-2 m/s²  per sample → 1e-2 / √180 = 7.454e-4 m/s²/√Hz
  //   gyroscope    std. dev. 1e-3 °/s   per sample → 1.745e-5 rad/s / √180 = 1.301e-6 rad/s/√Hz
  // Paper 4 §4.1: "our simulation framework does not simulate variations in
  // the IMU sensor biases": no initial bias, and only a very small bias random
  // walk (1e-5 m/s²/√s, 1e-6 rad/s/√s) so that a filter with bias states has
  // something consistent to track.
  constexpr double rate_hz = 180.0;
  ImuNoise n;
  n.accel_noise_density_mps2_per_rthz = 1e-2 / std::sqrt(rate_hz);
  n.gyro_noise_density_radps_per_rthz = 1e-3 * kDegToRad / std::sqrt(rate_hz);
  n.accel_bias_rw_mps2_per_rts = 1e-5;
  n.gyro_bias_rw_radps_per_rts = 1e-6;
  n.gyro_bias_init_sigma_radps = 0.0;
  n.accel_bias_init_sigma_mps2 = 0.0;
  return n;
}

}  // namespace navbox::sim
