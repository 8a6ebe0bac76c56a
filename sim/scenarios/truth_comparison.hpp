// Comparing a filter's estimate with the simulated truth: errors
// (estimate minus truth), the filter's 3x3 covariance blocks and Euler angles.
#pragma once

#include <Eigen/Geometry>

#include "sim/world/truth_state.hpp"
#include "rt_core/estimation/lr_ins.hpp"
#include "sim/scenarios/error_statistics.hpp"

namespace navbox::sim {

struct PoseErrors {
  Eigen::Vector3d p_m, v_mps, att_rad;
  /// Velocity error after rotating the true velocity by the yaw error into the
  /// estimated navigation frame (Paper 3 §5.1: yaw is unobservable, so the
  /// thesis compares velocities in the estimated world frame).
  Eigen::Vector3d v_yaw_aligned_mps;
  Eigen::Matrix3d cov_p, cov_v, cov_att;
};

/// Roll, pitch, yaw (ZYX) of a body-to-navigation rotation.
inline Eigen::Vector3d euler_rpy(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d c = q.toRotationMatrix();
  return {std::atan2(c(2, 1), c(2, 2)), std::asin(std::clamp(-c(2, 0), -1.0, 1.0)),
          std::atan2(c(1, 0), c(0, 0))};
}

template <typename Filter>
Eigen::Matrix3d covariance_block3(const Filter& f, int index) {
  Eigen::Matrix<typename Filter::Scalar, 3, 3> b;
  f.covariance().covariance_block(index, index, b);
  return b.template cast<double>();
}

/// `truth` must be expressed in the filter's current navigation frame.
template <typename Filter>
PoseErrors pose_errors(const Filter& f, const TruthState& truth) {
  using namespace estimation;
  const auto& x = f.state();
  PoseErrors e;
  const Eigen::Quaterniond q_est = x.q_nav_body.template cast<double>();
  e.p_m = x.p_nav_body_m.template cast<double>() - truth.p_nav_body_m;
  e.v_mps = x.v_nav_body_mps.template cast<double>() - truth.v_nav_body_mps;
  e.att_rad = math::rotation_vector_from_quat<double>(q_est * truth.q_nav_body.conjugate());
  const Eigen::Matrix3d yaw_error = math::rotation_about_z<double>(
      math::yaw_of<double>(q_est.toRotationMatrix()) - math::yaw_of<double>(truth.q_nav_body.toRotationMatrix()));
  e.v_yaw_aligned_mps = x.v_nav_body_mps.template cast<double>() - yaw_error * truth.v_nav_body_mps;
  e.cov_p = covariance_block3(f, kPos);
  e.cov_v = covariance_block3(f, kVel);
  e.cov_att = covariance_block3(f, kAtt);
  return e;
}

struct PoseStatistics {
  BlockStatistics position, velocity, attitude, velocity_yaw_aligned;
  void add(const PoseErrors& e) {
    position.add(e.p_m, e.cov_p);
    velocity.add(e.v_mps, e.cov_v);
    attitude.add(e.att_rad, e.cov_att);
    velocity_yaw_aligned.add(e.v_yaw_aligned_mps, e.cov_v);  // RMSE only
  }
};

}  // namespace navbox::sim
