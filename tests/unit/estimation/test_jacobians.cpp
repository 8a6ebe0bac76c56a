// Jacobians of the LR-INS measurement models, of the PRF augmentation and of
// the reference switch, against central finite differences: the true state is
// perturbed through the error convention (p_true = p + dp, C_true =
// Exp(dsigma) C), and the change of the predicted quantity (computed here
// independently of measurement_models.hpp) is compared with H * delta.
#include <gtest/gtest.h>

#include <functional>

#include "rt_core/estimation/measurement_models.hpp"
#include "rt_core/estimation/reference_switch.hpp"
#include "tests/unit/estimation/filter_fixture.hpp"

namespace navbox::estimation::test {
namespace {

constexpr double kEps = 1e-5;
constexpr double kTol = 1e-6;

SlotPose<double> random_pose(Rng& rng, double spread = 3.0) {
  SlotPose<double> p;
  p.p_nav_m = spread * rand3(rng);
  p.q_nav = exp_q(2.0 * rand3(rng));
  return p;
}

SlotPose<double> perturbed(const SlotPose<double>& s, const Vec6d& d) {
  return {s.p_nav_m + d.head<3>(), (exp_q(d.tail<3>()) * s.q_nav).normalized()};
}

/// [p_a - p_b, log(q_a q_b^*)].
Vec6d pose_difference(const Vec3& pa, const Quat& qa, const Vec3& pb, const Quat& qb) {
  Vec6d d;
  d.head<3>() = pa - pb;
  d.tail<3>() = attitude_difference(qa, qb);
  return d;
}

/// Central differences: column j = (f(+eps e_j) - f(-eps e_j)) / (2 eps), where
/// f(delta) returns the difference of the perturbed output to the nominal one.
Eigen::MatrixXd numeric_jacobian(int rows, int cols,
                                 const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f) {
  Eigen::MatrixXd j(rows, cols);
  for (int c = 0; c < cols; ++c) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(cols);
    d(c) = kEps;
    j.col(c) = (f(d) - f(-d)) / (2.0 * kEps);
  }
  return j;
}

void expect_jacobian(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric,
                     const char* what) {
  const double scale = std::max(1.0, analytic.cwiseAbs().maxCoeff());
  const double err = (analytic - numeric).cwiseAbs().maxCoeff() / scale;
  EXPECT_LT(err, kTol) << what << "\nanalytic\n" << analytic << "\nnumeric\n" << numeric;
}

Extrinsics<double> extrinsics() {
  const CameraExtrinsics c = test_camera();
  Extrinsics<double> e;
  e.p_body_cam_m = c.p_body_cam;
  e.c_body_cam = c.q_body_cam.toRotationMatrix();
  return e;
}

TEST(Jacobians, DeltaPoseModel) {
  Rng rng(1);
  const CameraExtrinsics cam = test_camera();
  const Extrinsics<double> ext = extrinsics();
  for (int trial = 0; trial < 10; ++trial) {
    const SlotPose<double> b1 = random_pose(rng), b2 = random_pose(rng);
    const auto [p12, q12] = true_delta_pose(b1, b2, cam);
    // The model predicts eq. 47: zero residual at the exact measurement.
    const TwoSlotModel<double> m = delta_pose_model<double>(b1, b2, ext, p12, q12);
    EXPECT_LT(m.residual.cwiseAbs().maxCoeff(), 1e-12);
    // Noise convention: position additive in C1, rotation a left rotation vector.
    const Vec6d n = (Vec6d() << 0.01, -0.02, 0.03, 0.002, -0.001, 0.003).finished();
    const TwoSlotModel<double> mn =
        delta_pose_model<double>(b1, b2, ext, p12 + n.head<3>(), exp_q(n.tail<3>()) * q12);
    EXPECT_LT((mn.residual - n).cwiseAbs().maxCoeff(), 1e-12);

    Eigen::Matrix<double, 6, 12> h;
    h << m.h_first, m.h_second;
    const Eigen::MatrixXd num = numeric_jacobian(6, 12, [&](const Eigen::VectorXd& d) {
      const auto [p, q] =
          true_delta_pose(perturbed(b1, d.head<6>()), perturbed(b2, d.tail<6>()), cam);
      return Eigen::VectorXd(pose_difference(p, q, p12, q12));
    });
    expect_jacobian(h, num, "delta pose");
    // The residual of the model itself is H delta to first order.
    Eigen::Matrix<double, 12, 1> d;
    d << rand3(rng), rand3(rng), rand3(rng), rand3(rng);
    d *= 1e-6;
    const auto [pt, qt] =
        true_delta_pose(perturbed(b1, d.head<6>()), perturbed(b2, d.tail<6>()), cam);
    const Vec6d r = delta_pose_model<double>(b1, b2, ext, pt, qt).residual;
    EXPECT_LT((r - h * d).norm(), 1e-5 * (h * d).norm());
  }
}

TEST(Jacobians, DeltaPoseModelSameSlot) {
  // seq_start == seq_end: both blocks land on one slot and cancel.
  Rng rng(2);
  const Extrinsics<double> ext = extrinsics();
  const SlotPose<double> b = random_pose(rng);
  const TwoSlotModel<double> m =
      delta_pose_model<double>(b, b, ext, Vec3::Zero(), Quat::Identity());
  EXPECT_LT((m.h_first + m.h_second).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Jacobians, PrfPoseModel) {
  Rng rng(3);
  const CameraExtrinsics cam = test_camera();
  const Extrinsics<double> ext = extrinsics();
  for (int trial = 0; trial < 10; ++trial) {
    const SlotPose<double> b = random_pose(rng), prf = random_pose(rng);
    const auto [pz, qz] = true_prf_observation(b, prf, cam);
    const TwoSlotModel<double> m = prf_pose_model<double>(b, prf, ext, pz, qz);
    EXPECT_LT(m.residual.cwiseAbs().maxCoeff(), 1e-12);
    const Vec6d n = (Vec6d() << -0.01, 0.02, 0.05, 0.001, 0.004, -0.002).finished();
    const TwoSlotModel<double> mn =
        prf_pose_model<double>(b, prf, ext, pz + n.head<3>(), exp_q(n.tail<3>()) * qz);
    EXPECT_LT((mn.residual - n).cwiseAbs().maxCoeff(), 1e-12);

    Eigen::Matrix<double, 6, 12> h;
    h << m.h_first, m.h_second;
    const Eigen::MatrixXd num = numeric_jacobian(6, 12, [&](const Eigen::VectorXd& d) {
      const auto [p, q] =
          true_prf_observation(perturbed(b, d.head<6>()), perturbed(prf, d.tail<6>()), cam);
      return Eigen::VectorXd(pose_difference(p, q, pz, qz));
    });
    expect_jacobian(h, num, "prf pose");
  }
}

/// PRF pose of eq. 16, independent of the model.
SlotPose<double> true_prf(const SlotPose<double>& b, const CameraExtrinsics& cam, const Vec3& p_cam,
                          const Quat& q_cam) {
  const SlotPose<double> c = camera_pose(b, cam);
  return {c.p_nav_m + c.q_nav * p_cam, (c.q_nav * q_cam).normalized()};
}

TEST(Jacobians, PrfAugmentation) {
  Rng rng(4);
  const CameraExtrinsics cam = test_camera();
  const Extrinsics<double> ext = extrinsics();
  for (int trial = 0; trial < 10; ++trial) {
    const SlotPose<double> b = random_pose(rng);
    const Vec3 p_cam = Vec3(0.5, -0.3, 2.5) + rand3(rng);
    const Quat q_cam = exp_q(rand3(rng));
    const PrfAugmentation<double> a = prf_augmentation<double>(b, ext, p_cam, q_cam);
    const SlotPose<double> expected = true_prf(b, cam, p_cam, q_cam);
    EXPECT_LT((a.prf.p_nav_m - expected.p_nav_m).norm(), 1e-12);
    EXPECT_LT(attitude_difference(a.prf.q_nav, expected.q_nav).norm(), 1e-12);

    // A: perturb the observing clone.
    const Eigen::MatrixXd num_a = numeric_jacobian(6, 6, [&](const Eigen::VectorXd& d) {
      const SlotPose<double> t = true_prf(perturbed(b, d), cam, p_cam, q_cam);
      return Eigen::VectorXd(pose_difference(t.p_nav_m, t.q_nav, expected.p_nav_m, expected.q_nav));
    });
    expect_jacobian(a.a, num_a, "augmentation A");
    // T: perturb the observation by its noise (additive position in C, left
    // rotation vector in C).
    const Eigen::MatrixXd num_t = numeric_jacobian(6, 6, [&](const Eigen::VectorXd& n) {
      const SlotPose<double> t = true_prf(b, cam, p_cam + n.head<3>(), exp_q(n.tail<3>()) * q_cam);
      return Eigen::VectorXd(pose_difference(t.p_nav_m, t.q_nav, expected.p_nav_m, expected.q_nav));
    });
    expect_jacobian(a.t, num_t, "augmentation T");
  }
}

TEST(Jacobians, GravityModel) {
  // residual(estimate) - residual(truth) = H (truth - estimate): the residual
  // computed at a perturbed estimate changes by -H delta. The attitude
  // Jacobian is taken at zero non-gravity acceleration (eq. 43), so the finite
  // differences are taken in hover (C (f - ba) = -g).
  Rng rng(5);
  const Vec3 g(0.0, 0.0, -kGravity);
  for (int trial = 0; trial < 10; ++trial) {
    const Quat q = exp_q(0.8 * rand3(rng));
    const Vec3 ba = 0.05 * rand3(rng);
    const Vec3 f_body = q.conjugate() * Vec3(0.0, 0.0, kGravity) + ba;
    auto residual = [&](const Quat& qx, const Vec3& bax) {
      return gravity_model<double>(qx, qx * (f_body - bax), g).residual;
    };
    const GravityModel<double> m = gravity_model<double>(q, q * (f_body - ba), g);
    EXPECT_LT(m.residual.norm(), 1e-12);
    Eigen::Matrix<double, 3, 6> h;
    h << m.h_att, m.h_accel_bias;
    const Vec3 r0 = residual(q, ba);
    const Eigen::MatrixXd num = numeric_jacobian(3, 6, [&](const Eigen::VectorXd& d) {
      return Eigen::VectorXd(r0 - residual(exp_q(d.head<3>()) * q, ba + d.tail<3>()));
    });
    expect_jacobian(h, num, "gravity");

    // With a non-gravity acceleration the attitude Jacobian stays the hover
    // one: roll and pitch only, no yaw information; the bias Jacobian is C.
    const Vec3 a = 0.5 * rand3(rng);
    const GravityModel<double> ma = gravity_model<double>(q, Vec3(0.0, 0.0, kGravity) + a, g);
    EXPECT_LT((ma.h_att - m.h_att).norm(), 1e-12);
    EXPECT_LT((ma.h_att * Vec3::UnitZ()).norm(), 1e-12);
    EXPECT_LT((ma.residual - a).norm(), 1e-12);
    EXPECT_LT((ma.h_accel_bias - q.toRotationMatrix()).norm(), 1e-12);
  }
}

TEST(Jacobians, GravityRowsAreAcrossGravity) {
  // The initial frame (and any after a yaw-only switch): exactly x and y.
  const Eigen::Matrix<double, 2, 3> level = across_gravity<double>(Vec3(0.0, 0.0, -kGravity));
  EXPECT_EQ(level, (Eigen::Matrix<double, 2, 3>() << 1, 0, 0, 0, 1, 0).finished());
  // Tilted frames (after a full switch), including gravity along x: two
  // orthonormal axes with no component along gravity.
  Rng rng(9);
  std::vector<Vec3> gs = {Vec3(-kGravity, 0.0, 0.0), Vec3(0.0, kGravity, 0.0)};
  for (int trial = 0; trial < 20; ++trial) gs.push_back(exp_q(1.5 * rand3(rng)) * Vec3(0.0, 0.0, -kGravity));
  for (const Vec3& g : gs) {
    const Eigen::Matrix<double, 2, 3> rows = across_gravity<double>(g);
    EXPECT_LT((rows * g).norm(), 1e-12);
    EXPECT_LT((rows * rows.transpose() - Eigen::Matrix2d::Identity()).norm(), 1e-12);
    // So an acceleration along gravity leaves the measurement unchanged.
    const Quat q = exp_q(0.3 * rand3(rng));
    const Vec3 f = -g + Vec3(0.1, -0.2, 0.05);
    const GravityModel<double> m0 = gravity_model<double>(q, f, g), m1 = gravity_model<double>(q, f + 0.7 * g.normalized(), g);
    EXPECT_LT((rows * (m1.residual - m0.residual)).norm(), 1e-12);
  }
}

struct NavState {
  Vec3 p, v;
  Quat q;
};

/// The documented linearization of reference_switch.hpp, as a 9 x 15 matrix
/// from [dp, dv, dsigma, dp_ref, dsigma_ref] to [dp', dv', dsigma'].
Eigen::Matrix<double, 9, 15> documented_switch_jacobian(const NavState& x,
                                                        const SlotPose<double>& ref,
                                                        const SwitchTransform<double>& t) {
  const Mat3 rt = t.r_apply.transpose();
  Eigen::Matrix<double, 9, 15> m = Eigen::Matrix<double, 9, 15>::Zero();
  m.block<3, 3>(0, 0) = rt;
  m.block<3, 3>(0, 9) = -rt;
  m.block<3, 3>(0, 12) = rt * math::skew<double>(x.p - ref.p_nav_m) * t.j_att;
  m.block<3, 3>(3, 3) = rt;
  m.block<3, 3>(3, 12) = rt * math::skew<double>(x.v) * t.j_att;
  m.block<3, 3>(6, 6) = rt;
  m.block<3, 3>(6, 12) = -rt * t.j_att;
  return m;
}

/// The new frame a switch defines, from the reference's estimate and its
/// truth: the estimate's tilt and the truth's yaw about up (full), the truth's
/// yaw alone (yaw-only), the old axes (identity); the truth's origin.
SwitchTransform<double> true_frame(const SlotPose<double>& ref, const SlotPose<double>& ref_true,
                                   SwitchRotation rotation, const Vec3& up) {
  SwitchTransform<double> t = switch_transform<double>(ref_true, rotation, -up);
  if (rotation == SwitchRotation::kFull) {
    const Mat3 a = Quat::FromTwoVectors(Vec3::UnitZ(), up).toRotationMatrix();
    const Mat3 c = ref.q_nav.toRotationMatrix(), c_true = ref_true.q_nav.toRotationMatrix();
    const double yaw_error = math::yaw_of<double>(Mat3(a.transpose() * c_true)) -
                             math::yaw_of<double>(Mat3(a.transpose() * c));
    t.r_apply = a * math::rotation_about_z<double>(yaw_error) * a.transpose() * c;
  }
  return t;
}

void check_switch(SwitchRotation rotation, std::uint64_t seed, const Vec3& up = Vec3::UnitZ()) {
  Rng rng(seed);
  for (int trial = 0; trial < 10; ++trial) {
    const NavState x{3.0 * rand3(rng), 2.0 * rand3(rng), exp_q(2.0 * rand3(rng))};
    // Reference tilted by up to ~0.6 rad, any yaw.
    const SlotPose<double> ref{
        3.0 * rand3(rng), euler_q(0.6 * rand3(rng)(0), 0.6 * rand3(rng)(1), 3.0 * rand3(rng)(2))};
    const SwitchTransform<double> t = switch_transform<double>(ref, rotation, -up);
    // r_apply is a rotation; yaw-only keeps the up axis; identity is I.
    EXPECT_LT((t.r_apply.transpose() * t.r_apply - Mat3::Identity()).norm(), 1e-12);
    if (rotation == SwitchRotation::kFull) {
      EXPECT_LT((t.r_apply - ref.q_nav.toRotationMatrix()).norm(), 1e-12);
    }
    if (rotation == SwitchRotation::kYawOnly) {
      EXPECT_LT((t.r_apply.col(2) - up).norm(), 1e-12);
      // R^T C_ref has no yaw left: its x axis lies in the x-z plane.
      EXPECT_NEAR((t.r_apply.transpose() * ref.q_nav.toRotationMatrix())(1, 0), 0.0, 1e-12);
    }
    if (rotation != SwitchRotation::kIdentity) {
      // J moves the frame about up only: gravity in the new frame is exact.
      EXPECT_LT((t.j_att - up * (up.transpose() * t.j_att)).norm(), 1e-12);
    }
    if (rotation == SwitchRotation::kIdentity) {
      EXPECT_LT((t.r_apply - Mat3::Identity()).norm(), 1e-15);
    }

    const Vec3 p0 = t.position(x.p), v0 = t.vector(x.v);
    const Quat q0 = t.orientation(x.q);
    const Eigen::MatrixXd num = numeric_jacobian(9, 15, [&](const Eigen::VectorXd& d) {
      const SlotPose<double> ref_true = perturbed(ref, d.segment<6>(9));
      const SwitchTransform<double> tt = true_frame(ref, ref_true, rotation, up);
      Eigen::VectorXd out(9);
      out.segment<3>(0) = tt.position(x.p + d.segment<3>(0)) - p0;
      out.segment<3>(3) = tt.vector(x.v + d.segment<3>(3)) - v0;
      out.segment<3>(6) = attitude_difference(tt.orientation(exp_q(d.segment<3>(6)) * x.q), q0);
      return out;
    });
    expect_jacobian(documented_switch_jacobian(x, ref, t), num, "switch");
  }
}

TEST(Jacobians, ReferenceSwitchFull) { check_switch(SwitchRotation::kFull, 6); }
TEST(Jacobians, ReferenceSwitchYawOnly) { check_switch(SwitchRotation::kYawOnly, 7); }
// After a full switch into a tilted landmark the frame is tilted: up is not z.
const Vec3 kTiltedUp = Vec3(0.3, -0.2, 0.9).normalized();
TEST(Jacobians, ReferenceSwitchFullInATiltedFrame) { check_switch(SwitchRotation::kFull, 9, kTiltedUp); }
TEST(Jacobians, ReferenceSwitchYawOnlyInATiltedFrame) {
  check_switch(SwitchRotation::kYawOnly, 10, kTiltedUp);
}
TEST(Jacobians, ReferenceSwitchIdentity) { check_switch(SwitchRotation::kIdentity, 8); }

}  // namespace
}  // namespace navbox::estimation::test
