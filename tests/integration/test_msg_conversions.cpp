// navbox-test-dds-link, part 1 (no DDS traffic): msg <-> struct round trips
// and the validation of incoming samples, reason by reason, allocation-free.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "messages/msg_conversions.hpp"
#include "messages/sample_validation.hpp"
#include "tests/integration/link_test_samples.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::link {
namespace {

TEST(DdsLinkConversions, DeltaPoseRoundTripIsExact) {
  const estimation::DeltaPose d = test::sample_delta_pose(3, 7);
  const DeltaPoseMsg m = to_msg(d);
  EXPECT_EQ(m.q_c1_c2[0], d.q_c1_c2.w());                  // (w, x, y, z) on the wire
  EXPECT_EQ(m.covariance[1 * 6 + 0], d.covariance(1, 0));  // row-major
  const estimation::DeltaPose r = from_msg(m);
  EXPECT_EQ(r.sensor, d.sensor);
  EXPECT_EQ(r.line, d.line);
  EXPECT_EQ(r.seq_start, d.seq_start);
  EXPECT_EQ(r.seq_end, d.seq_end);
  EXPECT_EQ(r.p_c1_c2, d.p_c1_c2);
  EXPECT_EQ(r.q_c1_c2.coeffs(), d.q_c1_c2.coeffs());
  EXPECT_EQ(r.covariance, d.covariance);
  EXPECT_EQ(r.keyframes, d.keyframes);
  EXPECT_EQ(r.keyframe_count, d.keyframe_count);
}

TEST(DdsLinkConversions, PrfObservationRoundTripIsExact) {
  estimation::PrfObservation o;
  o.landmark = 11;
  o.line = 1;
  o.seq = 99;
  o.p_cam_prf = {0.5, -1.25, 3.0};
  o.q_cam_prf = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  o.covariance = test::spd_covariance(0.02, 0.01);
  const estimation::PrfObservation r = from_msg(to_msg(o));
  EXPECT_EQ(r.landmark, o.landmark);
  EXPECT_EQ(r.line, o.line);
  EXPECT_EQ(r.seq, o.seq);
  EXPECT_EQ(r.p_cam_prf, o.p_cam_prf);
  EXPECT_EQ(r.q_cam_prf.coeffs(), o.q_cam_prf.coeffs());
  EXPECT_EQ(r.covariance, o.covariance);
}

TEST(DdsLinkConversions, TriggerStateAndSimPoseRoundTripAreExact) {
  const estimation::TriggerEvent t{2, 123456789012ULL, -5};
  const estimation::TriggerEvent tr = from_msg(to_msg(t));
  EXPECT_EQ(tr.line, t.line);
  EXPECT_EQ(tr.seq, t.seq);
  EXPECT_EQ(tr.t_ns, t.t_ns);

  StateEstimate s;
  s.t_ns = 42;
  s.reference_id = 3;
  s.p_nav_body_m = {1, 2, 3};
  s.v_nav_body_mps = {-1, 0.5, 0.25};
  s.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitZ()));
  s.accel_bias_mps2 = {0.01, 0.02, 0.03};
  s.gyro_bias_radps = {1e-4, 2e-4, 3e-4};
  s.position_variance_m2 = {1e-4, 2e-4, 3e-4};
  s.velocity_variance_m2ps2 = {4e-4, 5e-4, 6e-4};
  s.attitude_variance_rad2 = {7e-6, 8e-6, 9e-6};
  s.filter_size = 57;
  const StateEstimate sr = from_msg(to_msg(s));
  EXPECT_EQ(sr.t_ns, s.t_ns);
  EXPECT_EQ(sr.reference_id, s.reference_id);
  EXPECT_EQ(sr.p_nav_body_m, s.p_nav_body_m);
  EXPECT_EQ(sr.v_nav_body_mps, s.v_nav_body_mps);
  EXPECT_EQ(sr.q_nav_body.coeffs(), s.q_nav_body.coeffs());
  EXPECT_EQ(sr.accel_bias_mps2, s.accel_bias_mps2);
  EXPECT_EQ(sr.gyro_bias_radps, s.gyro_bias_radps);
  EXPECT_EQ(sr.position_variance_m2, s.position_variance_m2);
  EXPECT_EQ(sr.velocity_variance_m2ps2, s.velocity_variance_m2ps2);
  EXPECT_EQ(sr.attitude_variance_rad2, s.attitude_variance_rad2);
  EXPECT_EQ(sr.filter_size, s.filter_size);

  const SimCameraPose c = test::sample_camera_pose(0, 17, 1.7);
  const SimCameraPose cr = from_msg(to_msg(c));
  EXPECT_EQ(cr.line, c.line);
  EXPECT_EQ(cr.seq, c.seq);
  EXPECT_EQ(cr.t_ns, c.t_ns);
  EXPECT_EQ(cr.p_nav_cam_m, c.p_nav_cam_m);
  EXPECT_EQ(cr.q_nav_cam.coeffs(), c.q_nav_cam.coeffs());
}

