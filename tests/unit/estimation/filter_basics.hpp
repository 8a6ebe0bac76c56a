// Basics of the LR-INS tests: filter aliases (UD double, dense double
// reference, UD float), rotations, options with ADIS-like IMU noise.
// Test code: allocates freely.
#pragma once


#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <utility>
#include <variant>
#include <vector>

#include "rt_core/estimation/lr_ins.hpp"
#include "sim/scenarios/dense_lr_ins.hpp"

namespace navbox::estimation::test {

using UdFilter = LrIns<double>;
using DenseFilter = reference::DenseLrIns<double>;
using FloatFilter = LrIns<float>;

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Mat6d = Eigen::Matrix<double, 6, 6>;
using Vec6d = Eigen::Matrix<double, 6, 1>;
using Rng = std::mt19937_64;

inline constexpr std::int64_t kMs = 1'000'000;
inline constexpr double kGravity = 9.81;

inline double seconds(std::int64_t ns) { return double(ns) * 1e-9; }
inline std::int64_t nanoseconds(double s) { return std::int64_t(std::llround(s * 1e9)); }

// ---------------------------------------------------------------------------
// Rotations (double).

inline Quat exp_q(const Vec3& v) { return math::quat_from_rotation_vector<double>(v); }
inline Vec3 log_q(const Quat& q) { return math::rotation_vector_from_quat<double>(q); }
inline Mat3 exp_m(const Vec3& v) { return exp_q(v).toRotationMatrix(); }
inline Quat euler_q(double roll, double pitch, double yaw) {
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}
/// Left attitude difference log(C_a C_b^T) (a = (I + [d]x) b).
inline Vec3 attitude_difference(const Quat& a, const Quat& b) { return log_q(a * b.conjugate()); }

// ---------------------------------------------------------------------------
// Options.

/// ADIS16448-like densities: VRW ~0.12 m/s/sqrt(h), ARW ~0.7 deg/sqrt(h).
inline ImuNoiseDensities adis_noise() {
  ImuNoiseDensities n;
  n.accel_mps2_per_rthz = 2.0e-3;
  n.gyro_radps_per_rthz = 2.0e-4;
  n.accel_bias_mps3_per_rthz = 1.0e-4;
  n.gyro_bias_radps2_per_rthz = 1.0e-5;
  return n;
}

/// A camera with a lever arm and a rotation that is not axis aligned.
inline CameraExtrinsics test_camera() {
  CameraExtrinsics c;
  c.p_body_cam = Vec3(0.12, -0.03, 0.05);
  c.q_body_cam = Quat(Eigen::AngleAxisd(1.2, Vec3(0.3, -0.5, 0.8).normalized()));
  return c;
}

inline constexpr std::uint32_t kLine0 = 0;
inline constexpr std::uint32_t kLine1 = 1;

/// One odometry sensor on line 0; optionally a second on line 1 and PRFs on line 0.
inline LrInsOptions make_options(int odometry_sensors = 1, bool prf = false) {
  LrInsOptions o;
  o.imu = adis_noise();
  o.camera = test_camera();
  o.odometry_sensors = odometry_sensors;
  o.odometry[0].line = kLine0;
  o.odometry[0].max_delay_s = 0.5;
  o.odometry[1].line = kLine1;
  o.odometry[1].max_delay_s = 0.7;
  o.prf_enabled = prf;
  o.prf_line = kLine0;
  o.prf_max_delay_s = 0.5;
  return o;
}

inline InitialSigmas test_sigmas() {
  InitialSigmas s;
  s.pos_m = 0.0;
  s.vel_mps = 0.03;
  s.att_rad = 0.01;
  s.accel_bias_mps2 = 0.03;
  s.gyro_bias_radps = 0.002;
  return s;
}

template <typename F>
std::unique_ptr<F> make_filter(const LrInsOptions& o) {
  return std::make_unique<F>(o);
}

}  // namespace navbox::estimation::test
