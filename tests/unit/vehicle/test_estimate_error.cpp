// The autopilot's own attitude estimate in a hover in gusty, turbulent wind
// (a position hold on the truth keeps it in place): how far it is from the
// truth. Its error has two parts: the constant misalignment of its IMU and a
// dynamic part (gyro bias and noise, accelerations that its accelerometer
// takes for tilt). Both are reported; the bounds only catch a broken filter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "sim/vehicle/simulated_quadrotor.hpp"
#include "vehicle_test_util.hpp"

namespace navbox::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(EstimateError, HoverInTurbulenceRms) {
  SimulatedQuadrotorOptions o;  // default autopilot IMU: noise, bias, ~1° misalignment
  o.initial_p_nav_m = Eigen::Vector3d(0.0, 0.0, 2.0);
  o.initial_rotor_hover_fraction = 1.0;
  o.wind = WindOptions::gusty_outdoor();
  SimulatedQuadrotor q(o, 17);
  const test::TruthHoverHold hold(q.parameters(), Eigen::Vector3d(0.0, 0.0, 2.0));
  const Eigen::Quaterniond q_ap_body(q.autopilot().imu().c_ap_body());
  double sum2_body = 0.0, sum2_ap = 0.0, worst_pos = 0.0;
  int n = 0;
  for (int k = 0; k < 60'000; ++k) {
    const TruthState& s = q.step(hold(q.state()));
    if (k < 5'000) continue;  // let the hold settle
    const control::EulerZyx est = q.autopilot().euler_estimate();
    const control::EulerZyx body = test::euler_of(s.q_nav_body);
    // The attitude of its IMU frame: C_nav_A = C_nav_B C_A_Bᵀ.
    const control::EulerZyx ap = test::euler_of(s.q_nav_body * q_ap_body.conjugate());
    const double er_b = est.roll_rad - body.roll_rad, ep_b = est.pitch_rad - body.pitch_rad;
    const double er_a = est.roll_rad - ap.roll_rad, ep_a = est.pitch_rad - ap.pitch_rad;
    sum2_body += er_b * er_b + ep_b * ep_b;
    sum2_ap += er_a * er_a + ep_a * ep_a;
    worst_pos = std::max(worst_pos, (s.p_nav_body_m - Eigen::Vector3d(0, 0, 2)).norm());
    ++n;
  }
  // RMS per axis (roll and pitch pooled).
  const double rms_body_deg = std::sqrt(sum2_body / (2.0 * n)) / kDeg;
  const double rms_dynamic_deg = std::sqrt(sum2_ap / (2.0 * n)) / kDeg;
  std::printf(
      "[ figures  ] hover 55 s in gusty_outdoor wind: autopilot estimate error RMS "
      "(roll/pitch) %.3f deg vs body, %.3f deg without its misalignment; "
      "position held within %.2f m\n",
      rms_body_deg, rms_dynamic_deg, worst_pos);
  ::testing::Test::RecordProperty("estimate_rms_deg", std::to_string(rms_body_deg));
  ::testing::Test::RecordProperty("estimate_dynamic_rms_deg", std::to_string(rms_dynamic_deg));
  // Misalignment roll 1°, pitch −0.5° → ~0.79° RMS per axis on its own.
  EXPECT_GT(rms_body_deg, 0.5);
  EXPECT_LT(rms_body_deg, 2.0);
  EXPECT_GT(rms_dynamic_deg, 0.01);  // a real, dynamic error
  EXPECT_LT(rms_dynamic_deg, 1.0);
  EXPECT_LT(worst_pos, 3.0);
}

}  // namespace
}  // namespace navbox::sim
