// Reference switching (Paper 4 §3.3): into a PRF (yaw-only, full) and into
// the current pose (yaw-only, full, identity). With no IMU data between the
// last cycle and the switch cycle the prediction is the switch alone, so the
// new covariance must be M P M^T with M the linearization documented in
// reference_switch.hpp; plus the bookkeeping (a PRF target stays as the
// frame's landmark, a pose clone goes; frame id, event), gravity in the new
// frame, and the estimate relative to the true landmark.
#include <gtest/gtest.h>

#include "rt_core/estimation/reference_switch.hpp"
#include "tests/unit/estimation/filter_fixture.hpp"

namespace navbox::estimation::test {
namespace {

const SlotPose<double> kLandmark{Vec3(2.0, 1.0, -0.5), euler_q(0.25, -0.15, 0.8)};

/// The slots after a switch with no clone or augmentation in its prediction,
/// as indices into the slots before it: a PRF reference first (the frame's
/// landmark), then the others in their order; a pose clone reference goes.
std::vector<int> slots_after_switch(int slots, int ref_slot, bool keep_ref) {
  std::vector<int> order;
  if (keep_ref) order.push_back(ref_slot);
  for (int i = 0; i < slots; ++i) {
    if (i != ref_slot) order.push_back(i);
  }
  return order;
}

/// The documented switch Jacobian from the pre-switch layout (snapshot s) to
/// the post-switch layout, the slots in `order`: the kept reference's own rows
/// cancel to zero position and an attitude error R^T (I - J) dsigma_ref.
Eigen::MatrixXd switch_matrix(const Snapshot& s, int ref_slot, const std::vector<int>& order,
                              const SwitchTransform<double>& t) {
  const int n = int(s.p.rows());
  const int m = kMainSize + kSlotSize * int(order.size());
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(m, n);
  const Mat3 rt = t.r_apply.transpose();
  const int rp = slot_index(ref_slot) + kSlotPos;
  const int ra = slot_index(ref_slot) + kSlotAtt;
  auto pose_rows = [&](int row_p, int row_a, int col_p, int col_a, const Vec3& p) {
    j.block<3, 3>(row_p, col_p) += rt;
    j.block<3, 3>(row_p, rp) -= rt;
    j.block<3, 3>(row_p, ra) += rt * math::skew<double>(p - t.p_ref_nav_m) * t.j_att;
    j.block<3, 3>(row_a, col_a) += rt;
    j.block<3, 3>(row_a, ra) -= rt * t.j_att;
  };
  pose_rows(kPos, kAtt, kPos, kAtt, s.x.p_nav_body_m);
  j.block<3, 3>(kVel, kVel) += rt;
  j.block<3, 3>(kVel, ra) += rt * math::skew<double>(s.x.v_nav_body_mps) * t.j_att;
  j.block<3, 3>(kAccBias, kAccBias).setIdentity();
  j.block<3, 3>(kGyroBias, kGyroBias).setIdentity();
  for (int out = 0; out < int(order.size()); ++out) {
    const int i = order[std::size_t(out)];
    const int f = slot_index(out), c = slot_index(i);
    pose_rows(f + kSlotPos, f + kSlotAtt, c + kSlotPos, c + kSlotAtt,
              s.slots[std::size_t(i)].pose.p_nav_m);
  }
  return j;
}

/// Variance of the yaw of attitude q under attitude covariance p_att.
/// Variance of the yaw (about up) of attitude q with attitude covariance p_att.
double yaw_variance(const Quat& q, const Mat3& p_att, const Vec3& up = Vec3::UnitZ()) {
  const SwitchTransform<double> t =
      switch_transform<double>(SlotPose<double>{Vec3::Zero(), q}, SwitchRotation::kYawOnly, -up);
  const Eigen::RowVector3d j = up.transpose() * t.j_att;  // J = up d(yaw)/d(dsigma)
  return j * p_att * j.transpose();
}

class Switch : public ::testing::Test {
 protected:
  void start(const LrInsOptions& o, Motion motion = Motion::hover(), double yaw0 = 0.0) {
    SimConfig sc;
    sc.motion = motion;
    sc.x0.q_nav_body = euler_q(0.0, 0.0, yaw0);
    sim_ = std::make_unique<Sim>(sc);
    f_ = make_filter<UdFilter>(o);
    ASSERT_TRUE(f_->initialize(sim_->default_estimate(), sim_->time_ns(), test_sigmas()));
    run(200);
    // Drain the delay line and the queue so the switch cycle has no updates.
    observe_ = false;
    run(60);
    ASSERT_TRUE(delays_.empty());
    ASSERT_EQ(f_->queued_measurements(), 0u);
    ASSERT_EQ(f_->rejections().total(), 0u);
    ASSERT_TRUE(f_->prf_slot(1));
  }
  void run(int n) {
    for (int k = 0; k < n; ++k) {
      const Sim::Tick tick = sim_->tick();
      ++ticks_;
      feed_tick(*f_, tick);
      for (const auto& tr : tick.triggers) {
        if (!observe_) continue;
        vo_.on_trigger(*sim_, delays_, tr);
        if (tr.seq == 3 || tr.seq == 5 || tr.seq == 8) {
          delays_.push(tr.t_ns + 100 * kMs,
                       sim_->prf_observation(1, kLandmark, tr.line, tr.seq,
                                             pose_covariance(0.02, 0.01), true));
        }
      }
      for (const Input& in : delays_.pop_due(sim_->time_ns())) EXPECT_FALSE(feed(*f_, in));
      if (ticks_ % 4 == 0) f_->cycle();
    }
  }

