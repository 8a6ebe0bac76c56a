// navbox-rt-sim --mission on pc-sim: the main thread plays the mission daemon. It
// runs the mission's script through the control thread's command ring
// (MissionPilot), logs the state machine's transitions, and keeps the
// figures of the flight (tracking error while flying, the states visited)
// for the final report. Not real-time: the main thread.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/mission/script_runner.hpp"
#include "sim/pc_sim/mission_pilot.hpp"

namespace navbox::app {

class MissionFlight {
 public:
  MissionFlight(const sim::Mission& mission, RtChannels& channels, hal::Clock& clock, std::int64_t t0_ns);

  /// One main-loop period: the script, the transitions, the figures.
  void step();
  /// The script ran and the vehicle is powered off, or an emergency landing
  /// ended, or the mission's time is up.
  [[nodiscard]] bool done() const { return done_; }

  void print_summary(double touchdown_speed_mps) const;
  /// The "flight" member of the final JSON report.
  [[nodiscard]] nlohmann::json json(double touchdown_speed_mps) const;

 private:
  const sim::Mission& mission_;
  hal::Clock& clock_;
  std::int64_t t0_ns_;
  MissionPilot pilot_;
  sim::ScriptRunner script_;
  control::FlightState last_state_ = control::FlightState::kPreparation;
  std::vector<std::pair<double, std::string>> timeline_;
  double sum_track2_ = 0.0, max_track_ = 0.0;
  std::size_t n_track_ = 0;
  std::string failure_;
  double emergency_end_s_ = -1.0;
  double end_s_ = 0.0;
  bool done_ = false;
};

}  // namespace navbox::app
