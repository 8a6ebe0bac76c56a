#include "rt_core/control/low_level_state_machine.hpp"

#include <cmath>

namespace navbox::control {

LowLevelStateMachine::LowLevelStateMachine(const LowLevelStateMachineOptions& options)
    : options_(options) {
  if (!std::isfinite(options_.moved_threshold_m) || options_.moved_threshold_m <= 0.0) {
    options_.moved_threshold_m = LowLevelStateMachineOptions{}.moved_threshold_m;
  }
}

Refusal LowLevelStateMachine::check(FlightCommand command) const {
  if (state_ == FlightState::kEmergencyLanding) return Refusal::kEmergencyLandingActive;
  switch (command) {
    case FlightCommand::kFinishPreparation:
      return state_ == FlightState::kPreparation ? Refusal::kNone : Refusal::kNotInPreparation;
    case FlightCommand::kPrepare:
      return state_ == FlightState::kPoweredOff ? Refusal::kNone : Refusal::kNotPoweredOff;
    case FlightCommand::kMotorsOn:
      if (state_ != FlightState::kPoweredOff) return Refusal::kNotPoweredOff;
      if (!fusion_ready_) return Refusal::kFusionNotReady;
      if (!autopilot_ok_) return Refusal::kAutopilotNotReady;
      return Refusal::kNone;
    case FlightCommand::kMotorsOff:
      return state_ == FlightState::kLanded ? Refusal::kNone : Refusal::kNotLanded;
    case FlightCommand::kTakeOff:
      if (state_ != FlightState::kLanded) return Refusal::kNotLanded;
      if (!fusion_ready_) return Refusal::kFusionNotReady;
      if (!autopilot_ok_) return Refusal::kAutopilotNotReady;
      if (reference_reset_required_) return Refusal::kReferenceResetPending;
      return Refusal::kNone;
    case FlightCommand::kLand:
      if (state_ == FlightState::kLanding) return Refusal::kAlreadyLanding;
      return (state_ == FlightState::kTakingOff || state_ == FlightState::kFlying)
                 ? Refusal::kNone
                 : Refusal::kNotAirborne;
    case FlightCommand::kFlyPath:
      return state_ == FlightState::kFlying ? Refusal::kNone : Refusal::kNotFlying;
    case FlightCommand::kEmergencyLand:
      return control::airborne(state_) ? Refusal::kNone : Refusal::kNotAirborne;
  }
  return Refusal::kUnknownCommand;
}

Refusal LowLevelStateMachine::request(FlightCommand command, double t_s) {
  Refusal r = Refusal::kNone;
  if (!std::isfinite(t_s) || (has_time_ && t_s < last_t_s_)) {
    r = Refusal::kBadTime;
  } else if (static_cast<std::size_t>(command) >= kFlightCommandCount) {
    r = Refusal::kUnknownCommand;
  } else {
    r = check(command);
  }
  if (r != Refusal::kNone) {
    ++counters_.refusals[static_cast<std::size_t>(r)];
    return r;
  }
  has_time_ = true;
  last_t_s_ = t_s;
  ++counters_.commands_accepted;
  apply(command, t_s);
  return Refusal::kNone;
}

void LowLevelStateMachine::apply(FlightCommand command, double t_s) {
  const FusionFailure none = FusionFailure::kNotFinite;
  switch (command) {
    case FlightCommand::kFinishPreparation:
      // The fusion initializes now, from wherever the vehicle was carried:
      // the reference must follow it.
      reference_reset_required_ = true;
      has_rest_position_ = false;
      enter(FlightState::kPoweredOff, t_s, FlightEvent::kCommand, command, none);
      return;
    case FlightCommand::kPrepare:
      enter(FlightState::kPreparation, t_s, FlightEvent::kCommand, command, none);
      return;
    case FlightCommand::kMotorsOn:
      enter(FlightState::kLanded, t_s, FlightEvent::kCommand, command, none);
      return;
    case FlightCommand::kMotorsOff:
      enter(FlightState::kPoweredOff, t_s, FlightEvent::kCommand, command, none);
      return;
    case FlightCommand::kTakeOff:
      has_rest_position_ = false;
      enter(FlightState::kTakingOff, t_s, FlightEvent::kCommand, command, none);
      return;
    case FlightCommand::kLand:
      enter(FlightState::kLanding, t_s, FlightEvent::kCommand, command, none);
      return;
    case FlightCommand::kFlyPath:
      return;  // accepted: the path goes on to the reference generator
    case FlightCommand::kEmergencyLand:
      enter(FlightState::kEmergencyLanding, t_s, FlightEvent::kCommand, command, none);
      return;
  }
}

double LowLevelStateMachine::event_time(double t_s) {
  if (std::isfinite(t_s) && (!has_time_ || t_s >= last_t_s_)) {
    has_time_ = true;
    last_t_s_ = t_s;
    return t_s;
  }
  ++counters_.bad_event_times;
  return has_time_ ? last_t_s_ : 0.0;
}

void LowLevelStateMachine::on_takeoff_complete(double t_s) {
  const double t = event_time(t_s);
  if (state_ != FlightState::kTakingOff) {
    ++counters_.ignored_events;
    return;
  }
  enter(FlightState::kFlying, t, FlightEvent::kTakeoffComplete, FlightCommand::kFinishPreparation,
        FusionFailure::kNotFinite);
}

void LowLevelStateMachine::on_touchdown(double t_s) {
  const double t = event_time(t_s);
  if (state_ == FlightState::kLanding) {
    has_rest_position_ = false;  // the next landed position is the rest position
    enter(FlightState::kLanded, t, FlightEvent::kTouchdown, FlightCommand::kFinishPreparation,
          FusionFailure::kNotFinite);
  } else if (state_ == FlightState::kEmergencyLanding) {
    // Motors stop; the failed fusion re-initializes on the stationary vehicle
    // and the reference follows the drifted vehicle.
    fusion_ready_ = false;
    reference_reset_required_ = true;
    has_rest_position_ = false;
    enter(FlightState::kPoweredOff, t, FlightEvent::kTouchdown, FlightCommand::kFinishPreparation,
          FusionFailure::kNotFinite);
  } else {
    ++counters_.ignored_events;
  }
}

void LowLevelStateMachine::on_fusion_failure(FusionFailure failure, double t_s) {
  const double t = event_time(t_s);
  const auto index = static_cast<std::size_t>(failure);
  if (index < kFusionFailureCount) ++counters_.fusion_failures[index];
  if (control::airborne(state_)) {
    enter(FlightState::kEmergencyLanding, t, FlightEvent::kFusionFailure,
          FlightCommand::kFinishPreparation, failure);
    return;
  }
  switch (state_) {
    case FlightState::kPoweredOff:
    case FlightState::kLanded:
      if (failure == FusionFailure::kAutopilotLost) {
        autopilot_ok_ = false;
      } else {
        fusion_ready_ = false;
      }
      return;
    default:  // preparation (fusion off) or already in emergency landing
      ++counters_.ignored_events;
      return;
  }
}

void LowLevelStateMachine::on_landed_position(const Eigen::Vector3d& p_nav_m) {
  if (state_ != FlightState::kLanded && state_ != FlightState::kPoweredOff) return;
  if (!p_nav_m.allFinite()) {
    ++counters_.rejected_positions;
    return;
  }
  if (!has_rest_position_) {
    rest_p_nav_m_ = p_nav_m;
    has_rest_position_ = true;
    return;
  }
  if ((p_nav_m - rest_p_nav_m_).norm() > options_.moved_threshold_m) {
    reference_reset_required_ = true;
  }
}

void LowLevelStateMachine::acknowledge_reference_reset(const Eigen::Vector3d& p_nav_m) {
  reference_reset_required_ = false;
  has_rest_position_ = p_nav_m.allFinite();
  if (has_rest_position_) rest_p_nav_m_ = p_nav_m;
}

void LowLevelStateMachine::enter(FlightState to, double t_s, FlightEvent event,
                                 FlightCommand command, FusionFailure failure) {
  log_.push(Transition{state_, to, t_s, event, command, failure});
  state_ = to;
  state_since_s_ = t_s;
}

}  // namespace navbox::control
