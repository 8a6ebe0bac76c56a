// Smooth random reference for the fast part of the Paper 3 flight (§5.1:
// "long term fast dynamics with up to 1 g accelerations on the horizontal
// plane corresponding to roll and pitch angles of up to 50°. Velocities go up
// to 4 m/s").
//
// p(τ) = c + w(τ) s(τ): s a sum of random sinusoids per axis (a slow group
// that carries the speed and a fast group that carries the acceleration), w a
// quintic fade-in from rest over fade_in_s; yaw likewise. Analytic, so
// p, v, a are exact derivatives. At construction the two groups are scaled so
// that, over the phase, the speed peaks at max_speed_mps and the horizontal
// acceleration at (or just under) max_horizontal_accel_mps2, sampled every
// 20 ms. Deterministic given the seed.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "sim/world/gravity.hpp"
#include "sim/world/quadrotor_tracker.hpp"

namespace navbox::sim {

struct RandomFastOptions {
  double duration_s = 150.0;
  double fade_in_s = 4.0;
  double max_speed_mps = 3.8;
  double max_horizontal_accel_mps2 = 0.95 * kGravity_mps2;
  double fast_group_accel_share = 0.95;  ///< fast group alone peaks at this share of the limit
  double vertical_amplitude_m = 0.25;
  double yaw_amplitude_rad = 1.0;
};

class RandomFastReference {
 public:
  /// Starts at rest at centre_nav_m with yaw0_rad at t0_s.
  RandomFastReference(std::uint64_t seed, double t0_s, const Eigen::Vector3d& centre_nav_m,
                      double yaw0_rad, const RandomFastOptions& options = {});

  TrackingReference at(double t_s) const;

  /// Peaks over the phase found at construction (20 ms sampling).
  double peak_speed_mps() const { return peak_speed_mps_; }
  double peak_horizontal_accel_mps2() const { return peak_accel_mps2_; }

 private:
  static constexpr int kSlow = 3, kFast = 3, kVert = 2;
  struct Sinusoid {
    double amplitude, omega_radps, phase_rad;
  };
  struct Group {
    std::array<Sinusoid, kSlow> x, y;  // kSlow == kFast
  };
  // s, s', s'' of the scaled sum at τ, per axis (x, y, z), and of yaw.
  void evaluate(double tau_s, Eigen::Vector3d& s, Eigen::Vector3d& ds, Eigen::Vector3d& dds,
                double scale_slow, double scale_fast) const;

  double t0_s_;
  Eigen::Vector3d centre_nav_m_;
  double yaw0_rad_;
  RandomFastOptions options_;
  Group slow_{}, fast_{};
  std::array<Sinusoid, kVert> z_{};
  Sinusoid yaw_{};
  double scale_slow_ = 1.0, scale_fast_ = 1.0;
  double peak_speed_mps_ = 0.0, peak_accel_mps2_ = 0.0;
};

}  // namespace navbox::sim
