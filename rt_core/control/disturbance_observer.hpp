// Acceleration-based disturbance observer of the position controller
// (Paper 3 §4.5, eq. 50, Fig. 10). With the model
//   m x_dd = f + m g_nav + h,   f = f0 + m g_up,   g_up = -g_nav = (0, 0, g),
// gravity is compensated explicitly and h (external disturbance and model
// error) is left to the observer. Its pseudo-measurement m x_dd - f0 is
// low-passed by (T_d s + 1)^-1, which is eq. 50's
//   dh/dt = (m x_dd - f0 - h) / T_d,
// discretized exactly for a pseudo-measurement held over the step:
//   h_{k+1} = h_k + (1 - exp(-dt / T_d)) (m a_meas - f0_applied - h_k).
// f0_applied is the force that was really commanded (after saturation): the
// observer then estimates the true disturbance even while the controller is
// saturated, which is its anti-windup; a norm limit on h bounds what is left
// (a disturbance beyond the vehicle's authority, a wrong mass).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace navbox::control {

class DisturbanceObserver {
 public:
  /// time_constant_s > 0, max_norm_n >= 0, mass_kg > 0 (checked by the owner).
  void configure(double mass_kg, double time_constant_s, double max_norm_n) {
    mass_kg_ = mass_kg;
    time_constant_s_ = time_constant_s;
    max_norm_n_ = max_norm_n;
    cached_dt_s_ = -1.0;
  }

  void reset() {
    h_n_.setZero();
    limited_ = false;
  }

  /// One step with the acceleration measured at the end of the step and the
  /// applied force f0 (gravity part removed) held during it. dt_s > 0.
  void update(const Eigen::Vector3d& a_meas_nav_mps2, const Eigen::Vector3d& f0_applied_nav_n,
              double dt_s) {
    if (dt_s != cached_dt_s_) {  // the control period is fixed: one exp per run
      cached_dt_s_ = dt_s;
      cached_gain_ = -std::expm1(-dt_s / time_constant_s_);
    }
    const Eigen::Vector3d pseudo_n = mass_kg_ * a_meas_nav_mps2 - f0_applied_nav_n;
    h_n_ += cached_gain_ * (pseudo_n - h_n_);
    const double norm = h_n_.norm();
    limited_ = norm > max_norm_n_;
    if (limited_) h_n_ *= max_norm_n_ / norm;
  }

  /// Reference switch: the estimate is a vector in N, h' = R^T h.
  void rotate(const Eigen::Matrix3d& r_apply) { h_n_ = r_apply.transpose() * h_n_; }

  [[nodiscard]] const Eigen::Vector3d& estimate_n() const { return h_n_; }
  /// The last update hit the norm limit.
  [[nodiscard]] bool limited() const { return limited_; }

 private:
  Eigen::Vector3d h_n_ = Eigen::Vector3d::Zero();
  double mass_kg_ = 1.0;
  double time_constant_s_ = 1.0;
  double max_norm_n_ = 0.0;
  double cached_dt_s_ = -1.0;
  double cached_gain_ = 0.0;
  bool limited_ = false;
};

}  // namespace navbox::control
