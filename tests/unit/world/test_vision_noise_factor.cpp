// The delta-pose noise factor s(t) of Paper 3 §5.1 (Fig. 13 top).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/vision_noise_factor.hpp"

namespace navbox::sim {
namespace {

TEST(VisionNoiseFactor, MostlyOneWithSmoothBumpsAboutEveryFortySeconds) {
  const VisionNoiseFactor s(99);
  const double horizon_s = 40'000.0, dt = 0.01;
  int bumps = 0;
  double at_one = 0.0, max_factor = 1.0, max_dlog = 0.0, prev = 1.0;
  double bump_start = 0.0, bump_peak = 1.0;
  bool in_bump = false;
  for (double t = 0.0; t < horizon_s; t += dt) {
    const double v = s.at(t);
    ASSERT_GE(v, 1.0);
    ASSERT_LE(v, 100.0);
    if (v == 1.0) at_one += dt;
    max_factor = std::max(max_factor, v);
    max_dlog = std::max(max_dlog, std::abs(std::log(v) - std::log(prev)));
    if (!in_bump && v > 1.0) {
      in_bump = true;
      bump_start = t;
      bump_peak = v;
    } else if (in_bump && v > 1.0) {
      bump_peak = std::max(bump_peak, v);
    } else if (in_bump && v == 1.0) {
      in_bump = false;
      ++bumps;
      const double length = t - bump_start;
      EXPECT_GE(length, 5.0 - 2 * dt);
      EXPECT_LE(length, 15.0 + 2 * dt);
      EXPECT_GE(bump_peak, 9.9);
    }
    prev = v;
  }
  EXPECT_NEAR(bumps, horizon_s / 40.0, 0.1 * horizon_s / 40.0);
  EXPECT_GT(at_one / horizon_s, 0.6);
  EXPECT_LT(at_one / horizon_s, 0.9);
  EXPECT_GT(max_factor, 90.0);
  EXPECT_LT(max_dlog, 0.035);  // smooth: < 3.5 % change per 10 ms
}

TEST(VisionNoiseFactor, PureFunctionOfSeedAndTime) {
  const VisionNoiseFactor a(5), b(5), c(6);
  int differ = 0;
  for (double t = 1000.0; t > 0.0; t -= 0.37) {  // any order
    EXPECT_EQ(a.at(t), b.at(t));
    differ += a.at(t) != c.at(t) ? 1 : 0;
  }
  EXPECT_GT(differ, 100);
  EXPECT_EQ(a.at(-5.0), 1.0);
  VisionNoiseFactorOptions quiet;
  quiet.start_s = 20.0;
  const VisionNoiseFactor d(5, quiet);
  for (double t = 0.0; t < 20.0; t += 0.1) EXPECT_EQ(d.at(t), 1.0);
}

}  // namespace
}  // namespace navbox::sim
