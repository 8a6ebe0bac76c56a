// The emergency descent (Paper 2 §2.2, "emergency landing"): the fused data
// is not used; "only the raw altitude measurement is used for descend, while
// the vertical velocity is obtained by using an alpha-beta filter of the
// measured altitude. Attitude stabilization is active through the
// autopilot". The horizontal position drifts; the vehicle does not crash and
// a safety pilot can take over.
//
// Each control cycle (100 Hz) update(t, raw altitude sample if one arrived):
//   alpha-beta:  predict over dt, correct with the sample  (alpha_beta_filter.hpp)
//   reference:   v_ref = -descent_speed (-near_ground_speed within
//                slow_below_m of a known ground altitude), ramped in from 0
//                over ramp_s so that the wrong part of the hover thrust shows
//                before the descent is fast
//   thrust:      T = T_hover + K (v_ref - v) + I,  I' = Ki (v_ref - v)
//                (I: the hover trim, clamped to +-max_trim_fraction, no
//                wind-up while T saturates), T within [min, max]_thrust_ratio * T_hover
//   command:     roll = pitch = 0 (level, the autopilot stabilizes), yaw rate 0
// The integral term is not in the paper's sentence; without it a hover thrust
// wrong by 3 % (0.015) gives a steady descent error of 0.3 m/s (0.015 / K).
//
// Touchdown ("thrust commanded down with no descent"), both conditions
// without interruption for touchdown_dwell_s:
//  * still: the least-squares slope of the raw altitude over the last
//    still_window_s is within +-still_speed_mps. A 3 s window of 25 Hz,
//    sigma 0.3 m samples has a slope sigma of 0.04 m/s: the ground is 3 sigma
//    inside, a descent at 0.35 m/s 5 sigma outside.
//  * thrust low: T <= (1 - hover_tolerance) T_hover - thrust_low_margin, so
//    that an airborne vehicle whose hover thrust is within the tolerance
//    would accelerate down at >= 2 g margin (0.4 m/s^2). On the ground the
//    velocity error stays at v_ref, and the integral term takes the thrust
//    there.
// The window's slope is the velocity of its middle, 1.5 s old: at the apex of
// a climb that the controller turns into a descent, the slope is near zero
// and the thrust is low for a moment, so the dwell (1.5 s) is longer than the
// lag. Then touched_down() and thrust 0: the motors stop. Neither "altitude
// near the ground" (the barometer's datum drifts, and 0.3 m sigma is the
// height of the final approach) nor the alpha-beta rate alone is used: a
// false touchdown in the air is the one failure that drops the vehicle.
// The paper descends on a laser altitude (centimetres); with the 0.3 m
// barometer the price of a safe detection is time on the ground.
//
// What it needs, and what it guarantees (tests/unit/control/
// test_emergency_descent.cpp: vertical point mass, 30 ms motor lag, linear
// drag 0.1-0.6 N s/m, 25 Hz barometer of sigma 0.3 m; the figures are of a
// 4000-run sweep of the same model): from a hover at 1-3 m with the hover
// thrust known to +-3 %, touchdown below 1 m/s (mean 0.35 m/s, worst
// 0.74 m/s), never stopped in the air, motors stopped at most 11.4 s after
// contact and 19.6 s after the start. With +-5 % the worst touchdown is
// 0.96 m/s and 1 run in 4000 stopped the motors in the air: the hover
// thrust is what this descent relies on. Pass the trimmed hover thrust of the
// position controller (m g - h_z of its disturbance observer, eq. 50) from
// before the failure, not the last command.
//
// Bad input: a non-finite or non-increasing t_s returns the last command
// (counted); a non-finite sample is ignored (counted); no valid sample for
// altitude_timeout_s (or none yet) -> kAltitudeLost: the thrust holds
// T_hover + I, the trimmed thrust of the descent so far (with no altitude
// the descent cannot be controlled; holding it keeps the last vertical speed
// roughly and leaves the vehicle to the safety pilot); no touchdown can be
// detected meanwhile. An invalid hover thrust at start() takes
// nominal_hover_fraction (counted). No allocation, no exceptions.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>

#include "rt_core/control/alpha_beta_filter.hpp"
#include "rt_core/control/control_types.hpp"

