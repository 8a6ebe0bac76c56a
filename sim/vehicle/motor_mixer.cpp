#include "sim/vehicle/motor_mixer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace navbox::sim {

XMixer::XMixer(double arm_length_m, double yaw_moment_per_thrust_m, double motor_max_thrust_n)
    : d_m_(arm_length_m / std::numbers::sqrt2),
      k_m_(yaw_moment_per_thrust_m),
      motor_max_n_(motor_max_thrust_n) {}

Eigen::Vector4d XMixer::mix(double collective_n, const Eigen::Vector3d& torque_body_nm,
                            MixerSaturation* saturation) const {
  MixerSaturation sat;
  const double top = motor_max_n_;
  const double t = std::isfinite(collective_n) ? collective_n : 0.0;
  const Eigen::Vector3d tau = torque_body_nm.allFinite() ? torque_body_nm : Eigen::Vector3d::Zero();

  double base = std::clamp(0.25 * t, 0.0, top);
  Eigen::Vector4d rp, yaw;
  for (int i = 0; i < 4; ++i) {
    const auto u = static_cast<std::size_t>(i);
    rp[i] = (kRollSign[u] * tau.x() + kPitchSign[u] * tau.y()) / (4.0 * d_m_);
    yaw[i] = kYawSign[u] * tau.z() / (4.0 * k_m_);
  }

  // 1. A differential wider than one motor's range cannot be had at all.
  const double spread = rp.maxCoeff() - rp.minCoeff();
  if (spread > top) {
    rp *= top / spread;
    sat.roll_pitch_scaled = true;
  }
  // 2. Top: give up collective for roll/pitch.
  if (base + rp.maxCoeff() > top) {
    base = top - rp.maxCoeff();
    sat.collective_reduced = true;
  }
  // 3. Bottom: never add collective; scale roll/pitch to what is left.
  const double lowest = base + rp.minCoeff();
  if (lowest < 0.0) {
    rp *= base / (base - lowest);  // base − lowest = −min(rp) > 0
    sat.roll_pitch_scaled = true;
  }
  // 4. Yaw: the largest fraction that keeps every motor in range.
  double lambda = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double m = base + rp[i];
    if (yaw[i] > 0.0) lambda = std::min(lambda, (top - m) / yaw[i]);
    if (yaw[i] < 0.0) lambda = std::min(lambda, m / -yaw[i]);
  }
  lambda = std::max(lambda, 0.0);
  sat.yaw_fraction = lambda;
  sat.yaw_scaled = lambda < 1.0;

  Eigen::Vector4d out;
  for (int i = 0; i < 4; ++i) out[i] = std::clamp(base + rp[i] + lambda * yaw[i], 0.0, top);
  if (saturation != nullptr) *saturation = sat;
  return out;
}

Eigen::Vector4d XMixer::wrench(const Eigen::Vector4d& thrust_n) const {
  Eigen::Vector4d w = Eigen::Vector4d::Zero();
  for (int i = 0; i < 4; ++i) {
    const auto u = static_cast<std::size_t>(i);
    w[0] += thrust_n[i];
    w[1] += kRollSign[u] * d_m_ * thrust_n[i];
    w[2] += kPitchSign[u] * d_m_ * thrust_n[i];
    w[3] += kYawSign[u] * k_m_ * thrust_n[i];
  }
  return w;
}

}  // namespace navbox::sim
