// Contact of the vehicle with a flat ground through its compliant landing
// gear (landing_gear.hpp), kept inside the world's invariant: every tick is
// one propagate_zoh() of a held body rate and specific force, and the
// ground's force and torque enter the held signals like every other force,
// so the truth stays the exact integral of its IMU signals and a touchdown
// shows in them as what it is physically — a few g for some tens of
// milliseconds at 0.3 m/s, not a step.
//
// Where the ground is: height_m is the z of the body origin (the IMU) when
// the vehicle stands level on its gear with the rotors off (its weight
// compressing each foot by the static compression δ_s = m g / 4k, 5.96 mm
// with the defaults). The ground plane is therefore at
//   plane_z = height_m − h + δ_s     (h: gear height below the body origin),
// a vehicle starting on the ground starts in that equilibrium, and the gear
// first touches when the body origin comes down to height_m + δ_s.
//
// One tick [t0, t0 + dt] (Heun / trapezoidal average of the contact wrench,
// semi-implicit like the rest of the model):
//   1. W0 = contact wrench at s0 (with ω0); predictor: ω̃1 = ω0 + dt (α + J⁻¹τ0),
//      held (ω0 + ω̃1)/2 and f + F0/m → s̃1 = propagate_zoh(s0, ·);
//   2. W1 = contact wrench at s̃1 (with ω̃1); if neither touches, s̃1 is the
//      tick (free flight, one propagation);
//   3. corrector: W̄ = (W0 + W1)/2; ω1 = ω0 + dt (α + J⁻¹τ̄), held
//      ((ω0 + ω1)/2, f + F̄/m) → s1 = propagate_zoh(s0, ·);
//   4. friction anchors and the phase from the contact at s1.
// (f, α: specific force and angular acceleration of everything but the
// ground, from the caller.) The contact modes stay well below the tick
// rate: with the defaults 6.5 Hz vertical, fastest_rate_per_s() (an upper
// bound over the vertical, horizontal, rocking and yaw modes, undamped
// frequency or damping rate) 201 1/s, i.e. 0.2 per 1 ms tick. valid_for()
// accepts gears up to kMaxRateTimesDt = 0.5 per tick (the default gear up to
// 2.5 ms ticks); the scheme was measured stable and settling level up to
// ~1.6 per tick and degrading (residual tilt) from ~2, a margin of 3–4.
// A tilted or sliding touchdown takes the torques of the feet: the vehicle
// rights itself onto its four feet and rests level.
//
// Phases (from the feet at the end of each tick):
//  * airborne: no foot below the plane;
//  * contact: at least one foot below the plane (landing, bouncing, standing
//    on some feet, sliding);
//  * resting: all four feet down and settled (|v| < 1 mm/s, |ω| < 0.01 rad/s).
// A touchdown is the tick that goes from airborne to contact (a bounce that
// lifts every foot off the ground counts a lift-off and, on coming back, a new
// touchdown; a bounce that keeps a foot down counts nothing); a lift-off the
// tick that goes from contact or resting to airborne. touchdown_speed_mps()
// is the body's vertical speed at the instant the first foot met the plane
// (interpolated within the tick from the free-flight motion), positive down.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "sim/vehicle/landing_gear.hpp"
#include "sim/vehicle/quadrotor_parameters.hpp"
#include "sim/world/truth_state.hpp"

namespace navbox::sim {

struct GroundContactOptions {
  double height_m = 0.0;  ///< z of the body origin standing on the gear, rotors off [m, N]
  LandingGearOptions gear;
  [[nodiscard]] bool valid() const { return std::isfinite(height_m) && gear.valid(); }
};

enum class ContactPhase : std::uint8_t {
  kAirborne,
  kContact,  ///< some foot on the ground, not settled
  kResting,  ///< all feet on the ground, settled
};

class GroundContact {
 public:
  /// Largest contact rate (undamped frequency or damping rate of a mode) ×
  /// dt that valid_for() accepts.
  static constexpr double kMaxRateTimesDt = 0.5;
  /// Settled: speed and body rate below these.
  static constexpr double kRestSpeed_mps = 1e-3;
  static constexpr double kRestRate_radps = 1e-2;

  /// The ground with the vehicle `vehicle` in state `initial` (its phase is
  /// that of the initial state's feet; no touchdown is counted for it).
  /// options, vehicle and dt are checked by the owner (valid_for()).
  GroundContact(const GroundContactOptions& options, const QuadrotorParameters& vehicle,
                std::int64_t dt_ns, const TruthState& initial);

