// The fusion monitor (the emergency landing trigger, Paper 2 §2.2): each
// failure kind detected within its latency at a 100 Hz control rate, no false
// alarm on 60 s of a healthy stream with realistic jitter, the innovation
// window logic, bad input, no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <random>

#include "rt_core/control/fusion_monitor.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::control {
namespace {

constexpr double kControlPeriod_s = 0.01;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A healthy fusion as the control thread would see it: filter cycles at
/// 100 Hz with jitter and occasional late cycles, IMU at 1 kHz, keyframe VO
/// delta poses at 14.6 Hz with a few gate rejections and short dropouts,
/// sigmas that breathe.
class HealthyFusion {
 public:
  explicit HealthyFusion(std::uint64_t seed) : rng_(seed) {}

  FusionHealthSample next(double t_s) {
    FusionHealthSample s;
    s.t_s = t_s;
    s.estimate.t_s = t_s;
    s.estimate.p_nav_m = Eigen::Vector3d(std::sin(t_s), std::cos(0.5 * t_s), 1.5);
    s.estimate.v_nav_mps = Eigen::Vector3d(std::cos(t_s), -0.5 * std::sin(0.5 * t_s), 0.0);
    s.estimate.q_nav_body =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * t_s, Eigen::Vector3d::UnitZ()));
    s.sigma_p_m = 0.05 + 0.2 * (0.5 + 0.5 * std::sin(0.2 * t_s));
    s.sigma_v_mps = 0.02 + 0.05 * uniform_(rng_);
    // Filter: the last cycle ended 0..10 ms ago, 1 % of the time 30..80 ms.
    const double late = uniform_(rng_) < 0.01 ? 0.03 + 0.05 * uniform_(rng_) : 0.0;
    s.last_filter_cycle_t_s = t_s - kControlPeriod_s * uniform_(rng_) - late;
    s.last_imu_t_s = t_s - 0.002 * uniform_(rng_);
    // VO: 14.6 Hz, 3 % gate rejections, a 0.6 s dropout every 10 s.
    const bool dropout = std::fmod(t_s, 10.0) > 9.4;
    while (next_vo_s_ <= t_s) {
      if (!dropout) {
        if (uniform_(rng_) < 0.03) {
          ++rejected_;
        } else {
          ++accepted_;
        }
      }
      next_vo_s_ += 1.0 / 14.6;
    }
    s.odometry_accepted = accepted_;
    s.odometry_rejected = rejected_;
    s.filter_healthy = true;
    s.airborne = true;
    return s;
  }

 private:
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  double next_vo_s_ = 0.0;
  std::uint64_t accepted_ = 0;
  std::uint64_t rejected_ = 0;
};

/// Runs a healthy stream to t_fail_s, then the stream `inject` alters, and
/// returns the time of the first detection (NaN: none by t_end_s). A
/// detection before t_fail_s fails the test.
struct Detection {
  double t_s = kNaN;
  std::optional<FusionFailure> failure;
};

Detection run(FusionMonitor& monitor, double t_fail_s, double t_end_s,
              const std::function<void(FusionHealthSample&)>& inject, std::uint64_t seed = 1) {
  HealthyFusion fusion(seed);
  Detection d;
  for (int k = 1;; ++k) {
    const double t = k * kControlPeriod_s;
    if (t > t_end_s) break;
    FusionHealthSample s = fusion.next(t);
    if (t >= t_fail_s) inject(s);
    const auto f = monitor.check(s);
    if (f) {
      EXPECT_GE(t, t_fail_s) << "false alarm: " << fusion_failure_name(*f) << " at " << t;
      d.t_s = t;
      d.failure = f;
      break;
    }
  }
  return d;
}

void expect_detected(const Detection& d, FusionFailure kind, double t_fail_s,
                     double max_latency_s) {
  ASSERT_TRUE(d.failure.has_value()) << fusion_failure_name(kind) << " never detected";
  EXPECT_EQ(*d.failure, kind) << fusion_failure_name(*d.failure);
  EXPECT_LE(d.t_s - t_fail_s, max_latency_s + 1e-9);
}

constexpr double kFail_s = 5.0;

TEST(FusionMonitor, NoFalseAlarmOnSixtySecondsOfHealthyFusion) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    FusionMonitor monitor;
    const Detection d = run(
        monitor, 1e9, 60.0, [](FusionHealthSample&) {}, seed);
    EXPECT_FALSE(d.failure.has_value()) << "seed " << seed;
    EXPECT_EQ(monitor.counters().samples, 6000U);
    EXPECT_EQ(monitor.counters().failed_samples, 0U);
  }
}

