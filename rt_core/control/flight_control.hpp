// The control thread's flight logic in one object (Paper 3 §4.5, Fig. 11;
// Paper 2 §2.2): the low-level state machine decides which components run
// (Table 1); the reference generator and the position controller (eq. 50) fly
// the vehicle on the fusion's estimate; the fusion monitor watches the estimate
// and sends the state machine into emergency landing, where the emergency
// descent flies on the raw barometric altitude alone. One step() per control
// period (100 Hz). Fixed capacity, no allocation, no exceptions, no I/O: the
// same object runs in navbox-rt's control thread and in navbox-sim fly.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "rt_core/control/control_types.hpp"
#include "rt_core/control/emergency_descent.hpp"
#include "rt_core/control/fusion_monitor.hpp"
#include "rt_core/control/low_level_state_machine.hpp"
#include "rt_core/control/position_controller.hpp"
#include "rt_core/control/reference_generator.hpp"

namespace navbox::control {

struct FlightControlOptions {
  VehicleParameters vehicle{};
  PositionControllerGains gains{};
  FlightModeTable modes{};
  LowLevelStateMachineOptions machine{};
  FusionMonitorOptions monitor{};
  EmergencyDescentOptions descent{};
  double takeoff_height_m = 1.0;   ///< hover point above the start (Paper 2: "a predefined height")
  double landing_speed_mps = 0.3;  ///< the landing reference descends at most this fast ...
  double landing_depth_m = 0.3;    ///< ... to this far below the take-off ground (it presses on it)
  double touchdown_height_m = 0.3;    ///< touchdown: the estimate this close to the take-off height ...
  double touchdown_press_m = 0.1;     ///< ... the reference this far below it ...
  double touchdown_speed_mps = 0.1;   ///< ... and this slow vertically ...
  double touchdown_dwell_s = 0.5;     ///< ... for this long
};

/// What the control thread hands the flight logic each period: the fusion's
/// estimate and health (FusionHealthSample::airborne is set here, from the
/// state machine) and the raw barometric altitude for the emergency descent.
struct FlightControlInputs {
  FusionHealthSample fusion{};
  bool altitude_fresh = false;  ///< raw_altitude_m is a new sample this period
  double raw_altitude_m = 0.0;  ///< the last raw altitude sample (above the take-off datum)
};

/// The answer to a path: the state machine's (paths only while flying) and
/// the reference generator's (the waypoints themselves).
struct PathCommandResult {
  Refusal refusal = Refusal::kNone;
  PathRefusal path = PathRefusal::kNone;
  [[nodiscard]] bool accepted() const {
    return refusal == Refusal::kNone && path == PathRefusal::kNone;
  }
};

[[nodiscard]] constexpr const char* path_refusal_name(PathRefusal r) {
  switch (r) {
    case PathRefusal::kNone:
      return "none";
    case PathRefusal::kEmpty:
      return "empty_path";
    case PathRefusal::kTooLong:
      return "path_too_long";
    case PathRefusal::kNotFinite:
      return "waypoint_not_finite";
    case PathRefusal::kUnknownMode:
      return "unknown_flight_mode";
  }
  return "unknown";
}

class FlightControl {
 public:
  explicit FlightControl(const FlightControlOptions& options);

  /// Operator / mission commands; a refused command changes nothing and its
  /// reason goes back to the sender.
  Refusal command(FlightCommand c, double t_s);
  /// A path (Paper 3: a list of waypoints, flight mode per segment); only
  /// while flying.
  PathCommandResult fly_path(std::span<const Waypoint> path, double t_s);

  /// One control period: the autopilot command to send.
  AttitudeThrustCommand step(const FlightControlInputs& in, double dt_s);

  /// The LR-INS switched its reference: x' = r_applyᵀ (x − p_ref). Reference,
  /// waypoints and the observer's state move with it in the same period, so
  /// the flight sees no transient.
  void on_reference_switch(const Eigen::Matrix3d& r_apply, const Eigen::Vector3d& p_ref_nav_m);

  [[nodiscard]] FlightState state() const { return machine_.state(); }
  [[nodiscard]] const LowLevelStateMachine& machine() const { return machine_; }
  [[nodiscard]] const ReferenceSample& reference() const { return reference_; }
  [[nodiscard]] bool path_complete() const { return generator_.path_complete(); }
  [[nodiscard]] const ReferenceGenerator& generator() const { return generator_; }
  [[nodiscard]] const EmergencyDescent& descent() const { return descent_; }
  [[nodiscard]] const PositionController& controller() const { return controller_; }
  [[nodiscard]] const FusionMonitor& monitor() const { return monitor_; }
  /// The failure that sent the vehicle into emergency landing, if any.
  [[nodiscard]] std::optional<FusionFailure> last_failure() const { return last_failure_; }

 private:
  void supervise(const FusionHealthSample& in);
  void on_entry(FlightState from, const FlightControlInputs& in);
  AttitudeThrustCommand on_ground(const FlightControlInputs& in);
  AttitudeThrustCommand closed_loop(const FlightControlInputs& in, double dt_s);
  AttitudeThrustCommand emergency(const FlightControlInputs& in, double dt_s);
  void watch_touchdown(const EstimateSample& e, double t_s, double dt_s);

  FlightControlOptions options_;
  LowLevelStateMachine machine_;
  ReferenceGenerator generator_;
  PositionController controller_;
  FusionMonitor monitor_;
  EmergencyDescent descent_;
  FlightState handled_state_ = FlightState::kPreparation;  ///< the state step() last acted in
  ReferenceSample reference_{};
  Eigen::Vector3d ground_nav_m_ = Eigen::Vector3d::Zero();  ///< where the vehicle took off
  double touchdown_dwell_s_ = 0.0;
  std::optional<FusionFailure> last_failure_;
};

}  // namespace navbox::control