namespace navbox::control {

struct EmergencyDescentOptions {
  AlphaBetaGains gains{};              ///< 25 Hz baro, sigma 0.3 m (alpha_beta_filter.hpp)
  double descent_speed_mps = 0.35;     ///< far from (or with unknown) ground
  double near_ground_speed_mps = 0.3;  ///< within slow_below_m of ground_altitude_m
  double slow_below_m = 0.8;
  /// Ground altitude in the barometer's frame (its datum is the take-off
  /// point); NaN: unknown, no slowing near the ground.
  double ground_altitude_m = 0.0;
  double ramp_s = 3.0;               ///< v_ref from 0 to the descent speed
  double k_fraction_per_mps = 0.05;  ///< K: thrust fraction per m/s of velocity error
  double ki_fraction_per_m = 0.015;  ///< Ki: thrust fraction per m of integrated error
  double max_trim_fraction = 0.15;   ///< |I| bound
  double min_thrust_ratio = 0.5;     ///< of T_hover
  double max_thrust_ratio = 1.5;     ///< of T_hover (and at most 1)
  double still_window_s = 3.0;       ///< window of the altitude slope
  double still_speed_mps = 0.12;
  double hover_tolerance = 0.03;    ///< relative error of T_hover the detector allows
  double thrust_low_margin = 0.02;  ///< fraction below the tolerated hover
  double touchdown_dwell_s = 1.5;
  double altitude_timeout_s = 0.5;      ///< no sample for this long: altitude lost
  double nominal_hover_fraction = 0.5;  ///< VehicleParameters{}.hover_fraction()
};

enum class EmergencyDescentPhase : std::uint8_t {
  kInactive,  ///< not started: thrust 0
  kDescending,
  kAltitudeLost,  ///< no altitude: holding the trimmed thrust
  kTouchedDown,   ///< thrust 0, motors stop
};

[[nodiscard]] const char* emergency_descent_phase_name(EmergencyDescentPhase p);

struct EmergencyDescentCounters {
  std::uint64_t updates = 0;
  std::uint64_t updates_inactive = 0;  ///< update() before start()
  std::uint64_t bad_times = 0;         ///< non-finite or non-increasing t_s
  std::uint64_t samples_used = 0;
  std::uint64_t samples_rejected = 0;  ///< non-finite altitude
  std::uint64_t altitude_lost_cycles = 0;
  std::uint64_t saturated_cycles = 0;
  std::uint64_t invalid_hover_inputs = 0;
};

class EmergencyDescent {
 public:
  /// Raw samples the slope window holds; at most one per
  /// still_window_s / kWindowCapacity is kept (faster sensors are thinned).
  static constexpr std::size_t kWindowCapacity = 128;

  explicit EmergencyDescent(const EmergencyDescentOptions& options = {});

  /// Begins the descent at t_s from the hover thrust fraction (0..1 of full
  /// thrust), seeding the alpha-beta with the last altitude / vertical
  /// velocity estimate if finite (NaN: the first sample / 0).
  void start(double t_s, double hover_thrust_fraction, double altitude_estimate_m,
             double vertical_velocity_estimate_mps = std::numeric_limits<double>::quiet_NaN());

  /// One control cycle; altitude_sample_m: the raw altitude that arrived
  /// since the last cycle, if any.
  AttitudeThrustCommand update(double t_s, std::optional<double> altitude_sample_m);

  [[nodiscard]] bool active() const {
    return phase_ == EmergencyDescentPhase::kDescending ||
           phase_ == EmergencyDescentPhase::kAltitudeLost;
  }
  [[nodiscard]] bool touched_down() const { return phase_ == EmergencyDescentPhase::kTouchedDown; }
  [[nodiscard]] EmergencyDescentPhase phase() const { return phase_; }
  [[nodiscard]] double touchdown_t_s() const { return touchdown_t_s_; }

  [[nodiscard]] double altitude_m() const { return filter_.altitude_m(); }
  [[nodiscard]] double vertical_velocity_mps() const { return filter_.vertical_velocity_mps(); }
  [[nodiscard]] double reference_velocity_mps() const { return v_ref_mps_; }
  [[nodiscard]] double hover_thrust_fraction() const { return hover_fraction_; }
  [[nodiscard]] double trim_fraction() const { return trim_fraction_; }
  /// Least-squares altitude slope of the window; NaN while the window is short.
  [[nodiscard]] double window_slope_mps() const { return slope_mps_; }
  [[nodiscard]] const AttitudeThrustCommand& last_command() const { return command_; }
  [[nodiscard]] const AlphaBetaFilter& filter() const { return filter_; }
  [[nodiscard]] const EmergencyDescentOptions& options() const { return options_; }
  [[nodiscard]] const EmergencyDescentCounters& counters() const { return counters_; }

 private:
  struct RawSample {
    double t_s = 0.0;
    double z_m = 0.0;
  };
  void window_push(double t_s, double z_m);
  /// Slope of the samples within still_window_s of t_s; NaN if too short.
  [[nodiscard]] double window_slope(double t_s) const;
  [[nodiscard]] double clamp_thrust(double u) const;
  AttitudeThrustCommand level(double thrust_fraction);

  EmergencyDescentOptions options_;
  AlphaBetaFilter filter_;
  EmergencyDescentPhase phase_ = EmergencyDescentPhase::kInactive;
  double start_t_s_ = 0.0;
  double last_t_s_ = 0.0;
  double last_sample_t_s_ = 0.0;
  double hover_fraction_ = 0.5;
  double trim_fraction_ = 0.0;
  double v_ref_mps_ = 0.0;
  double slope_mps_ = std::numeric_limits<double>::quiet_NaN();
  double dwell_s_ = 0.0;
  double touchdown_t_s_ = std::numeric_limits<double>::quiet_NaN();
  std::array<RawSample, kWindowCapacity> window_{};
  std::size_t window_head_ = 0;
  std::size_t window_count_ = 0;
  AttitudeThrustCommand command_{};
  EmergencyDescentCounters counters_;
};

}  // namespace navbox::control
