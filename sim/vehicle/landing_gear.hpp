// The landing gear of the quadrotor and the forces the ground puts on it: a
// compliant contact (spring-damper per foot, friction with a Coulomb cap),
// evaluated at one instant. Integration over a tick: ground_contact.hpp.
//
// Geometry (body frame B: x forward, y left, z up, origin = centre of mass =
// the IMU): four feet at r_i = (±a, ±a, −h), the ends of two skids / four
// legs under the frame, a = 0.13 m (a 0.26 m square, inside the motor circle
// of arm/√2 = 0.18 m), h = 0.10 m below the body origin with the gear
// unloaded (modelling estimate of a Pelican-class gear under the ~0.1 m deep
// navigation box). The ground is the plane z = plane_z of N.
//
// Per foot, with p_i = p + C r_i, v_i = v + C (ω × r_i) (C = C_nav_body):
//  * penetration δ = plane_z − p_i,z; in contact iff δ > 0;
//  * normal force (Kelvin–Voigt, never pulling):
//      F_n = max(0, k δ + c δ̇),  δ̇ = −v_i,z;
//  * tangential force: an elasto-plastic friction ("bristle") model. The foot
//    keeps an anchor a_i on the ground (set where it touched down):
//      F_t = −k_t (p_i,xy − a_i) − c_t v_i,xy,   |F_t| ≤ μ F_n;
//    within the cap it is viscous with a stiff spring, so a resting vehicle
//    is held without creep under any horizontal force below μ·(its weight on
//    the feet); above the cap the force is μ F_n along F_t (sliding) and the
//    anchor is dragged to where the spring alone gives that force.
// The wrench on the body, in B: F_B = Cᵀ Σ F_i, τ_B = Σ r_i × (Cᵀ F_i).
//
// Defaults (per foot; m = 1.7 kg, J = diag(0.030, 0.030, 0.050) kg m²):
//  * k = 700 N/m: static compression m g / 4k = 5.96 mm; vertical mode
//    ω_n = √(4k/m) = 40.6 rad/s (6.5 Hz);
//  * c = 24 N·s/m: ζ = 4c / (2 √(4k m)) = 0.70 (no rebound off the ground
//    from a normal touchdown; the peak force of a touchdown at v0 is the
//    damper's at first contact, m·2ζω_n·v0 = 4c·v0, since ζ > 0.5);
//  * μ = 0.5 (skids on concrete, short grass);
//  * k_t = 2000 N/m, c_t = 40 N·s/m (ζ_t = 0.69 in translation).
// Contact modes (linearised about the rest): vertical 40.6 rad/s, ζ 0.70;
// yaw on the feet 73.5 rad/s, ζ 0.74; roll/pitch rocking coupled with the
// sliding of the feet: |λ| = 30.8 rad/s (ζ 0.50) and 88.5 rad/s (ζ 0.96). The
// fastest stays well below the 1 kHz tick: |λ|·dt ≈ 0.09 (ground_contact.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace navbox::sim {

struct LandingGearOptions {
  double foot_offset_m = 0.13;               ///< a: feet at (±a, ±a) in the body x-y plane
  double gear_height_m = 0.10;               ///< h: feet this far below the body origin, unloaded
  double stiffness_npm = 700.0;              ///< k, normal, per foot
  double damping_nspm = 24.0;                ///< c, normal, per foot
  double friction_coefficient = 0.5;         ///< μ
  double tangential_stiffness_npm = 2000.0;  ///< k_t, per foot
  double tangential_damping_nspm = 40.0;     ///< c_t, per foot

  /// Finite; a, h, k, k_t > 0; c, c_t, μ ≥ 0.
  [[nodiscard]] bool valid() const;
};

inline constexpr int kFeet = 4;

/// Per-foot friction anchors on the ground [m, N x-y]; `set` false: no anchor
/// (the foot is off the ground, or touches down now).
struct FootAnchors {
  std::array<Eigen::Vector2d, kFeet> xy_nav_m{};
  std::array<bool, kFeet> set{};
};

/// Kinematic state of the body that the gear needs.
struct GearBodyState {
  Eigen::Vector3d p_nav_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_nav_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_nav_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_body_radps = Eigen::Vector3d::Zero();  ///< instantaneous
};

/// The ground's action on the gear at one instant.
struct GearContact {
  Eigen::Vector3d force_body_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body_nm = Eigen::Vector3d::Zero();  ///< about the body origin
  std::array<Eigen::Vector3d, kFeet> foot_force_nav_n{};
  std::array<double, kFeet> penetration_m{};  ///< δ_i (negative: above the ground)
  int feet_in_contact = 0;                    ///< δ_i > 0
  FootAnchors anchors;                        ///< after this instant (set, kept or dragged)
  /// Largest δ_i (negative when every foot is above the ground) [m].
  [[nodiscard]] double max_penetration_m() const;
};

class LandingGear {
 public:
  explicit LandingGear(const LandingGearOptions& options) : options_(options) {}

  [[nodiscard]] const LandingGearOptions& options() const { return options_; }
  /// r_i in B [m]: 0 front-left, 1 rear-left, 2 rear-right, 3 front-right.
  [[nodiscard]] Eigen::Vector3d foot_body_m(int i) const;
  /// Sum of the normal stiffnesses [N/m].
  [[nodiscard]] double total_stiffness_npm() const { return kFeet * options_.stiffness_npm; }

  /// The contact forces with the plane z = plane_z_m. A foot in contact
  /// without an anchor gets one where it is now.
  [[nodiscard]] GearContact evaluate(const GearBodyState& body, double plane_z_m,
                                     const FootAnchors& anchors) const;

 private:
  LandingGearOptions options_;
};

}  // namespace navbox::sim