  /// A first sighting of `landmark` from the newest clone of the camera line,
  /// processed in this cycle; the next prediction augments it.
  void sight(std::uint32_t landmark, const SlotPose<double>& pose) {
    for (int i = 0; i < f_->slot_count(); ++i) {
      const auto& z = f_->slot(i);
      if (z.kind != SlotKind::kClone || z.line != kLine0) continue;
      EXPECT_FALSE(f_->add_prf(sim_->prf_observation(landmark, pose, z.line, z.seq,
                                                     pose_covariance(0.02, 0.01), true)));
      f_->cycle();
      return;
    }
    ADD_FAILURE() << "no clone to sight landmark " << landmark << " from";
  }

  /// After a switch into PRF 1: the landmark stays, at the origin of its
  /// frame, yawed into it: position and yaw exact, its tilt as uncertain as
  /// before the switch.
  void expect_landmark_keeps_its_tilt(const SwitchTransform<double>& t) {
    int ref = -1;
    for (int i = 0; i < int(before_.slots.size()); ++i) {
      const Slot<double>& s = before_.slots[std::size_t(i)];
      if (s.kind == SlotKind::kPrf && s.landmark == 1) ref = i;
    }
    ASSERT_GE(ref, 0);
    const Vec3 up = -f_->gravity_nav().cast<double>().normalized();
    const int lm = *f_->prf_slot(1);
    const Slot<double>& slot = f_->slot(lm);
    EXPECT_EQ(slot.pose.p_nav_m, Vec3::Zero());
    EXPECT_LT(attitude_difference(slot.pose.q_nav,
                                  t.orientation(before_.slots[std::size_t(ref)].pose.q_nav))
                  .norm(),
              1e-12);
    const int a = slot_index(lm) + kSlotAtt, a0 = slot_index(ref) + kSlotAtt;
    const Mat3 att = after_.p.block(a, a, 3, 3), att0 = before_.p.block(a0, a0, 3, 3);
    const int p = slot_index(lm) + kSlotPos;
    EXPECT_LT(after_.p.block(p, p, 3, 3).norm(), 1e-15 * att0.norm());
    EXPECT_LT(yaw_variance(slot.pose.q_nav, att, up), 1e-15 * att0.norm());
    const Mat3 tilt_only = t.r_apply.transpose() * (Mat3::Identity() - t.j_att);
    EXPECT_LT((att - tilt_only * att0 * tilt_only.transpose()).norm(), 1e-9 * att0.norm());
    EXPECT_GT(att.trace(), 0.3 * att0.trace());
  }

