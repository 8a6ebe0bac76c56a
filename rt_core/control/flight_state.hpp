// The words of the low-level state machine (Paper 2 §2.2, Fig. 4 and
// Table 1; Paper 3 §4.5 "Low level state machine"): the flight states, the
// commands an operator or the mission sends, why a command is refused, the
// failures that end a flight in an emergency landing, and which components
// (fusion, position control, waypoints) each state activates (Table 1).
// Every enum has a name() for messages: a refusal goes back to its sender.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace navbox::control {

/// Paper 2 Fig. 4. "Powered on" is not a state of its own: it is the group
/// landed, taking off, flying, landing (motors engaged).
enum class FlightState : std::uint8_t {
  kPreparation,       ///< fusion and control off: the vehicle may be carried freely
  kPoweredOff,        ///< motors off, vehicle stationary: the fusion initializes
  kLanded,            ///< motors on, on the ground; the fusion assumes motion
  kTakingOff,         ///< position loop closed, climbing to the hover point
  kFlying,            ///< nominal fault-free state; the only one that flies paths
  kLanding,           ///< position loop closed, descending to touchdown
  kEmergencyLanding,  ///< fusion not used: descent on raw altitude (emergency_descent.hpp)
};
inline constexpr std::size_t kFlightStateCount = 7;

/// Operator / mission commands (Fig. 4's edges that are not automatic).
enum class FlightCommand : std::uint8_t {
  kFinishPreparation,  ///< preparation -> powered off
  kMotorsOn,           ///< powered off -> landed
  kMotorsOff,          ///< landed -> powered off
  kTakeOff,            ///< landed -> taking off
  kLand,               ///< taking off | flying -> landing (cancels a take-off)
  kFlyPath,            ///< accepted only in flying; no state change
  kPrepare,            ///< powered off -> preparation
  kEmergencyLand,      ///< taking off | flying | landing -> emergency landing
};
inline constexpr std::size_t kFlightCommandCount = 8;

/// Why a command was refused. A refused command changes nothing.
enum class Refusal : std::uint8_t {
  kNone,                    ///< accepted
  kNotInPreparation,        ///< finish preparation outside preparation
  kNotPoweredOff,           ///< motors on / prepare need powered off
  kNotLanded,               ///< take off / motors off need landed
  kNotFlying,               ///< paths only in flying
  kNotAirborne,             ///< land / emergency land on the ground
  kAlreadyLanding,          ///< land while landing
  kEmergencyLandingActive,  ///< nothing but touchdown ends an emergency landing
  kFusionNotReady,          ///< motors on / take off before the fusion is (re)initialized
  kAutopilotNotReady,       ///< motors on / take off while the autopilot link is lost
  kReferenceResetPending,   ///< take off before the reference was reset to the current pose
  kBadTime,                 ///< t_s not finite or earlier than the last event
  kUnknownCommand,          ///< a value outside FlightCommand (from a message)
};
inline constexpr std::size_t kRefusalCount = 13;

/// What ends a flight in an emergency landing ("the fusion diverges or
/// dies", Paper 2 §2.2), as detected by the FusionMonitor. kAutopilotLost is
/// the control output path rather than the fusion, but has the same
/// consequence while airborne.
enum class FusionFailure : std::uint8_t {
  kNotFinite,          ///< NaN/Inf in position, velocity, attitude or their sigmas
  kFilterUnhealthy,    ///< the filter's own health flag is down
  kCovarianceBlowUp,   ///< position or velocity 1 sigma beyond its bound
  kImuSilent,          ///< no IMU sample reached the strapdown for too long
  kFusionSilent,       ///< no filter cycle for too long
  kInnovationMonitor,  ///< most recent delta poses rejected by the chi^2 gate
  kOdometryLost,       ///< no delta pose accepted for too long while airborne
  kAutopilotLost,      ///< drivers::LinkState::kLost: setpoints may not arrive
};
inline constexpr std::size_t kFusionFailureCount = 8;

/// What caused a transition of the state machine.
enum class FlightEvent : std::uint8_t {
  kCommand,          ///< Transition::command holds which
  kTakeoffComplete,  ///< hover point reached with the defined accuracy
  kTouchdown,        ///< landing or emergency landing reached the ground
  kFusionFailure,    ///< Transition::failure holds which
};
inline constexpr std::size_t kFlightEventCount = 4;

/// Paper 2 Table 1: which components a state activates.
struct ComponentActivation {
  bool fusion = false;     ///< data fusion runs (state estimation)
  bool control = false;    ///< a controller commands the autopilot
  bool waypoints = false;  ///< paths / waypoints are accepted and flown
};

[[nodiscard]] constexpr ComponentActivation activation(FlightState s) {
  switch (s) {
    case FlightState::kPreparation:
      return {false, false, false};
    case FlightState::kPoweredOff:
      return {true, false, false};
    case FlightState::kLanded:
      return {true, false, false};
    case FlightState::kTakingOff:
      return {true, true, false};
    case FlightState::kFlying:
      return {true, true, true};
    case FlightState::kLanding:
      return {true, true, false};
    case FlightState::kEmergencyLanding:
      return {false, true, false};
  }
  return {false, false, false};
}

/// In the air (or possibly so): the states in which a failure means an
/// emergency landing.
[[nodiscard]] constexpr bool airborne(FlightState s) {
  return s == FlightState::kTakingOff || s == FlightState::kFlying || s == FlightState::kLanding;
}

[[nodiscard]] constexpr const char* flight_state_name(FlightState s) {
  constexpr std::array<const char*, kFlightStateCount> names = {
      "preparation", "powered_off", "landed",           "taking_off",
      "flying",      "landing",     "emergency_landing"};
  const auto i = static_cast<std::size_t>(s);
  return i < names.size() ? names[i] : "unknown";
}

[[nodiscard]] constexpr const char* flight_command_name(FlightCommand c) {
  constexpr std::array<const char*, kFlightCommandCount> names = {
      "finish_preparation", "motors_on", "motors_off",    "take_off", "land",
      "fly_path",           "prepare",   "emergency_land"};
  const auto i = static_cast<std::size_t>(c);
  return i < names.size() ? names[i] : "unknown";
}

[[nodiscard]] constexpr const char* refusal_name(Refusal r) {
  constexpr std::array<const char*, kRefusalCount> names = {"none",
                                                            "not_in_preparation",
                                                            "not_powered_off",
                                                            "not_landed",
                                                            "not_flying",
                                                            "not_airborne",
                                                            "already_landing",
                                                            "emergency_landing_active",
                                                            "fusion_not_ready",
                                                            "autopilot_not_ready",
                                                            "reference_reset_pending",
                                                            "bad_time",
                                                            "unknown_command"};
  const auto i = static_cast<std::size_t>(r);
  return i < names.size() ? names[i] : "unknown";
}

[[nodiscard]] constexpr const char* fusion_failure_name(FusionFailure f) {
  constexpr std::array<const char*, kFusionFailureCount> names = {
      "not_finite",    "filter_unhealthy",   "covariance_blow_up", "imu_silent",
      "fusion_silent", "innovation_monitor", "odometry_lost",      "autopilot_lost"};
  const auto i = static_cast<std::size_t>(f);
  return i < names.size() ? names[i] : "unknown";
}

[[nodiscard]] constexpr const char* flight_event_name(FlightEvent e) {
  constexpr std::array<const char*, kFlightEventCount> names = {"command", "takeoff_complete",
                                                                "touchdown", "fusion_failure"};
  const auto i = static_cast<std::size_t>(e);
  return i < names.size() ? names[i] : "unknown";
}

}  // namespace navbox::control
