// Every refusal of the LR-INS: the right counter increments by one and the
// filter is unchanged (state, covariance, slots, queue, counters) - compared
// right after the call for inputs refused on arrival, and against a twin that
// never saw the input for those refused inside cycle().
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "tests/unit/estimation/filter_fixture.hpp"

namespace navbox::estimation::test {
namespace {

const SlotPose<double> kLandmark{Vec3(2.0, 1.0, -0.5), euler_q(0.25, -0.15, 0.8)};

/// A filter running for 1 s: keyframe VO on line 0 (sensor 0), a second
/// odometry sensor configured on line 1, PRFs on line 0 (landmark 1 augmented
/// and updated), barometer.
class Rejections : public ::testing::Test {
 protected:
  void SetUp() override {
    sim_ = std::make_unique<Sim>(SimConfig{});
    f_ = make_filter<UdFilter>(make_options(2, true));
    ASSERT_TRUE(f_->initialize(sim_->default_estimate(), sim_->time_ns(), test_sigmas()));
    run(200);
    ASSERT_EQ(f_->rejections().total(), 0u);
    ASSERT_TRUE(f_->prf_slot(1));
    ASSERT_GE(f_->counters().prf_updates, 1u);
    ASSERT_GE(f_->counters().delta_pose_updates, 5u);
  }

  /// Advances the world and every given filter by n ticks (cycles every 4).
  void run(int n, std::vector<UdFilter*> filters = {}) {
    if (filters.empty()) filters.push_back(f_.get());
    for (int k = 0; k < n; ++k) {
      const Sim::Tick tick = sim_->tick();
      ++ticks_;
      for (auto* f : filters) feed_tick(*f, tick);
      for (const auto& tr : tick.triggers) {
        vo_.on_trigger(*sim_, delays_, tr);
        if (tr.seq == 3 || tr.seq == 5) {
          delays_.push(tr.t_ns + 100 * kMs,
                       sim_->prf_observation(1, kLandmark, tr.line, tr.seq, prf_cov_, false));
        }
      }
      if (ticks_ % 20 == 0) delays_.push(sim_->time_ns(), sim_->baro(0.05, false));
      for (const Input& in : delays_.pop_due(sim_->time_ns())) {
        for (auto* f : filters) EXPECT_FALSE(feed(*f, in));
      }
      if (ticks_ % 4 == 0) {
        for (auto* f : filters) f->cycle();
      }
    }
  }

  /// An input refused on arrival: counted once, nothing changed, and the
  /// filter keeps behaving exactly like a twin that never saw it.
  void expect_refused_now(const std::function<std::optional<Rejection>(UdFilter&)>& call,
                          Rejection expected) {
    auto twin = std::make_unique<UdFilter>(*f_);
    const Snapshot before = snapshot(*f_);
    const std::uint64_t count = f_->rejections()[expected], total = f_->rejections().total();
    const auto r = call(*f_);
    ASSERT_TRUE(r) << "accepted, expected " << rejection_name(expected);
    EXPECT_EQ(*r, expected) << rejection_name(*r) << " instead of " << rejection_name(expected);
    EXPECT_EQ(f_->rejections()[expected], count + 1);
    EXPECT_EQ(f_->rejections().total(), total + 1);
    expect_same(before, snapshot(*f_));
    run(40, {f_.get(), twin.get()});
    expect_same(snapshot(*twin), snapshot(*f_));
  }

  /// An input accepted on arrival and refused by the next cycle.
  void expect_refused_at_cycle(const std::function<std::optional<Rejection>(UdFilter&)>& call,
                               Rejection expected) {
    auto twin = std::make_unique<UdFilter>(*f_);
    const std::uint64_t count = f_->rejections()[expected], total = f_->rejections().total();
    EXPECT_FALSE(call(*f_));
    f_->cycle();
    twin->cycle();
    EXPECT_EQ(f_->rejections()[expected], count + 1) << rejection_name(expected);
    EXPECT_EQ(f_->rejections().total(), total + 1);
    expect_same(snapshot(*twin), snapshot(*f_));
  }