  /// Switches with no IMU data since the last cycle and checks the covariance
  /// against M P M^T and the direct states against the documented transform.
  /// Into the pose: the first cycle clones the body pose (the reference),
  /// the second switches into that clone like into a PRF.
  SwitchTransform<double> switch_and_check(bool into_prf, SwitchRotation rotation) {
    if (!into_prf) {
      const Snapshot pre = snapshot(*f_);
      EXPECT_FALSE(f_->request_switch_to_current_pose(rotation));
      f_->cycle();
      EXPECT_FALSE(f_->take_switch_event());  // nothing switched yet
      const Snapshot cloned = snapshot(*f_);
      EXPECT_EQ(cloned.slots.size(), pre.slots.size() + 1);
      EXPECT_EQ(cloned.slots.front().line, kReferenceCloneLine);
      EXPECT_LT((cloned.slots.front().pose.p_nav_m - pre.x.p_nav_body_m).norm(), 1e-12);
      EXPECT_LT(attitude_difference(cloned.slots.front().pose.q_nav, pre.x.q_nav_body).norm(), 1e-12);
      EXPECT_EQ(cloned.counters.clones_taken, pre.counters.clones_taken);  // not a camera clone
    }
    const Snapshot before = snapshot(*f_);
    const int ref_slot = into_prf ? *f_->prf_slot(1) : 0;
    const SlotPose<double> ref = before.slots[std::size_t(ref_slot)].pose;
    const SwitchTransform<double> t = switch_transform<double>(ref, rotation);
    if (into_prf) {
      EXPECT_FALSE(f_->request_switch_to_prf(1, rotation));
    }
    EXPECT_FALSE(f_->take_switch_event());  // nothing happened yet
    f_->cycle();
    const Snapshot after = snapshot(*f_);
    EXPECT_EQ(f_->rejections().total(), 0u);

    // Bookkeeping.
    EXPECT_EQ(after.frame_id, before.frame_id + 1);
    EXPECT_EQ(after.counters.switches, before.counters.switches + 1);
    const std::vector<int> order = slots_after_switch(int(before.slots.size()), ref_slot, into_prf);
    EXPECT_EQ(after.slots.size(), order.size());
    EXPECT_TRUE(f_->prf_slot(1));  // the landmark of the new frame, or a PRF re-expressed
    EXPECT_EQ(f_->reference_landmark(), into_prf ? std::optional<std::uint32_t>(1) : std::nullopt);
    const auto e = f_->take_switch_event();
    EXPECT_TRUE(e);
    if (e) {
      EXPECT_EQ(e->frame_id, after.frame_id);
      EXPECT_EQ(e->into_prf, into_prf);
      if (into_prf) {
        EXPECT_EQ(e->landmark, 1u);
      }
      EXPECT_EQ(e->rotation, rotation);
      EXPECT_EQ(e->t_ns, f_->time_ns());
      EXPECT_LT((e->p_ref_nav_m - t.p_ref_nav_m).norm(), 1e-12);
      EXPECT_LT((e->r_apply - t.r_apply).norm(), 1e-12);
    }
    EXPECT_FALSE(f_->take_switch_event());  // reported once

    // Direct states: p' = R^T (p - p_ref), v' = R^T v, C' = R^T C, g' = R^T g.
    EXPECT_LT((after.x.p_nav_body_m - t.position(before.x.p_nav_body_m)).norm(), 1e-12);
    EXPECT_LT((after.x.v_nav_body_mps - t.vector(before.x.v_nav_body_mps)).norm(), 1e-12);
    EXPECT_LT(attitude_difference(after.x.q_nav_body, t.orientation(before.x.q_nav_body)).norm(),
              1e-12);
    EXPECT_LT((after.g_nav - t.vector(before.g_nav)).norm(), 1e-12);
    EXPECT_EQ(after.x.accel_bias_mps2, before.x.accel_bias_mps2);
    for (std::size_t out = 0; out < order.size(); ++out) {
      const auto& a = after.slots[out];
      const auto& b = before.slots[std::size_t(order[out])];
      EXPECT_EQ(a.seq, b.seq);
      EXPECT_EQ(a.kind, b.kind);
      EXPECT_LT((a.pose.p_nav_m - t.position(b.pose.p_nav_m)).norm(), 1e-12);
      EXPECT_LT(attitude_difference(a.pose.q_nav, t.orientation(b.pose.q_nav)).norm(), 1e-12);
    }

    // Covariance: exactly the documented linearization applied to P.
    const Eigen::MatrixXd m = switch_matrix(before, ref_slot, order, t);
    const Eigen::MatrixXd expected = m * before.p * m.transpose();
    // Into the pose the reference is an exact copy of the body pose, so the
    // body pose after the switch is a difference of equal numbers: zero up
    // to the rounding of the covariance (~1e-16 of its largest variance), not
    // the exact zero of a dedicated row; the floor covers that.
    const double floor = into_prf ? 1e-12 : 1e-7;
    EXPECT_LT(covariance_error(after.p, expected, floor), 1e-8);
    before_ = before;
    after_ = after;
    return t;
  }

