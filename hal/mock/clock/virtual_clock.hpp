// Virtual time for lock-step simulation (DESIGN.md "The mock HAL"): a
// hal::Clock whose now_ns() only moves when the simulation moves it.
//
// Lock-step contract:
//  * One thread owns time: the simulation loop calls set_ns()/advance_ns()
//    between steps and then runs the components of that step in order.
//  * A component that calls sleep_until_ns(t) in virtual time does not wait:
//    if t is in the future the clock jumps to t (its periodic loop "woke up"),
//    otherwise it returns at once. So a component may only sleep when it is
//    the one the loop is running; two threads sleeping on one VirtualClock
//    would race each other forward and is not a lock-step simulation.
//  * Time never goes backwards: set_ns() to an earlier time is refused.
// now_ns() may be read from any thread (atomic); the moves are lock-free.
#pragma once

#include <atomic>
#include <cstdint>

#include "hal/interfaces/clock.hpp"

namespace navbox::mock {

class VirtualClock final : public hal::Clock {
 public:
  explicit VirtualClock(std::int64_t start_ns = 0) : now_ns_(start_ns) {}

  [[nodiscard]] std::int64_t now_ns() const override {
    return now_ns_.load(std::memory_order_acquire);
  }
  /// Jumps to t_ns if it is in the future; returns at once otherwise.
  hal::Status sleep_until_ns(std::int64_t t_ns) override;

  /// Sets the time; kInvalidArgument (time unchanged) if t_ns < now_ns().
  hal::Status set_ns(std::int64_t t_ns);
  /// Moves the time forward by dt_ns >= 0; kInvalidArgument if dt_ns < 0.
  hal::Status advance_ns(std::int64_t dt_ns);

 private:
  /// Raises now_ns_ to at least t_ns (compare-and-swap loop).
  void raise_to(std::int64_t t_ns);

  std::atomic<std::int64_t> now_ns_;
};

}  // namespace navbox::mock