TEST(DdsLinkConversions, HealthRoundTripKeepsNamesCountsAndCounters) {
  Health h;
  h.t_ns = 1'000'000'000;
  h.thread_count = 2;
  set_health_name(h.threads[0].name, "imu");
  h.threads[0].rate_hz = 1000.0;
  h.threads[0].deadline_misses = 3;
  h.threads[0].exec_max_us = 81.5;
  h.threads[0].exec_p99_us = 40.25;
  set_health_name(h.threads[1].name, "a_name_longer_than_sixteen");
  h.queue_count = 1;
  set_health_name(h.queues[0].name, "delta_pose_in");
  h.queues[0].depth = 4;
  h.queues[0].capacity = 32;
  h.queues[0].drops = 9;
  h.filter_rejections.add(estimation::Rejection::kGateOutlier);
  h.filter_rejections.add(estimation::Rejection::kGateOutlier);
  LinkRejectionCounters lr;
  lr.add(LinkRejection::kQuaternionNorm);

  LinkRejectionCounters lr_back;
  const Health r = from_msg(to_msg(h, lr), &lr_back);
  EXPECT_EQ(r.t_ns, h.t_ns);
  ASSERT_EQ(r.thread_count, 2u);
  EXPECT_STREQ(r.threads[0].name.data(), "imu");
  EXPECT_EQ(r.threads[0].rate_hz, 1000.0);
  EXPECT_EQ(r.threads[0].deadline_misses, 3u);
  EXPECT_EQ(r.threads[0].exec_max_us, 81.5);
  EXPECT_EQ(r.threads[0].exec_p99_us, 40.25);
  EXPECT_STREQ(r.threads[1].name.data(), "a_name_longer_t");  // truncated, NUL-terminated
  ASSERT_EQ(r.queue_count, 1u);
  EXPECT_STREQ(r.queues[0].name.data(), "delta_pose_in");
  EXPECT_EQ(r.queues[0].depth, 4u);
  EXPECT_EQ(r.queues[0].capacity, 32u);
  EXPECT_EQ(r.queues[0].drops, 9u);
  EXPECT_EQ(r.filter_rejections[estimation::Rejection::kGateOutlier], 2u);
  EXPECT_EQ(r.filter_rejections.total(), 2u);
  EXPECT_EQ(lr_back[LinkRejection::kQuaternionNorm], 1u);
  EXPECT_EQ(lr_back.total(), 1u);
}

TEST(DdsLinkConversions, HealthFromHostileCountsIsClamped) {
  HealthMsg m{};
  m.thread_count = 1000;
  m.queue_count = 1000;
  m.filter_rejection_count = 1000;
  const Health h = from_msg(m);
  EXPECT_EQ(h.thread_count, kMaxHealthThreads);
  EXPECT_EQ(h.queue_count, kMaxHealthQueues);
}

