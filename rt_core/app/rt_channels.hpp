// Everything the threads of navbox-rt exchange (DESIGN.md "Threads"): the
// lock-free SPSC rings between producer and consumer threads, the seqlocks
// of the published states, and the stop flag. One object, created before the
// threads start, never resized; each ring has exactly one producer thread
// and one consumer thread, named next to it.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include "rt_core/control/flight_control.hpp"
#include "rt_core/estimation/inputs.hpp"
#include "rt_core/estimation/lr_ins.hpp"
#include "rt_core/estimation/output_predictor.hpp"
#include "rt_core/executive/seqlock.hpp"
#include "rt_core/executive/spsc_ring.hpp"
#include "rt_core/executive/watchdog.hpp"
#include "rt_core/link/link_rings.hpp"

namespace navbox::app {

/// The imu thread's direct state at 1 kHz (output predictor).
struct FastState {
  std::int64_t t_ns = 0;
  std::uint32_t frame_id = 0;
  estimation::DirectState<double> x{};
  /// Measured acceleration C_nav_body (f - b_a) + g of the last sample (the
  /// disturbance observer's x_dd, eq. 50).
  Eigen::Vector3d a_nav_mps2 = Eigen::Vector3d::Zero();
};

/// The raw barometric altitude of the IMU's pressure sensor (ADIS16407
/// BARO_OUT) above its value at start-up, for the emergency descent.
struct RawAltitude {
  std::int64_t t_ns = 0;
  std::uint64_t seq = 0;  ///< new pressure samples so far
  double height_m = 0.0;
};

/// A command for the control thread's flight logic (operator / mission).
struct FlightRequest {
  std::uint64_t id = 0;
  bool is_path = false;
  control::FlightCommand command = control::FlightCommand::kFinishPreparation;
  std::uint32_t waypoint_count = 0;
  std::array<control::Waypoint, control::ReferenceGenerator::kMaxWaypoints> waypoints{};
};

/// The control thread's answer to one FlightRequest.
struct FlightReply {
  std::uint64_t id = 0;
  control::PathCommandResult result{};
};

/// What the control thread publishes each period.
struct ControlStatus {
  std::int64_t t_ns = 0;
  control::FlightState state = control::FlightState::kPreparation;
  bool path_complete = false;
  bool has_failure = false;
  control::FusionFailure failure = control::FusionFailure::kNotFinite;
  control::ReferenceSample reference{};
  control::AttitudeThrustCommand command{};
  double tracking_error_m = 0.0;  ///< |reference - estimate| while the loop is closed
};

/// What the filter thread publishes after each cycle for the health line.
struct FilterStatus {
  std::int64_t t_ns = 0;
  std::uint64_t cycles = 0;
  int slot_count = 0;
  int clone_count = 0;
  std::uint32_t frame_id = 0;
  std::uint64_t queued_measurements = 0;
  estimation::LrInsCounters counters{};
  std::uint64_t rejections_total = 0;
  estimation::RejectionCounters rejections{};
  Eigen::Vector3d sigma_p_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_v_mps = Eigen::Vector3d::Zero();
  bool healthy = true;  ///< finite state, PSD covariance, no failed prediction
};

/// The true state of the simulated world (pc-sim only), for the health line's
/// estimate error.
struct TruthSample {
  std::int64_t t_ns = 0;
  Eigen::Vector3d p_nav_body_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_nav_body_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_nav_body = Eigen::Quaterniond::Identity();
  const char* phase = "";
};

}  // namespace navbox::app

// The seqlock copies these bytewise: Eigen fixed-size members are plain arrays.
template <>
struct navbox::executive::SeqlockPayload<navbox::app::FastState> : std::true_type {};
template <>
struct navbox::executive::SeqlockPayload<navbox::app::FilterStatus> : std::true_type {};
template <>
struct navbox::executive::SeqlockPayload<navbox::app::TruthSample> : std::true_type {};
template <>
struct navbox::executive::SeqlockPayload<navbox::app::RawAltitude> : std::true_type {};
template <>
struct navbox::executive::SeqlockPayload<navbox::app::ControlStatus> : std::true_type {};

namespace navbox::app {

/// Drop counter of one ring, written by its producer only.
struct DropCounter {
  std::atomic<std::uint64_t> drops{0};
  void count() { drops.store(drops.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t value() const { return drops.load(std::memory_order_relaxed); }
};

struct RtChannels {
  // imu -> filter: every validated IMU sample.
  executive::SpscRing<estimation::ImuSample, 256> imu_samples;
  DropCounter imu_samples_drops;
  // filter -> imu: the filter's state after each cycle (output predictor rebase).
  executive::SpscRing<estimation::FilterSnapshot, 8> snapshots;
  DropCounter snapshots_drops;
  // trigger -> filter: clone requests.
  executive::SpscRing<estimation::TriggerEvent, 64> triggers;
  DropCounter triggers_drops;
  // trigger -> link: trigger events for the companion.
  link::TriggerOutRing triggers_out;
  DropCounter triggers_out_drops;
  // filter -> link: state estimates (at the filter rate) and health (1 Hz).
  link::StateOutRing state_out;
  DropCounter state_out_drops;
  link::HealthOutRing health_out;
  // pc-sim hardware -> link: true camera pose of every exposure (simulation only).
  link::SimCameraPoseOutRing sim_camera_poses;
  DropCounter sim_camera_poses_drops;
  // link -> filter: validated measurements from the companion.
  link::DeltaPoseInRing delta_poses;
  link::PrfInRing prf_observations;

  executive::Seqlock<FastState> fast_state;
  executive::Seqlock<FilterStatus> filter_status;
  executive::Seqlock<TruthSample> truth;
  // imu -> control: the barometric altitude (emergency descent).
  executive::Seqlock<RawAltitude> raw_altitude;
  // main -> control: flight commands and paths; control -> main: the answers.
  executive::SpscRing<FlightRequest, 4> flight_requests;
  executive::SpscRing<FlightReply, 4> flight_replies;
  // control -> main, health line: the flight logic's state.
  executive::Seqlock<ControlStatus> control_status;

  // Supervised sources: the imu thread beats per valid sample, the filter
  // thread per cycle and per delta pose it takes from the companion.
  executive::Watchdog<4> watchdog;
  int imu_source = -1;
  int filter_source = -1;
  int companion_source = -1;
  // control -> main: what the watchdog told the state machine, for the log.
  executive::SpscRing<executive::WatchdogEvent, 16> watchdog_events;

  std::atomic<bool> stop{false};

  [[nodiscard]] link::LinkRings link_rings() {
    return {state_out, triggers_out, health_out, &sim_camera_poses, delta_poses, prf_observations};
  }
  [[nodiscard]] bool stopping() const { return stop.load(std::memory_order_relaxed); }
};

}  // namespace navbox::app

