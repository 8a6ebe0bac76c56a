#include "sim/world/imu_noise.hpp"

#include <cmath>
#include <numbers>

#include "drivers/adis16470/adis16470_noise.hpp"
#include "drivers/adis164xx/adis16407_noise.hpp"

namespace navbox::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace

ImuNoise ImuNoise::adis16407() { return {drivers::adis16407_noise()}; }

ImuNoise ImuNoise::adis16470() { return {drivers::adis16470_noise()}; }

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
