// The figures of a closed-loop flight (closed_loop_flight.hpp), gathered one
// control period at a time in the world frame of the truth: tracking error
// (reference - estimate, what the controller sees) and truth deviation while
// flying, the estimate's error while the fusion is valid, the disturbance
// response after a step, the states visited, and the time series for plots.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "rt_core/control/flight_state.hpp"
#include "sim/scenarios/closed_loop_flight.hpp"

namespace navbox::sim {

/// One control period, positions in the world frame of the truth.
struct FlyPeriod {
  double t_s = 0.0;
  control::FlightState state = control::FlightState::kPreparation;
  bool fusion_running = false;  ///< the filter has been initialized
  bool fusion_valid = false;    ///< ... is active (Table 1) and no failure was injected yet
  Eigen::Vector3d p_true_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_est_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_ref_m = Eigen::Vector3d::Zero();
  double thrust_fraction = 0.0;
  double clearance_m = 0.0;
  /// Body-to-world rotations of the truth, the estimate and the reference's yaw.
  Eigen::Quaterniond q_true = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_est = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_ref = Eigen::Quaterniond::Identity();
};

class FlyMetrics {
 public:
  FlyMetrics(FlyResult& result, bool record);

  /// The state machine's state this period; failure_t_s < 0 while none was injected.
  void on_state(double t_s, control::FlightState state, double failure_t_s);
  /// A disturbance step began; the vehicle hovered at hover_point_m.
  void on_disturbance(const Eigen::Vector3d& hover_point_m);
  void add(const FlyPeriod& p);
  /// Time at which the emergency landing ended (< 0: none has).
  [[nodiscard]] double emergency_end_s() const { return emergency_end_s_; }
  /// RMS values, the disturbance's final error.
  void finish();

 private:
  FlyResult& r_;
  bool record_;
  control::FlightState last_state_ = control::FlightState::kPreparation;
  double emergency_end_s_ = -1.0;
  bool disturbed_ = false;
  Eigen::Vector3d hover_point_m_ = Eigen::Vector3d::Zero();
  double sum_track2_ = 0.0, sum_est2_ = 0.0;
  std::size_t n_track_ = 0, n_est_ = 0;
  std::vector<std::pair<double, double>> disturbance_tail_;  ///< (t, |reference - estimate|) after the step
};

}  // namespace navbox::sim
