// A frame-level simulated autopilot on a CAN endpoint: it speaks the
// autopilot protocol (drivers/autopilot_can/PROTOCOL.md) exactly as the real
// one is specified to, so AutopilotLink can be tested end to end. The flight
// behaviour (attitude loop, motors) comes later; this is the protocol side:
//  * parses setpoints, refusing (and counting) bad CRC, wrong length, out of
//    range fields, unknown identifiers and replayed / out-of-order sequence
//    counters;
//  * sends status at 50 Hz and heartbeat at 10 Hz, each with its own rolling
//    counter;
//  * no valid setpoint for setpoint_timeout_ns -> failsafe: holds level
//    attitude, zero yaw rate and a thrust below hover (it descends), reported
//    in status; it returns to tracking only after recovery_setpoints valid
//    setpoints in a row (reason kRecovering meanwhile).
// Lock-step: call step(now_ns) every simulation tick (1 kHz or finer); it
// drains the endpoint with zero timeout. No allocation.
#pragma once

#include <cstdint>

#include "drivers/autopilot_can/autopilot_protocol.hpp"
#include "hal/interfaces/can_bus.hpp"

namespace navbox::mock {

struct SimulatedAutopilotOptions {
  std::int64_t setpoint_timeout_ns = 50'000'000;   ///< 5 setpoint periods
  std::uint32_t recovery_setpoints = 10;           ///< valid in a row to leave failsafe
  std::int64_t status_period_ns = 20'000'000;      ///< 50 Hz
  std::int64_t heartbeat_period_ns = 100'000'000;  ///< 10 Hz
  double hover_thrust_fraction = 0.5;
  double failsafe_descent_margin = 0.05;  ///< failsafe thrust = hover - margin
  std::uint16_t battery_mv = 16'000;
};

struct SimulatedAutopilotCounters {
  std::uint64_t setpoints_accepted = 0;
  std::uint64_t setpoints_lost = 0;  ///< sequence gaps
  std::uint64_t bad_crc = 0;
  std::uint64_t wrong_length = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t bad_sequence = 0;  ///< replayed or out of order
  std::uint64_t unknown_id = 0;
  std::uint64_t extended_or_remote = 0;
  std::uint64_t failsafe_entries = 0;
  std::uint64_t status_sent = 0;
  std::uint64_t heartbeats_sent = 0;
  std::uint64_t send_failures = 0;
};

class SimulatedAutopilot {
 public:
  SimulatedAutopilot(hal::CanBus& endpoint, const SimulatedAutopilotOptions& options = {});

  /// Installs the acceptance filter of the protocol block (start-up).
  hal::Status start();
  /// One simulation tick at now_ns.
  void step(std::int64_t now_ns);

  [[nodiscard]] drivers::autopilot_can::AutopilotMode mode() const { return mode_; }
  [[nodiscard]] drivers::autopilot_can::FailsafeReason failsafe_reason() const { return reason_; }
  /// The last accepted setpoint, in physical units.
  [[nodiscard]] const drivers::autopilot_can::AttitudeThrustSetpoint& last_setpoint() const {
    return last_setpoint_;
  }
  [[nodiscard]] std::uint8_t last_setpoint_seq() const { return last_setpoint_seq_; }
  /// What the autopilot flies now: the setpoint when tracking, level
  /// attitude with descent thrust in failsafe, zero thrust in standby.
  [[nodiscard]] drivers::autopilot_can::AttitudeThrustSetpoint applied_command() const;
  [[nodiscard]] const SimulatedAutopilotCounters& counters() const { return counters_; }

  // Fault knobs for tests.
  void set_heartbeat_enabled(bool enabled) { heartbeat_enabled_ = enabled; }
  void set_status_enabled(bool enabled) { status_enabled_ = enabled; }
  void set_battery_mv(std::uint16_t mv) { options_.battery_mv = mv; }

 private:
  void handle(const hal::CanFrame& frame, std::int64_t now_ns);
  void refuse(drivers::autopilot_can::DecodeError e);
  void send_status(std::int64_t now_ns);
  void send_heartbeat(std::int64_t now_ns);

  hal::CanBus& bus_;
  SimulatedAutopilotOptions options_;
  drivers::autopilot_can::SequenceCheck setpoint_seq_;
  drivers::autopilot_can::AutopilotMode mode_ = drivers::autopilot_can::AutopilotMode::kStandby;
  drivers::autopilot_can::FailsafeReason reason_ = drivers::autopilot_can::FailsafeReason::kNone;
  drivers::autopilot_can::AttitudeThrustSetpoint last_setpoint_{};
  std::uint8_t last_setpoint_seq_ = 0;
  bool have_setpoint_ = false;
  std::int64_t last_setpoint_ns_ = 0;
  std::uint32_t valid_in_a_row_ = 0;
  std::uint8_t setpoint_rejects_ = 0;
  bool started_clock_ = false;
  std::int64_t start_ns_ = 0;
  std::int64_t next_status_ns_ = 0;
  std::int64_t next_heartbeat_ns_ = 0;
  std::uint8_t status_seq_ = 0;
  std::uint8_t heartbeat_seq_ = 0;
  bool heartbeat_enabled_ = true;
  bool status_enabled_ = true;
  SimulatedAutopilotCounters counters_{};
};

}  // namespace navbox::mock
