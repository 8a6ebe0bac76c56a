// Position tracking controller (Paper 3 §4.5, eq. 50); the steps are listed
// in position_controller.hpp.
#include "rt_core/control/position_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rt_core/control/force_to_attitude.hpp"

namespace navbox::control {
namespace {

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }
bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

bool valid_vehicle(const VehicleParameters& v) {
  return finite_positive(v.mass_kg) && finite_positive(v.max_thrust_n);
}

bool valid_configuration(const VehicleParameters& v, const PositionControllerGains& g) {
  if (!valid_vehicle(v) || !g.valid()) return false;
  const double hover = v.hover_fraction();
  return g.min_thrust_fraction < hover && hover < g.max_thrust_fraction;
}

bool finite_estimate(const EstimateSample& e) {
  return e.p_nav_m.allFinite() && e.v_nav_mps.allFinite() && e.a_nav_mps2.allFinite() &&
         e.q_nav_body.coeffs().allFinite() && e.q_nav_body.norm() > 0.5;
}

bool finite_reference(const ReferenceSample& r) {
  return r.p_nav_m.allFinite() && r.v_nav_mps.allFinite() && r.a_nav_mps2.allFinite() &&
         std::isfinite(r.yaw_rad);
}

}  // namespace

bool PositionControllerGains::valid() const {
  return finite_positive(kp_per_s2) && finite_positive(kd_per_s) &&
         finite_positive(disturbance_time_constant_s) && finite_non_negative(max_disturbance_n) &&
         finite_positive(max_tilt_rad) && max_tilt_rad < 0.5 * std::numbers::pi &&
         finite_non_negative(min_thrust_fraction) && std::isfinite(max_thrust_fraction) &&
         min_thrust_fraction < max_thrust_fraction && max_thrust_fraction <= 1.0 &&
         finite_positive(max_accel_horizontal_mps2) && finite_positive(max_accel_vertical_mps2) &&
         finite_positive(max_position_error_m) &&
         finite_non_negative(attitude_integrator_gain_per_s) &&
         finite_non_negative(max_attitude_integral_rad) && finite_non_negative(yaw_gain_per_s) &&
         finite_positive(max_yaw_rate_radps);
}

PositionController::PositionController(const VehicleParameters& vehicle,
                                       const PositionControllerGains& gains)
    : vehicle_(vehicle), gains_(gains) {
  if (!valid_configuration(vehicle_, gains_)) {
    configuration_refused_ = true;
    if (!valid_vehicle(vehicle_)) vehicle_ = VehicleParameters{};
    gains_ = PositionControllerGains{};
  }
  observer_.configure(vehicle_.mass_kg, gains_.disturbance_time_constant_s,
                      gains_.max_disturbance_n);
  reset();
}

void PositionController::reset() {
  observer_.reset();
  integral_rad_.setZero();
  f0_applied_nav_n_.setZero();
  have_applied_force_ = false;
  have_command_ = false;
  last_command_ = AttitudeThrustCommand{};
  diagnostics_ = PositionControllerDiagnostics{};
}

bool PositionController::set_gains(const PositionControllerGains& gains) {
  if (!valid_configuration(vehicle_, gains)) return false;
  gains_ = gains;
  observer_.configure(vehicle_.mass_kg, gains_.disturbance_time_constant_s,
                      gains_.max_disturbance_n);
  if (!gains_.observer_enabled) observer_.reset();
  return true;
}

bool PositionController::change_frame(const Eigen::Matrix3d& r_apply) {
  if (!is_yaw_rotation(r_apply)) {
    ++counters_.refused_frame_changes;
    return false;
  }
  observer_.rotate(r_apply);
  f0_applied_nav_n_ = r_apply.transpose() * f0_applied_nav_n_;
  return true;
}

AttitudeThrustCommand PositionController::held_command() {
  ++counters_.rejected_inputs;
  diagnostics_.held = true;
  if (!have_command_) {
    last_command_ = AttitudeThrustCommand{};
    last_command_.thrust_fraction = std::clamp(
        vehicle_.hover_fraction(), gains_.min_thrust_fraction, gains_.max_thrust_fraction);
    have_command_ = true;
  }
  last_command_.yaw_rate_radps = 0.0;  // never keep turning on stale information
  return last_command_;
}

Eigen::Vector3d PositionController::saturate_force(const Eigen::Vector3d& f_nav_n) {
  const double t_min_n = gains_.min_thrust_fraction * vehicle_.max_thrust_n;
  const double t_max_n = gains_.max_thrust_fraction * vehicle_.max_thrust_n;
  Eigen::Vector3d f = f_nav_n;
  // Vertical first: never less than the minimum thrust straight up.
  if (f.z() < t_min_n) {
    f.z() = t_min_n;
    diagnostics_.saturated_thrust = true;
  }
  // Tilt: the horizontal part shrinks, the direction in the plane is kept.
  const double horizontal_n = std::hypot(f.x(), f.y());
  const double max_horizontal_n = f.z() * std::tan(gains_.max_tilt_rad);
  if (horizontal_n > max_horizontal_n) {
    const double s = max_horizontal_n / horizontal_n;
    f.x() *= s;
    f.y() *= s;
    diagnostics_.saturated_tilt = true;
  }
  // Maximum thrust: keep the vertical part, shrink the horizontal one.
  if (f.norm() > t_max_n) {
    diagnostics_.saturated_thrust = true;
    if (f.z() >= t_max_n) {
      f = Eigen::Vector3d(0.0, 0.0, t_max_n);
    } else {
      const double h_now = std::hypot(f.x(), f.y());
      const double h_allowed = std::sqrt(t_max_n * t_max_n - f.z() * f.z());
      const double s = h_now > 0.0 ? h_allowed / h_now : 0.0;
      f.x() *= s;
      f.y() *= s;
    }
  }
  return f;
}

