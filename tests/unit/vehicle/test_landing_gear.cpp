// The landing gear's force law at one instant (landing_gear.hpp): the
// spring-damper normal force that never pulls, friction that sticks below
// μ F_n and slides at it (dragging its anchor), the torques of the foot
// forces, feet off the ground, and option validity.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/vehicle/landing_gear.hpp"

namespace navbox::sim {
namespace {

constexpr double kPlane_m = 0.0;

/// Level body with its feet `depth_m` below the plane (h above it otherwise).
GearBodyState level_at_depth(const LandingGear& gear, double depth_m) {
  GearBodyState b;
  b.p_nav_m = Eigen::Vector3d(0.3, -0.2, kPlane_m + gear.options().gear_height_m - depth_m);
  return b;
}

TEST(LandingGear, FeetSitUnderTheArmsBelowTheBodyOrigin) {
  const LandingGear gear{LandingGearOptions{}};
  const double a = gear.options().foot_offset_m, h = gear.options().gear_height_m;
  EXPECT_EQ(gear.foot_body_m(0), Eigen::Vector3d(a, a, -h));    // front-left
  EXPECT_EQ(gear.foot_body_m(1), Eigen::Vector3d(-a, a, -h));   // rear-left
  EXPECT_EQ(gear.foot_body_m(2), Eigen::Vector3d(-a, -a, -h));  // rear-right
  EXPECT_EQ(gear.foot_body_m(3), Eigen::Vector3d(a, -a, -h));   // front-right
  EXPECT_DOUBLE_EQ(gear.total_stiffness_npm(), 4.0 * gear.options().stiffness_npm);
}

TEST(LandingGear, NormalForceIsSpringPlusDamperAndNeverPulls) {
  const LandingGearOptions o;
  const LandingGear gear(o);
  const double depth = 4e-3;
  GearBodyState b = level_at_depth(gear, depth);
  GearContact c = gear.evaluate(b, kPlane_m, FootAnchors{});
  EXPECT_EQ(c.feet_in_contact, 4);
  for (int i = 0; i < kFeet; ++i) {
    EXPECT_NEAR(c.penetration_m[std::size_t(i)], depth, 1e-15);
    EXPECT_NEAR(c.foot_force_nav_n[std::size_t(i)].z(), o.stiffness_npm * depth, 1e-12);
    EXPECT_TRUE(c.anchors.set[std::size_t(i)]);  // anchored where it touched
  }
  EXPECT_NEAR(c.force_body_n.z(), 4.0 * o.stiffness_npm * depth, 1e-12);
  EXPECT_LT(c.force_body_n.head<2>().norm(), 1e-12);
  EXPECT_LT(c.torque_body_nm.norm(), 1e-12);  // symmetric

  // Compressing at 0.2 m/s adds c·δ̇ per foot.
  b.v_nav_mps = Eigen::Vector3d(0.0, 0.0, -0.2);
  c = gear.evaluate(b, kPlane_m, FootAnchors{});
  EXPECT_NEAR(c.force_body_n.z(), 4.0 * (o.stiffness_npm * depth + o.damping_nspm * 0.2), 1e-12);

  // Extending faster than k δ / c: the damper would pull; the ground does not.
  b.v_nav_mps = Eigen::Vector3d(0.0, 0.0, 1.1 * o.stiffness_npm * depth / o.damping_nspm);
  c = gear.evaluate(b, kPlane_m, FootAnchors{});
  EXPECT_EQ(c.feet_in_contact, 4);
  EXPECT_EQ(c.force_body_n, Eigen::Vector3d::Zero());
}

TEST(LandingGear, FrictionSticksBelowTheCapAndSlidesAtIt) {
  const LandingGearOptions o;
  const LandingGear gear(o);
  const double depth = 5e-3;
  const GearBodyState rest = level_at_depth(gear, depth);
  const FootAnchors anchors = gear.evaluate(rest, kPlane_m, FootAnchors{}).anchors;
  const double normal = o.stiffness_npm * depth;       // per foot
  const double cap = o.friction_coefficient * normal;  // per foot

  // Displaced by half the stick range: the spring pulls it back, exactly.
  GearBodyState b = rest;
  const double x = 0.5 * cap / o.tangential_stiffness_npm;
  b.p_nav_m.x() += x;
  GearContact c = gear.evaluate(b, kPlane_m, anchors);
  for (int i = 0; i < kFeet; ++i) {
    EXPECT_NEAR(c.foot_force_nav_n[std::size_t(i)].x(), -o.tangential_stiffness_npm * x, 1e-12);
    EXPECT_NEAR(c.anchors.xy_nav_m[std::size_t(i)].x(), anchors.xy_nav_m[std::size_t(i)].x(), 0.0);
  }
  // Moving sideways adds the viscous part −c_t v (still under the cap).
  b.v_nav_mps = Eigen::Vector3d(0.0, 0.3 * cap / o.tangential_damping_nspm, 0.0);
  c = gear.evaluate(b, kPlane_m, anchors);
  EXPECT_NEAR(c.force_body_n.y(), -4.0 * 0.3 * cap, 1e-12);

  // Pushed beyond the stick range: μ F_n along the stick force, the anchor
  // dragged to where the spring alone gives it.
  b = rest;
  b.p_nav_m.x() += 3.0 * cap / o.tangential_stiffness_npm;
  c = gear.evaluate(b, kPlane_m, anchors);
  for (int i = 0; i < kFeet; ++i) {
    const auto k = std::size_t(i);
    EXPECT_NEAR(c.foot_force_nav_n[k].x(), -cap, 1e-12);
    EXPECT_NEAR(c.foot_force_nav_n[k].y(), 0.0, 1e-12);
    const Eigen::Vector3d foot = b.p_nav_m + gear.foot_body_m(i);
    EXPECT_NEAR(c.anchors.xy_nav_m[k].x(), foot.x() - cap / o.tangential_stiffness_npm, 1e-12);
  }
  // Sliding along y, no spring load: the viscous force is capped too.
  b = rest;
  b.v_nav_mps = Eigen::Vector3d(0.0, 1.0, 0.0);
  c = gear.evaluate(b, kPlane_m, anchors);
  EXPECT_NEAR(c.force_body_n.y(), -4.0 * cap, 1e-12);
  EXPECT_NEAR(c.force_body_n.x(), 0.0, 1e-12);
}

TEST(LandingGear, OneFootDownTurnsTheBodyWithItsLever) {
  const LandingGearOptions o;
  const LandingGear gear(o);
  // Rolled right (+φ about x lowers the right side, y < 0): only the right
  // feet touch, and their torque rolls it back (−x).
  const double roll = 0.05;
  GearBodyState b;
  b.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d right_foot_nav = b.q_nav_body * gear.foot_body_m(2);
  b.p_nav_m = Eigen::Vector3d(0.0, 0.0, kPlane_m - right_foot_nav.z() - 2e-3);
  const GearContact c = gear.evaluate(b, kPlane_m, FootAnchors{});
  EXPECT_EQ(c.feet_in_contact, 2);
  EXPECT_GT(c.penetration_m[2], 0.0);
  EXPECT_GT(c.penetration_m[3], 0.0);
  EXPECT_LT(c.penetration_m[0], 0.0);
  EXPECT_LT(c.penetration_m[1], 0.0);
  EXPECT_LT(c.torque_body_nm.x(), 0.0);
  EXPECT_NEAR(c.penetration_m[2], 2e-3, 1e-15);
  // τ = Σ r × (Cᵀ F), F vertical in N.
  Eigen::Vector3d tau = Eigen::Vector3d::Zero();
  for (int i = 0; i < kFeet; ++i) {
    tau += gear.foot_body_m(i).cross(b.q_nav_body.conjugate() * c.foot_force_nav_n[std::size_t(i)]);
  }
  EXPECT_LT((tau - c.torque_body_nm).norm(), 1e-12);
  EXPECT_NEAR(
      c.torque_body_nm.x(),
      (gear.foot_body_m(2).y() * std::cos(roll) - gear.foot_body_m(2).z() * std::sin(roll)) *
          (c.foot_force_nav_n[2].z() + c.foot_force_nav_n[3].z()),
      1e-9);
}

TEST(LandingGear, FeetAboveTheGroundCarryNothingAndForgetTheirAnchors) {
  const LandingGear gear{LandingGearOptions{}};
  FootAnchors anchors;
  anchors.set.fill(true);
  const GearContact c = gear.evaluate(level_at_depth(gear, -1e-3), kPlane_m, anchors);
  EXPECT_EQ(c.feet_in_contact, 0);
  EXPECT_NEAR(c.max_penetration_m(), -1e-3, 1e-15);
  EXPECT_EQ(c.force_body_n, Eigen::Vector3d::Zero());
  EXPECT_EQ(c.torque_body_nm, Eigen::Vector3d::Zero());
  for (bool s : c.anchors.set) EXPECT_FALSE(s);
}

TEST(LandingGear, OptionsAreChecked) {
  EXPECT_TRUE(LandingGearOptions{}.valid());
  const auto with = [](auto change) {
    LandingGearOptions o;
    change(o);
    return o.valid();
  };
  EXPECT_FALSE(with([](LandingGearOptions& o) { o.stiffness_npm = 0.0; }));
  EXPECT_FALSE(with([](LandingGearOptions& o) { o.damping_nspm = -1.0; }));
  EXPECT_FALSE(with([](LandingGearOptions& o) { o.friction_coefficient = std::nan(""); }));
  EXPECT_FALSE(with([](LandingGearOptions& o) { o.gear_height_m = -0.1; }));
  EXPECT_FALSE(with([](LandingGearOptions& o) { o.foot_offset_m = INFINITY; }));
  EXPECT_FALSE(with([](LandingGearOptions& o) { o.tangential_stiffness_npm = 0.0; }));
  EXPECT_TRUE(with([](LandingGearOptions& o) { o.damping_nspm = 0.0; }));
}

}  // namespace
}  // namespace navbox::sim
