// What lies under navbox-rt's process: the devices its drivers run on, where
// the filter's initial state comes from, and any threads and reports of the
// hardware itself. A real board's hardware is its Linux devices
// (linux_hardware.hpp); the pc-sim board's is the simulated hardware of
// sim/pc_sim, plugged in by the simulation build of the same process
// (navbox-rt-sim), as PX4's SITL target plugs in its simulator.
#pragma once

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivers/imu_driver.hpp"
#include "hal/board/board_config.hpp"
#include "hal/interfaces/can_bus.hpp"
#include "hal/interfaces/clock.hpp"
#include "hal/interfaces/gpio_edge_input.hpp"
#include "hal/interfaces/rt_thread.hpp"
#include "hal/interfaces/spi_device.hpp"
#include "rt_core/app/rt_channels.hpp"
#include "rt_core/app/task_stats.hpp"
#include "rt_core/app/thread_set.hpp"
#include "rt_core/control/control_types.hpp"
#include "rt_core/estimation/lr_ins.hpp"

namespace navbox::app {

/// The devices the drivers are built on; owned by the hardware.
struct RtDevices {
  hal::SpiDevice* imu_spi = nullptr;
  hal::GpioEdgeInput* imu_data_ready = nullptr;  ///< nullptr: the imu thread polls every period
  hal::GpioEdgeInput* trigger_gpio = nullptr;
  hal::CanBus* autopilot_bus = nullptr;
};

/// The filter's initial state and its uncertainty.
struct InitialState {
  estimation::DirectState<double> x0{};
  std::int64_t t_ns = 0;
  estimation::InitialSigmas sigma{};
};

/// Exit status of a start-up step: 0 on success, else what the process returns.
using StartStatus = int;

class RtHardware {
 public:
  virtual ~RtHardware() = default;

  /// Opens (or builds) the devices of board b; prints what failed and what
  /// to check. filter: the filter's options (the camera the simulated world
  /// mounts); vehicle: the vehicle file's model of the vehicle (the mass a
  /// simulated mission plans with).
  [[nodiscard]] virtual StartStatus open(const board::BoardConfig& b, const estimation::LrInsOptions& filter,
                                         const control::VehicleParameters& vehicle) = 0;
  [[nodiscard]] virtual RtDevices devices() = 0;

  /// The filter's initial state, for threads that start at t0_ns.
  /// datum_sigma_m: the uncertainty of the barometer's height datum.
  [[nodiscard]] virtual StartStatus initial_state(drivers::ImuDriver& imu, hal::Clock& clock,
                                                  const board::BoardConfig& b, std::int64_t t0_ns,
                                                  double datum_sigma_m, InitialState& out) = 0;

  /// Threads of the hardware itself, started after the RT threads; false
  /// (with a message) if one could not start.
  virtual bool start_threads(ThreadSet& /*threads*/, RtChannels& /*channels*/, hal::Clock& /*clock*/,
                             const board::BoardConfig& /*b*/, hal::RtPolicy /*policy*/, std::int64_t /*t0_ns*/) {
    return true;
  }
  /// Their execution statistics, for the health line and the final report.
  virtual void add_task_stats(std::vector<TaskStats*>& /*tasks*/) {}

  /// Period of the main thread's loop [ns].
  [[nodiscard]] virtual std::int64_t main_period_ns() const { return 100'000'000; }
  /// One period of the main thread's loop (not real-time).
  virtual void step_main() {}
  /// The run is over (a simulated flight or mission ended).
  [[nodiscard]] virtual bool finished() const { return false; }

  /// After the threads stopped: prints the hardware's summary and adds its
  /// members to the final JSON report.
  virtual void report(nlohmann::json& /*final_report*/) const {}
};

}  // namespace navbox::app