TEST(FusionMonitorLatency, NanPositionInTheSameCycle) {
  FusionMonitor monitor;
  const auto d =
      run(monitor, kFail_s, 10.0, [](FusionHealthSample& s) { s.estimate.p_nav_m.x() = kNaN; });
  expect_detected(d, FusionFailure::kNotFinite, kFail_s, 0.0);
}

TEST(FusionMonitorLatency, InfVelocityNanSigmaAndBrokenQuaternion) {
  {
    FusionMonitor monitor;
    const auto d = run(monitor, kFail_s, 10.0, [](FusionHealthSample& s) {
      s.estimate.v_nav_mps.z() = std::numeric_limits<double>::infinity();
    });
    expect_detected(d, FusionFailure::kNotFinite, kFail_s, 0.0);
  }
  {
    FusionMonitor monitor;
    const auto d = run(monitor, kFail_s, 10.0, [](FusionHealthSample& s) { s.sigma_v_mps = kNaN; });
    expect_detected(d, FusionFailure::kNotFinite, kFail_s, 0.0);
  }
  {
    FusionMonitor monitor;
    const auto d = run(monitor, kFail_s, 10.0,
                       [](FusionHealthSample& s) { s.estimate.q_nav_body.coeffs() *= 1.01; });
    expect_detected(d, FusionFailure::kNotFinite, kFail_s, 0.0);
  }
}

TEST(FusionMonitorLatency, FilterHealthFlagInTheSameCycle) {
  FusionMonitor monitor;
  const auto d =
      run(monitor, kFail_s, 10.0, [](FusionHealthSample& s) { s.filter_healthy = false; });
  expect_detected(d, FusionFailure::kFilterUnhealthy, kFail_s, 0.0);
}

TEST(FusionMonitorLatency, CovarianceBlowUpWhenSigmaCrossesItsBound) {
  FusionMonitor monitor;
  // Position sigma grows at 4 m/s from the failure (IMU-only divergence):
  // it crosses 2 m before 0.5 s.
  const auto d = run(monitor, kFail_s, 10.0,
                     [](FusionHealthSample& s) { s.sigma_p_m = 0.3 + 4.0 * (s.t_s - kFail_s); });
  expect_detected(d, FusionFailure::kCovarianceBlowUp, kFail_s,
                  (2.0 - 0.3) / 4.0 + kControlPeriod_s);
  EXPECT_GT(d.t_s - kFail_s, (2.0 - 0.3) / 4.0 - kControlPeriod_s);  // not before the bound
  FusionMonitor v_monitor;
  const auto dv = run(v_monitor, kFail_s, 10.0, [](FusionHealthSample& s) { s.sigma_v_mps = 1.2; });
  expect_detected(dv, FusionFailure::kCovarianceBlowUp, kFail_s, 0.0);
}

TEST(FusionMonitorLatency, FusionSilenceWithin250ms) {
  FusionMonitor monitor;
  double frozen = kNaN;
  const auto d = run(monitor, kFail_s, 10.0, [&](FusionHealthSample& s) {
    if (std::isnan(frozen)) frozen = s.last_filter_cycle_t_s;  // the last cycle that happened
    s.last_filter_cycle_t_s = frozen;
  });
  expect_detected(d, FusionFailure::kFusionSilent, frozen, 0.2 + kControlPeriod_s);
  EXPECT_GT(d.t_s - frozen, 0.2);
  EXPECT_LE(d.t_s - frozen, 0.5);  // the bound for the emergency landing
}

TEST(FusionMonitorLatency, ImuSilenceWithin150ms) {
  FusionMonitor monitor;
  double frozen = kNaN;
  const auto d = run(monitor, kFail_s, 10.0, [&](FusionHealthSample& s) {
    if (std::isnan(frozen)) frozen = s.last_imu_t_s;
    s.last_imu_t_s = frozen;
    s.last_filter_cycle_t_s =
        std::min(s.last_filter_cycle_t_s, frozen + 0.15);  // filter stalls later
  });
  expect_detected(d, FusionFailure::kImuSilent, frozen, 0.1 + kControlPeriod_s);
  EXPECT_GT(d.t_s - frozen, 0.1);
}

TEST(FusionMonitorLatency, NonFiniteLastTimesCountAsSilence) {
  FusionMonitor monitor;
  const auto d =
      run(monitor, kFail_s, 10.0, [](FusionHealthSample& s) { s.last_filter_cycle_t_s = kNaN; });
  expect_detected(d, FusionFailure::kFusionSilent, kFail_s, 0.0);
}

