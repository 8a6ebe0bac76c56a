// The filter's initial estimate: the truth plus an error drawn from the
// initial covariance, so that the run starts consistent.
#pragma once

#include <random>

#include "sim/world/truth_state.hpp"
#include "rt_core/estimation/lr_ins.hpp"

namespace navbox::sim {

inline estimation::DirectState<double> initial_estimate(const TruthState& truth,
                                                        const estimation::InitialSigmas& s,
                                                        std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  auto draw = [&](double sigma) -> Eigen::Vector3d {
    const double a = n(rng), b = n(rng), c = n(rng);
    return Eigen::Vector3d(a, b, c) * sigma;
  };
  estimation::DirectState<double> x;
  x.p_nav_body_m = truth.p_nav_body_m + draw(s.pos_m);
  x.v_nav_body_mps = truth.v_nav_body_mps + draw(s.vel_mps);
  x.q_nav_body = (math::quat_from_rotation_vector<double>(draw(s.att_rad)) * truth.q_nav_body).normalized();
  // Biases start at zero: the simulated IMU draws its biases from the same sigmas.
  return x;
}

}  // namespace navbox::sim
