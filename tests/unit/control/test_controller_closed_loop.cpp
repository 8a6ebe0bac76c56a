// The position controller (eq. 50) in closed loop on a point mass whose force
// follows the autopilot command through a first-order lag (the attitude loop
// and the motors, ~12 rad/s), simulated at 1 kHz under the 100 Hz controller:
// the observer removes the steady error of a constant disturbance that PD
// alone leaves (d / K_P); the limits hold; the observer does not wind up in a
// long saturation and recovers quickly from its norm limit; the roll/pitch
// integrators take out the autopilot's own attitude error; nothing integrates
// while the loop is open.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rt_core/control/force_to_attitude.hpp"
#include "rt_core/control/position_controller.hpp"

namespace navbox::control {
namespace {

constexpr double kDt = 0.01;
constexpr int kSubsteps = 10;

/// m x_dd = F + m g_nav + m d, F following the commanded thrust vector with a
/// first-order lag; the autopilot adds roll_offset_rad to every roll command
/// (its own attitude estimate differs from the fusion's).
struct LaggedPointMass {
  VehicleParameters vehicle{};
  double lag_s = 0.08;
  double roll_offset_rad = 0.0;
  Eigen::Vector3d disturbance_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_nav_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_nav_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_nav_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_nav_n{0.0, 0.0, 1.7 * kGravity_mps2};
  double yaw_rad = 0.0;

  void step(const AttitudeThrustCommand& u) {
    const double h = kDt / kSubsteps;
    const double decay = std::exp(-h / lag_s);
    for (int i = 0; i < kSubsteps; ++i) {
      const Eigen::Vector3d target =
          u.thrust_fraction * vehicle.max_thrust_n *
          (rotation_zyx({u.roll_rad + roll_offset_rad, u.pitch_rad, yaw_rad}) *
           Eigen::Vector3d::UnitZ());
      force_nav_n = target + decay * (force_nav_n - target);
      a_nav_mps2 = force_nav_n / vehicle.mass_kg + Eigen::Vector3d(0.0, 0.0, -kGravity_mps2) +
                   disturbance_mps2;
      v_nav_mps += h * a_nav_mps2;
      p_nav_m += h * v_nav_mps;
      yaw_rad = wrap_pi(yaw_rad + h * u.yaw_rate_radps);
    }
  }

