// Gaussian noise on a 6-D pose measurement in the measuring frame C, the
// convention of the LR-INS measurement models (Paper 3 eq. 44, Paper 4 eq. 18):
//   p̃ = p + n_p,   C̃ = Exp(n_att) C   (left perturbation, n_att in C)
//   n = (n_p, n_att) ~ N(0, diag(σ_p², σ_p², σ_p², σ_att², σ_att², σ_att²))
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rt_core/math/rotation.hpp"

namespace navbox::sim {

inline Eigen::Matrix<double, 6, 6> pose_covariance(double sigma_pos_m, double sigma_att_rad) {
  Eigen::Matrix<double, 6, 1> d;
  d << sigma_pos_m * sigma_pos_m, sigma_pos_m * sigma_pos_m, sigma_pos_m * sigma_pos_m,
      sigma_att_rad * sigma_att_rad, sigma_att_rad * sigma_att_rad, sigma_att_rad * sigma_att_rad;
  return d.asDiagonal();
}

/// Perturb (p, q) in place with the convention above.
/// unit_normal(rng) must return N(0, 1) variates (UnitNormal, std::normal_distribution).
template <typename Rng, typename Normal>
void perturb_pose(Eigen::Vector3d& p, Eigen::Quaterniond& q, double sigma_pos_m,
                  double sigma_att_rad, Rng& rng, Normal& unit_normal) {
  double n[6];
  for (double& x : n) x = unit_normal(rng);
  p += sigma_pos_m * Eigen::Vector3d(n[0], n[1], n[2]);
  const Eigen::Vector3d n_att = sigma_att_rad * Eigen::Vector3d(n[3], n[4], n[5]);
  q = (math::quat_from_rotation_vector(n_att) * q).normalized();
}

}  // namespace navbox::sim
