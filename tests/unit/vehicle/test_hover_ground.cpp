// Hover equilibrium; standing on the compliant gear (static equilibrium,
// rest with thrust below the weight, lift-off); drops and descents onto it
// (touchdown speed, compression within the physical bound, the body never
// reaching the ground, rest afterwards, level, at the equilibrium height).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/vehicle/simulated_quadrotor.hpp"
#include "sim/world/zoh_propagation.hpp"
#include "vehicle_test_util.hpp"

namespace navbox::sim {
namespace {

using test::airborne_options;
using test::command;
using test::euler_of;
using test::tilt_rad;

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

TEST(Ground, StartsStandingOnItsGearInStaticEquilibrium) {
  SimulatedQuadrotorOptions o;  // default, noisy autopilot IMU
  o.initial_p_nav_m = Eigen::Vector3d(1.0, -2.0, 0.0);
  o.initial_yaw_rad = 0.7;
  SimulatedQuadrotor q(o, 3);
  ASSERT_TRUE(q.options_valid());
  ASSERT_TRUE(q.on_ground());
  EXPECT_EQ(q.ground().phase(), ContactPhase::kResting);
  const GroundContact& g = q.ground();
  const LandingGearOptions& gear = g.gear().options();
  // δ_s = m g / 4k = 1.7 · 9.81 / 2800 = 5.96 mm; the plane is h − δ_s below.
  EXPECT_NEAR(g.static_compression_m(), 1.7 * kGravity_mps2 / (4.0 * gear.stiffness_npm), 1e-15);
  EXPECT_NEAR(g.static_compression_m(), 5.96e-3, 0.01e-3);
  EXPECT_NEAR(g.plane_z_m(), -gear.gear_height_m + g.static_compression_m(), 1e-15);
  EXPECT_EQ(g.contact().feet_in_contact, kFeet);
  for (double d : g.contact().penetration_m) EXPECT_NEAR(d, g.static_compression_m(), 1e-12);
  EXPECT_EQ(g.touchdowns(), 0u);
  EXPECT_EQ(q.touchdown_speed_mps(), 0.0);

  // Rotors off (what the flight control sends landed): it stays exactly.
  const TruthState s0 = q.state();
  for (int k = 0; k < 2'000; ++k) {
    const TruthState& s = q.step(command(0.0, 0.0, 0.0, 0.0));
    ASSERT_LT((s.p_nav_body_m - s0.p_nav_body_m).norm(), 1e-12) << k;
    ASSERT_LT(s.v_nav_body_mps.norm(), 1e-12) << k;
    ASSERT_LT(s.omega_body_radps.norm(), 1e-12) << k;
    ASSERT_LT((s.f_body_mps2 - Eigen::Vector3d(0.0, 0.0, kGravity_mps2)).norm(), 1e-9) << k;
  }
  EXPECT_NEAR(q.ground().held_force_body_n().z(), q.parameters().weight_n(), 1e-9);
  EXPECT_EQ(q.ground().phase(), ContactPhase::kResting);
}

TEST(Ground, RestingWithThrustBelowWeightStaysPutAndLevel) {
  SimulatedQuadrotorOptions o;
  o.initial_p_nav_m = Eigen::Vector3d(1.0, -2.0, 0.0);
  o.initial_yaw_rad = 0.7;
  o.autopilot.imu = AutopilotImuOptions::ideal();  // its "level" is level
  SimulatedQuadrotor q(o, 3);
  // 90 % of the weight on the rotors, a yaw-rate demand held by the friction
  // of the feet (0.05 N·m against a cap of ~0.15 N·m at this load).
  const control::AttitudeThrustCommand c = command(0.0, 0.0, 0.2, 0.45);
  for (int k = 0; k < 1'000; ++k) q.step(c);  // settles (motor lag, unloading)
  const TruthState s1 = q.state();
  double worst_m = 0.0, worst_yaw = 0.0, worst_tilt = 0.0;
  for (int k = 0; k < 10'000; ++k) {
    const TruthState& s = q.step(c);
    worst_m = std::max(worst_m, (s.p_nav_body_m - s1.p_nav_body_m).norm());
    worst_yaw = std::max(worst_yaw, s.q_nav_body.angularDistance(s1.q_nav_body));
    worst_tilt = std::max(worst_tilt, tilt_rad(s.q_nav_body));
  }
  EXPECT_LT(worst_m, 1e-6);  // no drift, no jitter
  EXPECT_LT(worst_yaw, 1e-6);
  EXPECT_LT(worst_tilt, 1e-6);
  EXPECT_EQ(q.ground().phase(), ContactPhase::kResting);
  // The gear carries the remaining 10 %: 0.1 δ_s of compression.
  const double ds = q.ground().static_compression_m();
  EXPECT_NEAR(q.state().p_nav_body_m.z(), 0.9 * ds, 1e-6);
  EXPECT_NEAR(q.state().p_nav_body_m.x(), 1.0, 1e-3);
  EXPECT_NEAR(q.state().p_nav_body_m.y(), -2.0, 1e-3);
  EXPECT_EQ(q.touchdowns(), 0u);
  EXPECT_EQ(q.lift_offs(), 0u);

  // Thrust above the weight lifts it off.
  for (int k = 0; k < 300; ++k) q.step(command(0.0, 0.0, 0.0, 0.6));
  EXPECT_FALSE(q.on_ground());
  EXPECT_GT(q.state().p_nav_body_m.z(), 0.01);
  EXPECT_EQ(q.lift_offs(), 1u);
  EXPECT_EQ(q.touchdowns(), 0u);
}

TEST(Ground, MisalignedAutopilotWithRotorsSpinningOnlyLeansOnItsGear) {
  // The default autopilot IMU (1° misaligned, biased, noisy) at 90 % of the
  // weight levels its own frame against the gear: the gear feels its torque
  // (a few tenths of a degree, its filter's slow drift), but holds it.
  SimulatedQuadrotorOptions o;
  SimulatedQuadrotor q(o, 3);
  for (int k = 0; k < 1'000; ++k) q.step(command(0.0, 0.0, 0.0, 0.45));
  const TruthState s1 = q.state();
  double worst_m = 0.0, worst_tilt = 0.0;
  for (int k = 0; k < 10'000; ++k) {
    const TruthState& s = q.step(command(0.0, 0.0, 0.0, 0.45));
    worst_m = std::max(worst_m, (s.p_nav_body_m - s1.p_nav_body_m).norm());
    worst_tilt = std::max(worst_tilt, tilt_rad(s.q_nav_body));
  }
  EXPECT_LT(worst_tilt, 0.5 * std::numbers::pi / 180.0);
  EXPECT_GT(worst_tilt, 0.05 * std::numbers::pi / 180.0);  // it does lean: the torque is real
  EXPECT_LT(worst_m, 1e-3);
  EXPECT_TRUE(q.on_ground());
  EXPECT_EQ(q.lift_offs(), 0u);
  EXPECT_EQ(q.touchdowns(), 0u);
}

/// Quadratic-drag fall from rest through h: v² = v_t² (1 − e^{−2gh/v_t²}).
double drag_fall_speed(const QuadrotorParameters& p, double h_m) {
  const double vt2 =
      2.0 * p.mass_kg * kGravity_mps2 / (p.air_density_kgpm3 * p.body_drag_area_m2.z());
  return std::sqrt(vt2 * (1.0 - std::exp(-2.0 * kGravity_mps2 * h_m / vt2)));
}

/// Largest compression of an undamped gear (4k) under the weight after a fall
/// that meets the ground at v: ½ K δ² = ½ m v² + m g δ. The damper only
/// lowers it.
double undamped_compression_m(const SimulatedQuadrotor& q, double v_mps) {
  const double ds = q.ground().static_compression_m();
  const double m = q.parameters().mass_kg;
  const double k = q.ground().gear().total_stiffness_npm();
  return ds + std::sqrt(ds * ds + m * v_mps * v_mps / k);
}

struct GroundRun {
  double first_touchdown_mps = -1.0;
  double max_f_mps2 = 0.0;
  double max_penetration_m = -1.0;
  double min_body_above_plane_m = 1e9;
};

/// Flies c until resting after a touchdown (plus settle_ticks), watching the
/// gear at every tick and the body origin at 8 instants inside each.
GroundRun fly_to_rest(SimulatedQuadrotor& q, const control::AttitudeThrustCommand& c, int max_ticks,
                      const control::AttitudeThrustCommand* after_touchdown = nullptr,
                      int settle_ticks = 1'000) {
  GroundRun r;
  const double plane = q.ground().plane_z_m();
  for (int k = 0; k < max_ticks; ++k) {
    const bool down = q.touchdowns() > 0;
    const TruthState& s = q.step(down && after_touchdown != nullptr ? *after_touchdown : c);
    if (q.touchdowns() > 0 && r.first_touchdown_mps < 0.0) {
      r.first_touchdown_mps = q.touchdown_speed_mps();
    }
    for (int i = 1; i <= 8; ++i) {
      const TruthState mid = truth_between(q.previous(), s, q.previous().t_ns + i * q.dt_ns() / 8);
      r.min_body_above_plane_m = std::min(r.min_body_above_plane_m, mid.p_nav_body_m.z() - plane);
    }
    r.max_f_mps2 = std::max(r.max_f_mps2, s.f_body_mps2.norm());
    r.max_penetration_m = std::max(r.max_penetration_m, q.ground().contact().max_penetration_m());
    if (q.ground().phase() == ContactPhase::kResting && q.touchdowns() > 0) {
      for (int j = 0; j < settle_ticks; ++j) {
        q.step(after_touchdown != nullptr ? *after_touchdown : c);
      }
      return r;
    }
  }
  ADD_FAILURE() << "did not come to rest";
  return r;
}

TEST(Ground, DropFromOneMetreIsACrashClassImpactThatTheGearSurvives) {
  SimulatedQuadrotorOptions o = airborne_options(1.0);
  o.initial_rotor_hover_fraction = 0.0;  // rotors stopped: a pure drop
  SimulatedQuadrotor q(o, 1);
  const double ds = q.ground().static_compression_m();
  const GroundRun r = fly_to_rest(q, command(0.0, 0.0, 0.0, 0.0), 3'000);
  // The gear touches when the body origin is δ_s above its resting height.
  const double expected = drag_fall_speed(q.parameters(), 1.0 - ds);
  const double vacuum = std::sqrt(2.0 * kGravity_mps2 * (1.0 - ds));
  EXPECT_NEAR(r.first_touchdown_mps, expected, 2e-3 * expected);
  EXPECT_LT(r.first_touchdown_mps, vacuum);
  EXPECT_GT(r.first_touchdown_mps, 0.97 * vacuum);
  // 4.4 m/s: beyond the IMU's ±18 g (a crash), but spread over the gear's
  // stroke — the damper's 4c·v at first contact, ~25 g, not |v|/dt ≈ 450 g.
  EXPECT_GT(r.max_f_mps2, 18.0 * kGravity_mps2);
  EXPECT_LT(r.max_f_mps2, 30.0 * kGravity_mps2);
  // It does not go through the ground: the feet compress (within the
  // undamped bound) and the body origin stays well above the plane.
  EXPECT_LT(r.max_penetration_m, undamped_compression_m(q, expected));
  EXPECT_GT(r.max_penetration_m, 0.4 * undamped_compression_m(q, expected));
  EXPECT_GT(r.min_body_above_plane_m, 0.4 * q.ground().gear().options().gear_height_m);
  // One bounce lifts the gear off the ground and lands again: counted so.
  EXPECT_GE(q.touchdowns(), 1u);
  EXPECT_LE(q.touchdowns(), 3u);
  EXPECT_EQ(q.lift_offs(), q.touchdowns() - 1u);

  // At rest on the gear at the standing height, level, and it stays there.
  for (int k = 0; k < 1'000; ++k) q.step(command(0.0, 0.0, 0.0, 0.0));
  EXPECT_NEAR(q.state().p_nav_body_m.z(), 0.0, 1e-9);
  EXPECT_LT(q.state().v_nav_body_mps.norm(), 1e-9);
  EXPECT_LT(tilt_rad(q.state().q_nav_body), 1e-9);
  EXPECT_EQ(q.ground().phase(), ContactPhase::kResting);
}

TEST(Ground, DropsFromManyHeightsCompressTheGearWithinItsBound) {
  // Different heights meet the plane at different phases of a tick.
  for (const double h : {0.02, 0.05, 0.137, 0.31, 0.5, 0.73, 1.37, 2.9}) {
    SimulatedQuadrotorOptions o = airborne_options(h);
    o.initial_rotor_hover_fraction = 0.0;
    SimulatedQuadrotor q(o, 1);
    const double ds = q.ground().static_compression_m();
    const GroundRun r = fly_to_rest(q, command(0.0, 0.0, 0.0, 0.0), 5'000);
    const double expected = drag_fall_speed(q.parameters(), h - ds);
    EXPECT_NEAR(r.first_touchdown_mps, expected, 2e-3 * expected + 1e-3) << h;
    EXPECT_LT(r.max_penetration_m, undamped_compression_m(q, expected)) << h;
    EXPECT_GT(r.max_penetration_m, ds) << h;
    // Never through the ground, even at 7 m/s (2.9 m): 1.7 cm left.
    EXPECT_GT(r.min_body_above_plane_m, 0.1 * q.ground().gear().options().gear_height_m) << h;
    EXPECT_NEAR(q.state().p_nav_body_m.z(), 0.0, 1e-9) << h;
    EXPECT_EQ(q.lift_offs(), q.touchdowns() - 1u) << h;
  }
}

TEST(Ground, TiltedSlidingTouchdownRightsItselfAndStops) {
  SimulatedQuadrotorOptions o = airborne_options(2.0);
  o.ground.height_m = 0.5;  // a raised floor
  SimulatedQuadrotor q(o, 1);
  // Pitch forward and sink: it meets the floor tilted, moving forward; the
  // motors stop on touchdown (as the flight control does when landed).
  const control::AttitudeThrustCommand sink = command(0.05, 0.25, 0.3, 0.42);
  const control::AttitudeThrustCommand idle = command(0.0, 0.0, 0.0, 0.0);
  for (int k = 0; k < 800; ++k) q.step(sink);
  ASSERT_FALSE(q.on_ground());
  const double tilt_before = tilt_rad(q.state().q_nav_body);
  EXPECT_GT(tilt_before, 0.2);
  const GroundRun r = fly_to_rest(q, sink, 10'000, &idle, 2'000);
  EXPECT_GT(r.first_touchdown_mps, 0.5);
  EXPECT_GT(r.min_body_above_plane_m, 0.0);
  EXPECT_LT(r.max_penetration_m, q.ground().gear().options().gear_height_m);
  const TruthState& s = q.state();
  EXPECT_NEAR(s.p_nav_body_m.z(), 0.5, 1e-9);
  EXPECT_LT(s.v_nav_body_mps.norm(), 1e-9);
  EXPECT_LT(tilt_rad(s.q_nav_body), 1e-9);
  EXPECT_LT(q.omega_body_radps().norm(), 1e-9);
  EXPECT_EQ(q.ground().contact().feet_in_contact, kFeet);
  EXPECT_EQ(q.ground().phase(), ContactPhase::kResting);
}

TEST(Ground, SlowDescentsTouchDownSoftlyAndRestOnTheRemainingWeight) {
  // Sinking onto the ground at 98–99.98 % of the weight, then pressing at
  // 90 % (as the flight control's landing does before the motors stop).
  const control::AttitudeThrustCommand press = command(0.0, 0.0, 0.0, 0.45);
  for (const double fraction : {0.49, 0.495, 0.4999}) {
    SimulatedQuadrotor q(airborne_options(0.05), 1);
    const double ds = q.ground().static_compression_m();
    const GroundRun r = fly_to_rest(q, command(0.0, 0.0, 0.0, fraction), 20'000, &press);
    // Constant acceleration (2 f − 1) g from rest over 5 cm − δ_s (drag
    // negligible).
    const double v = std::sqrt(2.0 * (1.0 - 2.0 * fraction) * kGravity_mps2 * (0.05 - ds));
    EXPECT_NEAR(r.first_touchdown_mps, v, 0.02 * v + 1e-4) << fraction;
    // Soft: the rotors' 2f·g plus the damper's 4c·v/m at first contact.
    const double damper = 4.0 * q.ground().gear().options().damping_nspm * v / 1.7;
    EXPECT_LT(r.max_f_mps2, 2.0 * fraction * kGravity_mps2 + 1.1 * damper) << fraction;
    EXPECT_GT(r.max_f_mps2, 2.0 * fraction * kGravity_mps2 + 0.5 * damper) << fraction;
    // The gear carries what the rotors do not: 10 % of δ_s.
    EXPECT_NEAR(q.state().p_nav_body_m.z(), 0.9 * ds, 1e-7) << fraction;
    EXPECT_EQ(q.ground().phase(), ContactPhase::kResting) << fraction;
    EXPECT_EQ(q.lift_offs(), q.touchdowns() - 1u) << fraction;
  }
}

}  // namespace
}  // namespace navbox::sim
