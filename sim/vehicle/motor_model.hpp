// The four motors of the quadrotor: a first-order lag of each rotor's thrust
// toward its command (motor and propeller spin-up), τ Ṫ = u − T, with the
// command held over one tick and integrated exactly:
//   T(t)  = u + (T0 − u) e^{−t/τ}
//   T(dt) = u + (T0 − u) α,                 α = e^{−dt/τ}
//   T̄     = u + (T0 − u) (τ/dt) (1 − α)     (mean over the tick)
// The mean is what the rigid body feels over the tick (force and torque held
// constant, like the world's IMU signals). Commands are clamped to
// [0, max_thrust_n] (a rotor cannot pull down or exceed its maximum); a
// non-finite command leaves that motor's command at its previous value.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace navbox::sim {

class MotorModel {
 public:
  /// time_constant_s > 0, dt_s > 0, max_thrust_n > 0 (checked by the owner).
  MotorModel(double time_constant_s, double max_thrust_n, double dt_s,
             double initial_thrust_n = 0.0)
      : max_thrust_n_(max_thrust_n),
        alpha_(std::exp(-dt_s / time_constant_s)),
        mean_gain_(time_constant_s / dt_s * (1.0 - alpha_)) {
    thrust_n_.setConstant(std::clamp(initial_thrust_n, 0.0, max_thrust_n));
    command_n_ = thrust_n_;
    mean_thrust_n_ = thrust_n_;
  }

  /// Advances one tick with command_n held; returns the mean thrust over it.
  const Eigen::Vector4d& advance(const Eigen::Vector4d& command_n) {
    for (int i = 0; i < 4; ++i) {
      const double u = command_n[i];
      if (std::isfinite(u)) command_n_[i] = std::clamp(u, 0.0, max_thrust_n_);
      const double delta = thrust_n_[i] - command_n_[i];
      mean_thrust_n_[i] = command_n_[i] + delta * mean_gain_;
      thrust_n_[i] = command_n_[i] + delta * alpha_;
    }
    return mean_thrust_n_;
  }

  /// Thrust of each rotor now (end of the last tick).
  [[nodiscard]] const Eigen::Vector4d& thrust_n() const { return thrust_n_; }
  /// Mean thrust of each rotor over the last tick.
  [[nodiscard]] const Eigen::Vector4d& mean_thrust_n() const { return mean_thrust_n_; }
  /// The (clamped) command held over the last tick.
  [[nodiscard]] const Eigen::Vector4d& command_n() const { return command_n_; }
  [[nodiscard]] double max_thrust_n() const { return max_thrust_n_; }

 private:
  double max_thrust_n_;
  double alpha_;
  double mean_gain_;
  Eigen::Vector4d thrust_n_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d command_n_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d mean_thrust_n_ = Eigen::Vector4d::Zero();
};

}  // namespace navbox::sim
