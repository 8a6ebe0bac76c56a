// The simulated flight of Paper 3 §5.1 (Fig. 13), in virtual time:
//   take-off and hover              0 – 12 s
//   flip (climb burst, 360° roll)  12 – ~13.1 s, then recovery to hover
//   slow square                    16 – 150 s (4 m sides at 0.4 m/s, 2 m
//                                  height, yaw turning 90° at each corner)
//   random fast flight            150 – 300 s (speed ≤ ~4 m/s, horizontal
//                                  acceleration ≤ ~1 g, tilt ≤ 50°)
// A closed-loop kinematic quadrotor (QuadrotorTracker) follows the reference;
// during the flip the body rate is commanded open loop. The truth is
// integrated exactly from its own noise-free IMU signals. Deterministic given
// the seed (only the random fast part is random).
#pragma once

#include <cstdint>
#include <numbers>

#include "sim/world/carrot_path.hpp"
#include "sim/world/flip_manoeuvre.hpp"
#include "sim/world/kinematic_quadrotor.hpp"
#include "sim/world/quadrotor_tracker.hpp"
#include "sim/world/random_fast_reference.hpp"
#include "sim/world/reference_filter.hpp"

namespace navbox::sim {

enum class ThesisPhase {
  kTakeoff,
  kHover,
  kFlipClimb,
  kFlipRoll,
  kFlipRecovery,
  kSquare,
  kRandomFast
};

struct ThesisFlightOptions {
  double duration_s = 300.0;
  double initial_yaw_rad = 0.0;
  double hover_height_m = 2.0;
  double takeoff_start_s = 1.0;
  double takeoff_speed_mps = 0.5;
  double flip_start_s = 12.0;
  double square_start_s = 16.0;
  double random_start_s = 150.0;
  double square_side_m = 4.0;
  double square_speed_mps = 0.4;
  double corner_turn_rad = 0.5 * std::numbers::pi;  ///< yaw turn at each corner (0: constant yaw)
  double yaw_rate_radps = 0.5;
  double square_settle_s = 6.0;  ///< the square's carrot stops this long before random_start_s
  double reference_bandwidth_radps = 2.5;
  double random_speed_guard_mps = 4.0;
  FlipOptions flip{};
  RandomFastOptions random_fast{};
  QuadrotorTrackerGains tracker{};
};

class ThesisFlight {
 public:
  ThesisFlight(std::uint64_t seed, double imu_rate_hz, const ThesisFlightOptions& options = {});

  /// Advance one tick; returns the new true state.
  const TruthState& step();

  const TruthState& state() const { return quad_.state(); }
  /// The state one tick ago (for truth_between() at trigger instants).
  const TruthState& previous() const { return quad_.previous(); }
  std::int64_t dt_ns() const { return quad_.dt_ns(); }
  double time_s() const { return quad_.time_s(); }
  double duration_s() const { return options_.duration_s; }
  bool finished() const { return time_s() >= options_.duration_s - 0.5 * quad_.dt_s(); }

  /// Nominal phase schedule (the flip's sub-phases by their nominal times).
  ThesisPhase phase(double t_s) const;
  const char* phase_name(double t_s) const;
  static const char* name(ThesisPhase phase);

  const ThesisFlightOptions& options() const { return options_; }
  const RandomFastReference& random_fast_reference() const { return random_; }

 private:
  ThesisFlightOptions options_;
  KinematicQuadrotor quad_;
  QuadrotorTracker tracker_;
  double takeoff_end_s_ = 0.0;  // set while building carrot_ (declared before it)
  CarrotPath carrot_;
  ReferenceFilter4<4> filter_;
  FlipManoeuvre flip_;
  RandomFastReference random_;
  bool flip_started_ = false;
  bool flip_finished_ = false;
  bool random_started_ = false;
};

}  // namespace navbox::sim
