// SimulatedAutopilot: the autopilot's side of the CAN protocol (see the header).
#include "sim/devices/autopilot/simulated_autopilot.hpp"

#include <array>

namespace navbox::mock {

namespace ap = drivers::autopilot_can;

namespace {
constexpr int kMaxFramesPerStep = 64;
}  // namespace

SimulatedAutopilot::SimulatedAutopilot(hal::CanBus& endpoint,
                                       const SimulatedAutopilotOptions& options)
    : bus_(endpoint), options_(options) {}

hal::Status SimulatedAutopilot::start() {
  const std::array<hal::CanFilter, 1> filter = {
      hal::CanFilter{.id = ap::kBlockId, .mask = ap::kBlockMask, .extended = false}};
  return bus_.set_filters(filter);
}

ap::AttitudeThrustSetpoint SimulatedAutopilot::applied_command() const {
  switch (mode_) {
    case ap::AutopilotMode::kTracking:
      return last_setpoint_;
    case ap::AutopilotMode::kFailsafe:
      return ap::AttitudeThrustSetpoint{.thrust_fraction = options_.hover_thrust_fraction -
                                                           options_.failsafe_descent_margin};
    case ap::AutopilotMode::kStandby:
      break;
  }
  return ap::AttitudeThrustSetpoint{};
}

void SimulatedAutopilot::refuse(ap::DecodeError e) {
  ++setpoint_rejects_;
  (void)ap::count_decode_error(e, counters_);
}

void SimulatedAutopilot::handle(const hal::CanFrame& frame, std::int64_t now_ns) {
  if (frame.extended || frame.remote) {
    refuse(ap::DecodeError::kExtendedOrRemote);
    return;
  }
  if (frame.id != ap::kSetpointId) {
    ++counters_.unknown_id;  // not addressed to the autopilot
    return;
  }
  ap::SetpointMessage msg;
  if (const ap::DecodeError e = ap::decode_setpoint(frame, msg); e != ap::DecodeError::kOk) {
    refuse(e);
    return;
  }
  const ap::SequenceVerdict verdict = setpoint_seq_.check(msg.seq);
  if (verdict == ap::SequenceVerdict::kReplay || verdict == ap::SequenceVerdict::kOutOfOrder) {
    ++counters_.bad_sequence;
    ++setpoint_rejects_;
    return;
  }
  if (verdict == ap::SequenceVerdict::kGap) counters_.setpoints_lost += setpoint_seq_.lost();
  ++counters_.setpoints_accepted;
  last_setpoint_ = ap::unscale_setpoint(msg.counts);
  last_setpoint_seq_ = msg.seq;
  last_setpoint_ns_ = now_ns;
  have_setpoint_ = true;
  switch (mode_) {
    case ap::AutopilotMode::kStandby:
      mode_ = ap::AutopilotMode::kTracking;
      break;
    case ap::AutopilotMode::kFailsafe:
      reason_ = ap::FailsafeReason::kRecovering;
      if (++valid_in_a_row_ >= options_.recovery_setpoints) {
        mode_ = ap::AutopilotMode::kTracking;
        reason_ = ap::FailsafeReason::kNone;
      }
      break;
    case ap::AutopilotMode::kTracking:
      break;
  }
}

void SimulatedAutopilot::send_status(std::int64_t /*now_ns*/) {
  ap::StatusMessage msg;
  msg.seq = status_seq_++;
  msg.mode = mode_;
  msg.failsafe_reason = reason_;
  msg.setpoint_echo_seq = last_setpoint_seq_;
  msg.battery_mv = options_.battery_mv;
  msg.setpoint_rejects = setpoint_rejects_;
  hal::CanFrame frame;
  ap::encode_status(msg, frame);
  if (bus_.send(frame, 0).ok()) {
    ++counters_.status_sent;
  } else {
    ++counters_.send_failures;
  }
}

void SimulatedAutopilot::send_heartbeat(std::int64_t now_ns) {
  ap::HeartbeatMessage msg;
  msg.seq = heartbeat_seq_++;
  msg.uptime_s = static_cast<std::uint16_t>((now_ns - start_ns_) / 1'000'000'000);
  msg.mode = mode_;
  hal::CanFrame frame;
  ap::encode_heartbeat(msg, frame);
  if (bus_.send(frame, 0).ok()) {
    ++counters_.heartbeats_sent;
  } else {
    ++counters_.send_failures;
  }
}

void SimulatedAutopilot::step(std::int64_t now_ns) {
  if (!started_clock_) {
    started_clock_ = true;
    start_ns_ = now_ns;
    next_status_ns_ = now_ns;
    next_heartbeat_ns_ = now_ns;
  }
  hal::CanFrame frame;
  for (int i = 0; i < kMaxFramesPerStep && bus_.receive(frame, 0).ok(); ++i) handle(frame, now_ns);

  if (have_setpoint_ && now_ns - last_setpoint_ns_ > options_.setpoint_timeout_ns &&
      (mode_ != ap::AutopilotMode::kFailsafe || reason_ != ap::FailsafeReason::kSetpointTimeout)) {
    if (mode_ != ap::AutopilotMode::kFailsafe) ++counters_.failsafe_entries;
    mode_ = ap::AutopilotMode::kFailsafe;
    reason_ = ap::FailsafeReason::kSetpointTimeout;
    valid_in_a_row_ = 0;
    setpoint_seq_.reset();  // the navbox may have restarted: accept its next counter
  }

  if (now_ns >= next_status_ns_) {
    if (status_enabled_) send_status(now_ns);
    next_status_ns_ += options_.status_period_ns;
    if (next_status_ns_ <= now_ns) next_status_ns_ = now_ns + options_.status_period_ns;
  }
  if (now_ns >= next_heartbeat_ns_) {
    if (heartbeat_enabled_) send_heartbeat(now_ns);
    next_heartbeat_ns_ += options_.heartbeat_period_ns;
    if (next_heartbeat_ns_ <= now_ns) next_heartbeat_ns_ = now_ns + options_.heartbeat_period_ns;
  }
}

}  // namespace navbox::mock
