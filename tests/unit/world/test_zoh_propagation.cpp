// Exact zero-order-hold propagation, and the kinematic consistency of the
// generated truth with its own noise-free IMU signals.
#include <gtest/gtest.h>

#include "sim/world/gravity.hpp"
#include "sim/world/landmark_flight.hpp"
#include "sim/world/thesis_flight.hpp"
#include "sim/world/zoh_propagation.hpp"
#include "world_test_util.hpp"

namespace navbox::sim {
namespace {

using test::angle_between;
using test::Rk4Strapdown;

TruthState some_state() {
  TruthState s;
  s.t_ns = 1'000'000'000;
  s.p_nav_body_m = Eigen::Vector3d(1.0, -2.0, 3.0);
  s.v_nav_body_mps = Eigen::Vector3d(0.5, 1.5, -0.3);
  s.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  return s;
}

void expect_matches_rk4(const Eigen::Vector3d& omega, double dt_s) {
  const TruthState s0 = some_state();
  const HeldImuSignals held{omega, Eigen::Vector3d(0.3, -0.8, 12.0)};
  const auto dt_ns = static_cast<std::int64_t>(dt_s * 1e9);
  const TruthState s1 = propagate_zoh(s0, held, dt_ns);
  Rk4Strapdown rk;
  rk.set(s0.p_nav_body_m, s0.v_nav_body_mps, s0.q_nav_body);
  rk.step(omega, held.f_body_mps2, static_cast<double>(dt_ns) * 1e-9, 2000);
  EXPECT_EQ(s1.t_ns, s0.t_ns + dt_ns);
  EXPECT_LT((s1.p_nav_body_m - rk.p).norm(), 1e-11);
  EXPECT_LT((s1.v_nav_body_mps - rk.v).norm(), 1e-11);
  EXPECT_LT(angle_between(s1.q_nav_body, rk.attitude()), 1e-11);
  // Specific force relation at the end of the interval.
  EXPECT_LT(
      (s1.q_nav_body.conjugate() * (s1.a_nav_body_mps2 - g_nav_mps2()) - held.f_body_mps2).norm(),
      1e-12);
}

TEST(ZohPropagation, MatchesFineRk4ForLargeRotation) {
  expect_matches_rk4(Eigen::Vector3d(3.0, -5.0, 8.0), 0.1);  // θ ≈ 1 rad
}

TEST(ZohPropagation, MatchesFineRk4ForSmallRotation) {
  expect_matches_rk4(Eigen::Vector3d(0.02, -0.01, 0.03), 0.005);  // θ ≈ 2e-4 rad (series branch)
  expect_matches_rk4(Eigen::Vector3d(9.0, 1.0, 0.0), 0.01);       // θ ≈ 0.09 rad (series edge)
  expect_matches_rk4(Eigen::Vector3d(11.0, 0.0, 0.0), 0.01);      // θ ≈ 0.11 rad (closed form)
}

TEST(ZohPropagation, TruthBetweenSplitsATickExactly) {
  const TruthState s0 = some_state();
  const HeldImuSignals held{Eigen::Vector3d(1.0, 2.0, -3.0), Eigen::Vector3d(0.1, 0.2, 9.0)};
  const TruthState s1 = propagate_zoh(s0, held, 5'000'000);
  const TruthState mid = truth_between(s0, s1, s0.t_ns + 2'000'000);
  const TruthState end = propagate_zoh(mid, held, 3'000'000);
  EXPECT_LT((end.p_nav_body_m - s1.p_nav_body_m).norm(), 1e-13);
  EXPECT_LT((end.v_nav_body_mps - s1.v_nav_body_mps).norm(), 1e-13);
  EXPECT_LT(angle_between(end.q_nav_body, s1.q_nav_body), 1e-13);
  EXPECT_EQ(truth_between(s0, s1, s1.t_ns).t_ns, s1.t_ns);
  EXPECT_EQ(truth_between(s0, s1, s0.t_ns).t_ns, s0.t_ns);
}

// The acceptance check of the truth generator: an independent integrator fed
// with the noise-free IMU signals reproduces the truth.
template <typename Flight>
void expect_imu_reproduces_truth(Flight& flight, double duration_s, double max_pos_err_m) {
  Rk4Strapdown rk;
  const TruthState& s0 = flight.state();
  rk.set(s0.p_nav_body_m, s0.v_nav_body_mps, s0.q_nav_body);
  const double dt = static_cast<double>(flight.dt_ns()) * 1e-9;
  double max_err = 0.0;
  while (flight.time_s() < duration_s) {
    const TruthState& s = flight.step();
    rk.step(s.omega_body_radps, s.f_body_mps2, dt);
    max_err = std::max(max_err, (rk.p - s.p_nav_body_m).norm());
  }
  const TruthState& s = flight.state();
  EXPECT_LT(max_err, max_pos_err_m);
  EXPECT_LT((rk.v - s.v_nav_body_mps).norm(), 1e-3);
  EXPECT_LT(angle_between(rk.attitude(), s.q_nav_body), 1e-6);
}

TEST(KinematicConsistency, ThesisFlightImuReproducesTruthAt1kHz) {
  ThesisFlight flight(7, 1000.0);  // 60 s: take-off, hover, flip, square (20 s in slow builds)
  expect_imu_reproduces_truth(flight, test::kOptimizedBuild ? 60.0 : 20.0, 0.01);
}

TEST(KinematicConsistency, LandmarkFlightImuReproducesTruthAt180Hz) {
  LandmarkFlight flight(7, 180.0);
  expect_imu_reproduces_truth(flight, 60.0, 0.01);
}

TEST(KinematicConsistency, SpecificForceMatchesAcceleration) {
  ThesisFlight flight(3, 1000.0);
  while (flight.time_s() < 14.0) {  // through the flip
    const TruthState& s = flight.step();
    const Eigen::Vector3d f = s.q_nav_body.conjugate() * (s.a_nav_body_mps2 - g_nav_mps2());
    ASSERT_LT((f - s.f_body_mps2).norm(), 1e-9) << "t=" << flight.time_s();
  }
}

}  // namespace
}  // namespace navbox::sim
