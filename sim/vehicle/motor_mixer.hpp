// The X-configuration mixer of the autopilot: from a demanded collective
// thrust T and body torque τ = (τx, τy, τz) to four rotor thrusts in
// [0, T_max/4], and the airframe's wrench from four rotor thrusts.
//
// Motors (body x forward, y left, z up; d = arm/√2 along x and y; k = yaw
// moment per thrust; CCW = spinning counter-clockwise seen from above, its
// reaction yaws the body clockwise, -z):
//   1 front-left  (+d, +d) CCW     τx = y·T, τy = −x·T (thrust along +z)
//   2 rear-left   (−d, +d) CW
//   3 rear-right  (−d, −d) CCW
//   4 front-right (+d, −d) CW
//   [T; τx; τy; τz] = [1 1 1 1; d d −d −d; −d d d −d; −k k −k k] · [T1..T4]
// The inverse is a quarter of the transposed sign pattern (rows orthogonal).
//
// Saturation, in order of priority (roll/pitch > collective > yaw):
//  1. a roll/pitch differential wider than one motor's range is scaled down
//     (direction kept);
//  2. at the top, the collective is reduced so the differential fits;
//  3. at the bottom the collective is never raised above the demand (zero
//     thrust stays zero thrust): the roll/pitch differential is scaled so
//     the lowest motor reaches zero;
//  4. yaw gets the largest fraction λ ∈ [0, 1] of its differential that keeps
//     every motor in range.
#pragma once

#include <Eigen/Core>
#include <array>

namespace navbox::sim {

/// Which limits one mix() call hit.
struct MixerSaturation {
  bool roll_pitch_scaled = false;   ///< steps 1 or 3
  bool collective_reduced = false;  ///< step 2
  bool yaw_scaled = false;          ///< step 4 (λ < 1)
  double yaw_fraction = 1.0;        ///< λ
  [[nodiscard]] bool any() const { return roll_pitch_scaled || collective_reduced || yaw_scaled; }
};

class XMixer {
 public:
  /// Sign of each motor's contribution to τx, τy, τz (motor order 1..4).
  static constexpr std::array<double, 4> kRollSign{+1.0, +1.0, -1.0, -1.0};
  static constexpr std::array<double, 4> kPitchSign{-1.0, +1.0, +1.0, -1.0};
  static constexpr std::array<double, 4> kYawSign{-1.0, +1.0, -1.0, +1.0};

  XMixer(double arm_length_m, double yaw_moment_per_thrust_m, double motor_max_thrust_n);

  /// Rotor thrusts [N] for the demand; non-finite demands count as zero.
  Eigen::Vector4d mix(double collective_n, const Eigen::Vector3d& torque_body_nm,
                      MixerSaturation* saturation = nullptr) const;

  /// (T, τx, τy, τz) [N, N·m] that rotor thrusts thrust_n produce.
  [[nodiscard]] Eigen::Vector4d wrench(const Eigen::Vector4d& thrust_n) const;

  [[nodiscard]] double motor_max_thrust_n() const { return motor_max_n_; }
  /// Moment arm d = arm/√2 of each motor about the x and y axes [m].
  [[nodiscard]] double moment_arm_m() const { return d_m_; }

 private:
  double d_m_;
  double k_m_;
  double motor_max_n_;
};

}  // namespace navbox::sim