  /// Clones held on a line, oldest first.
  [[nodiscard]] std::vector<std::uint64_t> clones_on(std::uint32_t line) const {
    std::vector<std::uint64_t> s;
    for (int i = 0; i < f_->slot_count(); ++i) {
      if (f_->slot(i).kind == SlotKind::kClone && f_->slot(i).line == line)
        s.push_back(f_->slot(i).seq);
    }
    std::sort(s.begin(), s.end());
    return s;
  }

  DeltaPose valid_delta_pose() {
    const auto held = clones_on(kLine0);
    EXPECT_GE(held.size(), 2u);
    return sim_->delta_pose(0, kLine0, held.front(), held.back(), vo_.keyframes(), vo_cov_, false);
  }

  std::unique_ptr<Sim> sim_;
  std::unique_ptr<UdFilter> f_;
  DelayLine delays_;
  Mat6d vo_cov_ = pose_covariance(0.01, 0.003);
  Mat6d prf_cov_ = pose_covariance(0.02, 0.01);
  KeyframeVo vo_{0, kLine0, 120 * kMs, 4, 2, vo_cov_, false};
  int ticks_ = 0;
};

TEST_F(Rejections, NonFiniteImu) {
  ImuSample s;
  s.t_ns = f_->time_ns() + 5 * kMs;
  s.f_body_mps2 = Vec3(0, 0, kGravity);
  s.omega_body_radps = Vec3(0, std::nan(""), 0);
  expect_refused_now([&](UdFilter& f) { return f.add_imu(s); }, Rejection::kNonFiniteImu);
  s.t_ns = f_->time_ns() + 5 * kMs;
  s.omega_body_radps.setZero();
  s.f_body_mps2.x() = std::numeric_limits<double>::infinity();
  expect_refused_now([&](UdFilter& f) { return f.add_imu(s); }, Rejection::kNonFiniteImu);
}

TEST_F(Rejections, ImuOutOfRange) {
  // Finite but beyond any IMU's rated range: a corrupted sample.
  ImuSample s;
  s.t_ns = f_->time_ns() + 5 * kMs;
  s.f_body_mps2 = Vec3(0, 0, kGravity);
  s.omega_body_radps = Vec3(0, 0, 1e30);
  expect_refused_now([&](UdFilter& f) { return f.add_imu(s); }, Rejection::kImuOutOfRange);
  s.omega_body_radps.setZero();
  s.f_body_mps2.y() = -2e3;
  expect_refused_now([&](UdFilter& f) { return f.add_imu(s); }, Rejection::kImuOutOfRange);
}

TEST(RejectionsPrediction, AFailedPredictionIsCountedAndLatchedUntilInitialize) {
  // With the range check opened, an absurd specific force overflows the
  // interval's transition: the prediction fails, and the filter says so until
  // it is initialized again.
  Sim sim{SimConfig{}};
  LrInsOptions o = make_options(1, false);
  o.imu_max_specific_force_mps2 = std::numeric_limits<double>::infinity();
  auto f = make_filter<UdFilter>(o);
  ASSERT_TRUE(f->initialize(sim.default_estimate(), sim.time_ns(), test_sigmas()));
  for (int k = 0; k < 8; ++k) feed_tick(*f, sim.tick());
  f->cycle();
  ASSERT_FALSE(f->prediction_failed());
  ImuSample s;
  s.t_ns = f->time_ns() + 5 * kMs;
  s.f_body_mps2 = Vec3(1e300, 1e300, 1e300);
  s.omega_body_radps.setZero();
  ASSERT_FALSE(f->add_imu(s));
  f->cycle();
  EXPECT_EQ(f->rejections()[Rejection::kNumericalFailure], 1u);
  EXPECT_TRUE(f->prediction_failed());
  ASSERT_TRUE(f->initialize(sim.default_estimate(), sim.time_ns(), test_sigmas()));
  EXPECT_FALSE(f->prediction_failed());
}

TEST_F(Rejections, NonFiniteDeltaPose) {
  DeltaPose m = valid_delta_pose();
  m.p_c1_c2.y() = std::nan("");
  expect_refused_now([&](UdFilter& f) { return f.add_delta_pose(m); },
                     Rejection::kNonFiniteMeasurement);
  m = valid_delta_pose();
  m.q_c1_c2.w() = std::numeric_limits<double>::infinity();
  expect_refused_now([&](UdFilter& f) { return f.add_delta_pose(m); },
                     Rejection::kNonFiniteMeasurement);
  m = valid_delta_pose();
  m.covariance(2, 2) = std::nan("");
  expect_refused_now([&](UdFilter& f) { return f.add_delta_pose(m); },
                     Rejection::kNonFiniteMeasurement);
}

TEST_F(Rejections, NonFinitePrfObservation) {
  const auto held = clones_on(kLine0);
  PrfObservation m = sim_->prf_observation(1, kLandmark, kLine0, held.back(), prf_cov_, false);
  m.q_cam_prf.x() = std::nan("");
  expect_refused_now([&](UdFilter& f) { return f.add_prf(m); }, Rejection::kNonFiniteMeasurement);
  m = sim_->prf_observation(1, kLandmark, kLine0, held.back(), prf_cov_, false);
  m.p_cam_prf.z() = -std::numeric_limits<double>::infinity();
  expect_refused_now([&](UdFilter& f) { return f.add_prf(m); }, Rejection::kNonFiniteMeasurement);
  BaroSample b = sim_->baro(0.05, false);
  b.height_m = std::nan("");
  expect_refused_now([&](UdFilter& f) { return f.add_baro(b); }, Rejection::kNonFiniteMeasurement);
}

TEST_F(Rejections, NonSymmetricCovariance) {
  DeltaPose m = valid_delta_pose();
  m.covariance(0, 4) += 1e-5;  // a symmetric matrix to 1e-9 relative is required
  expect_refused_now([&](UdFilter& f) { return f.add_delta_pose(m); },
                     Rejection::kCovarianceNotSpd);
  PrfObservation p =
      sim_->prf_observation(1, kLandmark, kLine0, clones_on(kLine0).back(), prf_cov_, false);
  p.covariance(5, 1) -= 1e-5;
  expect_refused_now([&](UdFilter& f) { return f.add_prf(p); }, Rejection::kCovarianceNotSpd);
}

TEST_F(Rejections, NonPositiveDefiniteCovariance) {
  DeltaPose m = valid_delta_pose();
  // Symmetric, but with a negative eigenvalue.
  m.covariance(1, 2) = m.covariance(2, 1) =
      2.0 * std::sqrt(m.covariance(1, 1) * m.covariance(2, 2));
  expect_refused_now([&](UdFilter& f) { return f.add_delta_pose(m); },
                     Rejection::kCovarianceNotSpd);
  m = valid_delta_pose();
  m.covariance(3, 3) = 0.0;
  m.covariance.row(3).setZero();
  m.covariance.col(3).setZero();  // singular
  expect_refused_now([&](UdFilter& f) { return f.add_delta_pose(m); },
                     Rejection::kCovarianceNotSpd);
  PrfObservation p =
      sim_->prf_observation(1, kLandmark, kLine0, clones_on(kLine0).back(), prf_cov_, false);
  p.covariance(4, 4) = -1e-4;
  expect_refused_now([&](UdFilter& f) { return f.add_prf(p); }, Rejection::kCovarianceNotSpd);
  BaroSample b = sim_->baro(0.05, false);
  b.sigma_m = 0.0;
  expect_refused_now([&](UdFilter& f) { return f.add_baro(b); }, Rejection::kCovarianceNotSpd);
}

TEST_F(Rejections, UnknownTrigger) {
  // A trigger id newer than any seen on the line.
  DeltaPose m = valid_delta_pose();
  m.seq_end = sim_->next_seq(kLine0) + 3;
  expect_refused_at_cycle([&](UdFilter& f) { return f.add_delta_pose(m); },
                          Rejection::kUnknownTrigger);
  // A PRF observation from an image not triggered yet.
  PrfObservation p =
      sim_->prf_observation(1, kLandmark, kLine0, clones_on(kLine0).back(), prf_cov_, false);
  p.seq = sim_->next_seq(kLine0);
  expect_refused_at_cycle([&](UdFilter& f) { return f.add_prf(p); }, Rejection::kUnknownTrigger);
}

TEST_F(Rejections, ExpiredTrigger) {
  // A trigger between the oldest and the newest clone whose clone was
  // marginalized (not a keyframe, older than the last measurement's end).
  std::uint64_t gone = 0;
  for (int tries = 0; tries < 50 && gone == 0; ++tries) {
    run(4);
    const auto held = clones_on(kLine0);
    for (std::uint64_t s = held.front() + 1; s < held.back() && gone == 0; ++s) {
      if (!f_->clone_slot(kLine0, s)) gone = s;
    }
  }
  ASSERT_NE(gone, 0u) << "no marginalized clone between held ones";
  DeltaPose m = valid_delta_pose();
  m.seq_start = gone;
  expect_refused_at_cycle([&](UdFilter& f) { return f.add_delta_pose(m); },
                          Rejection::kExpiredTrigger);
  PrfObservation p = sim_->prf_observation(1, kLandmark, kLine0, gone, prf_cov_, false);
  expect_refused_at_cycle([&](UdFilter& f) { return f.add_prf(p); }, Rejection::kExpiredTrigger);
}

TEST_F(Rejections, MeasurementTooOld) {
  const auto held = clones_on(kLine0);
  ASSERT_GT(held.front(), 1u);
  DeltaPose m = valid_delta_pose();
  m.seq_start = held.front() - 1;
  expect_refused_at_cycle([&](UdFilter& f) { return f.add_delta_pose(m); },
                          Rejection::kMeasurementTooOld);
  PrfObservation p = sim_->prf_observation(1, kLandmark, kLine0, 1, prf_cov_, false);
  expect_refused_at_cycle([&](UdFilter& f) { return f.add_prf(p); }, Rejection::kMeasurementTooOld);
}

TEST_F(Rejections, DuplicateTrigger) {
  const std::uint64_t last = sim_->next_seq(kLine0) - 1;
  const std::int64_t t = f_->time_ns() + 1 * kMs;
  expect_refused_now(
      [&](UdFilter& f) {
        return f.add_trigger(TriggerEvent{kLine0, last, t});
      },
      Rejection::kDuplicateTrigger);
  expect_refused_now(
      [&](UdFilter& f) {
        return f.add_trigger(TriggerEvent{kLine0, last - 2, f.time_ns() + kMs});
      },
      Rejection::kDuplicateTrigger);
}

TEST_F(Rejections, ImuTimeBackwards) {
  ImuSample s;
  s.f_body_mps2 = Vec3(0, 0, kGravity);
  s.t_ns = f_->time_ns();
  expect_refused_now([&](UdFilter& f) { return f.add_imu(s); }, Rejection::kTimeBackwards);
  s.t_ns = f_->time_ns() - 3 * kMs;
  expect_refused_now([&](UdFilter& f) { return f.add_imu(s); }, Rejection::kTimeBackwards);
}

TEST_F(Rejections, TriggerTimeBackwards) {
  // A new trigger id at (or before) the time of the last trigger on the line.
  auto next_at = [&](std::int64_t dt_ns) {
    const std::uint64_t last = sim_->next_seq(kLine0) - 1;
    return TriggerEvent{kLine0, last + 1, sim_->trigger_time(kLine0, last) + dt_ns};
  };
  expect_refused_now([&](UdFilter& f) { return f.add_trigger(next_at(0)); },
                     Rejection::kTimeBackwards);
  expect_refused_now([&](UdFilter& f) { return f.add_trigger(next_at(-10 * kMs)); },
                     Rejection::kTimeBackwards);
}

TEST_F(Rejections, TriggerTooLate) {
  // After the last trigger on the line, but inside the interval already predicted.
  const std::uint64_t last = sim_->next_seq(kLine0) - 1;
  const std::int64_t t_last = sim_->trigger_time(kLine0, last);
  ASSERT_LT(t_last + kMs, f_->time_ns());
  expect_refused_now(
      [&](UdFilter&) {
        return f_->add_trigger(TriggerEvent{kLine0, last + 1, t_last + kMs});
      },
      Rejection::kTriggerTooLate);
  // On a line not seen yet: the refusal must not take a trigger line.
  expect_refused_now(
      [&](UdFilter&) {
        return f_->add_trigger(TriggerEvent{kLine1, 1, f_->time_ns() - kMs});
      },
      Rejection::kTriggerTooLate);
}

TEST_F(Rejections, RefusedTriggersDoNotUseUpTriggerLines) {
  // Triggers on four new lines, all too late: none may take one of the four
  // trigger-line records, so a later valid trigger on a new line is accepted.
  for (std::uint32_t line = 10; line < 14; ++line) {
    const auto r = f_->add_trigger(TriggerEvent{line, 1, f_->time_ns() - kMs});
    ASSERT_TRUE(r);
    EXPECT_EQ(*r, Rejection::kTriggerTooLate);
  }
  EXPECT_FALSE(f_->add_trigger(TriggerEvent{kLine1, 1, f_->time_ns() + kMs}));
}

TEST_F(Rejections, GateOutlier) {
  DeltaPose m = valid_delta_pose();
  m.p_c1_c2.x() += 100.0 * std::sqrt(m.covariance(0, 0));
  expect_refused_at_cycle([&](UdFilter& f) { return f.add_delta_pose(m); },
                          Rejection::kGateOutlier);
  PrfObservation p =
      sim_->prf_observation(1, kLandmark, kLine0, clones_on(kLine0).back(), prf_cov_, false);
  p.q_cam_prf = (exp_q(Vec3(0, 0, 100.0 * 0.01)) * p.q_cam_prf).normalized();
  expect_refused_at_cycle([&](UdFilter& f) { return f.add_prf(p); }, Rejection::kGateOutlier);
}

TEST_F(Rejections, UnknownOdometrySensor) {
  DeltaPose m = valid_delta_pose();
  m.sensor = 2;  // two sensors configured
  expect_refused_now([&](UdFilter& f) { return f.add_delta_pose(m); }, Rejection::kUnknownSensor);
  m = valid_delta_pose();
  m.line = kLine1;  // sensor 0 runs on line 0
  expect_refused_now([&](UdFilter& f) { return f.add_delta_pose(m); }, Rejection::kUnknownSensor);
  m = valid_delta_pose();
  m.keyframe_count = DeltaPose::kMaxKeyframes + 1;
  expect_refused_now([&](UdFilter& f) { return f.add_delta_pose(m); }, Rejection::kUnknownSensor);
  // PRF observations on a line that is not the PRF line.
  PrfObservation p =
      sim_->prf_observation(1, kLandmark, kLine0, clones_on(kLine0).back(), prf_cov_, false);
  p.line = kLine1;
  expect_refused_now([&](UdFilter& f) { return f.add_prf(p); }, Rejection::kUnknownSensor);
}

TEST_F(Rejections, SwitchIntoUnknownPrf) {
  expect_refused_now(
      [&](UdFilter& f) { return f.request_switch_to_prf(77, SwitchRotation::kYawOnly); },
      Rejection::kUnknownPrf);
  EXPECT_EQ(f_->frame_id(), 0u);
}

TEST_F(Rejections, OutlierObservationOfTheReferenceLandmark) {
  ASSERT_FALSE(f_->request_switch_to_prf(1, SwitchRotation::kYawOnly));
  f_->cycle();
  ASSERT_EQ(f_->frame_id(), 1u);
  ASSERT_EQ(f_->reference_landmark(), std::optional<std::uint32_t>(1));
  PrfObservation p =
      sim_->prf_observation(1, kLandmark, kLine0, clones_on(kLine0).back(), prf_cov_, false);
  p.p_cam_prf.x() += 100.0 * 0.02;
  expect_refused_at_cycle([&](UdFilter& f) { return f.add_prf(p); }, Rejection::kGateOutlier);
}

TEST_F(Rejections, BarometerAfterSwitch) {
  ASSERT_FALSE(f_->request_switch_to_current_pose(SwitchRotation::kYawOnly));
  f_->cycle();  // clones the reference pose
  f_->cycle();  // switches into it
  ASSERT_EQ(f_->frame_id(), 1u);
  const BaroSample b = sim_->baro(0.05, false);
  expect_refused_at_cycle([&](UdFilter& f) { return f.add_baro(b); },
                          Rejection::kBaroFrameUnreferenced);
}

TEST(RejectionsBeforeInitialize, EveryInputIsRefused) {
  Sim sim{SimConfig{}};
  auto f = make_filter<UdFilter>(make_options(1, true));
  const Snapshot before = snapshot(*f);
  const Sim::Tick tick = sim.tick();
  std::vector<std::optional<Rejection>> r;
  r.push_back(f->add_imu(tick.imu));
  r.push_back(f->add_trigger(TriggerEvent{kLine0, 1, tick.imu.t_ns}));
  DeltaPose d;
  d.covariance = pose_covariance(0.01, 0.003);
  r.push_back(f->add_delta_pose(d));
  PrfObservation p;
  p.covariance = pose_covariance(0.01, 0.003);
  r.push_back(f->add_prf(p));
  BaroSample b;
  b.sigma_m = 0.1;
  r.push_back(f->add_baro(b));
  r.push_back(f->request_switch_to_prf(1, SwitchRotation::kFull));
  r.push_back(f->request_switch_to_current_pose(SwitchRotation::kFull));
  for (const auto& x : r) {
    ASSERT_TRUE(x);
    EXPECT_EQ(*x, Rejection::kNotInitialized);
  }
  EXPECT_EQ(f->rejections()[Rejection::kNotInitialized], r.size());
  EXPECT_EQ(f->rejections().total(), r.size());
  f->cycle();  // does nothing
  expect_same(before, snapshot(*f));
}

/// Clone capacity: two odometry sensors on line 0 that never release their
/// in-flight clones (long max delay). Oldest non-keyframe clones are evicted
/// first; when every clone is a keyframe, triggers are refused; the slot
/// count never exceeds its bounds.
TEST(RejectionsCapacity, OldestNonKeyframeEvictedThenRefused) {
  Sim sim{SimConfig{}};
  LrInsOptions o = make_options(2, false);
  o.odometry[0].max_delay_s = 100.0;
  o.odometry[1].line = kLine0;
  o.odometry[1].max_delay_s = 100.0;
  auto f = make_filter<UdFilter>(o);
  ASSERT_TRUE(f->initialize(sim.default_estimate(), sim.time_ns(), test_sigmas()));
  const Mat6d cov = pose_covariance(0.01, 0.003);
  int ticks = 0;
  std::uint64_t last_seq = 0;
  // Runs until trigger `seq` on line 0 has been through a cycle.
  auto run_until_trigger = [&](std::uint64_t seq, UdFilter* twin = nullptr) {
    while (last_seq < seq || ticks % 4 != 0) {
      const Sim::Tick tick = sim.tick();
      ++ticks;
      for (const auto& tr : tick.triggers) last_seq = tr.seq;
      feed_tick(*f, tick);
      if (twin) {
        // The twin gets the IMU data and the earlier triggers only.
        for (const auto& tr : tick.triggers) {
          if (tr.seq < seq) {
            EXPECT_FALSE(twin->add_trigger(tr));
          }
        }
        EXPECT_FALSE(twin->add_imu(tick.imu));
      }
      if (ticks % 4 == 0) {
        f->cycle();
        if (twin) twin->cycle();
        EXPECT_LE(f->clone_count(), kMaxClones);
        EXPECT_LE(f->slot_count(), kMaxSlots);
        EXPECT_LE(f->covariance().size(), kStateCapacity);
      }
    }
  };
  run_until_trigger(12);
  EXPECT_EQ(f->clone_count(), 12);
  EXPECT_EQ(f->counters().clones_evicted, 0u);
  // Trigger 13: the oldest in-flight clone (1) is evicted.
  run_until_trigger(13);
  EXPECT_EQ(f->clone_count(), 12);
  EXPECT_EQ(f->counters().clones_evicted, 1u);
  EXPECT_FALSE(f->clone_slot(kLine0, 1));
  EXPECT_TRUE(f->clone_slot(kLine0, 13));
  EXPECT_EQ(f->rejections().total(), 0u);

  // Sensor 0 names 2..9 as keyframes; trigger 14 evicts 10, the oldest
  // clone that is no keyframe, not 2.
  std::vector<std::uint64_t> kf0{2, 3, 4, 5, 6, 7, 8, 9};
  ASSERT_FALSE(f->add_delta_pose(sim.delta_pose(0, kLine0, 2, 9, kf0, cov, false)));
  run_until_trigger(14);
  EXPECT_EQ(f->counters().delta_pose_updates, 1u);
  EXPECT_EQ(f->counters().clones_evicted, 2u);
  EXPECT_FALSE(f->clone_slot(kLine0, 10));
  EXPECT_TRUE(f->clone_slot(kLine0, 2));
  EXPECT_TRUE(f->clone_slot(kLine0, 14));
  EXPECT_EQ(f->clone_count(), 12);

  // Sensor 1 names 11..14: every clone is a keyframe, trigger 15 is refused.
  std::vector<std::uint64_t> kf1{11, 12, 13, 14};
  ASSERT_FALSE(f->add_delta_pose(sim.delta_pose(1, kLine0, 11, 14, kf1, cov, false)));
  // Let the update happen (and its bookkeeping reach the next cycle) before trigger 15.
  while (ticks % 4 != 0 || f->counters().delta_pose_updates < 2) {
    const Sim::Tick tick = sim.tick();
    ++ticks;
    ASSERT_TRUE(tick.triggers.empty());
    feed_tick(*f, tick);
    if (ticks % 4 == 0) f->cycle();
  }
  auto twin = std::make_unique<UdFilter>(*f);
  const std::uint64_t refused = f->rejections()[Rejection::kCloneCapacityFull];
  run_until_trigger(15, twin.get());
  EXPECT_EQ(f->rejections()[Rejection::kCloneCapacityFull], refused + 1);
  EXPECT_EQ(f->rejections().total(), 1u);
  EXPECT_FALSE(f->clone_slot(kLine0, 15));
  EXPECT_EQ(f->clone_count(), 12);
  EXPECT_EQ(f->counters().clones_evicted, 2u);
  expect_same(snapshot(*twin), snapshot(*f));
}

TEST(RejectionsCapacity, AtMostThreeClonesPerCycle) {
  // Four triggers (four lines) inside one interval: kMaxClonesPerCycle = 3
  // are cloned, the fourth is refused.
  SimConfig sc;
  sc.lines.clear();
  Sim sim(sc);
  LrInsOptions o = make_options(4, false);
  for (int i = 0; i < 4; ++i) {
    o.odometry[std::size_t(i)].line = std::uint32_t(i);
    o.odometry[std::size_t(i)].max_delay_s = 10.0;
  }
  auto f = make_filter<UdFilter>(o);
  ASSERT_TRUE(f->initialize(sim.default_estimate(), sim.time_ns(), test_sigmas()));
  const std::int64_t t0 = sim.time_ns();
  for (std::uint32_t line = 0; line < 4; ++line) {
    ASSERT_FALSE(f->add_trigger(TriggerEvent{line, 1, t0 + 2 * kMs + std::int64_t(line) * kMs}));
  }
  for (int k = 0; k < 4; ++k) feed_tick(*f, sim.tick());
  f->cycle();
  EXPECT_EQ(f->clone_count(), 3);
  EXPECT_EQ(f->rejections()[Rejection::kCloneCapacityFull], 1u);
  EXPECT_EQ(f->rejections().total(), 1u);
  EXPECT_FALSE(f->clone_slot(3, 1));
}

}  // namespace
}  // namespace navbox::estimation::test
