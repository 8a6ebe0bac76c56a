// The world thread of the pc-sim board: ticks the simulated hardware once per
// IMU sample period in real time, above the imu thread's priority (the
// hardware is not preempted by the software that reads it). Stops the
// process when the flight ends.
#pragma once

#include "hal/interfaces/clock.hpp"
#include "sim/pc_sim/pc_sim_hardware.hpp"
#include "rt_core/app/task_stats.hpp"

namespace navbox::app {

class WorldTask {
 public:
  WorldTask(PcSimHardware& hardware, hal::Clock& clock, RtChannels& channels, std::int64_t t0_ns)
      : hardware_(hardware),
        clock_(clock),
        channels_(channels),
        t0_ns_(t0_ns),
        stats_("world", hardware.tick_period_ns(), hardware.tick_period_ns() / 5) {}

  static void body(void* self) { static_cast<WorldTask*>(self)->run(); }
  [[nodiscard]] TaskStats& stats() { return stats_; }
  [[nodiscard]] bool flight_finished() const { return flight_finished_.load(std::memory_order_acquire); }

 private:
  void run();

  PcSimHardware& hardware_;
  hal::Clock& clock_;
  RtChannels& channels_;
  std::int64_t t0_ns_;
  TaskStats stats_;
  std::atomic<bool> flight_finished_{false};
};

}  // namespace navbox::app
