// Paper 3 §5.1: the 300 s flight (flip, slow square, random fast flight) with
// an ADIS16407-class IMU, barometer and a keyframe delta-pose sensor at
// frequency f with delay d, fused by the LR-INS in virtual time.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rt_core/estimation/lr_ins.hpp"
#include "sim/scenarios/truth_comparison.hpp"
#include "sim/scenarios/tum_trajectory.hpp"

namespace navbox::sim {

struct FlightConfig {
  double f_hz = 9.5;
  double delay_s = 0.1;
  std::uint64_t seed = 1;
  double filter_hz = 100.0;
  double imu_hz = 1000.0;
  double duration_s = 300.0;
  bool gravity = true;
  bool first_estimate_jacobians = true;  ///< LrInsOptions::first_estimate_jacobians
  bool noise_bumps = true;  ///< the slowly varying 1..100 delta-pose noise factor
  bool record = false;  ///< keep time series for the figure and the TUM trajectories
};

/// Time series at the filter rate (only when FlightConfig::record).
struct FlightSeries {
  std::vector<double> t_s, noise_factor;
  std::array<std::vector<double>, 3> p_true, p_est, v_true, v_est, rpy_true, rpy_est;
  std::array<std::vector<double>, 3> e_p, s3_p, e_v, s3_v, e_att, s3_att;
  TumTrajectory truth_poses, estimate_poses;  ///< in the navigation frame
};

struct FlightResult {
  PoseStatistics stats;
  estimation::LrInsCounters counters;
  estimation::RejectionCounters rejections;
  int max_slots = 0;
  std::uint64_t filter_allocations = 0;  ///< heap allocations inside filter calls after init
  double wall_s = 0.0;
  FlightSeries series;
};

FlightResult run_flight(const FlightConfig& config);

}  // namespace navbox::sim