class DdsLinkValidation : public ::testing::Test {
 protected:
  SampleValidationOptions options_{};
  DeltaPoseMsg good_ = to_msg(test::sample_delta_pose(0, 1));
};

TEST_F(DdsLinkValidation, AcceptsAGoodDeltaPoseAndPrf) {
  EXPECT_FALSE(check(good_, options_).has_value());
  PrfObservationMsg prf = to_msg(estimation::PrfObservation{});
  prf.seq = 4;
  EXPECT_FALSE(check(prf, options_).has_value());
}

TEST_F(DdsLinkValidation, RejectsEachHostileDeltaPoseForItsReason) {
  auto expect = [&](DeltaPoseMsg m, LinkRejection why) {
    const auto r = check(m, options_);
    ASSERT_TRUE(r.has_value()) << link_rejection_name(why);
    EXPECT_EQ(*r, why) << "got " << link_rejection_name(*r);
  };
  DeltaPoseMsg m = good_;
  m.p_c1_c2_m[1] = std::numeric_limits<double>::quiet_NaN();
  expect(m, LinkRejection::kNonFinite);
  m = good_;
  m.covariance[20] = std::numeric_limits<double>::infinity();
  expect(m, LinkRejection::kNonFinite);
  m = good_;
  m.keyframe_count = 99;
  expect(m, LinkRejection::kKeyframeCount);
  m.keyframe_count = -1;
  expect(m, LinkRejection::kKeyframeCount);
  m = good_;
  m.seq_end = m.seq_start - 1;
  expect(m, LinkRejection::kSeqOrder);
  m.seq_end = m.seq_start;
  expect(m, LinkRejection::kSeqOrder);
  m = good_;
  m.keyframes[0] = m.seq_end + 1;
  expect(m, LinkRejection::kKeyframeId);
  m = good_;
  m.line = 7;
  expect(m, LinkRejection::kUnknownLine);
  m = good_;
  for (double& q : m.q_c1_c2) q = 0.0;
  expect(m, LinkRejection::kQuaternionNorm);
  m = good_;
  m.q_c1_c2[0] *= 1.001;
  expect(m, LinkRejection::kQuaternionNorm);
  m = good_;
  m.covariance[0 * 6 + 1] = 1e-5;  // C(0,1) != C(1,0)
  expect(m, LinkRejection::kCovarianceNotSymmetric);
  m = good_;
  m.covariance[3 * 6 + 3] = -1e-4;  // negative variance
  expect(m, LinkRejection::kCovarianceNotPd);
  m = good_;
  m.covariance[0 * 6 + 1] = m.covariance[1 * 6 + 0] = 2.0 * m.covariance[0];  // |rho| > 1
  expect(m, LinkRejection::kCovarianceNotPd);
}

TEST_F(DdsLinkValidation, ConfiguredLinesAreKnown) {
  options_.lines = {0, 5, 0, 0};
  options_.line_count = 2;
  DeltaPoseMsg m = good_;
  m.line = 5;
  EXPECT_FALSE(check(m, options_).has_value());
  m.line = 3;
  EXPECT_EQ(check(m, options_), LinkRejection::kUnknownLine);
}

TEST_F(DdsLinkValidation, CheckAndConversionDoNotAllocate) {
  DeltaPoseMsg bad = good_;
  bad.covariance[3 * 6 + 3] = -1.0;
  std::size_t rejected = 0;
  estimation::DeltaPose out;
  const navbox::executive::AllocationScope scope;
  for (int i = 0; i < 100; ++i) {
    if (!check(good_, options_)) out = from_msg(good_);
    if (check(bad, options_)) ++rejected;
  }
  const std::size_t allocations = scope.allocations();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(rejected, 100u);
  EXPECT_EQ(out.seq_end, good_.seq_end);
}

}  // namespace
}  // namespace navbox::link
