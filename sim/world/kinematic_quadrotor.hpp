// The vehicle of the simulated world: a true state advanced tick by tick by
// exact zero-order-hold propagation of the IMU signals decided for the tick.
// Holds the previous state too, so an instant inside the last tick (a camera
// trigger) can be evaluated exactly with truth_between().
#pragma once

#include <cmath>
#include <cstdint>

#include "sim/world/truth_state.hpp"
#include "sim/world/zoh_propagation.hpp"

namespace navbox::sim {

class KinematicQuadrotor {
 public:
  /// Tick period dt_ns = round(1e9 / rate_hz) (180 Hz: 5 555 556 ns).
  explicit KinematicQuadrotor(double rate_hz, const TruthState& initial = {})
      : dt_ns_(std::llround(1e9 / rate_hz)), state_(initial), previous_(initial) {}

  const TruthState& advance(const HeldImuSignals& held) {
    previous_ = state_;
    state_ = propagate_zoh(previous_, held, dt_ns_);
    return state_;
  }

  const TruthState& state() const { return state_; }
  const TruthState& previous() const { return previous_; }
  std::int64_t dt_ns() const { return dt_ns_; }
  double dt_s() const { return static_cast<double>(dt_ns_) * 1e-9; }
  double time_s() const { return static_cast<double>(state_.t_ns) * 1e-9; }

 private:
  std::int64_t dt_ns_;
  TruthState state_;
  TruthState previous_;
};

}  // namespace navbox::sim
