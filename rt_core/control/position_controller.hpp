// Position tracking controller of the control thread (Paper 3 §4.5, eq. 50,
// Fig. 10), called at 100 Hz with the fusion's estimate and the reference
// generator's sample. What it computes, in this order:
//
//  1. Disturbance observer (disturbance_observer.hpp), with the model
//     m x_dd = f + m g_nav + h and the previous period's applied f0:
//       h_{k+1} = h_k + (1 - exp(-dt/T_d)) (m a_meas - f0_applied,k-1 - h_k),
//     |h| <= max_disturbance_n (a_meas = EstimateSample::a_nav_mps2).
//  2. PD with acceleration feed-forward (eq. 50), as an acceleration:
//       a0 = a_d - K_D (v - v_d) - K_P sat(p - p_d) - h/m,
//     sat() limiting |p - p_d| to max_position_error_m (a reference far away,
//     e.g. a large step, is approached at ~K_P/K_D max_position_error_m
//     instead of accelerating until the braking comes too late),
//     limited to |a0_xy| <= max_accel_horizontal (direction kept) and
//     |a0_z| <= max_accel_vertical.
//  3. Gravity compensated explicitly: f = m (a0 + g_up), g_up = (0, 0, g).
//     Saturation with priority to the vertical: f_z >= T_min, the tilt of f
//     <= max_tilt, |f| <= T_max (horizontal part shrunk first), so
//     thrust_fraction stays in [min, max]. f0_applied = f - m g_up feeds the
//     observer at the next period (its anti-windup).
//  4. Force -> attitude in the yaw frame of the estimate's yaw
//     (force_to_attitude.hpp); thrust_fraction = |f| / max_thrust_n. The
//     thrust is NOT projected on the estimated body z: the roll/pitch
//     integrators make the autopilot reach the commanded attitude, and the
//     observer absorbs the force error of the attitude transient (it sees the
//     commanded force), so a projection would only couple the thrust to the
//     autopilot's transients.
//  5. Roll/pitch integrators (Paper 3: the autopilot's PD does not track
//     perfectly and its own attitude estimate differs from the fusion's):
//       i += k_i dt (phi_cmd - phi_est),  |i| <= max_attitude_integral,
//     sent = commanded + i, the sent tilt limited to max_tilt again; the
//     integrators freeze while the sent attitude is tilt limited.
//  6. Yaw: r = sat(K_yaw wrap(psi_d - psi), max_yaw_rate).
//
// With integrators_enabled == false (the loop is open: landed, Paper 3 "Low
// level state machine") neither the observer nor the attitude integrators
// update; their held values are still used. Any non-finite input or dt <= 0
// gives the held safe command (the previous command with zero yaw rate, or
// level hover thrust if there is none), counted; the output is never NaN.
//
// Fixed size, no allocation, no exceptions.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "rt_core/control/control_types.hpp"
#include "rt_core/control/disturbance_observer.hpp"

namespace navbox::control {

/// Defaults for the 1.7 kg quadrotor behind a PD Euler attitude autopilot
/// (attitude bandwidth ~10-15 rad/s): position wn = 2.5 rad/s, zeta = 0.9.
struct PositionControllerGains {
  double kp_per_s2 = 6.25;                   ///< K_P = wn^2
  double kd_per_s = 4.5;                     ///< K_D = 2 zeta wn
  double disturbance_time_constant_s = 0.3;  ///< T_d of eq. 50
  bool observer_enabled = true;              ///< off: h = 0 (the comparison without DOB)
  double max_disturbance_n = 8.0;            ///< |h| limit (~0.5 m g)
  double max_tilt_rad = 0.5;                 ///< ~29 deg
  double min_thrust_fraction = 0.2;          ///< of max_thrust_n (hover: 0.5)
  double max_thrust_fraction = 0.9;
  double max_accel_horizontal_mps2 = 4.0;  ///< |a0_xy| limit (below g tan(max_tilt))
  double max_accel_vertical_mps2 = 3.0;    ///< |a0_z| limit
  /// |p - p_d| limit in the PD (direction kept): a far reference is
  /// approached at about K_P/K_D times this, not ever faster.
  double max_position_error_m = 2.0;
  double attitude_integrator_gain_per_s = 1.0;
  double max_attitude_integral_rad = 0.1;  ///< per axis (~6 deg)
  double yaw_gain_per_s = 2.0;
  double max_yaw_rate_radps = 1.5;

