// Aerodynamic forces on the quadrotor, in the body frame, from the
// air-relative velocity v_air_B = C_nav_bodyᵀ (v_nav − w_nav) (the wind enters
// here and nowhere else):
//  * rotor drag (blade flapping + induced drag), linear in the body-horizontal
//    air-relative velocity and proportional to rotor speed:
//      F_r = −m d_r s (v_x, v_y, 0)_air,  s = ¼ Σ_i √(T_i / T_hover,i)
//    (T ∝ ω², so s is the mean rotor speed relative to hover; s = 1 in hover,
//    0 with stopped rotors);
//  * parasitic body drag, quadratic: F_b = −½ ρ |v_air| (C_dA ⊙ v_air).
// Parameters and sources: quadrotor_parameters.hpp.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "sim/vehicle/quadrotor_parameters.hpp"

namespace navbox::sim {

/// s = ¼ Σ √(T_i / T_hover,i) of the rotor thrusts [N].
inline double rotor_speed_ratio(const QuadrotorParameters& p, const Eigen::Vector4d& thrust_n) {
  const double hover_per_rotor_n = 0.25 * p.weight_n();
  double s = 0.0;
  for (int i = 0; i < 4; ++i) s += std::sqrt(std::max(thrust_n[i], 0.0) / hover_per_rotor_n);
  return 0.25 * s;
}

inline Eigen::Vector3d rotor_drag_body_n(const QuadrotorParameters& p, double rotor_speed_ratio,
                                         const Eigen::Vector3d& v_air_body_mps) {
  const double c = -p.mass_kg * p.rotor_drag_per_s * rotor_speed_ratio;
  return Eigen::Vector3d(c * v_air_body_mps.x(), c * v_air_body_mps.y(), 0.0);
}

inline Eigen::Vector3d body_drag_body_n(const QuadrotorParameters& p,
                                        const Eigen::Vector3d& v_air_body_mps) {
  const double q = -0.5 * p.air_density_kgpm3 * v_air_body_mps.norm();
  return q * p.body_drag_area_m2.cwiseProduct(v_air_body_mps);
}

}  // namespace navbox::sim
