#include "sim/vehicle/complementary_attitude_filter.hpp"

#include <cmath>

#include "sim/world/gravity.hpp"
#include "rt_core/math/rotation.hpp"

namespace navbox::sim {

bool ComplementaryFilterOptions::valid() const {
  return std::isfinite(accel_gain_per_s) && accel_gain_per_s >= 0.0 && accel_gain_per_s < 100.0 &&
         std::isfinite(accel_gate_fraction) && accel_gate_fraction >= 0.0;
}

ComplementaryAttitudeFilter::ComplementaryAttitudeFilter(const ComplementaryFilterOptions& options)
    : options_(options.valid() ? options : ComplementaryFilterOptions{}),
      options_valid_(options.valid()) {}

void ComplementaryAttitudeFilter::reset(const Eigen::Quaterniond& q_nav_ap) {
  q_nav_ap_ = q_nav_ap.normalized();
}

void ComplementaryAttitudeFilter::update(const AutopilotImuSample& sample, double dt_s) {
  if (!sample.gyro_radps.allFinite() || !sample.accel_mps2.allFinite() || !std::isfinite(dt_s) ||
      dt_s <= 0.0) {
    ++samples_skipped_;
    return;
  }
  Eigen::Vector3d omega = sample.gyro_radps;
  const double a_norm = sample.accel_mps2.norm();
  if (std::abs(a_norm - kGravity_mps2) <= options_.accel_gate_fraction * kGravity_mps2 &&
      a_norm > 0.0) {
    const Eigen::Vector3d u_meas = sample.accel_mps2 / a_norm;
    const Eigen::Vector3d u_est = q_nav_ap_.conjugate() * Eigen::Vector3d::UnitZ();
    omega += options_.accel_gain_per_s * u_meas.cross(u_est);
  } else {
    ++accel_gated_;
  }
  q_nav_ap_ = (q_nav_ap_ * math::quat_from_rotation_vector<double>(omega * dt_s)).normalized();
}

}  // namespace navbox::sim
