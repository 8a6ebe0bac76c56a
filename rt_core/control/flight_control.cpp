#include "rt_core/control/flight_control.hpp"

#include <cmath>

namespace navbox::control {

namespace {

double yaw_of(const EstimateSample& e) {
  return euler_zyx(e.q_nav_body.toRotationMatrix()).yaw_rad;
}

/// Motors at idle / off: the autopilot gets level attitude and zero thrust.
constexpr AttitudeThrustCommand kMotorsIdle{};

}  // namespace

FlightControl::FlightControl(const FlightControlOptions& options)
    : options_(options),
      machine_(options.machine),
      generator_(options.modes),
      controller_(options.vehicle, options.gains),
      monitor_(options.monitor),
      descent_(options.descent) {}

Refusal FlightControl::command(FlightCommand c, double t_s) {
  if (c == FlightCommand::kFlyPath) return Refusal::kUnknownCommand;  // paths come with fly_path()
  return machine_.request(c, t_s);
}

PathCommandResult FlightControl::fly_path(std::span<const Waypoint> path, double t_s) {
  PathCommandResult r;
  r.refusal = machine_.request(FlightCommand::kFlyPath, t_s);  // only while flying
  if (r.refusal == Refusal::kNone) r.path = generator_.set_path(path);
  return r;
}

void FlightControl::on_reference_switch(const Eigen::Matrix3d& r_apply,
                                        const Eigen::Vector3d& p_ref_nav_m) {
  if (!generator_.change_frame(r_apply, p_ref_nav_m))
    return;  // not about z: nothing moves (counted there)
  (void)controller_.change_frame(r_apply);
  ground_nav_m_ = r_apply.transpose() * (ground_nav_m_ - p_ref_nav_m);
  reference_ = generator_.last_output();
}

void FlightControl::supervise(const FusionHealthSample& sample) {
  FusionHealthSample s = sample;
  s.airborne = machine_.airborne();
  const bool fusion_on = machine_.activation().fusion;
  machine_.set_autopilot_link_ok(!s.autopilot_link_lost);
  if (!fusion_on && machine_.state() != FlightState::kEmergencyLanding) {
    machine_.set_fusion_ready(false);  // preparation: the fusion is off
    return;
  }
  const std::optional<FusionFailure> f = monitor_.check(s);
  if (f) {
    if (machine_.airborne()) last_failure_ = f;
    machine_.on_fusion_failure(*f, s.t_s);
  }
  // A lost autopilot link is no fault of the fusion: motors on / take off are
  // then refused for the autopilot's reason (the machine's own readiness).
  machine_.set_fusion_ready(fusion_on && (!f || *f == FusionFailure::kAutopilotLost));
}

void FlightControl::on_entry(FlightState from, const FlightControlInputs& in) {
  const EstimateSample& e = in.fusion.estimate;
  touchdown_dwell_s_ = 0.0;
  switch (machine_.state()) {
    case FlightState::kTakingOff:
      last_failure_.reset();  // a new flight
      ground_nav_m_ = e.p_nav_m;
      controller_.reset();
      (void)generator_.reset_to(e.p_nav_m, yaw_of(e));
      (void)generator_.hold(e.p_nav_m + Eigen::Vector3d(0.0, 0.0, options_.takeoff_height_m),
                            yaw_of(e));
      break;
    case FlightState::kLanding: {
      const Eigen::Vector3d below(e.p_nav_m.x(), e.p_nav_m.y(),
                                  ground_nav_m_.z() - options_.landing_depth_m);
      (void)generator_.land_at(below, options_.landing_speed_mps);
      break;
    }
    case FlightState::kEmergencyLanding:
    {
      // The hover thrust trimmed by the disturbance observer before the
      // failure (eq. 50: m g - h_z); the fused velocity is not used (Paper 2).
      const VehicleParameters& v = options_.vehicle;
      const double trimmed = (v.mass_kg * kGravity_mps2 - controller_.disturbance_estimate_n().z()) / v.max_thrust_n;
      descent_.start(in.fusion.t_s, trimmed, in.raw_altitude_m);
    }
      break;
    case FlightState::kPoweredOff:
      if (from == FlightState::kEmergencyLanding)
        monitor_.reset();  // the fusion must re-initialize
      controller_.reset();
      break;
    default:
      break;
  }
}

AttitudeThrustCommand FlightControl::step(const FlightControlInputs& in, double dt_s) {
  supervise(in.fusion);
  const FlightState state = machine_.state();
  if (state != handled_state_) {
    const FlightState from = handled_state_;
    handled_state_ = state;
    on_entry(from, in);
    // The descent's first command comes from start(), at this period's time.
    if (state == FlightState::kEmergencyLanding) return descent_.last_command();
  }
  if (state == FlightState::kEmergencyLanding) return emergency(in, dt_s);
  if (!activation(state).control) return on_ground(in);
  return closed_loop(in, dt_s);
}

AttitudeThrustCommand FlightControl::on_ground(const FlightControlInputs& in) {
  const EstimateSample& e = in.fusion.estimate;
  if (machine_.activation().fusion && e.p_nav_m.allFinite()) {
    machine_.on_landed_position(e.p_nav_m);
    // Paper 3 §4.5: the reference resets when the vehicle was moved while landed.
    if (machine_.reference_reset_required() && generator_.reset_to(e.p_nav_m, yaw_of(e))) {
      machine_.acknowledge_reference_reset(e.p_nav_m);
      reference_ = generator_.last_output();
    }
  }
  return kMotorsIdle;
}

AttitudeThrustCommand FlightControl::closed_loop(const FlightControlInputs& in, double dt_s) {
  const EstimateSample& e = in.fusion.estimate;
  reference_ = generator_.update(e, dt_s);
  const AttitudeThrustCommand cmd =
      controller_.update(e, reference_, dt_s, machine_.integrators_enabled());
  const double t_s = in.fusion.t_s;
  if (machine_.state() == FlightState::kTakingOff && generator_.target_reached()) {
    machine_.on_takeoff_complete(t_s);
  } else if (machine_.state() == FlightState::kLanding) {
    watch_touchdown(e, t_s, dt_s);
    if (machine_.state() == FlightState::kLanded) return kMotorsIdle;
  }
  return cmd;
}

void FlightControl::watch_touchdown(const EstimateSample& e, double t_s, double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) return;  // a bad period neither counts nor spoils the dwell
  // On the ground the vehicle stops following the landing reference, which
  // goes on into the ground: touchdown is the reference pressing below a
  // vehicle that no longer descends, near the take-off height. (Height and
  // speed alone would call a slow final approach a touchdown, and the motors
  // would stop in the air.)
  const bool near_ground = e.p_nav_m.z() - ground_nav_m_.z() < options_.touchdown_height_m;
  const bool pressing = e.p_nav_m.z() - reference_.p_nav_m.z() > options_.touchdown_press_m;
  const bool still = std::abs(e.v_nav_mps.z()) < options_.touchdown_speed_mps;
  touchdown_dwell_s_ = near_ground && pressing && still ? touchdown_dwell_s_ + dt_s : 0.0;
  if (touchdown_dwell_s_ >= options_.touchdown_dwell_s) machine_.on_touchdown(t_s);
}

AttitudeThrustCommand FlightControl::emergency(const FlightControlInputs& in, double dt_s) {
  // Paper 2 §2.2: fused data is not used; the raw altitude alone, attitude
  // stabilized by the autopilot.
  (void)dt_s;
  const AttitudeThrustCommand cmd = descent_.update(
      in.fusion.t_s, in.altitude_fresh ? std::optional<double>(in.raw_altitude_m) : std::nullopt);
  if (descent_.touched_down()) {
    machine_.on_touchdown(in.fusion.t_s);
    return kMotorsIdle;
  }
  return cmd;
}

}  // namespace navbox::control
