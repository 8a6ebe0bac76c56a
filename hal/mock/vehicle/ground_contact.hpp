// Contact of the vehicle with a flat, rigid ground, kept inside the world's
// invariant: every tick is still one propagate_zoh() of held body rate and
// specific force, so the truth stays the exact integral of its IMU signals
// and the ground reaction shows up in the specific force.
//
// The ground is the plane z = height_m of N, where height_m is the z of the
// body origin (the IMU) when the vehicle stands on its gear (0: N's origin is
// the take-off point). Phases:
//  * airborne: free flight under the vehicle's forces, unless that tick would
//    end in a state from which a touchdown could no longer be made without
//    penetration (below); then the touchdown starts from the current state.
//  * touchdown, two ticks (the fewest that stop a body exactly on a plane with
//    piecewise-constant acceleration; one tick ending at rest moves it by
//    exactly v0·dt/2, which cannot be chosen):
//      1. levelling rotation ω = Log(q0⁻¹ q_level)/dt (roll, pitch → 0, yaw
//         kept) and the specific force, solved from a 3×3 linear system, that
//         halves the horizontal velocity and leaves p_z + v_z·dt/2 = height;
//      2. ω = 0 and f = C_nav_bodyᵀ(−v1/dt − g): at rest, exactly at height.
//    Tick 1 ends above the ground iff v1_z ≤ 0; the free-flight rule above
//    keeps that true (by induction from a state at or above the ground at
//    rest). The impact is a real spike in the held signals (~|v|/dt in f,
//    ~tilt/dt in ω), as in a hard landing.
//  * resting: ω = 0, f = C_nav_bodyᵀ(−g) (the gear carries what the rotors do
//    not): zero velocity, zero acceleration, level attitude. Static friction
//    holds horizontal forces and yaw torques. It lifts off on the first tick
//    whose free-flight specific force has a vertical N component above g.
// touchdown_speed_mps() is the vertical speed at the plane, extrapolated from
// the state the touchdown starts in with its acceleration.
#pragma once

#include <cstdint>

#include "hal/mock/world/truth_state.hpp"

namespace navbox::sim {

struct GroundContactOptions {
  double height_m = 0.0;  ///< z of the body origin standing on the ground [m, N]
};

enum class ContactPhase : std::uint8_t {
  kAirborne,
  kTouchdownStop,  ///< tick 2 of a touchdown comes next
  kResting,
};

class GroundContact {
 public:
  /// Penetration tolerated by the rounding of the contact solution [m].
  static constexpr double kTolerance_m = 1e-9;

  GroundContact(const GroundContactOptions& options, std::int64_t dt_ns, bool start_resting);

  /// The state one tick after s0: free flight under free_flight, or what the
  /// ground makes of it. The result carries the held signals it was reached
  /// with (propagate_zoh).
  TruthState advance(const TruthState& s0, const HeldImuSignals& free_flight);

  [[nodiscard]] ContactPhase phase() const { return phase_; }
  [[nodiscard]] bool on_ground() const { return phase_ != ContactPhase::kAirborne; }
  [[nodiscard]] double height_m() const { return options_.height_m; }
  [[nodiscard]] double touchdown_speed_mps() const { return touchdown_speed_mps_; }
  [[nodiscard]] std::uint32_t touchdowns() const { return touchdowns_; }
  [[nodiscard]] std::uint32_t lift_offs() const { return lift_offs_; }
  /// Touchdowns that had to start from a state whose plan was not feasible
  /// (only possible from an initial state that violates the rule); then the
  /// stop may end up to |v|·dt/2 below the plane.
  [[nodiscard]] std::uint32_t infeasible_touchdowns() const { return infeasible_touchdowns_; }

 private:
  /// Tick 1 of a touchdown from s; true when it ends at or above the plane.
  bool touchdown_plan(const TruthState& s, HeldImuSignals* held, TruthState* s1) const;
  /// Cheap test: far enough above the plane that any touchdown is feasible.
  bool clearly_airborne(const TruthState& s) const;
  TruthState begin_touchdown(const TruthState& s0);

  GroundContactOptions options_;
  std::int64_t dt_ns_;
  double dt_s_;
  ContactPhase phase_;
  double touchdown_speed_mps_ = 0.0;
  std::uint32_t touchdowns_ = 0;
  std::uint32_t lift_offs_ = 0;
  std::uint32_t infeasible_touchdowns_ = 0;
};

}  // namespace navbox::sim
