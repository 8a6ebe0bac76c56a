// The true state of the simulated vehicle at one instant, and the IMU signals
// that the truth generator holds constant over one tick.
//
// Frames: N navigation (z-up, gravity (0,0,-g)); B body (the IMU frame).
// q_nav_body rotates B vectors into N (C_nav_body). The specific force is
// f_body = C_nav_bodyᵀ (a_nav - g_nav).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace navbox::sim {

/// Noise-free body rate and specific force, held constant (zero-order hold)
/// over one tick of the truth generator.
struct HeldImuSignals {
  Eigen::Vector3d omega_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_body_mps2 = Eigen::Vector3d::Zero();
};

/// True state at t_ns.
///
/// omega_body_radps and f_body_mps2 are the signals held over the tick that
/// *ended* at t_ns, i.e. over (t_ns - dt, t_ns]: exactly what an ideal IMU
/// sample stamped t_ns reports (an averaging IMU reports the preceding
/// interval). Integrating them from the previous state reproduces this one.
/// a_nav_body_mps2 is the acceleration at t_ns (left limit, under that hold).
struct TruthState {
  std::int64_t t_ns = 0;
  Eigen::Vector3d p_nav_body_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_nav_body_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_nav_body_mps2 = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_nav_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_body_mps2 = Eigen::Vector3d::Zero();
};

}  // namespace navbox::sim