  std::unique_ptr<Sim> sim_;
  std::unique_ptr<UdFilter> f_;
  DelayLine delays_;
  KeyframeVo vo_{0, kLine0, 120 * kMs, 4, 2, pose_covariance(0.01, 0.003), true};
  bool observe_ = true;
  int ticks_ = 0;
  Snapshot before_, after_;
};

TEST_F(Switch, IntoPrfYawOnly) {
  start(make_options(1, true));
  const SwitchTransform<double> t = switch_and_check(true, SwitchRotation::kYawOnly);
  // Gravity keeps pointing along -z.
  EXPECT_LT((f_->gravity_nav().cast<double>() - Vec3(0, 0, -kGravity)).norm(), 1e-12);
  // The main position variance is the uncertainty relative to the PRF.
  const int ref = [&] {
    for (int i = 0; i < int(before_.slots.size()); ++i)
      if (before_.slots[std::size_t(i)].kind == SlotKind::kPrf) return i;
    return -1;
  }();
  ASSERT_GE(ref, 0);
  Eigen::Matrix<double, 3, Eigen::Dynamic> rel =
      Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, before_.p.rows());
  rel.middleCols<3>(kPos) = Mat3::Identity();
  rel.middleCols<3>(slot_index(ref) + kSlotPos) = -Mat3::Identity();
  rel.middleCols<3>(slot_index(ref) + kSlotAtt) =
      math::skew<double>(before_.x.p_nav_body_m - t.p_ref_nav_m) * t.j_att;
  const Mat3 relative = t.r_apply.transpose() * (rel * before_.p * rel.transpose()) * t.r_apply;
  const Mat3 p_after = after_.p.topLeftCorner<3, 3>();
  EXPECT_LT((p_after - relative).norm(), 1e-9 * relative.norm());
  // It is not the absolute position variance (the PRF uncertainty dominates).
  EXPECT_GT((p_after - before_.p.topLeftCorner(3, 3)).norm(), 0.1 * relative.norm());
  expect_landmark_keeps_its_tilt(t);
}

TEST_F(Switch, TheFramesLandmarkIsTheLastPrfDropped) {
  start(make_options(1, true));
  switch_and_check(true, SwitchRotation::kYawOnly);
  sight(3, SlotPose<double>{Vec3(1.5, -2.0, 0.2), euler_q(-0.1, 0.2, 1.1)});
  f_->cycle();  // augments
  ASSERT_TRUE(f_->prf_slot(3));
  ASSERT_GT(*f_->prf_slot(1), *f_->prf_slot(3));  // the frame's landmark is the older slot
  const std::uint64_t dropped = f_->counters().prfs_dropped;
  sight(2, SlotPose<double>{Vec3(-1.0, 2.0, 0.3), euler_q(0.1, 0.05, -0.4)});
  f_->cycle();  // augments
  EXPECT_EQ(f_->counters().prfs_dropped, dropped + 1);
  EXPECT_TRUE(f_->prf_slot(2));
  EXPECT_FALSE(f_->prf_slot(3));
  EXPECT_TRUE(f_->prf_slot(1));
  EXPECT_EQ(f_->reference_landmark(), std::optional<std::uint32_t>(1));
  EXPECT_EQ(f_->rejections().total(), 0u);
}

TEST_F(Switch, IntoPrfFull) {
  start(make_options(1, true));
  const SwitchTransform<double> t = switch_and_check(true, SwitchRotation::kFull);
  // Gravity is rotated into the PRF axes: tilted by the landmark's roll and pitch.
  const Vec3 g = f_->gravity_nav().cast<double>();
  EXPECT_LT((g - t.r_apply.transpose() * Vec3(0, 0, -kGravity)).norm(), 1e-12);
  EXPECT_GT(std::acos(-g.z() / g.norm()), 0.2);
  // The frame takes the landmark's estimated tilt as exact: the landmark
  // keeps its tilt error, as after a yaw-only switch.
  expect_landmark_keeps_its_tilt(t);
}

TEST_F(Switch, APrfAugmentationWaitsForTheCycleAfterASwitchAndLosesNothing) {
  const LrInsOptions o = make_options(1, true);
  start(o);
  // A first sighting of landmark 2 from the newest clone of the camera line.
  std::optional<int> clone;
  for (int i = 0; i < f_->slot_count() && !clone; ++i) {
    if (f_->slot(i).kind == SlotKind::kClone && f_->slot(i).line == kLine0) clone = i;
  }
  ASSERT_TRUE(clone);
  const std::uint32_t line = f_->slot(*clone).line;
  const std::uint64_t seq = f_->slot(*clone).seq;
  const SlotPose<double> landmark2{Vec3(-1.0, 2.0, 0.3), euler_q(0.1, 0.05, -0.4)};
  const PrfObservation sighting =
      sim_->prf_observation(2, landmark2, line, seq, pose_covariance(0.02, 0.01), true);
  EXPECT_FALSE(f_->add_prf(sighting));
  f_->cycle();  // processes the sighting: the augmentation goes into the next prediction
  ASSERT_FALSE(f_->prf_slot(2));
  const Snapshot before = snapshot(*f_);
  Extrinsics<double> ext;
  ext.p_body_cam_m = o.camera.p_body_cam;
  ext.c_body_cam = o.camera.q_body_cam.toRotationMatrix();
  const SlotPose<double> prf_old_frame =
      prf_augmentation<double>(f_->slot(*f_->clone_slot(line, seq)).pose, ext, sighting.p_cam_prf,
                               sighting.q_cam_prf).prf;
  const SwitchTransform<double> t =
      switch_transform<double>(f_->slot(*f_->prf_slot(1)).pose, SwitchRotation::kFull);

  EXPECT_FALSE(f_->request_switch_to_prf(1, SwitchRotation::kFull));
  f_->cycle();  // switches; the augmentation waits, its clone held
  EXPECT_EQ(f_->counters().switches, before.counters.switches + 1);
  EXPECT_EQ(f_->counters().prfs_augmented, before.counters.prfs_augmented);
  EXPECT_EQ(f_->counters().prfs_dropped, before.counters.prfs_dropped);
  EXPECT_FALSE(f_->prf_slot(2));
  ASSERT_TRUE(f_->clone_slot(line, seq));

  f_->cycle();  // augments, in the new frame
  EXPECT_EQ(f_->counters().prfs_augmented, before.counters.prfs_augmented + 1);
  EXPECT_EQ(f_->rejections().total(), 0u);
  ASSERT_TRUE(f_->prf_slot(2));
  // The same landmark as an augmentation before the switch, re-expressed.
  const SlotPose<double>& prf = f_->slot(*f_->prf_slot(2)).pose;
  EXPECT_LT((prf.p_nav_m - t.position(prf_old_frame.p_nav_m)).norm(), 1e-9);
  EXPECT_LT(attitude_difference(prf.q_nav, t.orientation(prf_old_frame.q_nav)).norm(), 1e-9);
}

TEST_F(Switch, AnAugmentationThatWaitedGoesBeforeTheNextSwitch) {
  start(make_options(1, true));
  sight(3, SlotPose<double>{Vec3(1.5, -2.0, 0.2), euler_q(-0.1, 0.2, 1.1)});
  f_->cycle();
  ASSERT_TRUE(f_->prf_slot(3));  // PRFs 1 and 3: both slots taken
  sight(2, SlotPose<double>{Vec3(-1.0, 2.0, 0.3), euler_q(0.1, 0.05, -0.4)});
  const LrInsCounters c0 = f_->counters();

  EXPECT_FALSE(f_->request_switch_to_prf(1, SwitchRotation::kYawOnly));
  f_->cycle();  // the switch; the augmentation waits
  EXPECT_EQ(f_->counters().switches, c0.switches + 1);
  EXPECT_EQ(f_->counters().prfs_augmented, c0.prfs_augmented);

  EXPECT_FALSE(f_->request_switch_to_prf(3, SwitchRotation::kYawOnly));
  f_->cycle();  // the augmentation that waited; this switch waits
  EXPECT_EQ(f_->counters().prfs_augmented, c0.prfs_augmented + 1);
  // Both PRF slots were taken by 1 (the frame's landmark) and 3 (the switch
  // target, never dropped): landmark 1 makes room, and the frame keeps no slot.
  EXPECT_EQ(f_->counters().prfs_dropped, c0.prfs_dropped + 1);
  EXPECT_FALSE(f_->prf_slot(1));
  EXPECT_FALSE(f_->reference_landmark());
  EXPECT_EQ(f_->counters().switches, c0.switches + 1);
  EXPECT_TRUE(f_->prf_slot(2));
  EXPECT_TRUE(f_->prf_slot(3));

  f_->cycle();  // the switch that waited
  EXPECT_EQ(f_->counters().switches, c0.switches + 2);
  EXPECT_TRUE(f_->prf_slot(3));  // the new frame's landmark
  EXPECT_EQ(f_->reference_landmark(), std::optional<std::uint32_t>(3));
  EXPECT_EQ(f_->rejections().total(), 0u);
}

TEST_F(Switch, IntoCurrentPoseYawOnly) {
  start(make_options(1, true));
  const Snapshot pre = snapshot(*f_);
  switch_and_check(false, SwitchRotation::kYawOnly);
  const double pos_before = pre.p.topLeftCorner<3, 3>().trace();
  const double yaw_var_before = yaw_variance(pre.x.q_nav_body, pre.p.block<3, 3>(kAtt, kAtt));
  ASSERT_GT(pos_before, 1e-8);
  ASSERT_GT(yaw_var_before, 1e-6);
  EXPECT_LT(after_.p.topLeftCorner(3, 3).cwiseAbs().maxCoeff(), 1e-12 * pos_before);
  EXPECT_LT(yaw_variance(after_.x.q_nav_body, after_.p.block(kAtt, kAtt, 3, 3)),
            1e-10 * yaw_var_before);
  // Roll and pitch uncertainty remain.
  EXPECT_GT(after_.p.block(kAtt, kAtt, 3, 3).trace(), 0.1 * pre.p.block(kAtt, kAtt, 2, 2).trace());
  EXPECT_LT((f_->gravity_nav().cast<double>() - Vec3(0, 0, -kGravity)).norm(), 1e-12);
  // The PRF stays (re-expressed) and can still be observed and switched into.
  ASSERT_TRUE(f_->prf_slot(1));
  EXPECT_FALSE(f_->request_switch_to_prf(1, SwitchRotation::kYawOnly));
  f_->cycle();
  EXPECT_EQ(f_->frame_id(), 2u);
  EXPECT_EQ(f_->rejections().total(), 0u);
}

TEST_F(Switch, IntoCurrentPoseFullAndIdentity) {
  start(make_options(1, true));
  const Snapshot pre = snapshot(*f_);
  const SwitchTransform<double> t = switch_and_check(false, SwitchRotation::kFull);
  EXPECT_LT(after_.p.topLeftCorner(3, 3).cwiseAbs().maxCoeff(),
            1e-12 * pre.p.topLeftCorner(3, 3).trace());
  EXPECT_LT(after_.x.p_nav_body_m.norm(), 1e-12);
  EXPECT_LT(attitude_difference(after_.x.q_nav_body, Quat::Identity()).norm(), 1e-12);
  // The body's yaw is exact in the new frame; its tilt error stays.
  const Mat3 att = after_.p.block(kAtt, kAtt, 3, 3), att0 = before_.p.block(kAtt, kAtt, 3, 3);
  const Vec3 up = -f_->gravity_nav().cast<double>().normalized();
  EXPECT_LT(yaw_variance(after_.x.q_nav_body, att, up), 1e-12 * att0.trace());
  const Mat3 tilt_only = t.r_apply.transpose() * (Mat3::Identity() - t.j_att);
  EXPECT_LT((att - tilt_only * att0 * tilt_only.transpose()).norm(), 1e-9 * att0.norm());
  // Identity: only the origin moves; the attitude covariance stays.
  run(8);
  const Snapshot pre2 = snapshot(*f_);
  switch_and_check(false, SwitchRotation::kIdentity);
  EXPECT_LT(after_.p.topLeftCorner(3, 3).cwiseAbs().maxCoeff(),
            1e-12 * pre2.p.topLeftCorner(3, 3).trace() + 1e-300);
  EXPECT_LT((after_.p.block(kAtt, kAtt, 3, 3) - pre2.p.block(kAtt, kAtt, 3, 3)).norm(),
            1e-12 * pre2.p.block(kAtt, kAtt, 3, 3).norm());
  EXPECT_EQ(f_->frame_id(), 2u);
}

TEST_F(Switch, EstimateRelativeToTrueLandmarkAfterFullSwitch) {
  start(make_options(1, true));
  const SwitchTransform<double> t = switch_and_check(true, SwitchRotation::kFull);
  observe_ = true;
  run(100);  // VO keeps running in the new frame
  EXPECT_EQ(f_->rejections().total(), 0u);
  // Truth in the new frame: the landmark's true origin and yaw, the tilt of
  // its estimate at the switch.
  const DirectState<double>& x = sim_->truth().state();
  const double yaw_error = math::yaw_of<double>(Mat3(kLandmark.q_nav.toRotationMatrix())) -
                           math::yaw_of<double>(t.r_apply);
  const Mat3 r = math::rotation_about_z<double>(yaw_error) * t.r_apply;
  const Vec3 p_true = r.transpose() * (x.p_nav_body_m - kLandmark.p_nav_m);
  const Vec3 v_true = r.transpose() * x.v_nav_body_mps;
  const Quat q_true = Quat(r.transpose()) * x.q_nav_body;
  const Snapshot s = snapshot(*f_);
  const Vec3 dp = p_true - s.x.p_nav_body_m, dv = v_true - s.x.v_nav_body_mps;
  const Vec3 da = attitude_difference(q_true, s.x.q_nav_body);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(dp(i)), 5.0 * std::sqrt(s.p(kPos + i, kPos + i))) << i;
    EXPECT_LT(std::abs(dv(i)), 5.0 * std::sqrt(s.p(kVel + i, kVel + i))) << i;
    EXPECT_LT(std::abs(da(i)), 5.0 * std::sqrt(s.p(kAtt + i, kAtt + i))) << i;
  }
  // Gravity in the new frame is exact.
  const Vec3 g_true = r.transpose() * Vec3(0, 0, -kGravity);
  EXPECT_LT((g_true - f_->gravity_nav().cast<double>()).norm(), 1e-12 * kGravity);
  // The frame is the landmark's up to the PRF accuracy.
  EXPECT_LT(attitude_difference(Quat(r), kLandmark.q_nav).norm(), 0.05);
}

