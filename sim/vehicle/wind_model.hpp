// Wind at the vehicle, in N (Paper 3 §4.5: "When flying outdoors, especially
// in the vicinity of buildings, sudden wind gusts can occur ... flying through
// openings and in hallways can introduce air vortices"): the sum of
//  * a mean wind (constant vector);
//  * discrete gusts of the "1 − cos" shape (MIL-F-8785C discrete gust):
//      w_g(t) = A/2 (1 − cos(2π (t − t0)/D)) · d̂,  t ∈ [t0, t0 + D]
//    one at a time; the quiet time before each gust is exponential with
//    mean `mean_interval_s` (a Poisson process of gust onsets), amplitude A
//    and duration D uniform in their ranges, direction d̂ with a uniform
//    azimuth and an elevation uniform in ±max_elevation;
//  * turbulence: Dryden-like first-order shaping of white noise per N axis,
//    H(s) = σ √(2L/(πV)) / (1 + (L/V) s), i.e. a Gauss–Markov process of
//    standard deviation σ and correlation time L/V, integrated exactly:
//      x_{k+1} = φ x_k + σ √(1 − φ²) n_k,  φ = e^{−dt V/L}
//    (V: the mean wind speed, at least min_airspeed_mps, so that a hovering
//    vehicle in calm mean air still sees finite correlation times). The
//    MIL-F-8785C low-altitude scales at ~2 m height are L_u ≈ 16 m
//    horizontal, L_w = h ≈ 2 m vertical (the defaults).
// The wind acts on the vehicle only through the air-relative velocity in its
// drag terms (simulated_quadrotor.hpp). Everything is deterministic from the
// seed; off (zero) by default.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "sim/world/unit_normal.hpp"

namespace navbox::sim {

struct GustOptions {
  double mean_interval_s = 0.0;  ///< mean quiet time before a gust; 0: no gusts
  double min_amplitude_mps = 1.0;
  double max_amplitude_mps = 3.0;
  double min_duration_s = 1.0;
  double max_duration_s = 3.0;
  double max_elevation_rad = 0.2;
};

struct TurbulenceOptions {
  double sigma_horizontal_mps = 0.0;  ///< 0: no turbulence
  double sigma_vertical_mps = 0.0;
  double length_scale_horizontal_m = 16.0;
  double length_scale_vertical_m = 2.0;
  double min_airspeed_mps = 1.0;
};

struct WindOptions {
  Eigen::Vector3d mean_nav_mps = Eigen::Vector3d::Zero();
  GustOptions gusts;
  TurbulenceOptions turbulence;

  /// No wind at all (the default).
  static WindOptions calm() { return {}; }
  /// A breezy day outside a building: 2 m/s mean from the west, a 1–4 m/s
  /// gust every ~8 s, turbulence σ = 0.5 m/s horizontal, 0.25 m/s vertical.
  static WindOptions gusty_outdoor() {
    WindOptions w;
    w.mean_nav_mps = Eigen::Vector3d(2.0, 0.0, 0.0);
    w.gusts.mean_interval_s = 8.0;
    w.gusts.min_amplitude_mps = 1.0;
    w.gusts.max_amplitude_mps = 4.0;
    w.turbulence.sigma_horizontal_mps = 0.5;
    w.turbulence.sigma_vertical_mps = 0.25;
    return w;
  }
  [[nodiscard]] bool valid() const;
};

class WindModel {
 public:
  /// Invalid options (non-finite, negative σ or ranges, min > max) fall back
  /// to calm air; options_valid() then reports false.
  WindModel(const WindOptions& options, std::int64_t dt_ns, std::uint64_t seed);

  /// Advances by one tick.
  void advance();

  /// Wind now (mean + gust + turbulence) [m/s, N].
  [[nodiscard]] Eigen::Vector3d wind_nav_mps() const {
    return options_.mean_nav_mps + gust_nav_mps_ + turbulence_nav_mps_;
  }
  [[nodiscard]] const Eigen::Vector3d& gust_nav_mps() const { return gust_nav_mps_; }
  [[nodiscard]] const Eigen::Vector3d& turbulence_nav_mps() const { return turbulence_nav_mps_; }
  /// Direction, amplitude, start and duration of the current gust (of the
  /// next one while quiet).
  [[nodiscard]] const Eigen::Vector3d& gust_direction_nav() const { return gust_direction_; }
  [[nodiscard]] double gust_amplitude_mps() const { return gust_amplitude_mps_; }
  [[nodiscard]] double gust_start_s() const { return gust_start_s_; }
  [[nodiscard]] double gust_duration_s() const { return gust_duration_s_; }
  [[nodiscard]] bool gust_active() const { return gust_active_; }
  [[nodiscard]] std::uint64_t gusts_started() const { return gusts_started_; }
  [[nodiscard]] double time_s() const { return static_cast<double>(ticks_) * dt_s_; }
  [[nodiscard]] const WindOptions& options() const { return options_; }
  [[nodiscard]] bool options_valid() const { return options_valid_; }

 private:
  double uniform(std::mt19937_64& rng) const;
  void schedule_gust(double after_s);
  void update_gust(double t_s);

  WindOptions options_;
  bool options_valid_;
  double dt_s_;
  std::int64_t ticks_ = 0;
  std::mt19937_64 gust_rng_;
  std::mt19937_64 turbulence_rng_;
  UnitNormal normal_;
  Eigen::Vector3d phi_ = Eigen::Vector3d::Zero();    // per-axis decay per tick
  Eigen::Vector3d drive_ = Eigen::Vector3d::Zero();  // σ √(1 − φ²)
  Eigen::Vector3d turbulence_nav_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gust_nav_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gust_direction_ = Eigen::Vector3d::UnitX();
  double gust_amplitude_mps_ = 0.0;
  double gust_start_s_ = 0.0;
  double gust_duration_s_ = 0.0;
  bool gust_active_ = false;
  std::uint64_t gusts_started_ = 0;
};

}  // namespace navbox::sim
