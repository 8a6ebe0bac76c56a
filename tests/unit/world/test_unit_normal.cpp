// The ziggurat normal generator used by all sensor models.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/world/unit_normal.hpp"

namespace navbox::sim {
namespace {

TEST(UnitNormal, MomentsAndTails) {
  std::mt19937_64 rng(123);
  UnitNormal normal;
  const int n = 2'000'000;
  double s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0;
  int beyond_1 = 0, beyond_2 = 0, beyond_r = 0, beyond_4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = normal(rng);
    s1 += x;
    s2 += x * x;
    s3 += x * x * x;
    s4 += x * x * x * x;
    const double a = std::abs(x);
    beyond_1 += a > 1.0;
    beyond_2 += a > 2.0;
    beyond_r += a > 3.442619855899;  // the ziggurat's tail
    beyond_4 += a > 4.0;
  }
  const double N = n;
  EXPECT_NEAR(s1 / N, 0.0, 0.003);
  EXPECT_NEAR(s2 / N, 1.0, 0.004);
  EXPECT_NEAR(s3 / N, 0.0, 0.01);
  EXPECT_NEAR(s4 / N, 3.0, 0.03);
  EXPECT_NEAR(beyond_1 / N, 0.317311, 0.0015);
  EXPECT_NEAR(beyond_2 / N, 0.0455003, 0.0005);
  EXPECT_NEAR(beyond_r / N, 5.7596e-4, 0.6e-4);
  EXPECT_NEAR(beyond_4 / N, 6.3342e-5, 2.5e-5);
}

TEST(UnitNormal, DeterministicGivenEngine) {
  std::mt19937_64 a(9), b(9);
  UnitNormal na, nb;
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(na(a), nb(b));
}

}  // namespace
}  // namespace navbox::sim
