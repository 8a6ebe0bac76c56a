// Measurement models of the LR-INS, with Jacobians w.r.t. the error state
// (true = estimate + delta, C_true = (I + [dsigma]x) C_est, dsigma in N).
// Slot Jacobians are 6 x 6 blocks over a slot's [dp, dsigma].
//   - keyframe delta pose between two clones (Paper 3 eqs. 44-49)
//   - PRF augmentation from a clone and a landmark observation (Paper 4 eqs. 16-17)
//   - PRF pose measured from a clone (Paper 4 eq. 18)
//   - gravity pseudo-measurement of roll and pitch (Paper 3 eq. 43)
// Measurement noise conventions: position additive in the camera frame,
// orientation as a left rotation-vector error in the camera frame.
#pragma once

#include "rt_core/estimation/direct_state.hpp"

namespace navbox::estimation {

template <typename S>
using Vec6 = Eigen::Matrix<S, 6, 1>;
template <typename S>
using Mat6 = Eigen::Matrix<S, 6, 6>;

template <typename S>
struct Extrinsics {
  math::Vec3<S> p_body_cam_m = math::Vec3<S>::Zero();
  math::Mat3<S> c_body_cam = math::Mat3<S>::Identity();  ///< rotates C vectors into B
};

/// Rotation-vector difference log(C_measured C_predicted^T) (the ominus of eq. 48).
template <typename S>
math::Vec3<S> rotation_residual(const math::Quat<S>& q_measured, const math::Quat<S>& q_predicted) {
  return math::rotation_vector_from_quat<S>(q_measured * q_predicted.conjugate());
}

template <typename S>
struct TwoSlotModel {
  Vec6<S> residual;  ///< measured minus predicted: position, rotation vector
  Mat6<S> h_first;   ///< w.r.t. the first slot (keyframe clone / observing clone)
  Mat6<S> h_second;  ///< w.r.t. the second slot (current clone / PRF)
};

/// Delta pose of camera C2 in camera C1 (eq. 47) and its Jacobians (eq. 49,
/// in this file's error convention). The attitude Jacobian of the first slot
/// is linearized at `baseline_nav_m` = p2 - p1: the current estimates, or the
/// slots' first estimates (FEJ), which keep a rotation of the whole state about
/// gravity in the Jacobian's null space as the propagation had it.
template <typename S>
TwoSlotModel<S> delta_pose_model(const SlotPose<S>& b1, const SlotPose<S>& b2,
                                 const Extrinsics<S>& ext, const math::Vec3<S>& p_c1_c2,
                                 const math::Quat<S>& q_c1_c2, const math::Vec3<S>& baseline_nav_m) {
  const math::Mat3<S> c1 = b1.q_nav.toRotationMatrix();
  const math::Mat3<S> c2 = b2.q_nav.toRotationMatrix();
  const math::Mat3<S> r = ext.c_body_cam.transpose() * c1.transpose();  // N -> C1
  const math::Vec3<S> lever2 = c2 * ext.p_body_cam_m;
  const math::Vec3<S> delta_nav = b2.p_nav_m + lever2 - b1.p_nav_m - c1 * ext.p_body_cam_m;
  const math::Quat<S> q_cb(ext.c_body_cam);
  const math::Quat<S> q_pred = q_cb.conjugate() * b1.q_nav.conjugate() * b2.q_nav * q_cb;
  TwoSlotModel<S> m;
  m.residual.template head<3>() = p_c1_c2 - r * delta_nav;
  m.residual.template tail<3>() = rotation_residual<S>(q_c1_c2, q_pred);
  m.h_first.setZero();
  m.h_second.setZero();
  m.h_first.template block<3, 3>(0, 0) = -r;
  m.h_first.template block<3, 3>(0, 3) = r * math::skew<S>(baseline_nav_m + lever2);
  m.h_first.template block<3, 3>(3, 3) = -r;
  m.h_second.template block<3, 3>(0, 0) = r;
  m.h_second.template block<3, 3>(0, 3) = -r * math::skew<S>(lever2);
  m.h_second.template block<3, 3>(3, 3) = r;
  return m;
}

template <typename S>
TwoSlotModel<S> delta_pose_model(const SlotPose<S>& b1, const SlotPose<S>& b2,
                                 const Extrinsics<S>& ext, const math::Vec3<S>& p_c1_c2,
                                 const math::Quat<S>& q_c1_c2) {
  return delta_pose_model<S>(b1, b2, ext, p_c1_c2, q_c1_c2, b2.p_nav_m - b1.p_nav_m);
}

/// PRF pose observed from clone b (eq. 18): landmark position and orientation
/// in the camera frame. `baseline_nav_m` = p_prf - p_b linearizes the clone's
/// attitude Jacobian, as in delta_pose_model.
template <typename S>
TwoSlotModel<S> prf_pose_model(const SlotPose<S>& b, const SlotPose<S>& prf,
                               const Extrinsics<S>& ext, const math::Vec3<S>& p_cam_prf,
                               const math::Quat<S>& q_cam_prf, const math::Vec3<S>& baseline_nav_m) {
  const math::Mat3<S> cb = b.q_nav.toRotationMatrix();
  const math::Mat3<S> r = ext.c_body_cam.transpose() * cb.transpose();  // N -> C
  const math::Quat<S> q_cb(ext.c_body_cam);
  const math::Vec3<S> p_pred =
      ext.c_body_cam.transpose() * (cb.transpose() * (prf.p_nav_m - b.p_nav_m) - ext.p_body_cam_m);
  const math::Quat<S> q_pred = q_cb.conjugate() * b.q_nav.conjugate() * prf.q_nav;
  TwoSlotModel<S> m;
  m.residual.template head<3>() = p_cam_prf - p_pred;
  m.residual.template tail<3>() = rotation_residual<S>(q_cam_prf, q_pred);
  m.h_first.setZero();
  m.h_second.setZero();
  m.h_first.template block<3, 3>(0, 0) = -r;
  m.h_first.template block<3, 3>(0, 3) = r * math::skew<S>(baseline_nav_m);
  m.h_first.template block<3, 3>(3, 3) = -r;
  m.h_second.template block<3, 3>(0, 0) = r;
  m.h_second.template block<3, 3>(3, 3) = r;
  return m;
}

template <typename S>
TwoSlotModel<S> prf_pose_model(const SlotPose<S>& b, const SlotPose<S>& prf,
                               const Extrinsics<S>& ext, const math::Vec3<S>& p_cam_prf,
                               const math::Quat<S>& q_cam_prf) {
  return prf_pose_model<S>(b, prf, ext, p_cam_prf, q_cam_prf, prf.p_nav_m - b.p_nav_m);
}

/// PRF augmentation (eqs. 16-17): the new slot is A [dp_b, dsigma_b] + T n,
/// n ~ N(0, R) the observation noise.
template <typename S>
struct PrfAugmentation {
  SlotPose<S> prf;
  Mat6<S> a;  ///< w.r.t. the observing clone
  Mat6<S> t;  ///< w.r.t. the observation noise
};

template <typename S>
PrfAugmentation<S> prf_augmentation(const SlotPose<S>& b, const Extrinsics<S>& ext,
                                    const math::Vec3<S>& p_cam_prf,
                                    const math::Quat<S>& q_cam_prf) {
  const math::Mat3<S> cb = b.q_nav.toRotationMatrix();
  const math::Mat3<S> c_nav_cam = cb * ext.c_body_cam;
  const math::Vec3<S> arm = cb * (ext.c_body_cam * p_cam_prf + ext.p_body_cam_m);
  PrfAugmentation<S> out;
  out.prf.p_nav_m = b.p_nav_m + arm;
  out.prf.q_nav = (b.q_nav * math::Quat<S>(ext.c_body_cam) * q_cam_prf).normalized();
  out.a.setIdentity();
  out.a.template block<3, 3>(0, 3) = -math::skew<S>(arm);
  out.t.setZero();
  out.t.template block<3, 3>(0, 0) = c_nav_cam;
  out.t.template block<3, 3>(3, 3) = c_nav_cam;
  return out;
}

/// Gravity pseudo-measurement (eq. 43), in the navigation frame so that a mean
/// over a rotating interval is meaningful: with f_nav the mean of C f over the
/// interval, residual = f_nav + g = -[g]x dsigma + C dba + (a_nonGravity + noise).
/// As in eq. 43 the attitude Jacobian is taken at zero acceleration (f = -g):
/// it sees roll and pitch only. Linearizing at the measured f instead would
/// turn the non-gravity acceleration into false yaw information.
template <typename S>
struct GravityModel {
  math::Vec3<S> residual;
  math::Mat3<S> h_att;
  math::Mat3<S> h_accel_bias;
};

/// The two rows of the gravity pseudo-measurement: unit axes across gravity,
/// so that acceleration and accelerometer bias along gravity stay out of it.
/// For g along -z (the initial frame, after yaw-only switches) exactly x and
/// y; after a full switch into a tilted frame the axes across its gravity.
template <typename S>
Eigen::Matrix<S, 2, 3> across_gravity(const math::Vec3<S>& g_nav) {
  const math::Vec3<S> down = g_nav.normalized();
  const math::Vec3<S> axis = std::abs(down.x()) < S(0.9) ? math::Vec3<S>::UnitX() : math::Vec3<S>::UnitY();
  const math::Vec3<S> e1 = (axis - axis.dot(down) * down).normalized();
  Eigen::Matrix<S, 2, 3> rows;
  rows.row(0) = e1.transpose();
  rows.row(1) = e1.cross(down).transpose();
  return rows;
}

template <typename S>
GravityModel<S> gravity_model(const math::Quat<S>& q_nav_body, const math::Vec3<S>& f_nav_mean,
                              const math::Vec3<S>& g_nav) {
  GravityModel<S> m;
  m.residual = f_nav_mean + g_nav;
  m.h_att = -math::skew<S>(g_nav);
  m.h_accel_bias = q_nav_body.toRotationMatrix();
  return m;
}

}  // namespace navbox::estimation
