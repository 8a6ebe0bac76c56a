#include "sim/world/zoh_propagation.hpp"

#include <cmath>

#include "sim/world/gravity.hpp"
#include "rt_core/math/rotation.hpp"

namespace navbox::sim {
namespace {

struct GammaCoefficients {
  double a1, a2, a3;
};

GammaCoefficients gamma_coefficients(double theta) {
  const double t2 = theta * theta;
  if (theta < 0.1) {
    // Series to θ⁶: truncation below 1e-12 relative for θ < 0.1.
    const double t4 = t2 * t2, t6 = t4 * t2;
    return {0.5 - t2 / 24.0 + t4 / 720.0 - t6 / 40320.0,
            1.0 / 6.0 - t2 / 120.0 + t4 / 5040.0 - t6 / 362880.0,
            1.0 / 24.0 - t2 / 720.0 + t4 / 40320.0 - t6 / 3628800.0};
  }
  const double s = std::sin(theta), c = std::cos(theta);
  return {(1.0 - c) / t2, (theta - s) / (t2 * theta), (0.5 * t2 + c - 1.0) / (t2 * t2)};
}

}  // namespace

TruthState propagate_zoh(const TruthState& s0, const HeldImuSignals& held, std::int64_t dt_ns) {
  const double T = static_cast<double>(dt_ns) * 1e-9;
  const Eigen::Vector3d phi = held.omega_body_radps * T;
  const GammaCoefficients k = gamma_coefficients(phi.norm());
  const Eigen::Vector3d& f = held.f_body_mps2;
  const Eigen::Vector3d kf = phi.cross(f);
  const Eigen::Vector3d kkf = phi.cross(kf);
  const Eigen::Vector3d gamma1_f = f + k.a1 * kf + k.a2 * kkf;
  const Eigen::Vector3d gamma2_f = 0.5 * f + k.a2 * kf + k.a3 * kkf;

  const Eigen::Matrix3d c0 = s0.q_nav_body.toRotationMatrix();
  const Eigen::Vector3d g = g_nav_mps2();

  TruthState s1;
  s1.t_ns = s0.t_ns + dt_ns;
  s1.v_nav_body_mps = s0.v_nav_body_mps + T * (c0 * gamma1_f) + T * g;
  s1.p_nav_body_m =
      s0.p_nav_body_m + T * s0.v_nav_body_mps + (T * T) * (c0 * gamma2_f) + (0.5 * T * T) * g;
  s1.q_nav_body = (s0.q_nav_body * math::quat_from_rotation_vector(phi)).normalized();
  s1.omega_body_radps = held.omega_body_radps;
  s1.f_body_mps2 = f;
  s1.a_nav_body_mps2 = s1.q_nav_body * f + g;
  return s1;
}

TruthState truth_between(const TruthState& prev, const TruthState& now, std::int64_t t_ns) {
  if (t_ns >= now.t_ns) return now;
  if (t_ns <= prev.t_ns) return prev;
  const HeldImuSignals held{now.omega_body_radps, now.f_body_mps2};
  TruthState s = propagate_zoh(prev, held, t_ns - prev.t_ns);
  return s;
}

}  // namespace navbox::sim
