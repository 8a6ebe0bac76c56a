// The 24 h flight of Paper 4 §4.1: "four distinct landmarks. The quadrotor is
// randomly commanded to the landmark locations."
//
// The vehicle starts hovering at the centre of the landmark area. It flies a
// straight-line carrot (speed ≤ max_speed_mps, yaw rate ≤ max_yaw_rate_radps,
// smoothed by a 4th-order reference filter) to the hover point of a randomly
// chosen landmark: standoff_m in front of it (along the landmark's x axis) at
// its height, facing it (yaw = landmark yaw + π, so the forward-looking camera
// sees it). Once within reached_radius_m of the hover point the target counts
// as reached and a dwell of U[dwell_min_s, dwell_max_s] begins; after it the
// next target is drawn uniformly among the *other* landmarks. With the
// defaults one landmark is reached every ~12-14 s (Paper 4: 6386 reference
// switches in 24 h, one per 13.5 s).
//
// Built for 24 h runs: fixed-size state, no allocation after construction,
// a few hundred ns per tick.
#pragma once

#include <cstdint>
#include <random>

#include "sim/world/carrot_path.hpp"
#include "sim/world/kinematic_quadrotor.hpp"
#include "sim/world/landmark_layout.hpp"
#include "sim/world/quadrotor_tracker.hpp"
#include "sim/world/reference_filter.hpp"

namespace navbox::sim {

struct LandmarkFlightOptions {
  LandmarkLayoutOptions layout{};
  double standoff_m = 0.5;
  double max_speed_mps = 0.8;
  double max_yaw_rate_radps = 0.6;
  double dwell_min_s = 2.0;
  double dwell_max_s = 4.0;
  double reached_radius_m = 0.3;
  double reference_bandwidth_radps = 2.0;
  QuadrotorTrackerGains tracker{};
};

class LandmarkFlight {
 public:
  LandmarkFlight(std::uint64_t seed, double imu_rate_hz, const LandmarkFlightOptions& options = {});

  /// Advance one tick; returns the new true state.
  const TruthState& step();

  const TruthState& state() const { return quad_.state(); }
  const TruthState& previous() const { return quad_.previous(); }
  std::int64_t dt_ns() const { return quad_.dt_ns(); }
  double time_s() const { return quad_.time_s(); }

  /// True landmark poses (p_nav_prf_m, q_nav_prf).
  const LandmarkSet& landmarks() const { return landmarks_; }
  /// Index into landmarks() of the landmark flown to or dwelt at now.
  std::uint32_t current_target_landmark() const { return target_; }
  /// Within reached_radius_m of the target's hover point and dwelling.
  bool at_target() const { return reached_; }
  /// Number of targets reached so far.
  std::uint64_t targets_reached() const { return reached_count_; }

  /// Where the vehicle hovers to look at landmark i, and its yaw there.
  Eigen::Vector3d hover_point_nav_m(std::uint32_t i) const;
  double hover_yaw_rad(std::uint32_t i) const;

  const LandmarkFlightOptions& options() const { return options_; }

 private:
  void fly_to(std::uint32_t target, double t_s);

  LandmarkFlightOptions options_;
  LandmarkSet landmarks_;
  KinematicQuadrotor quad_;
  QuadrotorTracker tracker_;
  CarrotPath carrot_;
  ReferenceFilter4<4> filter_;
  std::mt19937_64 choice_rng_;
  std::uint32_t target_ = 0;
  Eigen::Vector3d target_point_nav_m_ = Eigen::Vector3d::Zero();
  bool reached_ = false;
  double dwell_end_s_ = 0.0;
  std::uint64_t reached_count_ = 0;
};

}  // namespace navbox::sim
