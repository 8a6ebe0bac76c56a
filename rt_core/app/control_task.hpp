// The control thread (DESIGN.md "Threads", 100 Hz): the flight logic
// (rt_core/control/flight_control.hpp: low-level state machine, reference
// generator, position controller of eq. 50, fusion monitor, emergency descent
// on the raw barometric altitude) flying the vehicle on the imu thread's 1 kHz
// direct state through the autopilot link. Each period it
//  * takes flight commands and paths from the main thread's ring and answers
//    each (accepted, or the reason it was refused);
//  * reads the direct state (seqlock), the filter's status (its sigmas,
//    cycle time, delta-pose counters), the raw altitude and the companion's
//    liveliness (link thread), polls the autopilot link;
//  * runs one FlightControl step and sends its command;
//  * publishes the flight state for the main thread, and tells the main
//    thread's log what the watchdog saw (IMU, filter, companion silent).
#pragma once

#include "drivers/autopilot_can/autopilot_link.hpp"
#include "hal/interfaces/clock.hpp"
#include "rt_core/app/link_task.hpp"
#include "rt_core/app/rt_channels.hpp"
#include "rt_core/app/task_stats.hpp"
#include "rt_core/control/flight_control.hpp"

namespace navbox::app {

class ControlTask {
 public:
  /// link_status: the link thread's published status (companion liveliness);
  /// nullptr when the board has no companion link.
  ControlTask(hal::Clock& clock, RtChannels& channels, std::int64_t period_ns, drivers::AutopilotLink& autopilot,
              const control::FlightControlOptions& flight, const executive::Seqlock<LinkStatus>* link_status);

  static void body(void* self) { static_cast<ControlTask*>(self)->run(); }
  [[nodiscard]] TaskStats& stats() { return stats_; }
  /// Direct-state reads that found the imu thread mid-write every retry.
  [[nodiscard]] std::uint64_t state_read_failures() const { return read_failures_.load(std::memory_order_relaxed); }
  /// The autopilot link as the control thread last saw it.
  [[nodiscard]] drivers::LinkState autopilot_state() const { return autopilot_state_.load(std::memory_order_relaxed); }
  /// Read only after the thread has finished.
  [[nodiscard]] const drivers::AutopilotLinkCounters& autopilot_counters() const { return autopilot_.counters(); }
  [[nodiscard]] const control::FlightControl& flight() const { return flight_; }

 private:
  void run();
  void step(std::int64_t now_ns);
  void serve_requests(double t_s);
  control::FusionHealthSample health(double t_s);

  hal::Clock& clock_;
  RtChannels& channels_;
  std::int64_t period_ns_;
  drivers::AutopilotLink& autopilot_;
  control::FlightControl flight_;
  const executive::Seqlock<LinkStatus>* link_status_;
  TaskStats stats_;
  FastState fast_{};
  FilterStatus filter_{};
  LinkStatus link_{};
  RawAltitude altitude_{};
  std::uint64_t altitude_seq_ = 0;
  FlightRequest request_{};  ///< one request buffer (2.6 kB), not on the stack
  std::atomic<std::uint64_t> read_failures_{0};
  std::atomic<drivers::LinkState> autopilot_state_{drivers::LinkState::kLost};
};

}  // namespace navbox::app