AttitudeThrustCommand PositionController::update(const EstimateSample& estimate,
                                                 const ReferenceSample& reference, double dt_s,
                                                 bool integrators_enabled) {
  if (!finite_estimate(estimate) || !finite_reference(reference) || !std::isfinite(dt_s) ||
      !(dt_s > 0.0)) {
    return held_command();
  }
  ++counters_.updates;
  const double m = vehicle_.mass_kg;
  const Eigen::Vector3d g_up_mps2(0.0, 0.0, kGravity_mps2);
  const EulerZyx attitude = euler_zyx(estimate.q_nav_body.normalized().toRotationMatrix());

  PositionControllerDiagnostics d;

  // 1. Disturbance observer on the force applied during the last period.
  if (!gains_.observer_enabled) {
    observer_.reset();
  } else if (integrators_enabled && have_applied_force_) {
    observer_.update(estimate.a_nav_mps2, f0_applied_nav_n_, dt_s);
    d.disturbance_limited = observer_.limited();
  }
  const Eigen::Vector3d& h_n = observer_.estimate_n();

  // 2. PD with acceleration feed-forward, minus the disturbance (eq. 50).
  Eigen::Vector3d p_error_m = estimate.p_nav_m - reference.p_nav_m;
  const double p_error_norm_m = p_error_m.norm();
  if (p_error_norm_m > gains_.max_position_error_m) {
    p_error_m *= gains_.max_position_error_m / p_error_norm_m;
    d.saturated_position_error = true;
  }
  const Eigen::Vector3d a0_mps2 = reference.a_nav_mps2 -
                                  gains_.kd_per_s * (estimate.v_nav_mps - reference.v_nav_mps) -
                                  gains_.kp_per_s2 * p_error_m - h_n / m;
  d.accel_command_mps2 = a0_mps2;
  Eigen::Vector3d a_limited = a0_mps2;
  const double a_xy = std::hypot(a0_mps2.x(), a0_mps2.y());
  if (a_xy > gains_.max_accel_horizontal_mps2) {
    a_limited.x() *= gains_.max_accel_horizontal_mps2 / a_xy;
    a_limited.y() *= gains_.max_accel_horizontal_mps2 / a_xy;
    d.saturated_accel = true;
  }
  if (std::abs(a0_mps2.z()) > gains_.max_accel_vertical_mps2) {
    a_limited.z() = std::copysign(gains_.max_accel_vertical_mps2, a0_mps2.z());
    d.saturated_accel = true;
  }

  // 3. Gravity compensation and saturation of the force.
  diagnostics_ = d;
  const Eigen::Vector3d f_n = saturate_force(m * (a_limited + g_up_mps2));
  diagnostics_.force_nav_n = f_n;
  f0_applied_nav_n_ = f_n - m * g_up_mps2;
  have_applied_force_ = true;

  // 4. Force -> attitude in the estimate's yaw frame.
  const AttitudeFromForce cmd = attitude_from_force(f_n, attitude.yaw_rad);
  diagnostics_.commanded_roll_rad = cmd.roll_rad;
  diagnostics_.commanded_pitch_rad = cmd.pitch_rad;

  // 5. Roll/pitch integrators: sent = commanded + i, frozen while the sent
  // attitude is tilt limited.
  AttitudeThrustCommand out;
  out.roll_rad = cmd.roll_rad + integral_rad_.x();
  out.pitch_rad = cmd.pitch_rad + integral_rad_.y();
  const bool sent_limited = limit_tilt(out.roll_rad, out.pitch_rad, gains_.max_tilt_rad);
  diagnostics_.saturated_tilt = diagnostics_.saturated_tilt || sent_limited;
  if (integrators_enabled && !sent_limited) {
    const double k = gains_.attitude_integrator_gain_per_s * dt_s;
    const double lim = gains_.max_attitude_integral_rad;
    integral_rad_.x() =
        std::clamp(integral_rad_.x() + k * wrap_pi(cmd.roll_rad - attitude.roll_rad), -lim, lim);
    integral_rad_.y() =
        std::clamp(integral_rad_.y() + k * wrap_pi(cmd.pitch_rad - attitude.pitch_rad), -lim, lim);
  }
  diagnostics_.attitude_integral_rad = integral_rad_;

  // Thrust along the commanded axis (no projection, see the header).
  out.thrust_fraction = std::clamp(cmd.thrust_n / vehicle_.max_thrust_n, gains_.min_thrust_fraction,
                                   gains_.max_thrust_fraction);

  // 6. Yaw: proportional on the wrapped error.
  const double yaw_rate = gains_.yaw_gain_per_s * wrap_pi(reference.yaw_rad - attitude.yaw_rad);
  out.yaw_rate_radps = std::clamp(yaw_rate, -gains_.max_yaw_rate_radps, gains_.max_yaw_rate_radps);
  diagnostics_.saturated_yaw_rate = std::abs(yaw_rate) > gains_.max_yaw_rate_radps;

  last_command_ = out;
  have_command_ = true;
  return out;
}

}  // namespace navbox::control
