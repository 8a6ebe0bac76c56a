// Simulated IMU: the noise-free signals of the truth plus a random-walk bias
// and white noise (ImuNoise), one sample per truth tick. Deterministic from
// its seed. The true biases are exposed for evaluation.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "sim/world/imu_noise.hpp"
#include "sim/world/truth_state.hpp"
#include "sim/world/unit_normal.hpp"
#include "rt_core/estimation/inputs.hpp"

namespace navbox::sim {

class ImuModel {
 public:
  /// rate_hz: the sampling rate (the truth tick rate it is fed at).
  ImuModel(const ImuNoise& noise, double rate_hz, std::uint64_t seed);

  /// Sample stamped truth.t_ns: truth's held signals (over the tick that ended
  /// at t_ns) + bias + noise. Advances the bias random walk by one period.
  estimation::ImuSample measure(const TruthState& truth);

  /// Biases contained in the last sample.
  const Eigen::Vector3d& gyro_bias_radps() const { return gyro_bias_radps_; }
  const Eigen::Vector3d& accel_bias_mps2() const { return accel_bias_mps2_; }

  /// Per-sample white-noise standard deviations (density · sqrt(rate)).
  double gyro_sigma_radps() const { return gyro_sigma_; }
  double accel_sigma_mps2() const { return accel_sigma_; }
  const ImuNoise& noise() const { return noise_; }

 private:
  Eigen::Vector3d gaussian3(double sigma);

  ImuNoise noise_;
  double gyro_sigma_, accel_sigma_;          // white noise per sample
  double gyro_bias_step_, accel_bias_step_;  // bias random-walk step per sample
  std::mt19937_64 rng_;
  UnitNormal normal_;
  Eigen::Vector3d gyro_bias_radps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mps2_ = Eigen::Vector3d::Zero();
};

}  // namespace navbox::sim
