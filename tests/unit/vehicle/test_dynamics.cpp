// Translational dynamics: free fall at g minus quadratic drag, terminal
// velocity at a constant tilt, an external force step, full-thrust climb and
// motor saturation.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/vehicle/simulated_quadrotor.hpp"
#include "vehicle_test_util.hpp"

namespace navbox::sim {
namespace {

using test::airborne_options;
using test::command;
using test::euler_of;

TEST(Dynamics, FreeFallAcceleratesAtGMinusQuadraticDrag) {
  SimulatedQuadrotorOptions o = airborne_options(200.0);
  o.initial_rotor_hover_fraction = 0.0;
  SimulatedQuadrotor q(o, 1);
  const QuadrotorParameters& p = q.parameters();
  const TruthState& first = q.step(command(0.0, 0.0, 0.0, 0.0));
  EXPECT_NEAR(first.a_nav_body_mps2.z(), -kGravity_mps2, 1e-9);  // no drag at rest
  EXPECT_LT(first.f_body_mps2.norm(), 1e-9);                     // the IMU reads zero
  for (int k = 1; k < 3'000; ++k) q.step(command(0.0, 0.0, 0.0, 0.0));
  // v(t) = −v_t tanh(g t / v_t), v_t = √(2 m g / (ρ C_dA_z)).
  const double vt =
      std::sqrt(2.0 * p.mass_kg * kGravity_mps2 / (p.air_density_kgpm3 * p.body_drag_area_m2.z()));
  const double t = q.time_s();
  EXPECT_NEAR(q.state().v_nav_body_mps.z(), -vt * std::tanh(kGravity_mps2 * t / vt), 2e-3);
  // Drag is real: well short of the vacuum speed g·t, and not dominant yet.
  EXPECT_GT(q.state().v_nav_body_mps.z(), -0.7 * kGravity_mps2 * t);
  EXPECT_LT(q.state().v_nav_body_mps.z(), -0.5 * kGravity_mps2 * t);
  EXPECT_LT(q.state().v_nav_body_mps.head<2>().norm(), 1e-9);
}

/// Point mass with a fixed attitude and rotor thrust under the documented
/// drag laws (quadrotor_parameters.hpp), written out here and integrated to
/// steady state, independently of the vehicle's autopilot, motors,
/// aerodynamics code and ZOH propagation:
///   rotor drag −m d_r √(T/(m g)) (v_x, v_y, 0)_B, body drag −½ ρ |v| C_dA ⊙ v_B.
Eigen::Vector3d terminal_velocity(const QuadrotorParameters& p, double pitch_rad, double thrust_n) {
  const Eigen::Matrix3d c = control::rotation_zyx({0.0, pitch_rad, 0.0});
  const double rotor_speed = std::sqrt(thrust_n / (p.mass_kg * kGravity_mps2));
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int k = 0; k < 200'000; ++k) {
    const Eigen::Vector3d vb = c.transpose() * v;
    Eigen::Vector3d f(0.0, 0.0, thrust_n);
    f.x() -= p.mass_kg * p.rotor_drag_per_s * rotor_speed * vb.x();
    f.y() -= p.mass_kg * p.rotor_drag_per_s * rotor_speed * vb.y();
    for (int i = 0; i < 3; ++i) {
      f[i] -= 0.5 * p.air_density_kgpm3 * vb.norm() * p.body_drag_area_m2[i] * vb[i];
    }
    v += 1e-3 * (c * f / p.mass_kg + g_nav_mps2());
  }
  return v;
}

TEST(Dynamics, ConstantTiltReachesTheDragTerminalVelocity) {
  SimulatedQuadrotor q(airborne_options(100.0), 1);
  const QuadrotorParameters& p = q.parameters();
  const double pitch = 0.2, fraction = 0.5 / std::cos(pitch);
  for (int k = 0; k < 40'000; ++k) q.step(command(0.0, pitch, 0.0, fraction));
  const Eigen::Vector3d expected = terminal_velocity(p, pitch, fraction * p.max_thrust_n);
  const Eigen::Vector3d v = q.state().v_nav_body_mps;
  EXPECT_GT(expected.x(), 3.0);  // a real drag balance, not a trivial one
  EXPECT_NEAR(v.x(), expected.x(), 0.01 * expected.x());
  EXPECT_NEAR(v.z(), expected.z(), 0.02);
  EXPECT_LT(q.state().a_nav_body_mps2.norm(), 5e-3);
  EXPECT_NEAR(euler_of(q.state().q_nav_body).pitch_rad, pitch, 1e-3);
}

TEST(Dynamics, ExternalForceStepAcceleratesByForceOverMass) {
  // A gyro-only autopilot estimate here: with its accelerometer correction,
  // the 2 m/s² the force adds to its accelerometer would read as a 0.2 rad
  // tilt and slowly tilt the vehicle (the dynamic estimate error, tested in
  // test_attitude_response.cpp).
  SimulatedQuadrotorOptions o = airborne_options();
  o.autopilot.filter.accel_gain_per_s = 0.0;
  SimulatedQuadrotor q(o, 1);
  const double m = q.parameters().mass_kg;
  for (int k = 0; k < 100; ++k) q.step(command(0.0, 0.0, 0.0, 0.5));
  q.set_external_force_nav(Eigen::Vector3d(2.0 * m, 0.0, 0.0));
  const TruthState& s = q.step(command(0.0, 0.0, 0.0, 0.5));
  EXPECT_NEAR(s.a_nav_body_mps2.x(), 2.0, 1e-6);
  EXPECT_NEAR(s.f_body_mps2.x(), 2.0, 1e-6);  // the IMU feels it
  for (int k = 0; k < 999; ++k) q.step(command(0.0, 0.0, 0.0, 0.5));
  // One second later: ~2 m/s, a little less for rotor drag (0.35 1/s).
  EXPECT_NEAR(q.state().v_nav_body_mps.x(), 2.0 * (1.0 - std::exp(-0.35)) / 0.35, 0.05);
  // A non-finite force is refused; the step stays.
  q.set_external_force_nav(Eigen::Vector3d(std::nan(""), 0.0, 0.0));
  EXPECT_EQ(q.counters().refused_external_forces, 1u);
  EXPECT_EQ(q.external_force_nav_n(), Eigen::Vector3d(2.0 * m, 0.0, 0.0));
}

TEST(Dynamics, FullThrustClimbsAtOneGAndMotorsSaturate) {
  SimulatedQuadrotor q(airborne_options(), 1);
  for (int k = 0; k < 300; ++k) q.step(command(0.0, 0.0, 0.0, 1.0));
  const double top = q.parameters().motor_max_thrust_n();
  EXPECT_GT(q.motors().thrust_n().minCoeff(), 0.99 * top);
  EXPECT_LE(q.motors().thrust_n().maxCoeff(), top);
  // Full thrust is 2 m g: +1 g, less the drag of the climb (a few %).
  EXPECT_NEAR(q.state().a_nav_body_mps2.z(), kGravity_mps2, 0.05 * kGravity_mps2);
  EXPECT_LT(q.state().a_nav_body_mps2.z(), kGravity_mps2);

  // Roll at full thrust: the collective gives way, the roll is flown.
  for (int k = 0; k < 500; ++k) q.step(command(0.4, 0.0, 0.0, 1.0));
  EXPECT_GT(q.autopilot().counters().mixer_saturated, 0u);
  EXPECT_NEAR(q.autopilot().euler_estimate().roll_rad, 0.4, 0.03);
  EXPECT_LE(q.motors().thrust_n().maxCoeff(), top);
  EXPECT_GE(q.motors().thrust_n().minCoeff(), 0.0);

  // Yaw at full thrust: no authority left, roll/pitch stay level.
  SimulatedQuadrotor r(airborne_options(), 1);
  for (int k = 0; k < 1'000; ++k) r.step(command(0.0, 0.0, 3.0, 1.0));
  EXPECT_GT(r.autopilot().counters().yaw_limited, 900u);
  EXPECT_LT(std::abs(r.state().omega_body_radps.z()), 0.05);
  EXPECT_LT(std::abs(euler_of(r.state().q_nav_body).roll_rad), 1e-3);
  EXPECT_LT(std::abs(euler_of(r.state().q_nav_body).pitch_rad), 1e-3);
}

}  // namespace
}  // namespace navbox::sim