  /// All finite, gains positive, 0 < max_tilt < pi/2, 0 <= min < max <= 1.
  [[nodiscard]] bool valid() const;
};

/// What the last update did (for logs, tests and the state machine).
struct PositionControllerDiagnostics {
  Eigen::Vector3d accel_command_mps2 = Eigen::Vector3d::Zero();  ///< a0 before its limits
  Eigen::Vector3d force_nav_n = Eigen::Vector3d::Zero();         ///< applied f (gravity included)
  Eigen::Vector2d attitude_integral_rad = Eigen::Vector2d::Zero();  ///< roll, pitch
  double commanded_roll_rad = 0.0;  ///< from the force, before the integrators
  double commanded_pitch_rad = 0.0;
  bool saturated_position_error = false;  ///< |p - p_d| was limited
  bool saturated_accel = false;           ///< a0 hit a horizontal or vertical limit
  bool saturated_tilt = false;            ///< f or the sent attitude hit max_tilt
  bool saturated_thrust = false;          ///< |f| or f_z hit the thrust range
  bool saturated_yaw_rate = false;
  bool disturbance_limited = false;  ///< the observer hit max_disturbance_n
  bool held = false;                 ///< the output is the held safe command
};

struct PositionControllerCounters {
  std::uint64_t updates = 0;          ///< computed commands
  std::uint64_t rejected_inputs = 0;  ///< held commands (non-finite input, dt <= 0)
  std::uint64_t refused_frame_changes = 0;
};

class PositionController {
 public:
  /// Invalid parameters or gains (see valid(); also hover_fraction must lie
  /// inside the thrust range) are refused: the defaults are used instead and
  /// configuration_refused() tells.
  PositionController(const VehicleParameters& vehicle, const PositionControllerGains& gains);

  /// One control period. integrators_enabled == false: the loop is open, the
  /// observer and the roll/pitch integrators do not update.
  AttitudeThrustCommand update(const EstimateSample& estimate, const ReferenceSample& reference,
                               double dt_s, bool integrators_enabled);

  /// Zero the disturbance estimate and the integrators, forget the previous
  /// command (landed, before take-off).
  void reset();

  /// In-flight gain change (Paper 2: switching and configuration in flight);
  /// false and nothing changed if the gains are invalid. The observer keeps
  /// its estimate (cleared if the new gains disable it).
  bool set_gains(const PositionControllerGains& gains);

  /// Reference switch of the fusion (x' = R^T (x - p_ref)): h' = R^T h and
  /// the stored applied force likewise; the roll/pitch integrators live in the
  /// yaw frame and do not change. Only rotations about N's z are accepted
  /// (false, counted, nothing changed otherwise).
  bool change_frame(const Eigen::Matrix3d& r_apply);

  [[nodiscard]] const Eigen::Vector3d& disturbance_estimate_n() const {
    return observer_.estimate_n();
  }
  [[nodiscard]] const Eigen::Vector2d& attitude_integral_rad() const { return integral_rad_; }
  [[nodiscard]] const PositionControllerDiagnostics& diagnostics() const { return diagnostics_; }
  [[nodiscard]] const PositionControllerCounters& counters() const { return counters_; }
  [[nodiscard]] const PositionControllerGains& gains() const { return gains_; }
  [[nodiscard]] const VehicleParameters& vehicle() const { return vehicle_; }
  [[nodiscard]] bool configuration_refused() const { return configuration_refused_; }

 private:
  AttitudeThrustCommand held_command();
  Eigen::Vector3d saturate_force(const Eigen::Vector3d& f_nav_n);

  VehicleParameters vehicle_;
  PositionControllerGains gains_;
  DisturbanceObserver observer_;
  Eigen::Vector3d f0_applied_nav_n_ = Eigen::Vector3d::Zero();  ///< previous period's f - m g_up
  Eigen::Vector2d integral_rad_ = Eigen::Vector2d::Zero();      ///< roll, pitch
  AttitudeThrustCommand last_command_{};
  bool have_applied_force_ = false;
  bool have_command_ = false;
  bool configuration_refused_ = false;
  PositionControllerDiagnostics diagnostics_{};
  PositionControllerCounters counters_{};
};

}  // namespace navbox::control
