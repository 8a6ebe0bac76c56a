#include "sim/vehicle/autopilot_imu.hpp"

#include <cmath>

namespace navbox::sim {
namespace {

bool nonneg(double x) { return std::isfinite(x) && x >= 0.0; }
bool small_angle(double x) { return std::isfinite(x) && std::abs(x) < 0.5; }  // < ~29°

}  // namespace

bool AutopilotImuOptions::valid() const {
  return nonneg(gyro_noise_density_radps_per_rthz) && nonneg(accel_noise_density_mps2_per_rthz) &&
         nonneg(gyro_bias_sigma_radps) && small_angle(misalignment.roll_rad) &&
         small_angle(misalignment.pitch_rad) && small_angle(misalignment.yaw_rad);
}

AutopilotImu::AutopilotImu(const AutopilotImuOptions& options, double rate_hz, std::uint64_t seed)
    : options_(options.valid() ? options : AutopilotImuOptions{}),
      options_valid_(options.valid()),
      gyro_sigma_radps_(options_.gyro_noise_density_radps_per_rthz * std::sqrt(rate_hz)),
      accel_sigma_mps2_(options_.accel_noise_density_mps2_per_rthz * std::sqrt(rate_hz)),
      c_ap_body_(control::rotation_zyx(options_.misalignment)),
      rng_(seed) {
  gyro_bias_radps_ = gaussian3(options_.gyro_bias_sigma_radps);
}

Eigen::Vector3d AutopilotImu::gaussian3(double sigma) {
  if (sigma == 0.0) return Eigen::Vector3d::Zero();
  const double x = normal_(rng_), y = normal_(rng_), z = normal_(rng_);
  return sigma * Eigen::Vector3d(x, y, z);
}

AutopilotImuSample AutopilotImu::measure(const Eigen::Vector3d& omega_body_radps,
                                         const Eigen::Vector3d& f_body_mps2) {
  AutopilotImuSample s;
  s.gyro_radps = c_ap_body_ * omega_body_radps + gyro_bias_radps_ + gaussian3(gyro_sigma_radps_);
  s.accel_mps2 = c_ap_body_ * f_body_mps2 + gaussian3(accel_sigma_mps2_);
  return s;
}

}  // namespace navbox::sim