TEST_F(Switch, ReferenceLandmarkObservationIsAnAbsolutePoseUpdate) {
  // Paper 4 §3.3: after the switch, eq. 18 of the reference landmark is an
  // absolute pose measurement. A twin without the observations runs along.
  start(make_options(1, true));
  switch_and_check(true, SwitchRotation::kYawOnly);
  ASSERT_EQ(f_->reference_landmark(), std::optional<std::uint32_t>(1));
  auto twin = std::make_unique<UdFilter>(*f_);
  DelayLine twin_delays;
  const Mat6d prf_cov = pose_covariance(0.02, 0.01);
  for (int k = 0; k < 200; ++k) {
    const Sim::Tick tick = sim_->tick();
    ++ticks_;
    feed_tick(*f_, tick);
    feed_tick(*twin, tick);
    for (const auto& tr : tick.triggers) {
      vo_.on_trigger(*sim_, delays_, tr);
      if (tr.seq % 2 == 0) {
        delays_.push(tr.t_ns + 100 * kMs, sim_->prf_observation(1, kLandmark, tr.line, tr.seq, prf_cov, true));
      }
    }
    for (const Input& in : delays_.pop_due(sim_->time_ns())) {
      EXPECT_FALSE(feed(*f_, in));
      if (std::holds_alternative<DeltaPose>(in)) {
        EXPECT_FALSE(feed(*twin, in));
      }
    }
    if (ticks_ % 4 == 0) {
      f_->cycle();
      twin->cycle();
    }
  }
  EXPECT_EQ(f_->rejections().total(), 0u);
  EXPECT_GE(f_->counters().reference_prf_updates, 4u);
  EXPECT_EQ(f_->counters().prf_updates, twin->counters().prf_updates);
  const Snapshot s = snapshot(*f_), t = snapshot(*twin);
  // The absolute measurements bound position and yaw relative to the landmark.
  for (int i : {kPos, kPos + 1, kPos + 2, kAtt + 2}) EXPECT_LT(s.p(i, i), 0.5 * t.p(i, i)) << i;
  // And the estimate agrees with the truth in the landmark's yaw frame.
  const DirectState<double>& x = sim_->truth().state();
  const Mat3 r_yaw = math::rotation_about_z<double>(math::yaw_of<double>(kLandmark.q_nav.toRotationMatrix()));
  const Vec3 dp = r_yaw.transpose() * (x.p_nav_body_m - kLandmark.p_nav_m) - s.x.p_nav_body_m;
  const Vec3 da = attitude_difference(Quat(r_yaw.transpose()) * x.q_nav_body, s.x.q_nav_body);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(dp(i)), 5.0 * std::sqrt(s.p(kPos + i, kPos + i))) << i;
    EXPECT_LT(std::abs(da(i)), 5.0 * std::sqrt(s.p(kAtt + i, kAtt + i))) << i;
  }
}

