#include "sim/world/flip_manoeuvre.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/world/quadrotor_tracker.hpp"
#include "rt_core/math/rotation.hpp"

namespace navbox::sim {

void FlipManoeuvre::start(double t_s, double yaw_rad) {
  start_s_ = t_s;
  yaw_rad_ = yaw_rad;
  rolling_ = false;
}

bool FlipManoeuvre::done(double t_s) const {
  // Half a nanosecond-rounding margin: tick times are integer nanoseconds.
  return rolling_ && t_s - roll_start_s_ >= options_.roll_s - 1e-7;
}

double FlipManoeuvre::roll_angle_rad(double tau_s) const {
  const double T = options_.roll_s;
  const double u = std::clamp(tau_s / T, 0.0, 1.0);
  constexpr double two_pi = 2.0 * std::numbers::pi;
  return two_pi * u - std::sin(two_pi * u);  // ∫ (2π/T)(1 - cos(2πτ/T)) dτ
}

HeldImuSignals FlipManoeuvre::command(const TruthState& s, double t_s, double dt_s) {
  const double tau = t_s - start_s_;
  if (tau < options_.climb_s) {
    const Eigen::Quaterniond q_level =
        attitude_from_thrust_and_yaw(Eigen::Vector3d::UnitZ(), yaw_rad_);
    const Eigen::Vector3d omega =
        options_.attitude_gain_per_s *
        math::rotation_vector_from_quat(Eigen::Quaterniond(s.q_nav_body.conjugate() * q_level));
    const double mid = tau + 0.5 * dt_s;
    const double sn = std::sin(std::numbers::pi * std::clamp(mid / options_.climb_s, 0.0, 1.0));
    const double thrust = kGravity_mps2 + (options_.peak_thrust_mps2 - kGravity_mps2) * sn * sn;
    return HeldImuSignals{omega, Eigen::Vector3d(0.0, 0.0, thrust)};
  }
  if (!rolling_) {
    rolling_ = true;
    roll_start_s_ = t_s;
  }
  const double tr = t_s - roll_start_s_;
  const double droll = roll_angle_rad(tr + dt_s) - roll_angle_rad(tr);
  return HeldImuSignals{Eigen::Vector3d(droll / dt_s, 0.0, 0.0),
                        Eigen::Vector3d(0.0, 0.0, options_.roll_thrust_mps2)};
}

}  // namespace navbox::sim
