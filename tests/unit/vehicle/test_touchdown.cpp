// Touchdowns on the compliant gear as the navigation box's IMU sees them: a
// 0.3 m/s landing stays inside the ADIS16407's range (±18 g, ±300 °/s —
// drivers/adis164xx) and within 5 g / 100 °/s, level or 2° tilted; a tilted
// touchdown ends level; the compression stays within the static compression
// and a bound; touchdowns and lift-offs are counted from the feet only; a
// gear too stiff for the tick is softened to fit it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/vehicle/simulated_quadrotor.hpp"
#include "vehicle_test_util.hpp"

namespace navbox::sim {
namespace {

using test::command;
using test::tilt_rad;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kAdisAccelRange_mps2 = 18.0 * kGravity_mps2;
constexpr double kAdisGyroRange_radps = 300.0 * kDeg;

struct Landing {
  double touchdown_mps = 0.0;
  double peak_f_mps2 = 0.0;       ///< held specific force, from first contact on
  double peak_omega_radps = 0.0;  ///< held body rate, from first contact on
  double above_1p5g_s = 0.0;      ///< time with |f| > 1.5 g
  double max_penetration_m = -1.0;
  double final_tilt_rad = 0.0;
  std::uint32_t touchdowns = 0, lift_offs = 0;
};

/// Descends at v_mps (a vertical-speed hold on the truth) tilted by roll_rad
/// onto the ground, then presses with `after_thrust` level for 3 s (the
/// flight control's landing: the reference goes on below the ground, then
/// the motors stop).
Landing land(double v_mps, double roll_rad, double after_thrust) {
  SimulatedQuadrotor q(test::airborne_options(0.4), 1);
  const double hover = q.parameters().hover_fraction() / std::cos(roll_rad);
  Landing r;
  int down_ticks = 0;
  for (int k = 0; k < 10'000 && down_ticks < 3'000; ++k) {
    const bool down = q.touchdowns() > 0;
    const double vz = q.state().v_nav_body_mps.z();
    const TruthState& s = down ? q.step(command(0.0, 0.0, 0.0, after_thrust))
                               : q.step(command(roll_rad, 0.0, 0.0, hover + 2.0 * (-v_mps - vz)));
    if (q.touchdowns() == 0) continue;
    if (down_ticks++ == 0) r.touchdown_mps = q.touchdown_speed_mps();
    r.peak_f_mps2 = std::max(r.peak_f_mps2, s.f_body_mps2.norm());
    r.peak_omega_radps = std::max(r.peak_omega_radps, s.omega_body_radps.norm());
    if (s.f_body_mps2.norm() > 1.5 * kGravity_mps2) r.above_1p5g_s += 1e-9 * double(q.dt_ns());
    r.max_penetration_m = std::max(r.max_penetration_m, q.ground().contact().max_penetration_m());
  }
  EXPECT_EQ(down_ticks, 3'000) << "never touched down";
  EXPECT_EQ(q.ground().phase(), ContactPhase::kResting);
  r.final_tilt_rad = tilt_rad(q.state().q_nav_body);
  r.touchdowns = q.touchdowns();
  r.lift_offs = q.lift_offs();
  return r;
}

/// m g / 4k of the default gear and vehicle.
double static_compression_m() {
  return QuadrotorParameters{}.weight_n() / (kFeet * LandingGearOptions{}.stiffness_npm);
}

/// v0/ω_n: what an undamped gear would add to the static compression at v0.
double dynamic_bound_m(double v_mps) {
  const QuadrotorParameters p;
  const LandingGear gear{LandingGearOptions{}};
  return v_mps * std::sqrt(p.mass_kg / gear.total_stiffness_npm());
}

TEST(Touchdown, ThirtyCentimetresPerSecondStaysWellInsideTheImuRange) {
  const Landing r = land(0.3, 0.0, 0.4);
  EXPECT_NEAR(r.touchdown_mps, 0.3, 0.01);
  // Rotors (~1 g) + the gear's damper 4c·v0/m ≈ 1.7 g at first contact.
  EXPECT_LT(r.peak_f_mps2, 5.0 * kGravity_mps2);
  EXPECT_GT(r.peak_f_mps2, 2.0 * kGravity_mps2);  // a real deceleration, not a rigid stop's spike
  EXPECT_LT(r.peak_f_mps2, kAdisAccelRange_mps2);
  EXPECT_LT(r.peak_omega_radps, 100.0 * kDeg);
  EXPECT_LT(r.peak_omega_radps, kAdisGyroRange_radps);
  // A few g for some milliseconds, not one tick.
  EXPECT_GT(r.above_1p5g_s, 0.010);
  EXPECT_LT(r.above_1p5g_s, 0.100);
  const double ds = static_compression_m();
  EXPECT_LT(r.max_penetration_m, ds + dynamic_bound_m(0.3));
  EXPECT_LT(r.final_tilt_rad, 1e-9);
  EXPECT_EQ(r.touchdowns, 1u);
  EXPECT_EQ(r.lift_offs, 0u);
  RecordProperty("peak_f_mg", int(1e3 * r.peak_f_mps2 / kGravity_mps2));
  RecordProperty("above_1p5g_ms", int(1e3 * r.above_1p5g_s));
  RecordProperty("max_penetration_um", int(1e6 * r.max_penetration_m));
}

TEST(Touchdown, TwoDegreesTiltedRightsItselfInsideTheImuRange) {
  const Landing r = land(0.3, 2.0 * kDeg, 0.0);
  EXPECT_NEAR(r.touchdown_mps, 0.3, 0.01);
  EXPECT_LT(r.peak_f_mps2, 5.0 * kGravity_mps2);
  EXPECT_LT(r.peak_omega_radps, 100.0 * kDeg);
  EXPECT_GT(r.peak_omega_radps, 10.0 * kDeg);  // the feet do turn it
  // Two feet first: they carry the whole impact for a while.
  const double ds = static_compression_m();
  EXPECT_GT(r.max_penetration_m, ds);
  EXPECT_LT(r.max_penetration_m, ds + dynamic_bound_m(0.3));
  EXPECT_LT(r.final_tilt_rad, 1e-6);  // rests level on its four feet
  EXPECT_EQ(r.touchdowns, 1u);        // rocking onto the other feet is no new touchdown
  EXPECT_EQ(r.lift_offs, 0u);
  RecordProperty("peak_f_mg", int(1e3 * r.peak_f_mps2 / kGravity_mps2));
  RecordProperty("peak_omega_mdegps", int(1e3 * r.peak_omega_radps / kDeg));
  RecordProperty("max_penetration_um", int(1e6 * r.max_penetration_m));
}

TEST(Touchdown, FiveDegreesTiltedStaysInsideTheImuRange) {
  const Landing r = land(0.3, 5.0 * kDeg, 0.0);
  EXPECT_LT(r.peak_f_mps2, 5.0 * kGravity_mps2);
  EXPECT_LT(r.peak_omega_radps, kAdisGyroRange_radps);
  EXPECT_LT(r.final_tilt_rad, 1e-6);
  RecordProperty("peak_f_mg", int(1e3 * r.peak_f_mps2 / kGravity_mps2));
  RecordProperty("peak_omega_mdegps", int(1e3 * r.peak_omega_radps / kDeg));
}

TEST(Touchdown, OnGroundFollowsTheFeetAndCountsOnlyRealLiftOffs) {
  // A hard drop bounces: every transition of on_ground() is a touchdown or a
  // lift-off, and on_ground() is "some foot below the plane".
  SimulatedQuadrotorOptions o = test::airborne_options(1.5);
  o.initial_rotor_hover_fraction = 0.0;
  SimulatedQuadrotor q(o, 1);
  std::uint32_t downs = 0, ups = 0;
  bool was = q.on_ground();
  for (int k = 0; k < 3'000; ++k) {
    q.step(command(0.0, 0.0, 0.0, 0.0));
    const GearContact& c = q.ground().contact();
    ASSERT_EQ(q.on_ground(), c.max_penetration_m() > 0.0) << k;
    ASSERT_EQ(q.on_ground(), c.feet_in_contact > 0) << k;
    if (q.on_ground() && !was) ++downs;
    if (!q.on_ground() && was) ++ups;
    was = q.on_ground();
  }
  EXPECT_EQ(q.touchdowns(), downs);
  EXPECT_EQ(q.lift_offs(), ups);
  EXPECT_GE(downs, 2u);  // 5.4 m/s: it does leave the ground once
  EXPECT_EQ(q.ground().phase(), ContactPhase::kResting);
}

TEST(Touchdown, AGearTooStiffForTheTickIsSoftenedToFitIt) {
  SimulatedQuadrotorOptions o = test::airborne_options(0.3);
  o.initial_rotor_hover_fraction = 0.0;
  o.ground.gear.stiffness_npm *= 100.0;  // 10× every rate: 2 per tick
  o.ground.gear.damping_nspm *= 10.0;
  o.ground.gear.tangential_stiffness_npm *= 100.0;
  o.ground.gear.tangential_damping_nspm *= 10.0;
  EXPECT_FALSE(GroundContact::valid_for(o.ground, o.vehicle, o.dt_ns));
  SimulatedQuadrotor q(o, 1);
  EXPECT_FALSE(q.options_valid());
  const LandingGearOptions& g = q.ground().gear().options();
  const double rate_dt = GroundContact::fastest_rate_per_s(g, q.parameters()) * 1e-3;
  EXPECT_LE(rate_dt, GroundContact::kMaxRateTimesDt);
  EXPECT_GT(rate_dt, 0.99 * GroundContact::kMaxRateTimesDt);
  // Damping ratios kept: c / √k scaled alike.
  EXPECT_NEAR(g.damping_nspm / std::sqrt(g.stiffness_npm),
              o.ground.gear.damping_nspm / std::sqrt(o.ground.gear.stiffness_npm), 1e-12);
  for (int k = 0; k < 3'000; ++k) q.step(command(0.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(q.ground().phase(), ContactPhase::kResting);
  EXPECT_NEAR(q.state().p_nav_body_m.z(), 0.0, 1e-9);

  // The default gear fits 1 ms (0.2 per tick) but not 5 ms.
  EXPECT_TRUE(GroundContact::valid_for(GroundContactOptions{}, QuadrotorParameters{}, 1'000'000));
  EXPECT_FALSE(GroundContact::valid_for(GroundContactOptions{}, QuadrotorParameters{}, 5'000'000));
  SimulatedQuadrotorOptions slow = test::airborne_options(0.3);
  slow.initial_rotor_hover_fraction = 0.0;
  slow.dt_ns = 5'000'000;
  SimulatedQuadrotor s(slow, 1);
  EXPECT_FALSE(s.options_valid());
  EXPECT_EQ(s.dt_ns(), 5'000'000);
  for (int k = 0; k < 1'000; ++k) s.step(command(0.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(s.ground().phase(), ContactPhase::kResting);
  EXPECT_NEAR(s.state().p_nav_body_m.z(), 0.0, 1e-9);
  EXPECT_GT(s.state().p_nav_body_m.z() - s.ground().plane_z_m(), 0.0);
}

}  // namespace
}  // namespace navbox::sim
