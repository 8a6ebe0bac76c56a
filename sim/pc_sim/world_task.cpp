#include "sim/pc_sim/world_task.hpp"

#include "rt_core/app/periodic_loop.hpp"

namespace navbox::app {

void WorldTask::run() {
  // Tick k (simulated time (k+1)·dt) is released at t0 + (k+1)·dt: the sample
  // exists when its timestamp is reached, as on the real chip.
  run_periodic(
      stats_, clock_, channels_, hardware_.tick_period_ns(),
      [this](const executive::Release& r) {
        // A late world must not skip physics: catch up tick by tick (the skips are counted).
        for (std::uint64_t k = 0; k < r.skipped && !hardware_.finished(); ++k) hardware_.tick(channels_);
        if (hardware_.finished()) return false;
        hardware_.tick(channels_);
        return true;
      },
      t0_ns_ + hardware_.tick_period_ns());
  flight_finished_.store(hardware_.finished(), std::memory_order_release);
}

}  // namespace navbox::app
