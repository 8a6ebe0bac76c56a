// The pc-sim board's hardware under navbox-rt's process (navbox-rt-sim): the
// simulated hardware (pc_sim_hardware.hpp) with its world thread ticking
// above the imu thread, the filter started from the simulated world's truth
// with an error drawn from its initial covariance (SITL's "home"), and, with
// a mission, the main thread playing the mission daemon (mission_flight.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "rt_core/app/rt_hardware.hpp"
#include "sim/pc_sim/mission_flight.hpp"
#include "sim/pc_sim/pc_sim_hardware.hpp"
#include "sim/pc_sim/world_task.hpp"

namespace navbox::app {

/// navbox-rt-sim's options beyond navbox-rt's.
struct PcSimCommandLine {
  std::uint64_t seed = 1;   ///< the simulated world's seed
  double from_s = 16.0;     ///< where in the thesis flight to start (16: after the flip)
  std::string mission;      ///< a mission flown closed loop instead of the thesis flight
};

class PcSimRtHardware final : public RtHardware {
 public:
  explicit PcSimRtHardware(const PcSimCommandLine& command_line) : command_line_(command_line) {}

  [[nodiscard]] StartStatus open(const board::BoardConfig& b, const estimation::LrInsOptions& filter,
                                 const control::VehicleParameters& vehicle) override;
  [[nodiscard]] RtDevices devices() override;
  [[nodiscard]] StartStatus initial_state(drivers::ImuDriver& imu, hal::Clock& clock, const board::BoardConfig& b,
                                          std::int64_t t0_ns, double datum_sigma_m, InitialState& out) override;
  bool start_threads(ThreadSet& threads, RtChannels& channels, hal::Clock& clock, const board::BoardConfig& b,
                     hal::RtPolicy policy, std::int64_t t0_ns) override;
  void add_task_stats(std::vector<TaskStats*>& tasks) override;
  [[nodiscard]] std::int64_t main_period_ns() const override { return flight_ ? 20'000'000 : 100'000'000; }
  void step_main() override;
  [[nodiscard]] bool finished() const override;
  void report(nlohmann::json& final_report) const override;

 private:
  StartStatus load_mission(double mass_kg);

  PcSimCommandLine command_line_;
  std::optional<sim::Mission> mission_;
  std::unique_ptr<PcSimHardware> hardware_;
  std::unique_ptr<WorldTask> world_task_;
  std::optional<MissionFlight> flight_;
  bool uses_data_ready_ = false;
};

}  // namespace navbox::app
