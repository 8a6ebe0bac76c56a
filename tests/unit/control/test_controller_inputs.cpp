// The position controller's single-period behaviour: eq. 50's force at the
// first period, the yaw P-controller and its wrap, the held safe command on
// non-finite input or bad dt, the refusal of invalid gains, the exact
// discrete observer step.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "rt_core/control/force_to_attitude.hpp"
#include "rt_core/control/position_controller.hpp"

namespace navbox::control {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

EstimateSample level_at(const Eigen::Vector3d& p, double yaw = 0.0) {
  EstimateSample e;
  e.p_nav_m = p;
  e.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return e;
}

TEST(ControllerInputs, FirstPeriodForceIsEq50WithGravityCompensated) {
  const PositionControllerGains g;
  PositionController c(VehicleParameters{}, g);
  EstimateSample e = level_at({0.1, -0.05, 0.02});
  e.v_nav_mps = Eigen::Vector3d(0.05, 0.02, -0.01);
  ReferenceSample r;
  r.a_nav_mps2 = Eigen::Vector3d(0.2, 0.1, -0.1);
  c.update(e, r, 0.01, true);
  const double m = 1.7;
  const Eigen::Vector3d expected =
      m * (r.a_nav_mps2 - g.kd_per_s * e.v_nav_mps - g.kp_per_s2 * e.p_nav_m) +
      Eigen::Vector3d(0.0, 0.0, m * kGravity_mps2);
  EXPECT_LT((c.diagnostics().force_nav_n - expected).norm(), 1e-12);
  EXPECT_FALSE(c.diagnostics().saturated_accel);
  EXPECT_FALSE(c.diagnostics().saturated_tilt);
  EXPECT_FALSE(c.diagnostics().saturated_thrust);
}

TEST(ControllerInputs, ObserverStepIsTheExactDiscretization) {
  PositionControllerGains g;
  g.disturbance_time_constant_s = 0.25;
  PositionController c(VehicleParameters{}, g);
  EstimateSample e = level_at(Eigen::Vector3d::Zero());
  const ReferenceSample r;
  c.update(e, r, 0.01, true);  // hover: f0 = 0, no observer step yet (no applied force)
  EXPECT_EQ(c.disturbance_estimate_n().norm(), 0.0);
  e.a_nav_mps2 = Eigen::Vector3d(1.0, -2.0, 0.5);
  c.update(e, r, 0.01, true);
  const double gain = 1.0 - std::exp(-0.01 / 0.25);
  const Eigen::Vector3d expected = gain * 1.7 * e.a_nav_mps2;  // pseudo = m a - f0, f0 = 0
  EXPECT_LT((c.disturbance_estimate_n() - expected).norm(), 1e-12);
}

TEST(ControllerInputs, YawRateIsProportionalOnTheWrappedError) {
  const PositionControllerGains g;
  PositionController c(VehicleParameters{}, g);
  ReferenceSample r;
  // Across the +-pi seam: 3.1 -> -3.1 is +0.083 rad, not -6.2.
  r.yaw_rad = -3.1;
  AttitudeThrustCommand u = c.update(level_at(Eigen::Vector3d::Zero(), 3.1), r, 0.01, true);
  EXPECT_NEAR(u.yaw_rate_radps, g.yaw_gain_per_s * (2.0 * std::numbers::pi - 6.2), 1e-12);
  EXPECT_FALSE(c.diagnostics().saturated_yaw_rate);
  r.yaw_rad = 0.2;
  u = c.update(level_at(Eigen::Vector3d::Zero(), 0.0), r, 0.01, true);
  EXPECT_NEAR(u.yaw_rate_radps, g.yaw_gain_per_s * 0.2, 1e-12);
  // Saturated.
  r.yaw_rad = -2.0;
  u = c.update(level_at(Eigen::Vector3d::Zero(), 0.5), r, 0.01, true);
  EXPECT_EQ(u.yaw_rate_radps, -g.max_yaw_rate_radps);
  EXPECT_TRUE(c.diagnostics().saturated_yaw_rate);
}

TEST(ControllerInputs, NonFiniteInputGivesTheHeldSafeCommand) {
  PositionController c(VehicleParameters{}, PositionControllerGains{});
  const ReferenceSample r;
  // No command yet: level hover thrust.
  EstimateSample bad = level_at(Eigen::Vector3d::Zero());
  bad.p_nav_m.x() = kNan;
  AttitudeThrustCommand u = c.update(bad, r, 0.01, true);
  EXPECT_EQ(u.roll_rad, 0.0);
  EXPECT_EQ(u.pitch_rad, 0.0);
  EXPECT_EQ(u.yaw_rate_radps, 0.0);
  EXPECT_DOUBLE_EQ(u.thrust_fraction, VehicleParameters{}.hover_fraction());
  EXPECT_TRUE(c.diagnostics().held);
  EXPECT_EQ(c.counters().rejected_inputs, 1u);

  // After a good command: that command again, yaw rate zeroed; the observer
  // and the integrators do not move.
  ReferenceSample r_good;
  r_good.p_nav_m = Eigen::Vector3d(0.3, 0.1, 0.0);
  r_good.yaw_rad = 0.4;
  EstimateSample good = level_at(Eigen::Vector3d::Zero());
  good.a_nav_mps2 = Eigen::Vector3d(0.1, 0.0, 0.0);
  c.update(good, r_good, 0.01, true);
  const AttitudeThrustCommand last = c.update(good, r_good, 0.01, true);
  EXPECT_FALSE(c.diagnostics().held);
  ASSERT_NE(last.yaw_rate_radps, 0.0);
  const Eigen::Vector3d h = c.disturbance_estimate_n();
  const Eigen::Vector2d i = c.attitude_integral_rad();

  int n = 1;
  auto expect_held = [&](const AttitudeThrustCommand& held) {
    ++n;
    EXPECT_EQ(held.roll_rad, last.roll_rad);
    EXPECT_EQ(held.pitch_rad, last.pitch_rad);
    EXPECT_EQ(held.thrust_fraction, last.thrust_fraction);
    EXPECT_EQ(held.yaw_rate_radps, 0.0);
    EXPECT_TRUE(std::isfinite(held.roll_rad) && std::isfinite(held.thrust_fraction));
    EXPECT_EQ(c.counters().rejected_inputs, std::uint64_t(n));
  };
  bad = good;
  bad.v_nav_mps.z() = kInf;
  expect_held(c.update(bad, r_good, 0.01, true));
  bad = good;
  bad.a_nav_mps2.y() = kNan;
  expect_held(c.update(bad, r_good, 0.01, true));
  bad = good;
  bad.q_nav_body.coeffs().setZero();
  expect_held(c.update(bad, r_good, 0.01, true));
  bad = good;
  bad.q_nav_body.w() = kNan;
  expect_held(c.update(bad, r_good, 0.01, true));
  ReferenceSample r_bad = r_good;
  r_bad.a_nav_mps2.x() = kNan;
  expect_held(c.update(good, r_bad, 0.01, true));
  r_bad = r_good;
  r_bad.yaw_rad = kInf;
  expect_held(c.update(good, r_bad, 0.01, true));
  expect_held(c.update(good, r_good, 0.0, true));
  expect_held(c.update(good, r_good, -0.01, true));
  expect_held(c.update(good, r_good, kNan, true));
  EXPECT_EQ(c.disturbance_estimate_n(), h);
  EXPECT_EQ(c.attitude_integral_rad(), i);

  // Good input again: a computed command.
  c.update(good, r_good, 0.01, true);
  EXPECT_FALSE(c.diagnostics().held);
}

TEST(ControllerInputs, InvalidGainsAreRefusedAndDefaultsUsed) {
  auto refused = [](PositionControllerGains g) {
    return PositionController(VehicleParameters{}, g).configuration_refused();
  };
  PositionControllerGains g;
  EXPECT_FALSE(refused(g));
  g.kp_per_s2 = -1.0;
  EXPECT_TRUE(refused(g));
  g = {};
  g.max_tilt_rad = 1.6;
  EXPECT_TRUE(refused(g));
  g = {};
  g.min_thrust_fraction = 0.95;
  EXPECT_TRUE(refused(g));
  g = {};
  g.max_thrust_fraction = 0.45;  // cannot hover (hover 0.5)
  EXPECT_TRUE(refused(g));
  g = {};
  g.disturbance_time_constant_s = kNan;
  EXPECT_TRUE(refused(g));
  VehicleParameters v;
  v.mass_kg = 0.0;
  PositionController c(v, PositionControllerGains{});
  EXPECT_TRUE(c.configuration_refused());
  EXPECT_EQ(c.vehicle().mass_kg, VehicleParameters{}.mass_kg);

  PositionController ok(VehicleParameters{}, PositionControllerGains{});
  g = {};
  g.kd_per_s = kInf;
  EXPECT_FALSE(ok.set_gains(g));
  EXPECT_EQ(ok.gains().kd_per_s, PositionControllerGains{}.kd_per_s);
  g = {};
  g.kp_per_s2 = 9.0;
  EXPECT_TRUE(ok.set_gains(g));
  EXPECT_EQ(ok.gains().kp_per_s2, 9.0);
}

}  // namespace
}  // namespace navbox::control
