// The simulated hardware of the pc-sim board (DESIGN.md "The mock HAL": on
// pc-sim the world lives inside navbox-rt, as in ArduPilot's SITL). One tick
// per IMU sample period, run by the world thread in real time: the truth
// (the thesis' 300 s flight, or with a mission the simulated quadrotor flown
// by the autopilot's applied command, pc_sim_truth.hpp) advances one step, the simulated IMU chip of the
// board's model (ADIS16407 or ADIS16470) gets the new measurement with its
// data-sheet noise, and the ADIS16407's pressure sensor the barometric
// pressure of the true height (25 Hz, 0.3 m of noise) (the chip's data-ready
// edge goes to the imu thread's GPIO line), a
// camera exposure becomes an edge on the trigger GPIO line, and the true
// camera pose of the exposure goes to the link thread for the simulated VO
// process, and the simulated autopilot behind the mock CAN bus runs its
// protocol (setpoints in, status and heartbeat out). Simulated time 0 is anchored at a monotonic time t0, so every
// timestamp the RT threads see is a monotonic-clock time.
//
// The real drivers run above it: the IMU driver over the SPI device, the trigger
// capture over the GPIO line. Nothing here is used on a real board.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include "hal/board/board_config.hpp"
#include "sim/devices/imu_chip/simulated_imu_chip.hpp"
#include "hal/mock/can/mock_can_bus.hpp"
#include "sim/devices/autopilot/simulated_autopilot.hpp"
#include "hal/mock/gpio/mock_gpio_edge_input.hpp"
#include "sim/world/camera_trigger.hpp"
#include "sim/world/imu_model.hpp"
#include "sim/world/baro_model.hpp"
#include "sim/pc_sim/pc_sim_truth.hpp"
#include "rt_core/app/rt_channels.hpp"
#include "rt_core/executive/seqlock.hpp"

namespace navbox::app {

struct PcSimOptions {
  std::uint64_t seed = 1;
  board::ImuModel imu_model = board::ImuModel::kAdis16407;
  double imu_rate_hz = 1000.0;
  double camera_rate_hz = 9.5;
  std::uint32_t trigger_line = 0;
  std::uint32_t data_ready_line = 1;
  double duration_s = 300.0;   ///< flight length (the thesis flight is 300 s)
  /// Where in the flight the process starts: the truth is advanced to this
  /// time in virtual time before the threads run. The default skips the flip
  /// (12-16 s): its roll peaks at 900 °/s, three times the ADIS16407's
  /// ±300 °/s range, so the simulated chip saturates as the real one would
  /// and the driver rejects those samples (start at 0 to see it).
  double start_s = 16.0;
  estimation::CameraExtrinsics camera{};
  /// A mission: the vehicle is flown closed loop by navbox-rt (pc_sim_truth.hpp)
  /// instead of the thesis flight being replayed; start_s and duration_s do not apply.
  std::optional<sim::Mission> mission;
  double baro_rate_hz = 25.0;  ///< the chip's pressure sensor (ADIS16407 BARO_OUT)
  double baro_sigma_m = 0.3;   ///< its noise as a height (Paper 3 §5.1's barometer)
};

/// The simulated chip as the imu thread's SPI device. The world thread never
/// touches the chip: it publishes each new internal sample through a seqlock
/// (wait-free for it), and the imu thread applies the newest one to the
/// chip's registers right before its own transfer, so the chip has exactly
/// one user. (A lock shared by the two would be a priority inversion: on one
/// CPU the higher-priority world thread would spin on a lock held by the
/// preempted imu thread forever.)
struct ChipSample {
  std::int64_t t_ns = 0;
  Eigen::Vector3d omega_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_body_mps2 = Eigen::Vector3d::Zero();
  double pressure_mbar = 0.0;
};

}  // namespace navbox::app

template <>
struct navbox::executive::SeqlockPayload<navbox::app::ChipSample> : std::true_type {};

