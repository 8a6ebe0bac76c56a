// Shared fixtures of navbox-test-dds-link: plausible samples, SPD covariances,
// a test-only domain id per test, and the simulated flight of the fake RT side.
#pragma once

#include <unistd.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <ctime>
#include <string>

#include "rt_core/estimation/inputs.hpp"
#include "messages/loopback_config.hpp"
#include "messages/out_samples.hpp"

namespace navbox::link::test {

/// A full (non-diagonal) symmetric positive-definite 6x6 covariance.
inline Eigen::Matrix<double, 6, 6> spd_covariance(double sigma_pos_m, double sigma_att_rad) {
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 3; ++i) c(i, i) = sigma_pos_m * sigma_pos_m;
  for (int i = 3; i < 6; ++i) c(i, i) = sigma_att_rad * sigma_att_rad;
  c(0, 1) = c(1, 0) = 0.3 * sigma_pos_m * sigma_pos_m;
  c(2, 4) = c(4, 2) = 0.2 * sigma_pos_m * sigma_att_rad;
  return c;
}

inline estimation::DeltaPose sample_delta_pose(std::uint32_t sensor, std::uint64_t seq_start) {
  estimation::DeltaPose d;
  d.sensor = sensor;
  d.line = 0;
  d.seq_start = seq_start;
  d.seq_end = seq_start + 3;
  d.p_c1_c2 = {0.125, -0.5, 1.75};
  d.q_c1_c2 = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.0, 0.6, 0.8)));
  d.covariance = spd_covariance(0.01, 0.02);
  d.keyframes = {seq_start, seq_start + 3, 0, 0, 0, 0, 0, 0};
  d.keyframe_count = 2;
  return d;
}

/// The fake RT side's flight: a horizontal circle of radius 2 m at 0.5 rad/s
/// with yaw along the path and a small roll oscillation, as the body pose;
/// the camera pose follows from the default extrinsics.
struct FlightPose {
  Eigen::Vector3d p_nav_body_m;
  Eigen::Quaterniond q_nav_body;
};

inline FlightPose flight_pose(double t_s) {
  const double w = 0.5;
  FlightPose f;
  f.p_nav_body_m = {2.0 * std::cos(w * t_s), 2.0 * std::sin(w * t_s), 1.0 + 0.2 * std::sin(t_s)};
  f.q_nav_body = Eigen::AngleAxisd(w * t_s + M_PI / 2, Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(0.1 * std::sin(2.0 * t_s), Eigen::Vector3d::UnitX());
  return f;
}

inline SimCameraPose sample_camera_pose(std::uint32_t line, std::uint64_t seq, double t_s) {
  const FlightPose f = flight_pose(t_s);
  SimCameraPose c;
  c.line = line;
  c.seq = seq;
  c.t_ns = std::int64_t(t_s * 1e9);
  c.p_nav_cam_m = f.p_nav_body_m;
  c.q_nav_cam = f.q_nav_body;
  return c;
}

inline std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

/// The loopback config with a discovery tag unique to this test process:
/// participants of other test processes never discover ours, even on the
/// same domain id.
inline std::string test_config_xml() {
  return loopback_config_xml(20, "navbox-test-" + std::to_string(getpid()));
}

}  // namespace navbox::link::test
