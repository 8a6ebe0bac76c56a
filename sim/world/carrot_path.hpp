// The "carrot": a piecewise-linear reference in (x, y, z, yaw) over time,
// given by knots. Straight-line segments travelled at constant speed; the
// corners are rounded by the ReferenceFilter4 it is fed into. Fixed capacity,
// no allocation. Yaw is an unwrapped angle [rad] so it interpolates smoothly.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace navbox::sim {

/// (x, y, z) [m] in N and yaw [rad], packed so one filter smooths all four.
using PoseYaw = Eigen::Vector4d;

class CarrotPath {
 public:
  static constexpr int kCapacity = 64;

  /// Forget all knots; the path holds `at` from time t_s on.
  void reset(double t_s, const PoseYaw& at);

  /// Append a knot. Its time must not precede the last knot's.
  void add_knot(double t_s, const PoseYaw& at);

  /// Append a straight segment from the last knot to `to`, travelled at
  /// speed_mps horizontally-and-vertically and at most yaw_rate_radps in yaw
  /// (yaw of `to` is moved by a multiple of 2π to be the nearest to the last
  /// knot's yaw when shortest_yaw is set). Returns the arrival time.
  double add_segment(const PoseYaw& to, double speed_mps, double yaw_rate_radps,
                     bool shortest_yaw = false);

  /// Hold the last knot's value for hold_s. Returns the end time.
  double add_hold(double hold_s);

  /// Value at t_s: the first knot before it, the last knot after it.
  PoseYaw at(double t_s) const;

  double end_time_s() const { return knots_t_s_[static_cast<std::size_t>(count_ - 1)]; }
  const PoseYaw& last() const { return knots_[static_cast<std::size_t>(count_ - 1)]; }
  int knot_count() const { return count_; }

 private:
  std::array<double, kCapacity> knots_t_s_{};
  std::array<PoseYaw, kCapacity> knots_{};
  int count_ = 0;
  mutable int cursor_ = 0;  // segment of the last query: queries are mostly monotonic
};

}  // namespace navbox::sim