TEST(FusionMonitorLatency, InnovationMonitorWhenTheGateRejectsEverything) {
  FusionMonitor monitor;
  std::uint64_t base_accepted = 0, base_rejected = 0;
  bool first = true;
  const auto d = run(monitor, kFail_s, 10.0, [&](FusionHealthSample& s) {
    if (first) {
      base_accepted = s.odometry_accepted;
      base_rejected = s.odometry_rejected;
      first = false;
    }
    // From now on every delta pose is rejected.
    const std::uint64_t arrived =
        (s.odometry_accepted - base_accepted) + (s.odometry_rejected - base_rejected);
    s.odometry_accepted = base_accepted;
    s.odometry_rejected = base_rejected + arrived;
  });
  // 8 rejections of a window of 10 at 14.6 Hz.
  expect_detected(d, FusionFailure::kInnovationMonitor, kFail_s, 8.0 / 14.6 + kControlPeriod_s);
}

TEST(FusionMonitorLatency, OdometryLostWhileAirborne) {
  FusionMonitor monitor;
  std::uint64_t frozen_accepted = 0, frozen_rejected = 0;
  bool first = true;
  const auto d = run(monitor, kFail_s, 10.0, [&](FusionHealthSample& s) {
    if (first) {
      frozen_accepted = s.odometry_accepted;
      frozen_rejected = s.odometry_rejected;
      first = false;
    }
    s.odometry_accepted = frozen_accepted;  // VO silent: nothing accepted, nothing rejected
    s.odometry_rejected = frozen_rejected;
  });
  // The last acceptance was at most one VO period before the failure.
  expect_detected(d, FusionFailure::kOdometryLost, kFail_s, 1.5 + kControlPeriod_s);
  EXPECT_GT(d.t_s - kFail_s, 1.5 - 1.0 / 14.6 - kControlPeriod_s);
}

TEST(FusionMonitorLatency, AutopilotLostInTheSameCycle) {
  FusionMonitor monitor;
  const auto d =
      run(monitor, kFail_s, 10.0, [](FusionHealthSample& s) { s.autopilot_link_lost = true; });
  expect_detected(d, FusionFailure::kAutopilotLost, kFail_s, 0.0);
}

TEST(FusionMonitorLatency, FirstFailureIsLatched) {
  FusionMonitor monitor;
  (void)run(monitor, kFail_s, 10.0, [](FusionHealthSample& s) { s.filter_healthy = false; });
  ASSERT_TRUE(monitor.first_failure().has_value());
  EXPECT_EQ(*monitor.first_failure(), FusionFailure::kFilterUnhealthy);
  EXPECT_NEAR(monitor.first_failure_t_s(), kFail_s, 1e-9);
  monitor.reset();
  EXPECT_FALSE(monitor.first_failure().has_value());
}

/// Monitor fed by hand: one sample per call with given cumulative counters.
class FusionMonitorWindow : public ::testing::Test {
 protected:
  FusionHealthSample sample(std::uint64_t accepted, std::uint64_t rejected, bool airborne = true) {
    t_s_ += kControlPeriod_s;
    FusionHealthSample s;
    s.t_s = t_s_;
    s.last_filter_cycle_t_s = t_s_;
    s.last_imu_t_s = t_s_;
    s.odometry_accepted = accepted;
    s.odometry_rejected = rejected;
    s.airborne = airborne;
    return s;
  }
  double t_s_ = 0.0;
};

TEST_F(FusionMonitorWindow, SevenOfTenRejectedIsHealthyEightIsNot) {
  FusionMonitor monitor;  // window 10, 80 %
  std::uint64_t acc = 0, rej = 0;
  EXPECT_FALSE(monitor.check(sample(acc, rej)));
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(monitor.check(sample(++acc, rej)));
  for (int i = 0; i < 7; ++i) EXPECT_FALSE(monitor.check(sample(acc, ++rej)));
  EXPECT_EQ(monitor.window_size(), 10U);
  EXPECT_DOUBLE_EQ(monitor.rejected_fraction(), 0.7);
  // The next rejection evicts the oldest acceptance: 8 of 10.
  EXPECT_EQ(monitor.check(sample(acc, ++rej)), FusionFailure::kInnovationMonitor);
  EXPECT_DOUBLE_EQ(monitor.rejected_fraction(), 0.8);
}

TEST_F(FusionMonitorWindow, NotJudgedUntilFull) {
  FusionMonitor monitor;
  std::uint64_t rej = 0;
  EXPECT_FALSE(monitor.check(sample(0, rej)));
  for (int i = 0; i < 9; ++i) EXPECT_FALSE(monitor.check(sample(0, ++rej))) << i;
  EXPECT_EQ(monitor.check(sample(0, ++rej)), FusionFailure::kInnovationMonitor);
}

TEST_F(FusionMonitorWindow, ABurstInOneCycleIsNotHiddenByAcceptances) {
  FusionMonitor monitor;
  EXPECT_FALSE(monitor.check(sample(0, 0)));
  EXPECT_FALSE(monitor.check(sample(10, 0)));
  // One cycle brings 2 acceptances and 100 rejections: only the last 10
  // outcomes matter, and rejections are entered last.
  EXPECT_EQ(monitor.check(sample(12, 100)), FusionFailure::kInnovationMonitor);
  EXPECT_DOUBLE_EQ(monitor.rejected_fraction(), 1.0);
}

