// The airframe behind the simulated autopilot: an AscTec Pelican-class X
// quadrotor carrying the navigation box (thesis §3.1: the Pelican2 with the
// ~740 g MoPeD; Paper 3 §5.4: "the quadrotor has a diameter of 0.77 m").
//
// Body frame B: x forward, y left, z up (thrust along +z), origin at the
// centre of mass = the IMU of the navigation box. Motors in X configuration
// (see motor_mixer.hpp for positions and spin directions).
//
// Figures and where they come from:
//  * mass 1.7 kg and full collective thrust 2·m·g: the controller's model
//    (control::VehicleParameters) and SimulatedAutopilotOptions::
//    hover_thrust_fraction = 0.5. Hover is at thrust fraction 0.5.
//  * arm length 0.258 m: tip to tip over two diagonal props = 2·0.258 m +
//    one 10" (0.254 m) prop = 0.77 m (Paper 3 §5.4).
//  * inertia diag(0.030, 0.030, 0.050) kg m²: modelling estimate — four
//    ~70 g motor/prop/ESC units at 0.258 m give ~0.009 kg m² about x; the box
//    (0.74 kg, hung ~0.1 m below the hub) and the battery add ~0.02; the yaw
//    axis carries the motors at full arm length. Same order as published
//    Pelican identifications scaled to 1.7 kg.
//  * motor time constant 30 ms: brushless motor + 10" prop, thrust first-order
//    lag of 20–40 ms (modelling assumption within that range).
//  * thrust per motor ∝ command: the autopilot commands thrust, not speed; the
//    ESC/autopilot linearises T ∝ ω² (steady thrust = command · max/4).
//  * yaw moment 0.016 N·m per N of thrust: rotor drag torque / thrust ratio
//    typical of 10" props (the value RotorS uses for its AscTec models).
//  * rotor drag 0.35 1/s (mass-normalised, at hover thrust): blade flapping
//    and induced drag, a force linear in the body-horizontal air-relative
//    velocity, of the order of 0.3–0.5 1/s identified on small quadrotors
//    (Faessler, Franchi, Scaramuzza, RA-L 2018); scaled with rotor speed,
//    i.e. √(T_i / T_hover,i) per rotor, so it vanishes with stopped rotors.
//  * body drag C_d·A = (0.04, 0.04, 0.08) m²: quadratic parasitic drag of the
//    frame, box and battery (modelling estimate: ~0.04 m² frontal, ~0.07 m²
//    seen from above, C_d ≈ 1.0–1.2); sea-level air density 1.225 kg/m³.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "sim/world/gravity.hpp"

namespace navbox::sim {

struct QuadrotorParameters {
  double mass_kg = 1.7;
  double max_thrust_n = 2.0 * 1.7 * kGravity_mps2;    ///< collective thrust at fraction 1
  double arm_length_m = 0.258;                        ///< hub to motor axis
  double prop_diameter_m = 0.254;                     ///< 10" propellers
  Eigen::Vector3d inertia_kgm2{0.030, 0.030, 0.050};  ///< principal moments (diagonal J)
  double motor_time_constant_s = 0.030;
  double yaw_moment_per_thrust_m = 0.016;               ///< rotor reaction torque / rotor thrust
  double rotor_drag_per_s = 0.35;                       ///< mass-normalised, at hover thrust
  Eigen::Vector3d body_drag_area_m2{0.04, 0.04, 0.08};  ///< C_d·A per body axis
  double air_density_kgpm3 = 1.225;

  [[nodiscard]] double motor_max_thrust_n() const { return 0.25 * max_thrust_n; }
  [[nodiscard]] double weight_n() const { return mass_kg * kGravity_mps2; }
  [[nodiscard]] double hover_fraction() const { return weight_n() / max_thrust_n; }
  /// Tip-to-tip diameter over two diagonal propellers.
  [[nodiscard]] double diameter_m() const { return 2.0 * arm_length_m + prop_diameter_m; }

  /// All figures finite and physical (positive mass, inertia, time constant;
  /// non-negative drag; enough thrust to hover).
  [[nodiscard]] bool valid() const {
    const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
    const auto nonneg = [](double x) { return std::isfinite(x) && x >= 0.0; };
    return pos(mass_kg) && pos(max_thrust_n) && max_thrust_n > weight_n() && pos(arm_length_m) &&
           nonneg(prop_diameter_m) && pos(inertia_kgm2.x()) && pos(inertia_kgm2.y()) &&
           pos(inertia_kgm2.z()) && pos(motor_time_constant_s) && pos(yaw_moment_per_thrust_m) &&
           nonneg(rotor_drag_per_s) && nonneg(body_drag_area_m2.x()) &&
           nonneg(body_drag_area_m2.y()) && nonneg(body_drag_area_m2.z()) &&
           nonneg(air_density_kgpm3);
  }
};

}  // namespace navbox::sim
