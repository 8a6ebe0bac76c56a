// Hover equilibrium, rest on the ground, lift-off, and touchdowns (speed,
// no penetration at and between ticks, levelling, rest afterwards).
#include <gtest/gtest.h>

#include <cmath>

#include "hal/mock/vehicle/simulated_quadrotor.hpp"
#include "hal/mock/world/zoh_propagation.hpp"
#include "vehicle_test_util.hpp"

namespace navbox::sim {
namespace {

using test::airborne_options;
using test::command;
using test::euler_of;

TEST(Hover, HoverFractionLevelStaysWithinCentimetresForTenSeconds) {
  SimulatedQuadrotor q(airborne_options(5.0), 1);
  ASSERT_TRUE(q.options_valid());
  ASSERT_FALSE(q.on_ground());
  const double hover = q.parameters().hover_fraction();
  EXPECT_DOUBLE_EQ(hover, 0.5);
  const Eigen::Vector3d p0 = q.state().p_nav_body_m;
  double worst_m = 0.0;
  for (int k = 0; k < 10'000; ++k) {
    const TruthState& s = q.step(command(0.0, 0.0, 0.0, hover));
    worst_m = std::max(worst_m, (s.p_nav_body_m - p0).norm());
  }
  EXPECT_LT(worst_m, 0.01);
  EXPECT_LT(q.state().v_nav_body_mps.norm(), 1e-3);
  EXPECT_NEAR(q.state().f_body_mps2.z(), kGravity_mps2, 1e-6);
  EXPECT_EQ(q.touchdowns(), 0u);
}

TEST(Hover, ThrustAboveOrBelowHoverClimbsOrSinks) {
  for (const double fraction : {0.45, 0.55}) {
    SimulatedQuadrotor q(airborne_options(5.0), 1);
    for (int k = 0; k < 500; ++k) q.step(command(0.0, 0.0, 0.0, fraction));
    // After the motor lag (30 ms) the acceleration is (2·fraction − 1) g.
    EXPECT_NEAR(q.state().a_nav_body_mps2.z(), (2.0 * fraction - 1.0) * kGravity_mps2, 0.02);
  }
}

TEST(Ground, RestingWithThrustBelowWeightStaysPutExactly) {
  SimulatedQuadrotorOptions o;  // default, noisy autopilot IMU: the ground holds regardless
  o.initial_p_nav_m = Eigen::Vector3d(1.0, -2.0, 0.0);
  o.initial_yaw_rad = 0.7;
  SimulatedQuadrotor q(o, 3);
  ASSERT_TRUE(q.on_ground());
  const TruthState s0 = q.state();
  for (int k = 0; k < 5'000; ++k) {
    const TruthState& s = q.step(command(0.1, -0.2, 0.5, 0.45));
    ASSERT_EQ(s.p_nav_body_m, s0.p_nav_body_m) << k;
    ASSERT_EQ(s.v_nav_body_mps, Eigen::Vector3d::Zero()) << k;
    ASSERT_EQ(s.a_nav_body_mps2, Eigen::Vector3d::Zero()) << k;
    ASSERT_EQ(s.omega_body_radps, Eigen::Vector3d::Zero()) << k;
    ASSERT_EQ(s.f_body_mps2, Eigen::Vector3d(0.0, 0.0, kGravity_mps2)) << k;
  }
  const control::EulerZyx e = euler_of(q.state().q_nav_body);
  EXPECT_EQ(e.roll_rad, 0.0);
  EXPECT_EQ(e.pitch_rad, 0.0);
  EXPECT_NEAR(e.yaw_rad, 0.7, 1e-14);
  EXPECT_TRUE(q.on_ground());
  EXPECT_EQ(q.touchdowns(), 0u);
  EXPECT_EQ(q.touchdown_speed_mps(), 0.0);

  // Thrust above the weight lifts it off.
  for (int k = 0; k < 300; ++k) q.step(command(0.0, 0.0, 0.0, 0.6));
  EXPECT_FALSE(q.on_ground());
  EXPECT_GT(q.state().p_nav_body_m.z(), 0.01);
  EXPECT_EQ(q.ground().lift_offs(), 1u);
}

/// Quadratic-drag fall from rest through h: v² = v_t² (1 − e^{−2gh/v_t²}).
double drag_fall_speed(const QuadrotorParameters& p, double h_m) {
  const double vt2 =
      2.0 * p.mass_kg * kGravity_mps2 / (p.air_density_kgpm3 * p.body_drag_area_m2.z());
  return std::sqrt(vt2 * (1.0 - std::exp(-2.0 * kGravity_mps2 * h_m / vt2)));
}

/// Runs until resting; checks no penetration at every tick and at 8 instants
/// inside each tick.
void fly_to_rest(SimulatedQuadrotor& q, const control::AttitudeThrustCommand& c, int max_ticks,
                 double* max_f_mps2 = nullptr) {
  const double floor = q.ground().height_m() - GroundContact::kTolerance_m;
  for (int k = 0; k < max_ticks; ++k) {
    const TruthState& s = q.step(c);
    ASSERT_GE(s.p_nav_body_m.z(), floor) << "tick " << k;
    for (int i = 1; i < 8; ++i) {
      const TruthState mid = truth_between(q.previous(), s, q.previous().t_ns + i * q.dt_ns() / 8);
      ASSERT_GE(mid.p_nav_body_m.z(), floor) << "tick " << k << " eighth " << i;
    }
    if (max_f_mps2 != nullptr) *max_f_mps2 = std::max(*max_f_mps2, s.f_body_mps2.norm());
    if (q.ground().phase() == ContactPhase::kResting && q.touchdowns() > 0) return;
  }
  FAIL() << "did not come to rest";
}

TEST(Ground, DropFromOneMetreTouchesDownAtTheDragFallSpeed) {
  SimulatedQuadrotorOptions o = airborne_options(1.0);
  o.initial_rotor_hover_fraction = 0.0;  // rotors stopped: a pure drop
  SimulatedQuadrotor q(o, 1);
  double max_f = 0.0;
  fly_to_rest(q, command(0.0, 0.0, 0.0, 0.0), 2'000, &max_f);
  const double expected = drag_fall_speed(q.parameters(), 1.0);
  const double vacuum = std::sqrt(2.0 * kGravity_mps2 * 1.0);
  EXPECT_EQ(q.touchdowns(), 1u);
  EXPECT_NEAR(q.touchdown_speed_mps(), expected, 2e-3 * expected);
  EXPECT_LT(q.touchdown_speed_mps(), vacuum);
  EXPECT_GT(q.touchdown_speed_mps(), 0.97 * vacuum);
  // The impact is a spike of ~|v|/dt in the specific force.
  EXPECT_GT(max_f, 0.3 * expected / 1e-3);
  EXPECT_EQ(q.ground().infeasible_touchdowns(), 0u);

  // At rest exactly on the plane, level, and it stays there.
  for (int k = 0; k < 1'000; ++k) q.step(command(0.0, 0.0, 0.0, 0.0));
  EXPECT_NEAR(q.state().p_nav_body_m.z(), 0.0, 1e-12);
  EXPECT_LT(q.state().v_nav_body_mps.norm(), 1e-12);
  EXPECT_TRUE(q.on_ground());
}

TEST(Ground, DropsFromManyHeightsNeverPenetrate) {
  // Different heights meet the plane at different phases of a tick.
  for (const double h : {0.05, 0.137, 0.31, 0.5, 0.73, 1.37, 2.9}) {
    SimulatedQuadrotorOptions o = airborne_options(h);
    o.initial_rotor_hover_fraction = 0.0;
    SimulatedQuadrotor q(o, 1);
    fly_to_rest(q, command(0.0, 0.0, 0.0, 0.0), 5'000);
    const double expected = drag_fall_speed(q.parameters(), h);
    EXPECT_NEAR(q.touchdown_speed_mps(), expected, 2e-3 * expected + 1e-3) << h;
    EXPECT_EQ(q.ground().infeasible_touchdowns(), 0u) << h;
    EXPECT_NEAR(q.state().p_nav_body_m.z(), 0.0, 1e-12) << h;
  }
}

TEST(Ground, TiltedSlidingTouchdownLevelsAndStopsWithoutPenetration) {
  SimulatedQuadrotorOptions o = airborne_options(2.0);
  o.ground.height_m = 0.5;  // a raised floor
  SimulatedQuadrotor q(o, 1);
  // Pitch forward and sink: it meets the floor tilted, moving forward.
  for (int k = 0; k < 800; ++k) q.step(command(0.05, 0.25, 0.3, 0.42));
  ASSERT_FALSE(q.on_ground());
  fly_to_rest(q, command(0.05, 0.25, 0.3, 0.42), 10'000);
  EXPECT_EQ(q.touchdowns(), 1u);
  EXPECT_GT(q.touchdown_speed_mps(), 0.5);
  const TruthState& s = q.state();
  EXPECT_NEAR(s.p_nav_body_m.z(), 0.5, 1e-12);
  EXPECT_LT(s.v_nav_body_mps.norm(), 1e-12);
  const control::EulerZyx e = euler_of(s.q_nav_body);
  EXPECT_LT(std::abs(e.roll_rad), 1e-12);
  EXPECT_LT(std::abs(e.pitch_rad), 1e-12);
  EXPECT_EQ(q.omega_body_radps(), Eigen::Vector3d::Zero());
  EXPECT_EQ(q.ground().infeasible_touchdowns(), 0u);
}

TEST(Ground, SlowDescentsTouchDownSoftlyAndAtTheirSpeed) {
  for (const double fraction : {0.49, 0.495, 0.4999}) {
    SimulatedQuadrotor q(airborne_options(0.05), 1);
    fly_to_rest(q, command(0.0, 0.0, 0.0, fraction), 20'000);
    // Constant acceleration (2 f − 1) g from rest over 5 cm (drag negligible).
    const double expected = std::sqrt(2.0 * (1.0 - 2.0 * fraction) * kGravity_mps2 * 0.05);
    EXPECT_NEAR(q.touchdown_speed_mps(), expected, 0.02 * expected + 1e-4) << fraction;
    EXPECT_NEAR(q.state().p_nav_body_m.z(), 0.0, 1e-12);
    EXPECT_EQ(q.ground().infeasible_touchdowns(), 0u);
  }
}

}  // namespace
}  // namespace navbox::sim
