// Open-loop flip of the Paper 3 flight (§5.1: "a short, highly dynamic
// manoeuvre ... accelerations of up to 3 g are measured"):
//   1. climb burst (climb_s): attitude held level at the entry yaw by a
//      P-loop while thrust follows g + (peak - g) sin²(π τ / climb_s);
//   2. roll (roll_s): body rate commanded directly about body x with the
//      profile ω(τ) = (4π/roll_s) sin²(π τ / roll_s), a full 360° roll, at a
//      reduced constant thrust. The per-tick rate is the tick average of that
//      profile, so the ticks add up to exactly 2π and the vehicle comes out
//      level with zero rate.
// The owner hands the vehicle back to its tracking loop afterwards.
#pragma once

#include <cstdint>

#include "sim/world/gravity.hpp"
#include "sim/world/truth_state.hpp"

namespace navbox::sim {

struct FlipOptions {
  double climb_s = 0.3;
  double roll_s = 0.8;
  double peak_thrust_mps2 = 3.0 * kGravity_mps2;
  double roll_thrust_mps2 = 0.5 * kGravity_mps2;
  double attitude_gain_per_s = 20.0;
};

class FlipManoeuvre {
 public:
  explicit FlipManoeuvre(const FlipOptions& options = {}) : options_(options) {}

  /// Begin at t_s (the tick start of the first climb tick), holding yaw_rad.
  void start(double t_s, double yaw_rad);

  /// Signals for the tick [t_s, t_s + dt_s). Call once per tick while
  /// !done(t_s); the roll starts on the first tick at or after the climb.
  HeldImuSignals command(const TruthState& s, double t_s, double dt_s);

  bool climbing(double t_s) const { return t_s < start_s_ + options_.climb_s; }
  /// True once the whole roll has been commanded.
  bool done(double t_s) const;
  /// Nominal end of the manoeuvre.
  double end_time_s() const { return start_s_ + options_.climb_s + options_.roll_s; }
  const FlipOptions& options() const { return options_; }

 private:
  double roll_angle_rad(double tau_s) const;  // cumulative roll after tau_s of rolling

  FlipOptions options_;
  double start_s_ = 0.0;
  double yaw_rad_ = 0.0;
  double roll_start_s_ = 0.0;
  bool rolling_ = false;
};

}  // namespace navbox::sim
