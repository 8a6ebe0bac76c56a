// The imu thread's output predictor against the filter it follows: after a
// rebase on a snapshot and the replay of the samples since, it must hold
// exactly the filter's direct state once the filter has integrated the same
// samples — through feedback corrections and a reference switch.
#include <gtest/gtest.h>

#include "rt_core/estimation/lr_ins.hpp"
#include "rt_core/estimation/output_predictor.hpp"
#include "rt_core/executive/allocation_counter.hpp"
#include "tests/unit/estimation/filter_fixture.hpp"

namespace navbox::estimation::test {
namespace {

FilterSnapshot snapshot_of(const LrIns<double>& f) {
  return {f.time_ns(), f.frame_id(), f.state(), f.gravity_nav()};
}

void expect_equal_states(const DirectState<double>& a, const DirectState<double>& b) {
  EXPECT_LT((a.p_nav_body_m - b.p_nav_body_m).norm(), 1e-12);
  EXPECT_LT((a.v_nav_body_mps - b.v_nav_body_mps).norm(), 1e-12);
  EXPECT_LT(attitude_difference(a.q_nav_body, b.q_nav_body).norm(), 1e-12);
  EXPECT_LT((a.gyro_bias_radps - b.gyro_bias_radps).norm(), 1e-15);
}

TEST(OutputPredictor, FollowsTheFilterThroughCorrectionsExactly) {
  SimConfig c;
  c.imu_noise = true;
  Sim sim(c);
  auto filter = make_filter<LrIns<double>>(make_options());
  ASSERT_TRUE(filter->initialize(sim.default_estimate(), c.t0_ns, test_sigmas()));
  OutputPredictor<> predictor;
  predictor.reset(snapshot_of(*filter));

  // The imu thread runs `lead` samples ahead of the filter thread.
  constexpr int kLead = 3;
  std::vector<Sim::Tick> pending;
  std::uint64_t keyframe = 0;
  double max_correction_m = 0.0;
  for (int k = 0; k < 400; ++k) {
    pending.push_back(sim.tick());
    ASSERT_TRUE(predictor.add_sample(pending.back().imu));
    if (pending.size() <= kLead) continue;
    const Sim::Tick tick = pending.front();
    pending.erase(pending.begin());
    feed_tick(*filter, tick);
    for (const auto& tr : tick.triggers) {
      if (keyframe != 0) {
        ASSERT_FALSE(filter->add_delta_pose(sim.delta_pose(0, tr.line, keyframe, tr.seq, {tr.seq},
                                                           pose_covariance(0.01, 0.02), true)));
      }
      keyframe = tr.seq;
    }
    if (k % 4 == 0) {
      const Vec3 before = filter->state().p_nav_body_m;
      filter->cycle();
      max_correction_m = std::max(max_correction_m, (filter->state().p_nav_body_m - before).norm());
      predictor.rebase(snapshot_of(*filter));
      // The predictor is ahead: replaying the filter forward must land on it.
      auto copy = std::make_unique<LrIns<double>>(*filter);
      for (const auto& t : pending) ASSERT_FALSE(copy->add_imu(t.imu));
      expect_equal_states(predictor.state(), copy->state());
      EXPECT_EQ(predictor.time_ns(), copy->time_ns());
    }
  }
  EXPECT_GT(max_correction_m, 0.0) << "the scenario must exercise feedback corrections";
  EXPECT_GT(filter->counters().delta_pose_updates, 5u);
  EXPECT_EQ(predictor.counters().stale_snapshots, 0u);
  EXPECT_EQ(predictor.counters().replayed_samples, predictor.counters().rebases * kLead);
}

TEST(OutputPredictor, FollowsAReferenceSwitch) {
  SimConfig c;
  Sim sim(c);
  auto filter = make_filter<LrIns<double>>(make_options());
  ASSERT_TRUE(filter->initialize(sim.default_estimate(), c.t0_ns, test_sigmas()));
  OutputPredictor<> predictor;
  predictor.reset(snapshot_of(*filter));
  for (int k = 0; k < 50; ++k) {
    const auto tick = sim.tick();
    feed_tick(*filter, tick);
    ASSERT_TRUE(predictor.add_sample(tick.imu));
  }
  ASSERT_FALSE(filter->request_switch_to_current_pose(SwitchRotation::kYawOnly));
  filter->cycle();  // clones the reference pose
  filter->cycle();  // switches into it
  ASSERT_EQ(filter->counters().switches, 1u);
  const auto extra = sim.tick();
  ASSERT_TRUE(predictor.add_sample(extra.imu));
  predictor.rebase(snapshot_of(*filter));
  EXPECT_EQ(predictor.frame_id(), filter->frame_id());
  ASSERT_FALSE(filter->add_imu(extra.imu));
  expect_equal_states(predictor.state(), filter->state());
  EXPECT_LT(predictor.state().p_nav_body_m.norm(), 0.05) << "the new frame is at the body";
}

TEST(OutputPredictor, RejectsBadSamplesAndCountsStaleSnapshots) {
  OutputPredictor<8> predictor;
  ImuSample s;
  EXPECT_FALSE(predictor.add_sample(s)) << "not initialized";
  FilterSnapshot snap;
  snap.t_ns = 1000;
  predictor.reset(snap);
  s.t_ns = 1000;
  EXPECT_FALSE(predictor.add_sample(s)) << "not after the snapshot";
  s.t_ns = 2000;
  s.f_body_mps2.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(predictor.add_sample(s));
  EXPECT_EQ(predictor.counters().rejected_samples, 3u);
  s.f_body_mps2 = Vec3(0.0, 0.0, 9.81);
  const navbox::executive::AllocationScope scope;
  for (int k = 0; k < 20; ++k) {
    s.t_ns = 2000 + k * 1000;
    EXPECT_TRUE(predictor.add_sample(s));
  }
  predictor.rebase(snap);  // 20 samples since, only 8 held: replay is incomplete
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(predictor.counters().stale_snapshots, 1u);
  EXPECT_EQ(predictor.counters().replayed_samples, 8u);
}

}  // namespace
}  // namespace navbox::estimation::test
