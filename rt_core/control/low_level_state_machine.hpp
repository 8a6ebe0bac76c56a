// The low-level state machine of the control thread (Paper 2 §2.2, Fig. 4,
// Table 1; Paper 3 §4.5 "Low level state machine"). It keeps the system in
// a known state: which components run (activation(), Table 1), when the
// controller's integrators may update (only with the position loop closed
// and airborne), when the reference must be reset (the vehicle was moved
// while on the ground), and it refuses wrong operator actions (paths only
// while flying, motors off only when landed, ...), telling the sender why.
//
// Transitions (Fig. 4 and its text):
//   preparation  --finish preparation-->  powered off   (fusion initializes: vehicle stationary)
//   powered off  --prepare-->             preparation
//   powered off  --motors on-->           landed        (needs fusion ready, autopilot link up)
//   landed       --motors off-->          powered off
//   landed       --take off-->            taking off    (needs fusion, autopilot, reference reset)
//   taking off   --take-off complete-->   flying        (event: hover point reached)
//   taking off | flying --land-->         landing       (a take-off can be cancelled)
//   landing      --touchdown-->           landed        (event)
//   taking off | flying | landing --fusion failure | emergency land--> emergency landing
//   emergency landing --touchdown-->      powered off   (event; motors stop)
//
// Decisions the paper leaves open, and why:
//  * Emergency landing has no exit but touchdown, and no command is accepted
//    in it (not even a "recover"): its trigger means the fusion cannot be
//    trusted, and the paper's recovery is a safety pilot taking over on the
//    remote, outside this software. Touchdown goes to powered off, not
//    landed: the motors must stop, and powered off is the state in which the
//    fusion re-initializes on a stationary vehicle, which a failed fusion
//    needs. The reference must be reset too (the vehicle drifted).
//  * A fusion failure on the ground does not change the state: landed and
//    powered off are safe. It withdraws the readiness it concerns (fusion, or
//    the autopilot link for kAutopilotLost), so motors on / take off are
//    refused until the caller reports ready again. In preparation the fusion
//    is off, so a failure report is ignored (counted).
//  * Autopilot link lost while airborne (drivers::LinkState::kLost) is a
//    failure too: the autopilot already flies its own failsafe (level, thrust
//    below hover: PROTOCOL.md "Timeouts"); the navbox goes to emergency
//    landing so that, should the link come back, the autopilot gets a
//    controlled descent instead of position commands towards a stale
//    reference.
//  * integrators_enabled() is true in taking off, flying and landing (loop
//    closed, airborne); not in emergency landing (the position loop is open:
//    the emergency descent does not use the position controller).
//
// Times: commands with a non-finite t_s or one earlier than the last event
// are refused (kBadTime). Events (take-off complete, touchdown, fusion
// failure) come from the flight logic and are never dropped for a bad time:
// they are applied and logged at the last valid time (counted).
//
// Fixed capacity, no allocation, no exceptions; one thread (control).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/common/fixed_ring.hpp"
#include "rt_core/control/flight_state.hpp"

namespace navbox::control {

struct LowLevelStateMachineOptions {
  /// A landed / powered-off estimate farther than this from where the vehicle
  /// came to rest means it was carried elsewhere: the reference must be reset
  /// before the next take-off (Paper 3 §4.5). Well above the drift of a
  /// stationary estimate, well below a manual move across a room.
  double moved_threshold_m = 0.3;
};

struct Transition {
  FlightState from = FlightState::kPreparation;
  FlightState to = FlightState::kPreparation;
  double t_s = 0.0;
  FlightEvent event = FlightEvent::kCommand;
  FlightCommand command = FlightCommand::kFinishPreparation;  ///< valid when event == kCommand
  FusionFailure failure = FusionFailure::kNotFinite;  ///< valid when event == kFusionFailure
};

/// The last kCapacity transitions, oldest first (the timeline plot's data).
class TransitionLog {
 public:
  static constexpr std::size_t kCapacity = 64;
  [[nodiscard]] std::size_t size() const { return ring_.size(); }
  [[nodiscard]] const Transition& at(std::size_t i) const { return ring_.at(i); }
  /// The newest transition (a default one while empty).
  [[nodiscard]] const Transition& back() const {
    return ring_.empty() ? empty_ : ring_.at(ring_.size() - 1);
  }
  /// Transitions ever logged (size() is at most kCapacity of them).
  [[nodiscard]] std::uint64_t total() const { return total_; }
  void push(const Transition& t) {
    if (ring_.full()) ring_.pop();
    (void)ring_.push(t);
    ++total_;
  }

