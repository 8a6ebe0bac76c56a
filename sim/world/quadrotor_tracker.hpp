// Closed-loop kinematic quadrotor: decides the IMU signals (body rate and
// specific force) of one tick from the true state and a tracking reference,
// the way a quadrotor's position and attitude loops would:
//   a_d   = a_ref + Kp (p_ref - p) + Kd (v_ref - v)   (saturated, speed guard)
//   z_d   = normalize(a_d - g)                         (tilt limited)
//   R_d   = [x_d y_d z_d] from z_d and the reference yaw
//   ω_B   = K_att log(Rᵀ R_d) + feed-forward of Ṙ_d    (rate limited)
//   f_B   = (0, 0, (a_d - g)·(R e_z))                  (thrust along body z only)
// No allocation; one call per tick.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <numbers>

#include "sim/world/gravity.hpp"
#include "sim/world/truth_state.hpp"

namespace navbox::sim {

/// What the vehicle should do now, in N.
struct TrackingReference {
  Eigen::Vector3d p_nav_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_nav_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_nav_mps2 = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

struct QuadrotorTrackerGains {
  double kp_per_s2 = 6.25;            ///< position gain (ωn = 2.5 rad/s)
  double kd_per_s = 4.5;              ///< velocity gain (ζ = 0.9)
  double attitude_gain_per_s = 20.0;  ///< attitude P-loop bandwidth [rad/s]
  double max_tilt_rad = 50.0 * std::numbers::pi / 180.0;
  double max_horizontal_accel_mps2 = 1.2 * kGravity_mps2;
  double max_up_accel_mps2 = 1.0 * kGravity_mps2;    ///< a_d,z upper bound
  double max_down_accel_mps2 = 0.5 * kGravity_mps2;  ///< -a_d,z upper bound
  double min_thrust_mps2 = 0.1 * kGravity_mps2;
  double max_thrust_mps2 = 3.5 * kGravity_mps2;
  double max_rate_radps = 6.0;  ///< norm limit of the commanded body rate
  /// Speed above which a braking acceleration is added (infinite: off).
  double speed_guard_mps = std::numeric_limits<double>::infinity();
  double speed_guard_gain_per_s = 8.0;
};

class QuadrotorTracker {
 public:
  explicit QuadrotorTracker(const QuadrotorTrackerGains& gains = {}) : gains_(gains) {}

  /// Signals to hold over the next tick of length dt_s.
  HeldImuSignals command(const TruthState& s, const TrackingReference& ref, double dt_s);

  /// Forget the previous desired attitude (no feed-forward on the next call),
  /// e.g. when taking over from an open-loop manoeuvre.
  void reset() { have_prev_ = false; }

  QuadrotorTrackerGains& gains() { return gains_; }
  const QuadrotorTrackerGains& gains() const { return gains_; }

 private:
  QuadrotorTrackerGains gains_;
  Eigen::Quaterniond q_nav_desired_prev_ = Eigen::Quaterniond::Identity();
  bool have_prev_ = false;
  double cached_tilt_rad_ = -1.0, cached_tan_tilt_ = 0.0;
};

/// Desired attitude whose body z is along thrust_dir_nav (unit) and whose
/// heading (body x projected on the horizontal plane) is yaw_rad.
Eigen::Quaterniond attitude_from_thrust_and_yaw(const Eigen::Vector3d& thrust_dir_nav,
                                                double yaw_rad);

}  // namespace navbox::sim
