#include "sim/world/imu_model.hpp"

#include <cmath>

namespace navbox::sim {

ImuModel::ImuModel(const ImuNoise& noise, double rate_hz, std::uint64_t seed)
    : noise_(noise),
      gyro_sigma_(noise.gyro_noise_density_radps_per_rthz * std::sqrt(rate_hz)),
      accel_sigma_(noise.accel_noise_density_mps2_per_rthz * std::sqrt(rate_hz)),
      gyro_bias_step_(noise.gyro_bias_rw_radps_per_rts / std::sqrt(rate_hz)),
      accel_bias_step_(noise.accel_bias_rw_mps2_per_rts / std::sqrt(rate_hz)),
      rng_(seed) {
  gyro_bias_radps_ = gaussian3(noise.gyro_bias_init_sigma_radps);
  accel_bias_mps2_ = gaussian3(noise.accel_bias_init_sigma_mps2);
}

Eigen::Vector3d ImuModel::gaussian3(double sigma) {
  if (sigma == 0.0) return Eigen::Vector3d::Zero();
  const double x = normal_(rng_), y = normal_(rng_), z = normal_(rng_);
  return sigma * Eigen::Vector3d(x, y, z);
}

estimation::ImuSample ImuModel::measure(const TruthState& truth) {
  gyro_bias_radps_ += gaussian3(gyro_bias_step_);
  accel_bias_mps2_ += gaussian3(accel_bias_step_);
  estimation::ImuSample sample;
  sample.t_ns = truth.t_ns;
  sample.omega_body_radps = truth.omega_body_radps + gyro_bias_radps_ + gaussian3(gyro_sigma_);
  sample.f_body_mps2 = truth.f_body_mps2 + accel_bias_mps2_ + gaussian3(accel_sigma_);
  return sample;
}

}  // namespace navbox::sim
