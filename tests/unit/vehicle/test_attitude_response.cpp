// The autopilot's closed loops on the simulated airframe: roll step (rise,
// overshoot, settling, steady error = its own misalignment), pitch sign,
// yaw-rate tracking (error = its gyro bias), and the drift a misaligned
// autopilot IMU gives a "level" hover.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "sim/vehicle/simulated_quadrotor.hpp"
#include "vehicle_test_util.hpp"

namespace navbox::sim {
namespace {

using test::airborne_options;
using test::command;
using test::euler_of;

constexpr double kStep_rad = 0.2;
constexpr double kDeg = std::numbers::pi / 180.0;

struct RollStepRun {
  std::vector<double> truth_rad, estimate_rad;  // one per ms after the step
};

RollStepRun roll_step(const SimulatedQuadrotorOptions& o, int ticks_after = 800) {
  SimulatedQuadrotor q(o, 5);
  const double hover = q.parameters().hover_fraction();
  for (int k = 0; k < 300; ++k) q.step(command(0.0, 0.0, 0.0, hover));
  RollStepRun r;
  for (int k = 0; k < ticks_after; ++k) {
    const TruthState& s = q.step(command(kStep_rad, 0.0, 0.0, hover));
    r.truth_rad.push_back(euler_of(s.q_nav_body).roll_rad);
    r.estimate_rad.push_back(q.autopilot().euler_estimate().roll_rad);
  }
  return r;
}

struct StepFigures {
  double rise_s = -1.0;  ///< 10 % → 90 % of the step
  double overshoot = 0.0;
  double settle_s = -1.0;  ///< last time outside ±5 % of the step
};

StepFigures figures(const std::vector<double>& y, double step) {
  StepFigures f;
  double t10 = -1.0, t90 = -1.0, peak = -1e9;
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = 1e-3 * static_cast<double>(k + 1);
    if (t10 < 0.0 && y[k] >= 0.1 * step) t10 = t;
    if (t90 < 0.0 && y[k] >= 0.9 * step) t90 = t;
    if (t < 0.4) peak = std::max(peak, y[k]);
    if (std::abs(y[k] - step) > 0.05 * step) f.settle_s = t;
  }
  f.rise_s = t90 - t10;
  f.overshoot = (peak - step) / step;
  return f;
}

double mean_over(const std::vector<double>& y, int from, int to) {
  double s = 0.0;
  for (int k = from; k < to; ++k) s += y[static_cast<std::size_t>(k)];
  return s / (to - from);
}

TEST(AttitudeAutopilot, RollStepRisesInATenthOfASecondAndSettles) {
  const RollStepRun r = roll_step(airborne_options());
  const StepFigures est = figures(r.estimate_rad, kStep_rad);
  const StepFigures truth = figures(r.truth_rad, kStep_rad);
  std::printf(
      "[ figures  ] roll step 0.2 rad, own estimate: rise %.3f s, overshoot %.1f %%, "
      "within 5 %% after %.3f s\n",
      est.rise_s, 100.0 * est.overshoot, est.settle_s);
  std::printf("[ figures  ] roll step 0.2 rad, truth:        rise %.3f s, overshoot %.1f %%\n",
              truth.rise_s, 100.0 * truth.overshoot);
  ::testing::Test::RecordProperty("roll_rise_s", std::to_string(est.rise_s));
  ::testing::Test::RecordProperty("roll_overshoot_pct", std::to_string(100.0 * est.overshoot));
  EXPECT_GT(est.rise_s, 0.05);
  EXPECT_LT(est.rise_s, 0.15);
  EXPECT_LT(est.overshoot, 0.10);
  EXPECT_GT(est.settle_s, 0.1);
  EXPECT_LT(est.settle_s, 0.5);
  EXPECT_NEAR(truth.rise_s, est.rise_s, 0.02);
  EXPECT_LT(truth.overshoot, 0.15);
  // Tracking of its own estimate: a PD on a slowly drifting estimate (the
  // accelerometer pulls it toward "level" while the vehicle accelerates
  // sideways) keeps a small steady error ≈ Kd·k_a·tilt/Kp ≈ 4e-3 rad.
  EXPECT_NEAR(mean_over(r.estimate_rad, 500, 800), kStep_rad, 0.01);
  // The truth runs ahead of the estimate by the pull ∫ k_a (tilt − tilt seen
  // by the accelerometer) dt: at most k_a·tilt·t (accelerometer reads level),
  // at least a quarter of that (rotor drag builds up and shows part of it).
  const double k_a = ComplementaryFilterOptions{}.accel_gain_per_s;
  const double gap = r.truth_rad.back() - r.estimate_rad.back();
  const double bound = k_a * kStep_rad * 0.8;
  std::printf("[ figures  ] roll step: truth - own estimate after 0.8 s: %.4f rad (bound %.4f)\n",
              gap, bound);
  EXPECT_GT(gap, 0.25 * bound);
  EXPECT_LT(gap, bound);
}

TEST(AttitudeAutopilot, RollStepSteadyErrorIsItsOwnMisalignment) {
  SimulatedQuadrotorOptions aligned = airborne_options();
  SimulatedQuadrotorOptions misaligned = aligned;
  misaligned.autopilot.imu.misalignment.roll_rad = 1.0 * kDeg;
  const RollStepRun a = roll_step(aligned), m = roll_step(misaligned);
  const double offset = mean_over(m.truth_rad, 400, 800) - mean_over(a.truth_rad, 400, 800);
  std::printf(
      "[ figures  ] roll step: truth offset by a 1.000 deg misalignment: %.3f deg "
      "(0.4-0.8 s after the step)\n",
      offset / kDeg);
  // While it accelerates sideways its accelerometer (thrust along body z)
  // reads the misaligned frame as tilted by −m, so the estimate is pulled
  // toward −m instead of 0: offset ≈ m (1 + k_a t), t ≈ 0.6 s in the window.
  const double k_a = ComplementaryFilterOptions{}.accel_gain_per_s;
  EXPECT_NEAR(offset, 1.0 * kDeg * (1.0 + k_a * 0.6), 0.05 * kDeg);
  // Its own estimate does not see it: both track the setpoint alike.
  EXPECT_NEAR(mean_over(m.estimate_rad, 400, 800), mean_over(a.estimate_rad, 400, 800), 1e-3);
}

TEST(AttitudeAutopilot, LongRollHoldSettlesOnItsMisalignment) {
  // Held long enough for drag to balance the tilt (a → 0): its accelerometer
  // reads gravity again, its estimate converges on its own frame, and the
  // body sits at setpoint + misalignment.
  for (const double m_deg : {0.0, 1.0}) {
    SimulatedQuadrotorOptions o = airborne_options(50.0);
    o.autopilot.imu.misalignment.roll_rad = m_deg * kDeg;
    SimulatedQuadrotor q(o, 1);
    for (int k = 0; k < 40'000; ++k)
      q.step(command(kStep_rad, 0.0, 0.0, 0.5 / std::cos(kStep_rad)));
    EXPECT_LT(q.state().a_nav_body_mps2.head<2>().norm(), 0.01);
    EXPECT_NEAR(euler_of(q.state().q_nav_body).roll_rad - kStep_rad, m_deg * kDeg, 0.03 * kDeg)
        << m_deg;
  }
}

TEST(AttitudeAutopilot, PositivePitchAcceleratesForwardPositiveRollToTheRight) {
  for (const bool pitch : {true, false}) {
    SimulatedQuadrotor q(airborne_options(), 1);
    for (int k = 0; k < 1'000; ++k) {
      q.step(command(pitch ? 0.0 : 0.15, pitch ? 0.15 : 0.0, 0.0, 0.5 / std::cos(0.15)));
    }
    const Eigen::Vector3d v = q.state().v_nav_body_mps;
    if (pitch) {
      EXPECT_GT(v.x(), 0.5);
      EXPECT_LT(std::abs(v.y()), 0.01);
      EXPECT_NEAR(euler_of(q.state().q_nav_body).pitch_rad, 0.15, 0.03);
    } else {
      EXPECT_LT(v.y(), -0.5);
      EXPECT_LT(std::abs(v.x()), 0.01);
      EXPECT_NEAR(euler_of(q.state().q_nav_body).roll_rad, 0.15, 0.03);
    }
  }
}

TEST(AttitudeAutopilot, TracksYawRate) {
  SimulatedQuadrotor q(airborne_options(), 1);
  const double hover = q.parameters().hover_fraction();
  double t90 = -1.0;
  for (int k = 0; k < 2'000; ++k) {
    const TruthState& s = q.step(command(0.0, 0.0, 1.0, hover));
    if (t90 < 0.0 && s.omega_body_radps.z() >= 0.9) t90 = 1e-3 * (k + 1);
  }
  std::printf("[ figures  ] yaw rate step 1 rad/s: 90 %% after %.3f s\n", t90);
  // Kr = 5 1/s with the 30 ms motor lag: τm s² + s + Kr has its roots at
  // −6.1 and −27 1/s, so 90 % after ~0.41 s.
  EXPECT_GT(t90, 0.3);
  EXPECT_LT(t90, 0.5);
  EXPECT_NEAR(q.state().omega_body_radps.z(), 1.0, 0.01);
  EXPECT_LT(std::abs(euler_of(q.state().q_nav_body).roll_rad), 1e-3);
  EXPECT_LT(std::abs(euler_of(q.state().q_nav_body).pitch_rad), 1e-3);
  EXPECT_EQ(q.autopilot().counters().yaw_limited, 0u);
}

TEST(AttitudeAutopilot, YawRateErrorIsItsGyroBias) {
  SimulatedQuadrotorOptions o = airborne_options();
  o.autopilot.imu.gyro_bias_sigma_radps = 2.0 * kDeg;  // large, so it stands out
  SimulatedQuadrotor q(o, 7);
  const double bias_z = q.autopilot().imu().gyro_bias_radps().z();
  ASSERT_GT(std::abs(bias_z), 1e-3);
  double sum = 0.0;
  for (int k = 0; k < 3'000; ++k) {
    const TruthState& s = q.step(command(0.0, 0.0, 0.5, q.parameters().hover_fraction()));
    if (k >= 2'000) sum += s.omega_body_radps.z();
  }
  EXPECT_NEAR(sum / 1'000.0, 0.5 - bias_z, 2e-3);
}

TEST(AttitudeAutopilot, MisalignedImuMakesALevelHoverDriftAtTheDragSpeed) {
  SimulatedQuadrotorOptions o = airborne_options();
  o.autopilot.imu.misalignment.roll_rad = 1.0 * kDeg;
  SimulatedQuadrotor q(o, 1);
  for (int k = 0; k < 40'000; ++k) q.step(command(0.0, 0.0, 0.0, q.parameters().hover_fraction()));
  // It flies its own IMU level: the body rolls +1° and drifts toward −y at
  // about g·tan(1°)/d_r (rotor drag; body drag is negligible at 0.5 m/s).
  const double expected = kGravity_mps2 * std::tan(1.0 * kDeg) / q.parameters().rotor_drag_per_s;
  const Eigen::Vector3d v = q.state().v_nav_body_mps;
  EXPECT_NEAR(euler_of(q.state().q_nav_body).roll_rad, 1.0 * kDeg, 0.02 * kDeg);
  EXPECT_NEAR(v.y(), -expected, 0.05 * expected);
  EXPECT_LT(std::abs(v.x()), 0.01);
}

}  // namespace
}  // namespace navbox::sim