  /// Options valid, and the gear's fastest contact rate × dt ≤ kMaxRateTimesDt.
  [[nodiscard]] static bool valid_for(const GroundContactOptions& options,
                                      const QuadrotorParameters& vehicle, std::int64_t dt_ns);
  /// gear, with its stiffnesses scaled by s² and its dampings by s (damping
  /// ratios kept, every rate scaled by s) for the largest s ≤ 1 that makes
  /// it fit the tick (valid_for); unchanged when it fits.
  [[nodiscard]] static LandingGearOptions fitted_gear(const LandingGearOptions& gear,
                                                      const QuadrotorParameters& vehicle,
                                                      std::int64_t dt_ns);
  /// Fastest rate of the gear's contact modes on this vehicle [1/s] (an
  /// upper estimate: vertical, horizontal, rocking and yaw modes, undamped
  /// frequency and damping rate of each).
  [[nodiscard]] static double fastest_rate_per_s(const LandingGearOptions& gear,
                                                 const QuadrotorParameters& vehicle);

  /// The state one tick after s0 (see the header comment). omega0_body_radps
  /// is the instantaneous body rate at t0; free_f_body_mps2 and
  /// free_omega_dot_body_radps2 the specific force and angular acceleration
  /// of all other forces and torques (incl. −J⁻¹ ω × Jω) over the tick.
  /// *omega1_body_radps receives the instantaneous body rate at t0 + dt. The
  /// result carries the held signals it was reached with (propagate_zoh).
  TruthState advance(const TruthState& s0, const Eigen::Vector3d& omega0_body_radps,
                     const Eigen::Vector3d& free_f_body_mps2,
                     const Eigen::Vector3d& free_omega_dot_body_radps2,
                     Eigen::Vector3d* omega1_body_radps);

  [[nodiscard]] ContactPhase phase() const { return phase_; }
  [[nodiscard]] bool on_ground() const { return phase_ != ContactPhase::kAirborne; }
  [[nodiscard]] double height_m() const { return options_.height_m; }
  /// z of the ground plane in N [m].
  [[nodiscard]] double plane_z_m() const { return plane_z_m_; }
  /// Compression of each foot under the vehicle's weight, level [m].
  [[nodiscard]] double static_compression_m() const { return static_compression_m_; }
  [[nodiscard]] const LandingGear& gear() const { return gear_; }
  /// Vertical speed at the last touchdown [m/s, positive down]; 0 before any.
  [[nodiscard]] double touchdown_speed_mps() const { return touchdown_speed_mps_; }
  /// The hardest touchdown so far [m/s] (a bounce touches down again, softer).
  [[nodiscard]] double max_touchdown_speed_mps() const { return max_touchdown_speed_mps_; }
  [[nodiscard]] std::uint32_t touchdowns() const { return touchdowns_; }
  [[nodiscard]] std::uint32_t lift_offs() const { return lift_offs_; }
  /// The contact at the end of the last tick (feet, penetrations, forces).
  [[nodiscard]] const GearContact& contact() const { return contact_; }
  /// The ground's force and torque held over the last tick [N, N·m, B].
  [[nodiscard]] const Eigen::Vector3d& held_force_body_n() const { return held_force_body_n_; }
  [[nodiscard]] const Eigen::Vector3d& held_torque_body_nm() const { return held_torque_body_nm_; }

 private:
  GearContact contact_at(const TruthState& s, const Eigen::Vector3d& omega_body_radps,
                         const FootAnchors& anchors) const;
  void update_phase(const TruthState& s0, const TruthState& s1_free, const GearContact& c0,
                    const GearContact& c1, const Eigen::Vector3d& omega1_body_radps,
                    const TruthState& s1);

  GroundContactOptions options_;
  LandingGear gear_;
  double mass_kg_;
  Eigen::Vector3d inertia_kgm2_;
  std::int64_t dt_ns_;
  double dt_s_;
  double static_compression_m_;
  double plane_z_m_;
  FootAnchors anchors_;
  GearContact contact_;
  ContactPhase phase_ = ContactPhase::kAirborne;
  Eigen::Vector3d held_force_body_n_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d held_torque_body_nm_ = Eigen::Vector3d::Zero();
  double touchdown_speed_mps_ = 0.0;
  double max_touchdown_speed_mps_ = 0.0;
  std::uint32_t touchdowns_ = 0;
  std::uint32_t lift_offs_ = 0;
};

}  // namespace navbox::sim