TEST_F(FusionMonitorWindow, CountersGoingDownRebaseline) {
  FusionMonitor monitor;
  EXPECT_FALSE(monitor.check(sample(500, 20)));
  EXPECT_FALSE(monitor.check(sample(510, 20)));
  EXPECT_FALSE(monitor.check(sample(3, 0)));  // the filter was re-initialized
  EXPECT_EQ(monitor.counters().counter_resets, 1U);
  EXPECT_EQ(monitor.window_size(), 10U);  // the window is kept
  EXPECT_FALSE(monitor.check(sample(4, 0)));
}

TEST_F(FusionMonitorWindow, OdometryTimerStartsWhenAirborne) {
  FusionMonitor monitor;
  // 10 s on the ground with no delta pose: no odometry failure there.
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(monitor.check(sample(0, 0, false)));
  // Take-off: the timer starts now.
  for (int i = 0; i < 149; ++i) EXPECT_FALSE(monitor.check(sample(0, 0, true))) << i;
  std::optional<FusionFailure> f;
  for (int i = 0; i < 3 && !f; ++i) f = monitor.check(sample(0, 0, true));  // 1.5 s after take-off
  EXPECT_EQ(f, FusionFailure::kOdometryLost);
}

TEST_F(FusionMonitorWindow, AnAcceptanceRestartsTheOdometryTimer) {
  FusionMonitor monitor;
  std::uint64_t acc = 0;
  for (int k = 0; k < 30; ++k) {
    for (int i = 0; i < 140; ++i) ASSERT_FALSE(monitor.check(sample(acc, 0, true)));
    ++acc;  // one delta pose every 1.4 s keeps it alive
  }
}

TEST_F(FusionMonitorWindow, OptionsOutOfRangeFallBackToDefaults) {
  FusionMonitorOptions o;
  o.innovation_window = 100000;
  o.max_rejected_fraction = kNaN;
  o.max_filter_silence_s = -1.0;
  FusionMonitor monitor(o);
  EXPECT_EQ(monitor.options().innovation_window, FusionMonitor::kMaxInnovationWindow);
  EXPECT_DOUBLE_EQ(monitor.options().max_rejected_fraction, 0.8);
  EXPECT_DOUBLE_EQ(monitor.options().max_filter_silence_s, 0.2);
}

TEST_F(FusionMonitorWindow, BadTimesAreEvaluatedAtTheLastValidTime) {
  FusionMonitor monitor;
  EXPECT_FALSE(monitor.check(sample(0, 0)));
  FusionHealthSample s = sample(0, 0);
  s.t_s = kNaN;
  EXPECT_FALSE(monitor.check(s));  // the silences measured at the last valid time
  s.t_s = 0.0;                     // backwards
  s.estimate.p_nav_m.y() = kNaN;
  EXPECT_EQ(monitor.check(s), FusionFailure::kNotFinite);  // the time-free checks still run
  EXPECT_EQ(monitor.counters().bad_times, 2U);
}

TEST(FusionMonitorNoAlloc, CheckDoesNotAllocate) {
  FusionMonitor monitor;
  HealthyFusion fusion(7);
  static std::array<FusionHealthSample, 1000> samples;
  for (std::size_t k = 0; k < samples.size(); ++k)
    samples[k] = fusion.next((k + 1) * kControlPeriod_s);
  samples[900].estimate.p_nav_m.x() = kNaN;
  std::size_t allocations = 0, failures = 0;
  {
    executive::AllocationScope scope;
    for (const auto& s : samples) failures += monitor.check(s).has_value() ? 1 : 0;
    monitor.reset();
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(failures, 1U);
}

}  // namespace
}  // namespace navbox::control

namespace navbox::control {
namespace {

TEST(FusionMonitorLatency, OdometrySourceGoneIsSeenInTheSameCycle) {
  FusionMonitor monitor;
  FusionHealthSample s;
  s.airborne = true;
  s.t_s = 1.0;
  s.last_filter_cycle_t_s = s.last_imu_t_s = 1.0;
  EXPECT_FALSE(monitor.check(s));
  s.t_s = s.last_filter_cycle_t_s = s.last_imu_t_s = 1.01;
  s.odometry_alive = false;  // the VO writer's liveliness lapsed
  EXPECT_EQ(monitor.check(s), FusionFailure::kOdometryLost);
  // On the ground a missing VO is no failure: nothing flies on it.
  FusionMonitor ground;
  s.airborne = false;
  EXPECT_FALSE(ground.check(s));
}

}  // namespace
}  // namespace navbox::control
