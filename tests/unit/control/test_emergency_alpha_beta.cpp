// The alpha-beta filter of the emergency descent (Paper 2 §2.2): Kalata's
// gains, exact tracking of a ramp, the noise of the documented 25 Hz /
// 0.3 m barometer defaults, missing and NaN samples, refused steps, invalid
// gains, no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rt_core/control/alpha_beta_filter.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::control {
namespace {

constexpr double kBaroPeriod_s = 0.04;     // 25 Hz
constexpr double kControlPeriod_s = 0.01;  // predicted at 100 Hz

TEST(AlphaBetaGains, DefaultsAreKalataForTheDocumentedBarometer) {
  const double lambda = tracking_index(1.0, kBaroPeriod_s, 0.3);
  EXPECT_NEAR(lambda, 0.0053333, 1e-6);
  const AlphaBetaGains g = alpha_beta_gains_from_tracking_index(lambda);
  const AlphaBetaGains d{};
  EXPECT_NEAR(g.alpha, d.alpha, 2e-4);
  EXPECT_NEAR(g.beta, d.beta, 2e-5);
  // Kalata's relations, independent of the closed form used:
  //   lambda^2 = beta^2 / (1 - alpha),  beta = 2 (2 - alpha) - 4 sqrt(1 - alpha).
  EXPECT_NEAR(g.beta * g.beta / (1.0 - g.alpha), lambda * lambda, 1e-12);
  EXPECT_NEAR(g.beta, 2.0 * (2.0 - g.alpha) - 4.0 * std::sqrt(1.0 - g.alpha), 1e-12);
  EXPECT_TRUE(g.valid());
}

TEST(AlphaBetaGains, GainsGrowWithTheTrackingIndex) {
  double alpha = 0.0, beta = 0.0;
  for (double lambda : {1e-4, 1e-3, 1e-2, 0.1, 1.0, 10.0}) {
    const AlphaBetaGains g = alpha_beta_gains_from_tracking_index(lambda);
    EXPECT_GT(g.alpha, alpha);
    EXPECT_GT(g.beta, beta);
    EXPECT_TRUE(g.valid()) << lambda;
    alpha = g.alpha;
    beta = g.beta;
  }
  EXPECT_TRUE(alpha_beta_gains_from_tracking_index(-1.0).valid());  // defaults
}

TEST(AlphaBetaFilter, FirstSampleInitializesAltitudeWithZeroRate) {
  AlphaBetaFilter f;
  EXPECT_FALSE(f.initialized());
  EXPECT_TRUE(f.predict(0.01));  // nothing to predict yet
  EXPECT_TRUE(f.correct(2.5));
  EXPECT_TRUE(f.initialized());
  EXPECT_DOUBLE_EQ(f.altitude_m(), 2.5);
  EXPECT_DOUBLE_EQ(f.vertical_velocity_mps(), 0.0);
}

/// Feeds z(t) at 25 Hz while predicting at 100 Hz, for duration_s.
template <typename Altitude>
void feed(AlphaBetaFilter& f, Altitude z, double t0_s, double duration_s, int skip_every = 0) {
  const int steps = static_cast<int>(std::lround(duration_s / kControlPeriod_s));
  for (int k = 1; k <= steps; ++k) {
    const double t = t0_s + k * kControlPeriod_s;
    f.predict(kControlPeriod_s);
    if (k % 4 == 0) {
      const int sample = k / 4;
      if (skip_every > 0 && sample % skip_every != 0) continue;
      f.correct(z(t));
    }
  }
}

TEST(AlphaBetaFilter, ConvergesOnARampWithoutLag) {
  AlphaBetaFilter f;
  f.initialize(3.0, 0.0);  // hovering, then descends at 0.5 m/s
  auto ramp = [](double t) { return 3.0 - 0.5 * t; };
  feed(f, ramp, 0.0, 20.0);
  EXPECT_NEAR(f.vertical_velocity_mps(), -0.5, 1e-3);
  EXPECT_NEAR(f.altitude_m(), ramp(20.0), 1e-3);
}

TEST(AlphaBetaFilter, VelocityStepSettlesInAboutOneSecondAndAHalf) {
  AlphaBetaFilter f;
  f.initialize(2.0, 0.0);
  auto ramp = [](double t) { return 2.0 - 0.5 * t; };
  feed(f, ramp, 0.0, 1.0);
  const double after_1s = f.vertical_velocity_mps();
  feed(f, ramp, 1.0, 1.0);
  EXPECT_LT(after_1s, -0.2);   // most of the step seen after 1 s
  EXPECT_GT(after_1s, -0.55);  // not yet settled (the lag the descent is tuned for)
  EXPECT_NEAR(f.vertical_velocity_mps(), -0.5, 0.15);
}

TEST(AlphaBetaFilter, MissingSamplesArePredictionsOnly) {
  // The rate correction divides by the time actually predicted.
  AlphaBetaFilter one;
  one.initialize(0.0, 0.0);
  for (int k = 0; k < 16; ++k) one.predict(kControlPeriod_s);  // 3 samples missing
  ASSERT_TRUE(one.correct(0.16));
  EXPECT_NEAR(one.vertical_velocity_mps(), one.gains().beta / 0.16 * 0.16, 1e-12);
  EXPECT_NEAR(one.altitude_m(), one.gains().alpha * 0.16, 1e-12);
  // A ramp with 3 of 4 samples missing is still acquired and tracked.
  AlphaBetaFilter f;
  f.initialize(1.0, 0.0);
  auto ramp = [](double t) { return 1.0 + 0.2 * t; };
  feed(f, ramp, 0.0, 60.0, 4);
  EXPECT_NEAR(f.vertical_velocity_mps(), 0.2, 1e-4);
  EXPECT_NEAR(f.altitude_m(), ramp(60.0), 1e-3);
  EXPECT_DOUBLE_EQ(f.time_since_correction_s(), 0.0);
}

TEST(AlphaBetaFilter, NanAndInfSamplesAreIgnoredAndCounted) {
  AlphaBetaFilter f;
  f.initialize(2.0, -0.3);
  f.predict(0.04);
  const double h = f.altitude_m(), v = f.vertical_velocity_mps();
  EXPECT_FALSE(f.correct(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(f.correct(std::numeric_limits<double>::infinity()));
  EXPECT_DOUBLE_EQ(f.altitude_m(), h);
  EXPECT_DOUBLE_EQ(f.vertical_velocity_mps(), v);
  EXPECT_EQ(f.counters().rejected_samples, 2U);
  EXPECT_EQ(f.counters().corrections, 0U);
  // The interval keeps growing: the next good sample corrects over 0.08 s.
  f.predict(0.04);
  EXPECT_NEAR(f.time_since_correction_s(), 0.08, 1e-12);
  EXPECT_TRUE(f.correct(2.0 - 0.3 * 0.08));
  EXPECT_NEAR(f.vertical_velocity_mps(), -0.3, 1e-12);  // consistent sample: no change
}

TEST(AlphaBetaFilter, BadStepsAreRefused) {
  AlphaBetaFilter f;
  f.initialize(1.0, 1.0);
  EXPECT_FALSE(f.predict(0.0));
  EXPECT_FALSE(f.predict(-0.01));
  EXPECT_FALSE(f.predict(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_DOUBLE_EQ(f.altitude_m(), 1.0);
  EXPECT_EQ(f.counters().rejected_steps, 3U);
  // A correction with no time predicted moves the altitude only.
  EXPECT_TRUE(f.correct(2.0));
  EXPECT_DOUBLE_EQ(f.vertical_velocity_mps(), 1.0);
  EXPECT_EQ(f.counters().rate_not_updated, 1U);
}

TEST(AlphaBetaFilter, InvalidGainsFallBackToDefaults) {
  AlphaBetaFilter f(AlphaBetaGains{1.5, 2.0});  // beta >= 4 - 2 alpha: unstable
  EXPECT_TRUE(f.gains_rejected());
  EXPECT_DOUBLE_EQ(f.gains().alpha, AlphaBetaGains{}.alpha);
  AlphaBetaFilter g(AlphaBetaGains{std::numeric_limits<double>::quiet_NaN(), 0.1});
  EXPECT_TRUE(g.gains_rejected());
  AlphaBetaFilter h(AlphaBetaGains{0.5, 0.1});
  EXPECT_FALSE(h.gains_rejected());
}

TEST(AlphaBetaFilter, NoiseMatchesTheDocumentedSigmas) {
  // Stationary altitude, 25 Hz samples of sigma 0.3 m: the steady-state
  // sigmas of the header (0.082 m, 0.088 m/s) within sampling error.
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 0.3);
  AlphaBetaFilter f;
  f.initialize(1.0, 0.0);
  double sum_h2 = 0.0, sum_v2 = 0.0;
  int n = 0;
  for (int k = 1; k <= 4 * 25 * 2000; ++k) {  // 2000 s
    f.predict(kControlPeriod_s);
    if (k % 4 == 0) {
      f.correct(1.0 + noise(rng));
      if (k > 4 * 25 * 20) {  // after the start-up
        sum_h2 += (f.altitude_m() - 1.0) * (f.altitude_m() - 1.0);
        sum_v2 += f.vertical_velocity_mps() * f.vertical_velocity_mps();
        ++n;
      }
    }
  }
  EXPECT_NEAR(std::sqrt(sum_h2 / n), 0.082, 0.008);
  EXPECT_NEAR(std::sqrt(sum_v2 / n), 0.088, 0.009);
}

TEST(AlphaBetaFilterNoAlloc, PredictAndCorrectDoNotAllocate) {
  AlphaBetaFilter f;
  std::size_t allocations = 0;
  {
    executive::AllocationScope scope;
    for (int k = 0; k < 10000; ++k) {
      f.predict(kControlPeriod_s);
      if (k % 4 == 0) f.correct(k % 400 == 0 ? std::numeric_limits<double>::quiet_NaN() : 1.0);
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
}

}  // namespace
}  // namespace navbox::control
