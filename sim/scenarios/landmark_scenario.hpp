// Paper 4 §4.1: the landmark flight with reference switching (Table 1
// parameters: IMU at 180 Hz, frame-to-frame visual odometry at 5 Hz, PRF
// observations at 5 Hz within 2 m of one of four landmarks), run with any
// LR-INS variant (UD or naive covariance, float or double).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "sim/scenarios/truth_comparison.hpp"
#include "sim/scenarios/tum_trajectory.hpp"

namespace navbox::sim {

struct LandmarkConfig {
  double hours = 24.0;
  std::uint64_t seed = 1;
  double imu_hz = 180.0;
  int imu_ticks_per_cycle = 2;  ///< filter at 90 Hz
  double delay_s = 0.1;         ///< VO and PRF measurement delay
  bool gravity = true;
  bool first_estimate_jacobians = true;  ///< LrInsOptions::first_estimate_jacobians
  estimation::SwitchRotation rotation = estimation::SwitchRotation::kYawOnly;
  bool record = false;              ///< time series (1 Hz), a zoom window and the TUM trajectories
  double zoom_start_h = 12.0;       ///< Fig. 2: 2 minutes at 12 h
  double zoom_length_s = 120.0;
  int progress_every_s = 3600;      ///< 0: quiet
  const char* label = "LR-UD double";
};

struct LandmarkSeries {
  std::vector<double> t_h, e_px, s3_px, e_yaw, s3_yaw, nees_p, nees_v, nees_att;
  std::vector<double> zoom_t_s, zoom_e_px, zoom_s3_px, zoom_e_yaw, zoom_s3_yaw;
  std::vector<double> zoom_augment_t_s, zoom_switch_t_s;
  /// 1 Hz, in the world frame of the landmarks: the estimate is carried out of
  /// the filter's current reference frame by that frame's true pose.
  TumTrajectory truth_poses, estimate_poses;
};

struct HalfMaxima {
  double position_3sigma_m = 0.0;
  double yaw_3sigma_rad = 0.0;
};

struct LandmarkResult {
  PoseStatistics stats;
  estimation::LrInsCounters counters;
  estimation::RejectionCounters rejections;
  std::array<HalfMaxima, 2> halves{};
  std::vector<HalfMaxima> hourly;  ///< the same maxima per simulated hour
  /// The position 3-sigma peak of each leg from one switch to the next, by the
  /// half its switch falls in (the last, unfinished leg is left out).
  std::array<std::vector<double>, 2> leg_peaks_m;
  std::uint64_t targets_reached = 0;
  std::uint64_t psd_violations = 0;  ///< cycles whose covariance was not a valid PSD matrix
  bool diverged = false;
  double sim_hours = 0.0;
  double wall_s = 0.0;
  int max_slots = 0;
  std::uint64_t filter_allocations = 0;  ///< heap allocations inside filter calls after init
  LandmarkSeries series;
};

/// The UD variants (float, double) and the naive dense variants.
enum class FilterVariant { kUdFloat, kUdDouble, kNaiveFloat, kNaiveDouble };
const char* variant_name(FilterVariant v);

LandmarkResult run_landmark_flight(const LandmarkConfig& config, FilterVariant variant);

// One per variant, each in its own translation unit.
LandmarkResult run_landmark_ud_float(const LandmarkConfig& config);
LandmarkResult run_landmark_ud_double(const LandmarkConfig& config);
LandmarkResult run_landmark_naive_float(const LandmarkConfig& config);
LandmarkResult run_landmark_naive_double(const LandmarkConfig& config);

}  // namespace navbox::sim
