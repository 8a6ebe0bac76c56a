// The README's estimation figures, in versions short enough for CI: the thesis flight at
// f = 9.5 Hz, d = 100 ms (full 300 s), a landmark flight with reference
// switching and the float/double precision comparison. The long runs
// (Monte Carlo, 24 h) are navbox-sim commands.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/scenarios/flight_scenario.hpp"
#include "sim/scenarios/hourly_trend.hpp"
#include "sim/scenarios/landmark_scenario.hpp"
#include "sim/scenarios/leg_peaks.hpp"

namespace navbox::sim {
namespace {

TEST(FlightScenario, ThesisFlightMeetsTheVelocityBoundAndIsConsistent) {
  // Share of samples inside 3 sigma: >= 99 % for velocity in every run and for
  // position over the seeds together; a single 300 s run has strongly
  // time-correlated errors (seed 3 holds its height error at 3.0 sigma for
  // 10 s: 98.9 % of position samples), so a run's position only gets 98.5 %.
  double position_inside = 0.0, velocity_inside = 0.0;
  const std::uint64_t seeds[] = {1, 2, 3, 4};
  for (std::uint64_t seed : seeds) {
    FlightConfig c;
    c.seed = seed;
    const FlightResult r = run_flight(c);
    const auto v = r.stats.velocity_yaw_aligned.rmse();
    EXPECT_LE(v[0], 0.03) << "seed " << seed;
    EXPECT_LE(v[1], 0.03) << "seed " << seed;
    EXPECT_GE(r.stats.position.within_3sigma(), 0.985) << "seed " << seed;
    EXPECT_GE(r.stats.velocity.within_3sigma(), 0.99) << "seed " << seed;
    EXPECT_GT(r.counters.delta_pose_updates, 2700u);
    EXPECT_LE(r.max_slots, 6);
    EXPECT_EQ(r.filter_allocations, 0u);
    position_inside += r.stats.position.within_3sigma() / 4.0;
    velocity_inside += r.stats.velocity.within_3sigma() / 4.0;
  }
  EXPECT_GE(position_inside, 0.99);
  EXPECT_GE(velocity_inside, 0.99);
}

TEST(HourlyTrend, SlopeAndItsStandardError) {
  // An exact line: its slope, no error; the partial last hour is left out.
  const Trend line = hourly_trend({1.0, 1.5, 2.0, 2.5, 0.1}, 4);
  EXPECT_EQ(line.samples, 4);
  EXPECT_NEAR(line.slope_per_h, 0.5, 1e-12);
  EXPECT_NEAR(line.sigma_per_h, 0.0, 1e-12);
  // Alternating values around a constant: slope 0 within its error.
  const Trend flat = hourly_trend({1.0, 1.1, 1.0, 1.1, 1.0, 1.1, 1.0, 1.1}, 8);
  EXPECT_LT(std::abs(flat.slope_per_h), 2.0 * flat.sigma_per_h);
  EXPECT_GT(flat.sigma_per_h, 0.0);
  // y = 0, 0, 3 at x = 0.5, 1.5, 2.5: slope 1.5, residuals 0.5, -1, 0.5, sigma sqrt(1.5 / 1 / 2).
  const Trend three = hourly_trend({0.0, 0.0, 3.0}, 3);
  EXPECT_NEAR(three.slope_per_h, 1.5, 1e-12);
  EXPECT_NEAR(three.sigma_per_h, std::sqrt(0.75), 1e-12);
  EXPECT_EQ(hourly_trend({1.0, 2.0}, 2).slope_per_h, 0.0);  // too few hours
}

TEST(LegPeaks, SpreadAndTwoSampleKolmogorovSmirnov) {
  const PeakSpread s = peak_spread({3.0, 1.0, 2.0, 4.0});
  EXPECT_EQ(s.legs, 4);
  EXPECT_DOUBLE_EQ(s.median_m, 2.5);
  EXPECT_DOUBLE_EQ(s.max_m, 4.0);
  EXPECT_NEAR(s.sd_m, std::sqrt(5.0 / 3.0), 1e-12);
  // Disjoint samples: D = 1 and p = 2 (e^-2l^2 - e^-8l^2 + ...),
  // l = sqrt(2) + 0.12 + 0.11 / sqrt(2).
  const KsTest apart = ks_two_sample({1.0, 2.0, 3.0, 4.0}, {5.0, 6.0, 7.0, 8.0});
  const double l = std::sqrt(2.0) + 0.12 + 0.11 / std::sqrt(2.0);
  EXPECT_DOUBLE_EQ(apart.d, 1.0);
  EXPECT_NEAR(apart.p, 2.0 * (std::exp(-2.0 * l * l) - std::exp(-8.0 * l * l)), 1e-9);
  EXPECT_DOUBLE_EQ(ks_two_sample({1.0, 3.0, 5.0, 7.0}, {2.0, 4.0, 6.0, 8.0}).d, 0.25);
  const KsTest same = ks_two_sample({1.0, 2.0, 2.0}, {2.0, 1.0, 2.0});  // ties step together
  EXPECT_DOUBLE_EQ(same.d, 0.0);
  EXPECT_DOUBLE_EQ(same.p, 1.0);
  // Two evenly spread samples of one uniform distribution agree; a shift of
  // a tenth of its width is found.
  std::vector<double> a, b, shifted;
  for (int i = 1; i <= 2000; ++i) {
    a.push_back(std::fmod(i * 0.6180339887498949, 1.0));
    b.push_back(std::fmod(i * 0.4142135623730950, 1.0));
    shifted.push_back(b.back() + 0.1);
  }
  EXPECT_GT(ks_two_sample(a, b).p, 0.5);
  EXPECT_LT(ks_two_sample(a, shifted).p, 1e-6);
}

/// The band for the mean NEES per dof of every block: [0.5, 1.5].
void expect_nees_in_band(const LandmarkResult& r) {
  for (double nees : {r.stats.position.nees_mean(), r.stats.velocity.nees_mean(),
                      r.stats.attitude.nees_mean()}) {
    EXPECT_GE(nees, 0.5);
    EXPECT_LE(nees, 1.5);
  }
}

TEST(LandmarkScenario, SwitchesKeepCovariancesBoundedAndConsistent) {
  LandmarkConfig c;
  c.hours = 0.5;
  c.progress_every_s = 0;
  const LandmarkResult r = run_landmark_flight(c, FilterVariant::kUdDouble);
  EXPECT_FALSE(r.diverged);
  EXPECT_EQ(r.psd_violations, 0u);
  EXPECT_GE(r.counters.switches, 100u);  // ~ one per 13 s
  EXPECT_EQ(r.filter_allocations, 0u);   // clones, PRFs, switches: no heap after init
  EXPECT_LE(r.halves[1].position_3sigma_m, r.halves[0].position_3sigma_m * 1.05);
  EXPECT_LE(r.halves[1].yaw_3sigma_rad, r.halves[0].yaw_3sigma_rad * 1.05);
  // Every leg between two switches peaks alike in both halves.
  EXPECT_EQ(r.leg_peaks_m[0].size() + r.leg_peaks_m[1].size(), r.counters.switches);
  EXPECT_GT(ks_two_sample(r.leg_peaks_m[0], r.leg_peaks_m[1]).p, 0.01);
  expect_nees_in_band(r);
}

TEST(LandmarkScenario, FullRotationSwitchesStayConsistent) {
  // 15 min of full switches, consistent against the frame they define: the
  // landmark's true origin and yaw, the tilt of its estimate (gravity exact).
  LandmarkConfig c;
  c.hours = 0.25;
  c.progress_every_s = 0;
  c.rotation = estimation::SwitchRotation::kFull;
  const LandmarkResult r = run_landmark_flight(c, FilterVariant::kUdDouble);
  EXPECT_FALSE(r.diverged);
  EXPECT_GE(r.counters.switches, 50u);
  expect_nees_in_band(r);
}

TEST(PrecisionScenario, FloatUdWithinOnePercentOfDoubleUd) {
  LandmarkConfig c;
  c.hours = 0.25;
  c.progress_every_s = 0;
  const LandmarkResult f = run_landmark_flight(c, FilterVariant::kUdFloat);
  const LandmarkResult d = run_landmark_flight(c, FilterVariant::kUdDouble);
  ASSERT_FALSE(f.diverged);
  EXPECT_EQ(f.psd_violations, 0u);
  EXPECT_NEAR(f.stats.position.rmse_norm(), d.stats.position.rmse_norm(),
              0.01 * d.stats.position.rmse_norm());
}

}  // namespace
}  // namespace navbox::sim
