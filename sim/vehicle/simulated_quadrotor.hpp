// The simulated vehicle behind the mock CAN bus: the attitude autopilot
// (its own IMU, estimate and PD loop at 1 kHz), the motors, the quadrotor's
// rigid body with rotor and body drag, wind and the ground. It takes the
// command the autopilot flies (SimulatedAutopilot::applied_command(), as
// control::AttitudeThrustCommand) once per tick and produces the TruthState
// that the world's sensors (IMU, baro, camera trigger, VO) consume.
//
// One tick [t0, t0 + dt] (dt = 1 ms):
//   1. autopilot: samples its IMU on the held signals of the tick that ended
//      at t0, updates its estimate, PD + mixer → rotor thrust commands;
//   2. motors: first-order lag over the tick → mean rotor thrusts T̄_i;
//   3. forces at t0 in B: thrust (0, 0, ΣT̄_i), rotor drag, body drag (both on
//      the air-relative velocity v − w of the wind at t0), external force
//      C_nav_bodyᵀ f_ext → held specific force f_B = ΣF/m;
//   4. rigid-body rotation J ω̇ = τ − ω × Jω (τ from T̄_i and the ground,
//      explicit Euler) → ω1; held body rate ω_B = (ω0 + ω1)/2;
//   5. the landing gear adds the ground's force and torque (compliant feet,
//      friction; a trapezoidal mean over the tick, ground_contact.hpp) and
//      advances p, v, q with propagate_zoh: the truth is exactly the integral
//      of the held signals it carries (sim/world/README.md).
// The instantaneous ω, the rotor thrusts and the gear's friction anchors are
// kept as extra state.
//
// Start: at rest at options.initial_p_nav_m with yaw initial_yaw_rad, t = 0:
// on the ground when that z is at or below the ground height (z is raised to
// it: standing on the gear, compressed by the weight), else released at rest
// in the air. Bad input: a command with a non-finite field is replaced by the
// previous one, out-of-range fields are clamped (both counted by the
// autopilot); a non-finite external force is refused (counted); invalid
// options fall back to their defaults, a landing gear too stiff for the tick
// is softened to fit it (GroundContact::fitted_gear; both options_valid()
// false). No allocation and no exception in step().
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "sim/vehicle/attitude_autopilot.hpp"
#include "sim/vehicle/ground_contact.hpp"
#include "sim/vehicle/motor_mixer.hpp"
#include "sim/vehicle/motor_model.hpp"
#include "sim/vehicle/quadrotor_parameters.hpp"
#include "sim/vehicle/wind_model.hpp"
#include "sim/world/truth_state.hpp"
#include "rt_core/control/control_types.hpp"

namespace navbox::sim {

struct SimulatedQuadrotorOptions {
  QuadrotorParameters vehicle;
  AttitudeAutopilotOptions autopilot;
  WindOptions wind;  ///< calm by default
  GroundContactOptions ground;
  /// Tick = autopilot cycle (1 kHz); valid 0.1–10 ms (the default gear fits
  /// ticks up to 2.5 ms; longer ones soften it, GroundContact::fitted_gear).
  std::int64_t dt_ns = 1'000'000;
  Eigen::Vector3d initial_p_nav_m = Eigen::Vector3d::Zero();
  double initial_yaw_rad = 0.0;
  /// Rotor thrust at t = 0 as a fraction of the hover thrust per rotor
  /// (0: stopped; 1: spinning at hover, e.g. for a start in the air).
  double initial_rotor_hover_fraction = 0.0;
};

struct SimulatedQuadrotorCounters {
  std::uint64_t ticks = 0;
  std::uint64_t refused_external_forces = 0;
};

class SimulatedQuadrotor {
 public:
  SimulatedQuadrotor(const SimulatedQuadrotorOptions& options, std::uint64_t seed);

  /// One tick with the command the autopilot flies now.
  const TruthState& step(const control::AttitudeThrustCommand& applied);

  [[nodiscard]] const TruthState& state() const { return state_; }
  /// The state one tick earlier (camera triggers: truth_between(previous, state)).
  [[nodiscard]] const TruthState& previous() const { return previous_; }
  [[nodiscard]] std::int64_t dt_ns() const { return dt_ns_; }
  [[nodiscard]] double time_s() const { return static_cast<double>(state_.t_ns) * 1e-9; }
  /// Some foot of the gear on the ground (GroundContact::on_ground()).
  [[nodiscard]] bool on_ground() const { return ground_.on_ground(); }
  /// Vertical speed at the last touchdown [m/s, positive down]; 0 before any.
  [[nodiscard]] double touchdown_speed_mps() const { return ground_.touchdown_speed_mps(); }
  /// The hardest touchdown so far [m/s, positive down].
  [[nodiscard]] double max_touchdown_speed_mps() const { return ground_.max_touchdown_speed_mps(); }
  [[nodiscard]] std::uint32_t touchdowns() const { return ground_.touchdowns(); }
  [[nodiscard]] std::uint32_t lift_offs() const { return ground_.lift_offs(); }

  /// Disturbance force in N [N], held until changed (e.g. a 2 m/s² · m step).
  void set_external_force_nav(const Eigen::Vector3d& f_nav_n);
  [[nodiscard]] const Eigen::Vector3d& external_force_nav_n() const {
    return external_force_nav_n_;
  }
  /// Wind at the vehicle now [m/s, N].
  [[nodiscard]] Eigen::Vector3d wind_nav_mps() const { return wind_.wind_nav_mps(); }

  [[nodiscard]] const AttitudeAutopilot& autopilot() const { return autopilot_; }
  [[nodiscard]] const WindModel& wind() const { return wind_; }
  [[nodiscard]] const GroundContact& ground() const { return ground_; }
  [[nodiscard]] const MotorModel& motors() const { return motors_; }
  [[nodiscard]] const QuadrotorParameters& parameters() const { return vehicle_; }
  /// Instantaneous body rate at t (the held one is state().omega_body_radps).
  [[nodiscard]] const Eigen::Vector3d& omega_body_radps() const { return omega_body_radps_; }
  [[nodiscard]] const SimulatedQuadrotorCounters& counters() const { return counters_; }
  /// False when some option was invalid and its default is used instead.
  [[nodiscard]] bool options_valid() const { return options_valid_; }

 private:
  static TruthState initial_state(const SimulatedQuadrotorOptions& o);

  bool options_valid_;
  QuadrotorParameters vehicle_;
  std::int64_t dt_ns_;
  double dt_s_;
  TruthState state_;
  TruthState previous_;
  AttitudeAutopilot autopilot_;
  MotorModel motors_;
  XMixer airframe_;  // the airframe's wrench from rotor thrusts
  WindModel wind_;
  GroundContact ground_;
  Eigen::Vector3d omega_body_radps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d external_force_nav_n_ = Eigen::Vector3d::Zero();
  SimulatedQuadrotorCounters counters_{};
};

}  // namespace navbox::sim