  /// The fusion's estimate: the true state; the attitude is the one whose
  /// thrust axis is along the actual force.
  [[nodiscard]] EstimateSample estimate() const {
    EstimateSample e;
    e.p_nav_m = p_nav_m;
    e.v_nav_mps = v_nav_mps;
    e.a_nav_mps2 = a_nav_mps2;
    const AttitudeFromForce a = attitude_from_force(force_nav_n, yaw_rad);
    e.q_nav_body = Eigen::Quaterniond(rotation_zyx({a.roll_rad, a.pitch_rad, yaw_rad}));
    return e;
  }
};

ReferenceSample step_reference(const Eigen::Vector3d& p, double yaw = 0.0) {
  ReferenceSample r;
  r.p_nav_m = p;
  r.yaw_rad = yaw;
  return r;
}

struct RunStats {
  double max_tilt_rad = 0.0;
  double min_thrust = 1.0, max_thrust = 0.0;
  double max_disturbance_n = 0.0;
  int saturated_periods = 0;
};

RunStats fly(PositionController& c, LaggedPointMass& plant, const ReferenceSample& r, int periods,
             bool enabled = true) {
  RunStats s;
  for (int k = 0; k < periods; ++k) {
    const AttitudeThrustCommand u = c.update(plant.estimate(), r, kDt, enabled);
    s.max_tilt_rad = std::max(s.max_tilt_rad, tilt_of(u.roll_rad, u.pitch_rad));
    s.min_thrust = std::min(s.min_thrust, u.thrust_fraction);
    s.max_thrust = std::max(s.max_thrust, u.thrust_fraction);
    s.max_disturbance_n = std::max(s.max_disturbance_n, c.disturbance_estimate_n().norm());
    const auto& d = c.diagnostics();
    if (d.saturated_accel || d.saturated_tilt || d.saturated_thrust) ++s.saturated_periods;
    plant.step(u);
  }
  return s;
}

TEST(ControllerClosedLoop, ObserverRemovesSteadyErrorOfConstantDisturbance) {
  PositionController c(VehicleParameters{}, PositionControllerGains{});
  ASSERT_FALSE(c.configuration_refused());
  LaggedPointMass plant;
  plant.disturbance_mps2 = Eigen::Vector3d(2.0, 0.0, 0.0);
  const Eigen::Vector3d goal(1.0, -0.5, 0.8);
  fly(c, plant, step_reference(goal), 2000);
  EXPECT_LT((plant.p_nav_m - goal).norm(), 1e-3);
  EXPECT_LT(plant.v_nav_mps.norm(), 1e-3);
  // The estimate is the disturbance force m d.
  EXPECT_NEAR(c.disturbance_estimate_n().x(), 1.7 * 2.0, 1e-2);
  EXPECT_NEAR(c.disturbance_estimate_n().y(), 0.0, 1e-2);
  EXPECT_NEAR(c.disturbance_estimate_n().z(), 0.0, 1e-2);

  // The same along z (the thrust carries it).
  PositionController cz(VehicleParameters{}, PositionControllerGains{});
  LaggedPointMass pz;
  pz.disturbance_mps2 = Eigen::Vector3d(0.0, 0.0, -2.0);
  fly(cz, pz, step_reference(goal), 2000);
  EXPECT_LT((pz.p_nav_m - goal).norm(), 1e-3);
}

TEST(ControllerClosedLoop, WithoutObserverTheDisturbanceLeavesError_dOverKp) {
  PositionControllerGains g;
  g.observer_enabled = false;
  PositionController c(VehicleParameters{}, g);
  LaggedPointMass plant;
  plant.disturbance_mps2 = Eigen::Vector3d(2.0, 0.0, 0.0);
  const Eigen::Vector3d goal(1.0, -0.5, 0.8);
  fly(c, plant, step_reference(goal), 2000);
  // PD alone: K_P e = d in steady state.
  EXPECT_NEAR(plant.p_nav_m.x() - goal.x(), 2.0 / g.kp_per_s2, 1e-3);
  EXPECT_NEAR(plant.p_nav_m.y() - goal.y(), 0.0, 1e-3);
  EXPECT_NEAR(plant.p_nav_m.z() - goal.z(), 0.0, 1e-3);
  EXPECT_EQ(c.disturbance_estimate_n().norm(), 0.0);
}

TEST(ControllerClosedLoop, StepResponseIsWellDampedWithObserver) {
  PositionController c(VehicleParameters{}, PositionControllerGains{});
  LaggedPointMass plant;
  const Eigen::Vector3d goal(0.5, 0.0, 0.0);  // small: no saturation
  double max_x = 0.0;
  double t_within_5pct = -1.0;
  for (int k = 0; k < 1000; ++k) {
    const AttitudeThrustCommand u = c.update(plant.estimate(), step_reference(goal), kDt, true);
    plant.step(u);
    max_x = std::max(max_x, plant.p_nav_m.x());
    if (std::abs(plant.p_nav_m.x() - goal.x()) > 0.05 * goal.x())
      t_within_5pct = -1.0;
    else if (t_within_5pct < 0.0)
      t_within_5pct = (k + 1) * kDt;
  }
  const double overshoot = (max_x - goal.x()) / goal.x();
  RecordProperty("overshoot_percent", std::to_string(100.0 * overshoot));
  RecordProperty("settling_5pct_s", std::to_string(t_within_5pct));
  EXPECT_LT(overshoot, 0.15);
  EXPECT_GT(t_within_5pct, 0.5);  // not instantaneous: the loop is really closed
  EXPECT_LT(t_within_5pct, 3.0);
}

TEST(ControllerClosedLoop, TiltAndThrustStayWithinLimitsOnLargeSteps) {
  // Acceleration and error limits wide open, so that the tilt and thrust
  // limits are the ones that bind; the autopilot's roll error makes the
  // integrators push the sent attitude against the limit too.
  PositionControllerGains g;
  g.max_accel_horizontal_mps2 = 12.0;
  g.max_accel_vertical_mps2 = 12.0;
  g.max_position_error_m = 1e3;
  for (int trial = 0; trial < 8; ++trial) {
    PositionController c(VehicleParameters{}, g);
    ASSERT_FALSE(c.configuration_refused());
    LaggedPointMass plant;
    plant.roll_offset_rad = (trial % 3 - 1) * 0.08;
    const double a = 0.8 * trial;
    const Eigen::Vector3d goal(20.0 * std::cos(a), 20.0 * std::sin(a), (trial % 2 ? 15.0 : -15.0));
    plant.disturbance_mps2 = Eigen::Vector3d(3.0 * std::sin(a), -3.0, 1.5 * std::cos(a));
    const RunStats s = fly(c, plant, step_reference(goal), 1500);
    EXPECT_LE(s.max_tilt_rad, g.max_tilt_rad + 1e-12);
    EXPECT_GE(s.min_thrust, g.min_thrust_fraction);
    EXPECT_LE(s.max_thrust, g.max_thrust_fraction);
    EXPECT_GT(s.saturated_periods, 100);  // the limits were really exercised
    EXPECT_NEAR(s.max_tilt_rad, g.max_tilt_rad, 1e-9);
    EXPECT_EQ(s.max_thrust, g.max_thrust_fraction);
  }
}

TEST(ControllerClosedLoop, ObserverDoesNotWindUpInLongSaturation) {
  // No position-error limit: a 30 m step keeps acceleration and tilt
  // saturated for seconds. The observer, fed with the applied force, sees no
  // disturbance (only the force lag), and the flight is the same as without
  // the observer; an observer fed with the unsaturated force would take the
  // whole saturation for a disturbance.
  PositionControllerGains g;
  g.max_position_error_m = 1e3;
  PositionControllerGains g_off = g;
  g_off.observer_enabled = false;
  PositionController c(VehicleParameters{}, g);
  PositionController c_off(VehicleParameters{}, g_off);
  LaggedPointMass plant, plant_off;
  const Eigen::Vector3d goal(30.0, 0.0, 10.0);
  double max_x = 0.0, max_x_off = 0.0;
  RunStats total;
  for (int k = 0; k < 4000; ++k) {
    const RunStats s = fly(c, plant, step_reference(goal), 1);
    fly(c_off, plant_off, step_reference(goal), 1);
    total.saturated_periods += s.saturated_periods;
    total.max_disturbance_n = std::max(total.max_disturbance_n, s.max_disturbance_n);
    max_x = std::max(max_x, plant.p_nav_m.x());
    max_x_off = std::max(max_x_off, plant_off.p_nav_m.x());
  }
  RecordProperty("max_disturbance_estimate_n", std::to_string(total.max_disturbance_n));
  RecordProperty("overshoot_m", std::to_string(max_x - goal.x()));
  EXPECT_GT(total.saturated_periods, 300);  // more than 3 s in saturation
  EXPECT_LT(total.max_disturbance_n, 3.0);  // the norm limit is 8 N
  EXPECT_LT(std::abs(max_x - max_x_off), 0.05 * goal.x());
  EXPECT_LT((plant.p_nav_m - goal).norm(), 1e-3);
}

TEST(ControllerClosedLoop, PositionErrorLimitApproachesFarReferenceWithoutOvershoot) {
  PositionController c(VehicleParameters{}, PositionControllerGains{});
  LaggedPointMass plant;
  const Eigen::Vector3d goal(30.0, 0.0, 10.0);
  double max_x = 0.0, max_speed = 0.0;
  for (int k = 0; k < 3000; ++k) {
    fly(c, plant, step_reference(goal), 1);
    max_x = std::max(max_x, plant.p_nav_m.x());
    max_speed = std::max(max_speed, plant.v_nav_mps.norm());
  }
  RecordProperty("overshoot_m", std::to_string(max_x - goal.x()));
  RecordProperty("max_speed_mps", std::to_string(max_speed));
  const PositionControllerGains g;
  EXPECT_LT(max_speed, 1.05 * g.kp_per_s2 / g.kd_per_s * g.max_position_error_m);
  EXPECT_LT(max_x - goal.x(), 0.05);
  EXPECT_LT((plant.p_nav_m - goal).norm(), 1e-3);
}

TEST(ControllerClosedLoop, ObserverNormLimitHoldsAndRecoversQuickly) {
  const PositionControllerGains g;
  PositionController c(VehicleParameters{}, g);
  LaggedPointMass plant;
  // 7 m/s^2 (11.9 N) is more than the observer may take (8 N) and more than
  // the horizontal authority (4 m/s^2): a long saturation.
  plant.disturbance_mps2 = Eigen::Vector3d(0.0, 7.0, 0.0);
  const ReferenceSample r = step_reference(Eigen::Vector3d::Zero());
  const RunStats pushed = fly(c, plant, r, 300);
  EXPECT_LE(pushed.max_disturbance_n, g.max_disturbance_n + 1e-9);
  EXPECT_TRUE(c.diagnostics().disturbance_limited);
  EXPECT_NEAR(c.disturbance_estimate_n().norm(), g.max_disturbance_n, 1e-9);
  plant.disturbance_mps2.setZero();
  int periods_to_recover = -1;
  for (int k = 0; k < 3000; ++k) {
    fly(c, plant, r, 1);
    if (periods_to_recover < 0 && c.disturbance_estimate_n().norm() < 0.1 * g.max_disturbance_n) {
      periods_to_recover = k + 1;
    }
  }
  RecordProperty("recovery_to_10pct_s", std::to_string(periods_to_recover * kDt));
  ASSERT_GT(periods_to_recover, 0);
  EXPECT_LT(periods_to_recover * kDt, 1.5);
  EXPECT_LT(plant.p_nav_m.norm(), 1e-2);  // and the vehicle came back
}

TEST(ControllerClosedLoop, AttitudeIntegratorsRemoveTheAutopilotsAttitudeError) {
  LaggedPointMass plant;
  plant.roll_offset_rad = 0.05;
  PositionController c(VehicleParameters{}, PositionControllerGains{});
  const Eigen::Vector3d goal(0.3, 0.2, 0.5);
  fly(c, plant, step_reference(goal), 2000);
  EXPECT_LT((plant.p_nav_m - goal).norm(), 1e-3);
  // Commanded attitude == estimated attitude; the integrator holds the offset.
  const EulerZyx est = euler_zyx(plant.estimate().q_nav_body.toRotationMatrix());
  EXPECT_NEAR(c.diagnostics().commanded_roll_rad, est.roll_rad, 1e-4);
  EXPECT_NEAR(c.attitude_integral_rad().x(), -0.05, 1e-3);
  EXPECT_LT(c.disturbance_estimate_n().norm(), 1e-2);

  // Without the integrators the observer still holds the position, but only
  // by taking the attitude error for a disturbance.
  PositionControllerGains no_i;
  no_i.attitude_integrator_gain_per_s = 0.0;
  PositionController c0(VehicleParameters{}, no_i);
  LaggedPointMass p0;
  p0.roll_offset_rad = 0.05;
  fly(c0, p0, step_reference(goal), 2000);
  EXPECT_LT((p0.p_nav_m - goal).norm(), 1e-3);
  EXPECT_GT(std::abs(c0.disturbance_estimate_n().y()), 0.5);  // ~ m g sin(0.05) = 0.83 N
  EXPECT_EQ(c0.attitude_integral_rad().norm(), 0.0);
}

TEST(ControllerClosedLoop, NothingIntegratesWhileTheLoopIsOpen) {
  LaggedPointMass plant;
  plant.roll_offset_rad = 0.05;
  plant.disturbance_mps2 = Eigen::Vector3d(1.0, -1.0, 0.5);
  PositionController c(VehicleParameters{}, PositionControllerGains{});
  const ReferenceSample r = step_reference(Eigen::Vector3d(0.2, 0.0, 0.3));
  fly(c, plant, r, 200, /*enabled=*/false);
  EXPECT_EQ(c.disturbance_estimate_n().norm(), 0.0);
  EXPECT_EQ(c.attitude_integral_rad().norm(), 0.0);

  // Closed for a while: both move; open again: both frozen exactly.
  fly(c, plant, r, 200, true);
  const Eigen::Vector3d h = c.disturbance_estimate_n();
  const Eigen::Vector2d i = c.attitude_integral_rad();
  EXPECT_GT(h.norm(), 0.5);
  EXPECT_GT(i.norm(), 1e-3);
  fly(c, plant, r, 200, false);
  EXPECT_EQ(c.disturbance_estimate_n(), h);
  EXPECT_EQ(c.attitude_integral_rad(), i);

  c.reset();
  EXPECT_EQ(c.disturbance_estimate_n().norm(), 0.0);
  EXPECT_EQ(c.attitude_integral_rad().norm(), 0.0);
}

TEST(ControllerClosedLoop, ReferenceSwitchLeavesTheCommandUnchanged) {
  // Two controllers fly the same vehicle; one sees everything in a frame
  // rotated by 0.8 rad about z and shifted (a yaw-only reference switch).
  LaggedPointMass plant;
  plant.disturbance_mps2 = Eigen::Vector3d(1.5, -0.5, 0.3);
  plant.roll_offset_rad = 0.02;
  PositionController a(VehicleParameters{}, PositionControllerGains{});
  PositionController b(VehicleParameters{}, PositionControllerGains{});
  const Eigen::Vector3d goal(1.0, 2.0, 0.5);
  for (int k = 0; k < 150; ++k) {
    const auto u = a.update(plant.estimate(), step_reference(goal, 0.3), kDt, true);
    b.update(plant.estimate(), step_reference(goal, 0.3), kDt, true);
    plant.step(u);
  }
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p_ref(3.0, -1.0, 0.2);
  ASSERT_TRUE(b.change_frame(r));
  EXPECT_LT((b.disturbance_estimate_n() - r.transpose() * a.disturbance_estimate_n()).norm(),
            1e-12);
  double max_diff = 0.0;
  for (int k = 0; k < 300; ++k) {
    const EstimateSample e = plant.estimate();
    EstimateSample e2 = e;
    e2.p_nav_m = r.transpose() * (e.p_nav_m - p_ref);
    e2.v_nav_mps = r.transpose() * e.v_nav_mps;
    e2.a_nav_mps2 = r.transpose() * e.a_nav_mps2;
    e2.q_nav_body = Eigen::Quaterniond(r.transpose()) * e.q_nav_body;
    ReferenceSample r2 = step_reference(r.transpose() * (goal - p_ref), wrap_pi(0.3 - 0.8));
    const auto ua = a.update(e, step_reference(goal, 0.3), kDt, true);
    const auto ub = b.update(e2, r2, kDt, true);
    max_diff = std::max({max_diff, std::abs(ua.roll_rad - ub.roll_rad),
                         std::abs(ua.pitch_rad - ub.pitch_rad),
                         std::abs(ua.yaw_rate_radps - ub.yaw_rate_radps),
                         std::abs(ua.thrust_fraction - ub.thrust_fraction)});
    plant.step(ua);
  }
  EXPECT_LT(max_diff, 1e-9);
  // A switch that tilts the frame is refused.
  const Eigen::Matrix3d tilted =
      Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d h = b.disturbance_estimate_n();
  EXPECT_FALSE(b.change_frame(tilted));
  EXPECT_EQ(b.disturbance_estimate_n(), h);
  EXPECT_EQ(b.counters().refused_frame_changes, 1u);
}

}  // namespace
}  // namespace navbox::control