namespace navbox::app {

class SimulatedImuBus final : public hal::SpiDevice {
 public:
  explicit SimulatedImuBus(sim::SimulatedImuChip& chip) : chip_(chip) {}
  hal::Status configure(const hal::SpiConfig& config) override;
  hal::Status transfer(std::span<const hal::SpiSegment> segments) override;
  /// World thread: the chip's next internal sample.
  void publish(const ChipSample& sample) { pending_.write(sample); }

 private:
  void apply_pending();

  sim::SimulatedImuChip& chip_;
  executive::Seqlock<ChipSample> pending_;
  std::uint64_t applied_version_ = 0;
};

class PcSimHardware {
 public:
  explicit PcSimHardware(const PcSimOptions& options);

  /// Anchor the start of the flown part (options.start_s) at the monotonic time t0_ns.
  void anchor(std::int64_t t0_ns) { t0_ns_ = t0_ns; }
  [[nodiscard]] std::int64_t to_monotonic_ns(std::int64_t sim_ns) const { return t0_ns_ + (sim_ns - start_ns_); }

  /// One tick (world thread). Publishes the truth into channels.truth and the
  /// exposure's camera pose into channels.sim_camera_poses.
  void tick(RtChannels& channels);
  [[nodiscard]] bool finished() const { return truth_.finished(options_.duration_s); }
  [[nodiscard]] std::int64_t tick_period_ns() const { return truth_.dt_ns(); }
  [[nodiscard]] double time_s() const { return truth_.time_s(); }

  /// The true state at the start of the flown part (before its first tick).
  [[nodiscard]] const sim::TruthState& truth() const { return truth_.state(); }
  /// Closed loop: the simulated vehicle (nullptr when the thesis flight is replayed).
  [[nodiscard]] const sim::SimulatedQuadrotor* vehicle() const { return truth_.vehicle(); }
  /// Read after the world thread stopped.
  [[nodiscard]] const PcSimTruth& truth_source() const { return truth_; }

  // The devices the drivers are built on.
  [[nodiscard]] hal::SpiDevice& imu_spi() { return imu_bus_; }
  [[nodiscard]] hal::GpioEdgeInput& imu_data_ready() { return data_ready_gpio_; }
  [[nodiscard]] hal::GpioEdgeInput& trigger_gpio() { return trigger_gpio_; }
  [[nodiscard]] mock::MockGpioEdgeInput& trigger_line() { return trigger_gpio_; }
  /// navbox's end of the CAN bus (the autopilot is the other end).
  [[nodiscard]] hal::CanBus& autopilot_bus() { return can_.endpoint(0); }
  [[nodiscard]] mock::MockCanBus& can() { return can_; }
  [[nodiscard]] const mock::SimulatedAutopilot& autopilot() const { return autopilot_; }

  [[nodiscard]] const PcSimOptions& options() const { return options_; }
  [[nodiscard]] std::uint64_t exposures() const { return exposures_.load(std::memory_order_relaxed); }

 private:
  PcSimOptions options_;
  PcSimTruth truth_;
  sim::ImuModel imu_model_;
  sim::CameraTrigger camera_trigger_;
  std::unique_ptr<sim::SimulatedImuChip> chip_;
  SimulatedImuBus imu_bus_;
  mock::MockGpioEdgeInput data_ready_gpio_;
  mock::MockGpioEdgeInput trigger_gpio_;
  mock::MockCanBus can_;
  mock::SimulatedAutopilot autopilot_;
  std::int64_t t0_ns_ = 0;
  std::int64_t start_ns_ = 0;  ///< simulated time of the first flown tick's start
  std::atomic<std::uint64_t> exposures_{0};
  sim::BaroModel baro_;  ///< the chip's pressure sensor, as the height it reads
  double pressure_mbar_ = kDatumPressure_mbar;
  static constexpr double kDatumPressure_mbar = 1013.25;
};

}  // namespace navbox::app
