// The flight-control figures of the README, flown closed loop in virtual time
// on the LR-INS estimate: tracking on the square and through the window
// (20 seeds), the step disturbance with and without the observer, the
// failsafes, a reference switch in flight, and no allocation in the control
// period. The same runs are `navbox-sim fly --mission NAME` commands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/scenarios/closed_loop_flight.hpp"

namespace navbox::sim {
namespace {

FlyResult fly(const std::string& mission, std::uint64_t seed = 1, bool observer = true, bool events = true) {
  FlyConfig c;
  c.mission = mission;
  c.seed = seed;
  c.observer = observer;
  c.events = events;
  return run_fly(c);
}

bool visited(const FlyResult& r, const std::string& state) {
  return std::find(r.states.begin(), r.states.end(), state) != r.states.end();
}

TEST(FlyMission, SquareTracksWithinATenthOfAMetreAndLandsSoftly) {
  const FlyResult r = fly("square");
  EXPECT_TRUE(r.mission_complete);
  EXPECT_FALSE(r.crashed);
  EXPECT_LE(r.tracking_rms_m, 0.10);
  EXPECT_LE(r.touchdown_speed_mps, 1.0);
  EXPECT_TRUE(r.refusals.empty()) << r.refusals.front();
  EXPECT_EQ(r.states, (std::vector<std::string>{"preparation", "powered_off", "landed", "taking_off", "flying",
                                                "landing", "landed", "powered_off"}));
  EXPECT_EQ(r.control_allocations, 0u);
  // Back where it took off, in truth: the estimate's drift is what is left.
  EXPECT_LE(std::hypot(r.final_truth_p_m[0], r.final_truth_p_m[1]), 0.3);
}

TEST(FlyMission, WindowPassesWithClearanceOverTwentySeeds) {
  double worst_clearance = 1e9, worst_tracking = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const FlyResult r = fly("window", seed);
    EXPECT_TRUE(r.mission_complete) << "seed " << seed;
    EXPECT_GT(r.min_clearance_m, 0.0) << "seed " << seed;
    EXPECT_LE(r.tracking_rms_m, 0.10) << "seed " << seed;
    EXPECT_GE(r.final_truth_p_m[0], 6.0) << "seed " << seed << ": did not get through the window";
    worst_clearance = std::min(worst_clearance, r.min_clearance_m);
    worst_tracking = std::max(worst_tracking, r.tracking_rms_m);
  }
  RecordProperty("worst_clearance_mm", int(worst_clearance * 1e3));
  RecordProperty("worst_tracking_rms_mm", int(worst_tracking * 1e3));
}

TEST(FlyMission, GustsAreFlownWithoutLosingTheVehicle) {
  const FlyResult r = fly("gusts");
  EXPECT_TRUE(r.mission_complete);
  EXPECT_FALSE(r.crashed);
  EXPECT_FALSE(visited(r, "emergency_landing"));
  EXPECT_LE(r.tracking_rms_m, 0.25);
  EXPECT_LE(r.touchdown_speed_mps, 1.0);
}

TEST(FlyMission, StepDisturbanceIsRejectedByTheObserverAndNotWithoutIt) {
  const FlyResult with = fly("disturbance", 1, true);
  const FlyResult without = fly("disturbance", 1, false);
  EXPECT_LE(with.disturbance_max_deviation_m, 0.3);
  EXPECT_LE(with.disturbance_final_error_m, 0.05);  // no steady-state error
  // Without the observer the PD settles at d / K_P = 2 / 6.25 = 0.32 m.
  EXPECT_GE(without.disturbance_final_error_m, 0.2);
  EXPECT_FALSE(with.crashed);
}

TEST(FlyMission, FusionFailureStartsTheEmergencyLandingWithinHalfASecond) {
  const FlyResult r = fly("failsafe-fusion");
  ASSERT_TRUE(visited(r, "emergency_landing"));
  EXPECT_GE(r.emergency_latency_s, 0.0);
  EXPECT_LE(r.emergency_latency_s, 0.5);
  EXPECT_EQ(r.failures.front(), "fusion_silent");
  EXPECT_LE(r.touchdown_speed_mps, 1.0);
  EXPECT_EQ(r.states.back(), "powered_off");
  EXPECT_FALSE(r.crashed);
}

TEST(FlyMission, OdometryFailureStartsTheEmergencyLandingWithinHalfASecond) {
  const FlyResult r = fly("failsafe");
  ASSERT_TRUE(visited(r, "emergency_landing"));
  EXPECT_GE(r.emergency_latency_s, 0.0);
  EXPECT_LE(r.emergency_latency_s, 0.5);  // the VO's 200 ms liveliness lease + one cycle
  EXPECT_EQ(r.failures.front(), "odometry_lost");
  EXPECT_LE(r.touchdown_speed_mps, 1.0);
  EXPECT_EQ(r.states.back(), "powered_off");
  EXPECT_FALSE(r.crashed);
}

TEST(FlyMission, ReferenceSwitchInFlightIsInvisibleToTheVehicle) {
  const FlyResult switched = fly("switch", 1, true, true);
  const FlyResult plain = fly("switch", 1, true, false);
  double shift = 0.0;
  const std::size_t n = std::min(switched.truth_track.size(), plain.truth_track.size());
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      const double d = switched.truth_track[k][i] - plain.truth_track[k][i];
      s += d * d;
    }
    shift = std::max(shift, std::sqrt(s));
  }
  EXPECT_LE(shift, 0.05);
  EXPECT_TRUE(switched.mission_complete);
  RecordProperty("switch_truth_shift_um", int(shift * 1e6));
}

}  // namespace
}  // namespace navbox::sim
