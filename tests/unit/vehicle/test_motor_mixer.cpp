// The X mixer (exact inverse of the airframe wrench inside the limits,
// saturation priorities) and the first-order motor lag.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/vehicle/motor_mixer.hpp"
#include "sim/vehicle/motor_model.hpp"
#include "sim/vehicle/quadrotor_parameters.hpp"

namespace navbox::sim {
namespace {

XMixer pelican_mixer() {
  const QuadrotorParameters p;
  return XMixer(p.arm_length_m, p.yaw_moment_per_thrust_m, p.motor_max_thrust_n());
}

TEST(XMixer, InvertsTheAirframeWrenchInsideTheLimits) {
  const XMixer mixer = pelican_mixer();
  const QuadrotorParameters p;
  const double hover = p.weight_n();
  const Eigen::Vector3d torques[] = {
      {0.3, 0.0, 0.0}, {0.0, -0.4, 0.0}, {0.0, 0.0, 0.1}, {0.2, 0.25, -0.05}};
  for (const Eigen::Vector3d& tau : torques) {
    MixerSaturation sat;
    const Eigen::Vector4d t = mixer.mix(hover, tau, &sat);
    EXPECT_FALSE(sat.any());
    const Eigen::Vector4d w = mixer.wrench(t);
    EXPECT_NEAR(w[0], hover, 1e-12);
    EXPECT_NEAR(w[1], tau.x(), 1e-12);
    EXPECT_NEAR(w[2], tau.y(), 1e-12);
    EXPECT_NEAR(w[3], tau.z(), 1e-12);
  }
}

TEST(XMixer, GeometryRollLiftsTheLeftSideAndCcwRotorsYawClockwise) {
  const XMixer mixer = pelican_mixer();
  // Motor 1 (front-left, CCW) alone: +τx (left side up), −τy (front lifted:
  // nose up; a positive pitch tilts the thrust toward +x, nose down), −τz
  // (reaction of a CCW rotor).
  const Eigen::Vector4d w = mixer.wrench(Eigen::Vector4d(1.0, 0.0, 0.0, 0.0));
  const double d = 0.258 / std::sqrt(2.0);
  EXPECT_NEAR(w[1], d, 1e-12);
  EXPECT_NEAR(w[2], -d, 1e-12);
  EXPECT_NEAR(w[3], -0.016, 1e-12);
}

TEST(XMixer, FullThrustGivesUpCollectiveForRollAndYawForBoth) {
  const XMixer mixer = pelican_mixer();
  const double top = mixer.motor_max_thrust_n();
  MixerSaturation sat;
  const Eigen::Vector3d tau(0.5, 0.0, 0.2);
  const Eigen::Vector4d t = mixer.mix(4.0 * top, tau, &sat);
  EXPECT_TRUE(sat.collective_reduced);
  EXPECT_FALSE(sat.roll_pitch_scaled);
  EXPECT_TRUE(sat.yaw_scaled);
  EXPECT_LT(sat.yaw_fraction, 1e-12);  // no room left for yaw at all
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(t[i], 0.0);
    EXPECT_LE(t[i], top);
  }
  const Eigen::Vector4d w = mixer.wrench(t);
  EXPECT_NEAR(w[1], tau.x(), 1e-12);  // roll delivered in full
  EXPECT_NEAR(w[2], 0.0, 1e-12);
  EXPECT_LT(w[0], 4.0 * top);
}

TEST(XMixer, YawIsCutBeforeRollPitch) {
  const XMixer mixer = pelican_mixer();
  const QuadrotorParameters p;
  MixerSaturation sat;
  const Eigen::Vector3d tau(0.2, -0.1, 1.0);  // yaw far beyond authority
  const Eigen::Vector4d t = mixer.mix(p.weight_n(), tau, &sat);
  EXPECT_TRUE(sat.yaw_scaled);
  EXPECT_GT(sat.yaw_fraction, 0.0);
  EXPECT_LT(sat.yaw_fraction, 1.0);
  const Eigen::Vector4d w = mixer.wrench(t);
  EXPECT_NEAR(w[0], p.weight_n(), 1e-12);
  EXPECT_NEAR(w[1], 0.2, 1e-12);
  EXPECT_NEAR(w[2], -0.1, 1e-12);
  EXPECT_NEAR(w[3], sat.yaw_fraction * 1.0, 1e-12);
  EXPECT_NEAR(t.minCoeff() * (t.maxCoeff() - mixer.motor_max_thrust_n()), 0.0, 1e-12);
}

TEST(XMixer, ZeroThrustStaysZeroAndNonFiniteDemandsCountAsZero) {
  const XMixer mixer = pelican_mixer();
  MixerSaturation sat;
  const Eigen::Vector4d t = mixer.mix(0.0, Eigen::Vector3d(0.3, 0.3, 0.1), &sat);
  EXPECT_EQ(t, Eigen::Vector4d::Zero());
  EXPECT_TRUE(sat.roll_pitch_scaled);
  const Eigen::Vector4d n = mixer.mix(std::nan(""), Eigen::Vector3d(std::nan(""), 0.0, 0.0));
  EXPECT_EQ(n, Eigen::Vector4d::Zero());
}

TEST(MotorModel, FirstOrderLagWithExactMean) {
  const double tau = 0.03, dt = 0.001, top = 8.0;
  MotorModel m(tau, top, dt);
  const Eigen::Vector4d u = Eigen::Vector4d::Constant(4.0);
  double integral = 0.0;
  for (int k = 0; k < 30; ++k) integral += m.advance(u)[0] * dt;
  // After one time constant: 1 − e⁻¹ of the step; the mean thrust integrates
  // exactly to ∫ u (1 − e^{−t/τ}) dt.
  EXPECT_NEAR(m.thrust_n()[0], 4.0 * (1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(integral, 4.0 * (0.03 - tau * (1.0 - std::exp(-1.0))), 1e-12);
}

TEST(MotorModel, CommandsAreClampedAndNonFiniteHeld) {
  MotorModel m(0.03, 8.0, 0.001, 2.0);
  m.advance(Eigen::Vector4d(-1.0, 100.0, 3.0, 3.0));
  EXPECT_EQ(m.command_n()[0], 0.0);
  EXPECT_EQ(m.command_n()[1], 8.0);
  m.advance(Eigen::Vector4d(std::nan(""), 4.0, INFINITY, 3.0));
  EXPECT_EQ(m.command_n()[0], 0.0);  // held
  EXPECT_EQ(m.command_n()[2], 3.0);  // held
  EXPECT_TRUE(m.thrust_n().allFinite());
}

}  // namespace
}  // namespace navbox::sim
