// The Paper 4 §4.1 landmark flight: random landmark targets at the expected
// rate, fast enough for 24 h runs.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "sim/world/landmark_flight.hpp"
#include "sim/world/thesis_flight.hpp"
#include "world_test_util.hpp"

namespace navbox::sim {
namespace {

using test::kRadToDeg;
using test::tilt_rad;

TEST(LandmarkFlight, FourLevelLandmarksAtTheCorners) {
  LandmarkFlight f(11, 180.0);
  ASSERT_EQ(f.landmarks().size(), 4U);
  for (std::uint32_t i = 0; i < 4; ++i) {
    const Landmark& l = f.landmarks()[i];
    EXPECT_EQ(l.id, i);
    EXPECT_NEAR(std::abs(l.p_nav_prf_m.x()), 3.0, 1e-12);
    EXPECT_NEAR(std::abs(l.p_nav_prf_m.y()), 2.5, 1e-12);
    EXPECT_GE(l.p_nav_prf_m.z(), 1.0);
    EXPECT_LE(l.p_nav_prf_m.z(), 2.0);
    const Eigen::Vector3d z = l.q_nav_prf * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(z.z(), 1.0, 1e-12);  // level
    EXPECT_NEAR((f.hover_point_nav_m(i) - l.p_nav_prf_m).norm(), 0.5, 1e-12);
  }
}

// One hour at 180 Hz: targets reached at about one per 12-14 s, only within
// the reach radius, never the same landmark twice in a row; and it is fast.
// (10 min in debug/sanitizer builds.)
TEST(LandmarkFlight, OneHourReachesTargetsAtTheThesisRate) {
  const double duration_s = test::kOptimizedBuild ? 3600.0 : 600.0;
  LandmarkFlight f(2024, 180.0);
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t reached = 0;
  std::uint32_t last_target = 99;
  double max_speed = 0.0, max_tilt = 0.0;
  std::int64_t ticks = 0;
  while (f.time_s() < duration_s) {
    const bool was_at = f.at_target();
    const TruthState& s = f.step();
    ++ticks;
    max_speed = std::max(max_speed, s.v_nav_body_mps.norm());
    max_tilt = std::max(max_tilt, tilt_rad(s.q_nav_body));
    if (!was_at && f.at_target()) {
      ++reached;
      ASSERT_EQ(f.targets_reached(), reached);
      const std::uint32_t target = f.current_target_landmark();
      EXPECT_LE((s.p_nav_body_m - f.hover_point_nav_m(target)).norm(), 0.3);
      EXPECT_NE(target, last_target);
      last_target = target;
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double per_target_s = duration_s / static_cast<double>(reached);
  std::printf(
      "[landmark flight] %.0f s at 180 Hz: %lld ticks in %.3f s (%.2f Mticks/s), %llu targets "
      "(one per %.2f s), max speed %.2f m/s, max tilt %.1f deg\n",
      duration_s, static_cast<long long>(ticks), wall_s, static_cast<double>(ticks) / wall_s * 1e-6,
      static_cast<unsigned long long>(reached), per_target_s, max_speed, max_tilt * kRadToDeg);
  EXPECT_GE(per_target_s, test::kOptimizedBuild ? 11.0 : 10.0);
  EXPECT_LE(per_target_s, test::kOptimizedBuild ? 15.0 : 16.0);
  EXPECT_LE(max_speed, 0.85);
  EXPECT_LE(max_tilt * kRadToDeg, 10.0);
  if (test::kOptimizedBuild) {
    EXPECT_LT(wall_s, 5.0);  // the 24 h runs need ≪ 1 µs per tick
  }
}

TEST(LandmarkFlight, DwellsFacingTheTarget) {
  LandmarkFlight f(5, 180.0);
  int checked = 0;
  while (f.time_s() < 300.0) {
    const TruthState& s = f.step();
    if (!f.at_target()) continue;
    const Eigen::Vector3d fwd = s.q_nav_body * Eigen::Vector3d::UnitX();
    const Landmark& l = f.landmarks()[f.current_target_landmark()];
    const Eigen::Vector3d to_landmark = (l.p_nav_prf_m - s.p_nav_body_m).normalized();
    if ((s.p_nav_body_m - f.hover_point_nav_m(f.current_target_landmark())).norm() < 0.1) {
      EXPECT_GT(fwd.dot(to_landmark), std::cos(30.0 / kRadToDeg));
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(LandmarkFlight, DeterministicGivenSeed) {
  LandmarkFlight a(9, 180.0), b(9, 180.0), c(10, 180.0);
  while (a.time_s() < 120.0) {
    a.step();
    b.step();
    c.step();
  }
  EXPECT_EQ(a.state().p_nav_body_m, b.state().p_nav_body_m);
  EXPECT_EQ(a.targets_reached(), b.targets_reached());
  EXPECT_NE(a.landmarks()[0].p_nav_prf_m.z(), c.landmarks()[0].p_nav_prf_m.z());
}

TEST(WorldSpeed, TicksPerSecond) {
  // Measure and print; the bound is generous (sanitizer / debug builds).
  auto measure = [](auto& flight, double sim_s) {
    const auto start = std::chrono::steady_clock::now();
    std::int64_t n = 0;
    while (flight.time_s() < sim_s) {
      flight.step();
      ++n;
    }
    return static_cast<double>(n) /
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  ThesisFlight thesis(1, 1000.0);
  LandmarkFlight landmark(1, 180.0);
  const double scale = test::kOptimizedBuild ? 1.0 : 0.1;
  const double thesis_rate = measure(thesis, 300.0 * scale);
  const double landmark_rate = measure(landmark, 600.0 * scale);
  std::printf(
      "[world speed] ThesisFlight 1 kHz: %.2f Mticks/s; LandmarkFlight 180 Hz: %.2f Mticks/s\n",
      thesis_rate * 1e-6, landmark_rate * 1e-6);
  if (test::kOptimizedBuild) {
    EXPECT_GT(landmark_rate, 2e5);
  }
}

}  // namespace
}  // namespace navbox::sim