 private:
  FixedRing<Transition, kCapacity> ring_;
  std::uint64_t total_ = 0;
  Transition empty_{};
};

struct StateMachineCounters {
  std::uint64_t commands_accepted = 0;
  std::array<std::uint64_t, kRefusalCount> refusals{};  ///< index: Refusal (kNone unused)
  std::array<std::uint64_t, kFusionFailureCount> fusion_failures{};  ///< reported, any state
  std::uint64_t ignored_events = 0;  ///< take-off complete / touchdown / failure with nothing to do
  std::uint64_t bad_event_times = 0;     ///< events applied at the last valid time
  std::uint64_t rejected_positions = 0;  ///< non-finite landed positions
  [[nodiscard]] std::uint64_t refused(Refusal r) const {
    return refusals[static_cast<std::size_t>(r)];
  }
  [[nodiscard]] std::uint64_t refused_total() const {
    std::uint64_t n = 0;
    for (auto c : refusals) n += c;
    return n;
  }
};

class LowLevelStateMachine {
 public:
  explicit LowLevelStateMachine(const LowLevelStateMachineOptions& options = {});

  /// Operator / mission command. kNone: accepted (and applied); otherwise the
  /// reason, and nothing changed.
  Refusal request(FlightCommand command, double t_s);

  /// Flight logic: the hover point of the take-off was reached with the
  /// defined accuracy (taking off -> flying; ignored elsewhere, counted).
  void on_takeoff_complete(double t_s);
  /// Flight logic: touchdown detected (landing -> landed, emergency landing
  /// -> powered off; ignored elsewhere, counted).
  void on_touchdown(double t_s);
  /// FusionMonitor: airborne -> emergency landing; see the header comment
  /// for the other states.
  void on_fusion_failure(FusionFailure failure, double t_s);

  /// The fusion is initialized and healthy (set by the control task after the
  /// fusion (re)initialized and the monitor reports no failure).
  void set_fusion_ready(bool ready) { fusion_ready_ = ready; }
  /// The autopilot link is not lost (drivers::LinkState != kLost).
  void set_autopilot_link_ok(bool ok) { autopilot_ok_ = ok; }

  /// The estimated position while landed or powered off (ignored in other
  /// states). The first one after coming to rest is the rest position; one
  /// farther than moved_threshold_m from it flags reference_reset_required().
  void on_landed_position(const Eigen::Vector3d& p_nav_m);
  /// The reference generator was reset to p_nav_m: clears the flag; p_nav_m
  /// is the new rest position (a non-finite one clears the rest position).
  void acknowledge_reference_reset(const Eigen::Vector3d& p_nav_m);

  [[nodiscard]] FlightState state() const { return state_; }
  [[nodiscard]] ComponentActivation activation() const { return control::activation(state_); }
  [[nodiscard]] bool airborne() const { return control::airborne(state_); }
  /// Integrators of the position controller may update: loop closed and airborne.
  [[nodiscard]] bool integrators_enabled() const { return control::airborne(state_); }
  /// Paths may be sent (Paper 3 §4.5: only while flying).
  [[nodiscard]] bool accepts_paths() const { return state_ == FlightState::kFlying; }
  /// The reference must be reset to the current estimate before take-off:
  /// after the fusion (re)initialized, after an emergency landing, or when
  /// the vehicle was moved while on the ground.
  [[nodiscard]] bool reference_reset_required() const { return reference_reset_required_; }
  [[nodiscard]] bool fusion_ready() const { return fusion_ready_; }
  [[nodiscard]] bool autopilot_link_ok() const { return autopilot_ok_; }
  /// Time of the last transition (or of construction's 0).
  [[nodiscard]] double state_since_s() const { return state_since_s_; }

  [[nodiscard]] const TransitionLog& transitions() const { return log_; }
  [[nodiscard]] const StateMachineCounters& counters() const { return counters_; }

 private:
  Refusal check(FlightCommand command) const;
  void apply(FlightCommand command, double t_s);
  /// An event's time: t_s if valid, else the last valid time (counted).
  double event_time(double t_s);
  void enter(FlightState to, double t_s, FlightEvent event, FlightCommand command,
             FusionFailure failure);

  LowLevelStateMachineOptions options_;
  FlightState state_ = FlightState::kPreparation;
  bool has_time_ = false;  ///< a valid time was seen
  double last_t_s_ = 0.0;
  double state_since_s_ = 0.0;
  bool fusion_ready_ = false;
  bool autopilot_ok_ = false;
  bool reference_reset_required_ = false;
  bool has_rest_position_ = false;
  Eigen::Vector3d rest_p_nav_m_ = Eigen::Vector3d::Zero();
  TransitionLog log_;
  StateMachineCounters counters_;
};

}  // namespace navbox::control