TEST_F(Switch, GravityPseudoMeasurementUsesTheNewFrame) {
  // The specific force collected for the gravity pseudo-measurement before
  // the switch must be re-expressed with the rest. A yaw-only switch into the
  // current pose leaves roll, pitch and the accelerometer bias untouched and
  // gravity along -z, so the switched filter's gravity update must equal its
  // twin's (no switch), seen in the body frame (yaw-free): same tilt, same bias.
  LrInsOptions o = make_options(1, true);
  o.gravity_enabled = true;
  o.gravity_every_cycles = 67;  // the first update falls into the switch cycle
  start(o, Motion::still(), 1.0);
  ASSERT_EQ(f_->counters().gravity_updates, 0u);
  ASSERT_EQ(f_->counters().predictions, 65u);
  auto twin = std::make_unique<UdFilter>(*f_);
  ASSERT_FALSE(f_->request_switch_to_current_pose(SwitchRotation::kYawOnly));
  for (int c = 0; c < 2; ++c) {  // the reference clone's cycle, then the switch's
    for (int k = 0; k < 4; ++k) {
      const Sim::Tick tick = sim_->tick();
      ++ticks_;
      feed_tick(*f_, tick);
      feed_tick(*twin, tick);
    }
    if (c == 1) break;
    f_->cycle();
    twin->cycle();
  }
  const Snapshot pre = snapshot(*twin);  // the prediction leaves the direct state as it is
  f_->cycle();
  twin->cycle();
  ASSERT_EQ(f_->counters().gravity_updates, 1u);
  ASSERT_EQ(twin->counters().gravity_updates, 1u);
  ASSERT_TRUE(f_->take_switch_event());
  const Snapshot a = snapshot(*f_), b = snapshot(*twin);
  // The update did something: the twin's tilt moved by more than the tolerance.
  const Vec3 up_a = a.x.q_nav_body.conjugate() * Vec3::UnitZ();
  const Vec3 up_b = b.x.q_nav_body.conjugate() * Vec3::UnitZ();
  const Vec3 up_pre = pre.x.q_nav_body.conjugate() * Vec3::UnitZ();
  EXPECT_GT((up_b - up_pre).norm(), 1e-4);
  EXPECT_LT((up_a - up_b).norm(), 1e-6) << up_a.transpose() << " vs " << up_b.transpose();
  EXPECT_LT((a.x.accel_bias_mps2 - b.x.accel_bias_mps2).norm(), 1e-7);
}

}  // namespace
}  // namespace navbox::estimation::test
