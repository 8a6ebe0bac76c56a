// The autopilot's attitude estimate: a complementary filter on its gyro and
// accelerometer (Mahony, Hamel, Pflimlin, IEEE TAC 2008, the explicit
// complementary filter without bias integrator), in the autopilot IMU frame A:
//   u_est  = Ĉ_nav_Aᵀ e_z               (expected direction of the specific
//                                        force when unaccelerated, "up")
//   u_meas = a / |a|
//   ω_c    = gyro + k_a (u_meas × u_est)
//   q̂     ← q̂ ⊗ Exp(ω_c dt)
// The accelerometer is a gravity reference only when the vehicle does not
// accelerate; on a quadrotor it mostly measures thrust along body z, so
// every manoeuvre pulls the estimate toward "level" at the rate k_a·tilt and
// a gyro bias b leaves a steady tilt error of about b/k_a: the real, dynamic
// attitude error the position controller's integrators see (Paper 3 §4.5:
// "the orientation estimate used for control will differ from that of our
// data fusion"). Yaw is gyro-only (no magnetometer): it drifts, and only the
// yaw rate is controlled. Samples with ||a| − g| > gate·g (free fall, impact)
// skip the correction.
//
// Defaults: k_a = 0.2 1/s (5 s crossover, the order of PX4's attitude
// estimator), gate 0.25.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "sim/vehicle/autopilot_imu.hpp"
#include "rt_core/control/control_types.hpp"

namespace navbox::sim {

struct ComplementaryFilterOptions {
  double accel_gain_per_s = 0.2;
  double accel_gate_fraction = 0.25;  ///< of g
  [[nodiscard]] bool valid() const;
};

class ComplementaryAttitudeFilter {
 public:
  /// Invalid options fall back to the defaults (options_valid() false).
  explicit ComplementaryAttitudeFilter(const ComplementaryFilterOptions& options = {});

  /// Starts from a known attitude of the autopilot IMU frame (converged).
  void reset(const Eigen::Quaterniond& q_nav_ap);

  /// One sample over dt_s. Non-finite samples are skipped (counted).
  void update(const AutopilotImuSample& sample, double dt_s);

  [[nodiscard]] const Eigen::Quaterniond& q_nav_ap() const { return q_nav_ap_; }
  [[nodiscard]] control::EulerZyx euler() const {
    return control::euler_zyx(q_nav_ap_.toRotationMatrix());
  }
  [[nodiscard]] std::uint64_t accel_gated() const { return accel_gated_; }
  [[nodiscard]] std::uint64_t samples_skipped() const { return samples_skipped_; }
  [[nodiscard]] bool options_valid() const { return options_valid_; }

 private:
  ComplementaryFilterOptions options_;
  bool options_valid_;
  Eigen::Quaterniond q_nav_ap_ = Eigen::Quaterniond::Identity();
  std::uint64_t accel_gated_ = 0;
  std::uint64_t samples_skipped_ = 0;
};

}  // namespace navbox::sim
