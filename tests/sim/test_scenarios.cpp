// The figures, in versions short enough for CI: the thesis flight at
// f = 9.5 Hz, d = 100 ms (full 300 s), a landmark flight with reference
// switching and the float/double precision comparison. The long runs
// (Monte Carlo, 24 h) are navbox-sim commands.
#include <gtest/gtest.h>

#include "tests/sim/flight_scenario.hpp"
#include "tests/sim/hourly_trend.hpp"
#include "tests/sim/landmark_scenario.hpp"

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
  for (double nees : {r.stats.position.nees_mean(), r.stats.velocity.nees_mean(),
                      r.stats.attitude.nees_mean()}) {
    EXPECT_GE(nees, 0.5);
    EXPECT_LE(nees, 1.5);
  }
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
