// The world's invariant (the truth is exactly the integral of its held IMU
// signals, through take-off, gusts, a disturbance, a touchdown and rest),
// determinism from the seed, and the defined behaviour on bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/vehicle/simulated_quadrotor.hpp"
#include "sim/world/zoh_propagation.hpp"
#include "vehicle_test_util.hpp"

namespace navbox::sim {
namespace {

using test::command;

/// A flight through every phase: take-off and manoeuvres around a hold at
/// 3 m in gusty turbulent wind (with a disturbance step), a descent to
/// touchdown at ~3 m/s, rest, a second take-off.
control::AttitudeThrustCommand scenario(const SimulatedQuadrotor& q) {
  static const test::TruthHoverHold hold(QuadrotorParameters{}, Eigen::Vector3d(0.0, 0.0, 3.0));
  const double t = q.time_s();
  if (t < 6.0) {
    control::AttitudeThrustCommand c = hold(q.state());
    c.roll_rad += 0.2 * std::sin(2.0 * t);
    c.pitch_rad += 0.15 * std::sin(3.1 * t + 0.4);
    c.yaw_rate_radps = 0.8 * std::cos(t);
    c.thrust_fraction += 0.05 * std::sin(5.0 * t);
    return c;
  }
  if (t < 10.0) return command(0.05, -0.05, 0.0, 0.40);  // sinks to the ground
  if (t < 11.0) return command(0.0, 0.0, 0.0, 0.30);     // rests
  return command(0.0, 0.0, 0.2, 0.6);                    // takes off again
}

SimulatedQuadrotorOptions gusty_default() {
  SimulatedQuadrotorOptions o;  // noisy, biased, misaligned autopilot IMU
  o.wind = WindOptions::gusty_outdoor();
  o.wind.gusts.mean_interval_s = 1.0;
  return o;
}

TEST(Invariant, TruthIsTheIntegralOfItsHeldImuSignals) {
  SimulatedQuadrotor q(gusty_default(), 21);
  double worst_p = 0.0, worst_v = 0.0, worst_q = 0.0;
  bool was_on_ground_after_flight = false;
  for (int k = 0; k < 12'000; ++k) {
    const double t = 1e-3 * k;
    if (k == 3'000) q.set_external_force_nav(Eigen::Vector3d(2.0 * 1.7, -1.0, 0.5));
    if (k == 5'000) q.set_external_force_nav(Eigen::Vector3d::Zero());
    const TruthState& s = q.step(scenario(q));
    const TruthState re =
        propagate_zoh(q.previous(), HeldImuSignals{s.omega_body_radps, s.f_body_mps2}, q.dt_ns());
    ASSERT_EQ(re.t_ns, s.t_ns);
    worst_p = std::max(worst_p, (re.p_nav_body_m - s.p_nav_body_m).norm());
    worst_v = std::max(worst_v, (re.v_nav_body_mps - s.v_nav_body_mps).norm());
    worst_q = std::max(worst_q, re.q_nav_body.angularDistance(s.q_nav_body));
    ASSERT_LT((re.a_nav_body_mps2 - s.a_nav_body_mps2).norm(), 1e-9);
    ASSERT_TRUE(s.p_nav_body_m.allFinite() && s.v_nav_body_mps.allFinite());
    if (t > 2.0 && q.on_ground()) was_on_ground_after_flight = true;
  }
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_q, 1e-9);
  // The scenario went through every phase.
  EXPECT_TRUE(was_on_ground_after_flight);
  // ~3 m/s onto the gear: a touchdown (and a bounce or two that leave the
  // ground); every touchdown was followed by a lift-off, the first take-off
  // came before them.
  EXPECT_GE(q.touchdowns(), 1u);
  EXPECT_LE(q.touchdowns(), 3u);
  EXPECT_EQ(q.ground().lift_offs(), q.touchdowns() + 1u);
  EXPECT_GT(q.wind().gusts_started(), 2u);
  EXPECT_FALSE(q.on_ground());
}

TEST(Determinism, SameSeedSameFlightOtherSeedOtherFlight) {
  SimulatedQuadrotor a(gusty_default(), 8), b(gusty_default(), 8), c(gusty_default(), 9);
  double diff = 0.0;
  for (int k = 0; k < 6'000; ++k) {
    const TruthState& sa = a.step(scenario(a));
    const TruthState& sb = b.step(scenario(b));
    const TruthState& sc = c.step(scenario(c));
    ASSERT_EQ(sa.p_nav_body_m, sb.p_nav_body_m) << k;
    ASSERT_EQ(sa.q_nav_body.coeffs(), sb.q_nav_body.coeffs()) << k;
    ASSERT_EQ(sa.f_body_mps2, sb.f_body_mps2) << k;
    diff = std::max(diff, (sa.p_nav_body_m - sc.p_nav_body_m).norm());
  }
  EXPECT_GT(diff, 0.05);
}

TEST(BadInput, NonFiniteCommandIsTheLastCommandAgain) {
  SimulatedQuadrotor a(gusty_default(), 4), b(gusty_default(), 4);
  const control::AttitudeThrustCommand lift = command(0.0, 0.0, 0.0, 0.6);
  const control::AttitudeThrustCommand c = command(0.1, -0.1, 0.3, 0.55);
  for (int k = 0; k < 1'000; ++k) {
    a.step(lift);
    b.step(lift);
  }
  a.step(c);
  b.step(c);
  const double nan = std::nan("");
  const control::AttitudeThrustCommand bad[] = {
      command(nan, 0.0, 0.0, 0.5), command(0.0, INFINITY, 0.0, 0.5),
      command(0.0, 0.0, -INFINITY, 0.5), command(0.0, 0.0, 0.0, nan)};
  for (int k = 0; k < 400; ++k) {
    const TruthState& sa = a.step(c);
    const TruthState& sb = b.step(bad[k % 4]);
    ASSERT_EQ(sa.p_nav_body_m, sb.p_nav_body_m) << k;
    ASSERT_EQ(sa.q_nav_body.coeffs(), sb.q_nav_body.coeffs()) << k;
  }
  EXPECT_EQ(b.autopilot().counters().non_finite_commands, 400u);
  EXPECT_EQ(a.autopilot().counters().non_finite_commands, 0u);
}

TEST(BadInput, OutOfRangeCommandIsClampedToTheProtocolRange) {
  SimulatedQuadrotor a(test::airborne_options(), 4), b(test::airborne_options(), 4);
  for (int k = 0; k < 300; ++k) {
    const TruthState& sa = a.step(command(0.785, -0.785, 3.14, 1.0));
    const TruthState& sb = b.step(command(2.0, -9.0, 50.0, 7.0));
    ASSERT_EQ(sa.p_nav_body_m, sb.p_nav_body_m) << k;
  }
  EXPECT_EQ(b.autopilot().counters().clamped_commands, 300u);
  EXPECT_EQ(a.autopilot().counters().clamped_commands, 0u);
  SimulatedQuadrotor c(test::airborne_options(), 4);
  c.step(command(0.0, 0.0, 0.0, -0.5));  // negative thrust: zero
  EXPECT_EQ(c.autopilot().command().thrust_fraction, 0.0);
}

TEST(BadInput, InvalidOptionsFallBackToDefaults) {
  SimulatedQuadrotorOptions o;
  o.vehicle.mass_kg = -1.0;
  o.dt_ns = 0;
  o.initial_p_nav_m.x() = std::nan("");
  SimulatedQuadrotor q(o, 1);
  EXPECT_FALSE(q.options_valid());
  EXPECT_EQ(q.parameters().mass_kg, QuadrotorParameters{}.mass_kg);
  EXPECT_EQ(q.dt_ns(), 1'000'000);
  EXPECT_EQ(q.state().p_nav_body_m, Eigen::Vector3d::Zero());
  for (int k = 0; k < 100; ++k) q.step(command(0.0, 0.0, 0.0, 0.6));
  EXPECT_TRUE(q.state().p_nav_body_m.allFinite());

  SimulatedQuadrotorOptions g;
  g.autopilot.gains.roll_pitch_kp_per_s2 = std::nan("");
  g.autopilot.imu.gyro_bias_sigma_radps = -1.0;
  g.wind.gusts.min_duration_s = 0.0;
  SimulatedQuadrotor r(g, 1);
  EXPECT_FALSE(r.options_valid());
  EXPECT_EQ(r.autopilot().gains().roll_pitch_kp_per_s2,
            AttitudeAutopilotGains{}.roll_pitch_kp_per_s2);

  SimulatedQuadrotorOptions gear;  // an impossible gear: the default gear
  gear.ground.gear.stiffness_npm = -700.0;
  gear.ground.gear.friction_coefficient = std::nan("");
  SimulatedQuadrotor t(gear, 1);
  EXPECT_FALSE(t.options_valid());
  EXPECT_EQ(t.ground().gear().options().stiffness_npm, LandingGearOptions{}.stiffness_npm);
  EXPECT_EQ(t.ground().gear().options().friction_coefficient,
            LandingGearOptions{}.friction_coefficient);
  for (int k = 0; k < 100; ++k) t.step(command(0.0, 0.0, 0.0, 0.0));
  EXPECT_LT(t.state().p_nav_body_m.norm(), 1e-12);  // stands on it

  SimulatedQuadrotorOptions below;  // below the ground: raised onto it
  below.initial_p_nav_m.z() = -3.0;
  SimulatedQuadrotor s(below, 1);
  EXPECT_TRUE(s.on_ground());
  EXPECT_EQ(s.state().p_nav_body_m.z(), 0.0);
  EXPECT_TRUE(SimulatedQuadrotor(SimulatedQuadrotorOptions{}, 1).options_valid());
}

}  // namespace
}  // namespace navbox::sim
