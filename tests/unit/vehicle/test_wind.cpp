// The wind model (deterministic from the seed, 1 − cos gust shape, Dryden-like
// turbulence statistics) and its effect on a hovering vehicle.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/vehicle/simulated_quadrotor.hpp"
#include "sim/vehicle/wind_model.hpp"
#include "vehicle_test_util.hpp"

namespace navbox::sim {
namespace {

using test::airborne_options;
using test::command;

constexpr std::int64_t kDt_ns = 1'000'000;

TEST(WindModel, CalmByDefault) {
  WindModel w(WindOptions{}, kDt_ns, 1);
  for (int k = 0; k < 10'000; ++k) {
    w.advance();
    ASSERT_EQ(w.wind_nav_mps(), Eigen::Vector3d::Zero());
  }
  EXPECT_EQ(w.gusts_started(), 0u);
  SimulatedQuadrotor q(SimulatedQuadrotorOptions{}, 1);
  EXPECT_EQ(q.wind_nav_mps(), Eigen::Vector3d::Zero());
}

TEST(WindModel, DeterministicFromTheSeed) {
  const WindOptions o = WindOptions::gusty_outdoor();
  WindModel a(o, kDt_ns, 42), b(o, kDt_ns, 42), c(o, kDt_ns, 43);
  double max_diff = 0.0;
  for (int k = 0; k < 20'000; ++k) {
    a.advance();
    b.advance();
    c.advance();
    ASSERT_EQ(a.wind_nav_mps(), b.wind_nav_mps()) << k;
    max_diff = std::max(max_diff, (a.wind_nav_mps() - c.wind_nav_mps()).norm());
  }
  EXPECT_GT(max_diff, 0.1);
}

TEST(WindModel, GustsHaveTheOneMinusCosineShape) {
  WindOptions o;
  o.gusts.mean_interval_s = 2.0;
  o.gusts.min_duration_s = 1.0;
  o.gusts.max_duration_s = 2.0;
  WindModel w(o, kDt_ns, 9);
  int gusts_checked = 0;
  double start = -1.0, amplitude = 0.0, duration = 0.0;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  for (int k = 0; k < 60'000; ++k) {
    w.advance();
    const double t = w.time_s();
    if (w.gust_active() && start < 0.0) {
      start = w.gust_start_s();
      amplitude = w.gust_amplitude_mps();
      duration = w.gust_duration_s();
      EXPECT_GE(duration, 1.0);
      EXPECT_LE(duration, 2.0);
      direction = w.gust_direction_nav();
      EXPECT_GE(amplitude, 1.0);
      EXPECT_LE(amplitude, 3.0);
      EXPECT_NEAR(direction.norm(), 1.0, 1e-12);
      EXPECT_LE(std::abs(std::asin(direction.z())), 0.2 + 1e-12);
    }
    if (start >= 0.0) {
      if (!w.gust_active()) {
        EXPECT_EQ(w.gust_nav_mps(), Eigen::Vector3d::Zero());
        start = -1.0;
        ++gusts_checked;
        continue;
      }
      const double tau = t - start;
      ASSERT_GE(tau, 0.0);
      ASSERT_LE(tau, duration + 1e-9);
      const Eigen::Vector3d g = w.gust_nav_mps();
      EXPECT_NEAR(g.cross(direction).norm(), 0.0, 1e-9);  // along its direction
      EXPECT_GE(g.dot(direction), -1e-12);
      const double shape = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * tau / duration));
      EXPECT_NEAR(g.norm(), amplitude * shape, 1e-9);
    } else {
      EXPECT_EQ(w.gust_nav_mps(), Eigen::Vector3d::Zero());
    }
  }
  EXPECT_GE(gusts_checked, 10);
  EXPECT_EQ(static_cast<int>(w.gusts_started()), gusts_checked + (w.gust_active() ? 1 : 0));
}

TEST(WindModel, GustPeakIsItsAmplitudeAtItsMiddle) {
  WindOptions o;
  o.gusts.mean_interval_s = 1.0;
  o.gusts.min_duration_s = o.gusts.max_duration_s = 2.0;  // so the middle is known
  WindModel w(o, kDt_ns, 3);
  while (!w.gust_active()) w.advance();
  const double start = w.gust_start_s();
  while (w.time_s() < start + 0.5) w.advance();
  const double quarter = w.gust_nav_mps().norm();
  while (w.time_s() < start + 1.0) w.advance();
  EXPECT_NEAR(w.gust_nav_mps().norm(), w.gust_amplitude_mps(), 1e-4);
  EXPECT_NEAR(quarter, 0.5 * w.gust_amplitude_mps(), 5e-3);
}

TEST(WindModel, TurbulenceHasItsSigmaAndCorrelationTime) {
  WindOptions o;
  o.turbulence.sigma_horizontal_mps = 0.8;
  o.turbulence.sigma_vertical_mps = 0.3;
  o.turbulence.length_scale_horizontal_m = 0.5;  // τ = L / V = 0.5 s at V = 1 m/s
  o.turbulence.length_scale_vertical_m = 0.25;
  WindModel w(o, kDt_ns, 5);
  const int n = 600'000, lag = 500;  // 600 s; lag 0.5 s = τ
  std::vector<double> x(n);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    w.advance();
    const Eigen::Vector3d t = w.turbulence_nav_mps();
    x[static_cast<std::size_t>(k)] = t.x();
    sum += t;
    sum2 += t.cwiseProduct(t);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d sigma = (sum2 / n - mean.cwiseProduct(mean)).cwiseSqrt();
  EXPECT_NEAR(sigma.x(), 0.8, 0.08);
  EXPECT_NEAR(sigma.y(), 0.8, 0.08);
  EXPECT_NEAR(sigma.z(), 0.3, 0.03);
  double c = 0.0;
  for (int k = 0; k + lag < n; ++k) {
    c += (x[static_cast<std::size_t>(k)] - mean.x()) *
         (x[static_cast<std::size_t>(k + lag)] - mean.x());
  }
  c /= (n - lag) * sigma.x() * sigma.x();
  EXPECT_NEAR(c, std::exp(-1.0), 0.1);  // autocorrelation e^{−lag V/L}
}

TEST(WindModel, InvalidOptionsFallBackToCalm) {
  WindOptions o = WindOptions::gusty_outdoor();
  o.turbulence.sigma_horizontal_mps = -1.0;
  WindModel w(o, kDt_ns, 1);
  EXPECT_FALSE(w.options_valid());
  w.advance();
  EXPECT_EQ(w.wind_nav_mps(), Eigen::Vector3d::Zero());
}

TEST(WindOnVehicle, GustPushesTheHoveringVehicleInItsDirection) {
  SimulatedQuadrotorOptions o = airborne_options(20.0);
  o.wind.gusts.mean_interval_s = 0.5;
  o.wind.gusts.min_amplitude_mps = o.wind.gusts.max_amplitude_mps = 3.0;
  o.wind.gusts.min_duration_s = o.wind.gusts.max_duration_s = 2.0;
  SimulatedQuadrotor q(o, 11);
  const double hover = q.parameters().hover_fraction();
  while (!q.wind().gust_active()) q.step(command(0.0, 0.0, 0.0, hover));
  const Eigen::Vector3d p_start = q.state().p_nav_body_m;
  EXPECT_EQ(q.state().v_nav_body_mps, Eigen::Vector3d::Zero());  // still air so far
  const Eigen::Vector3d d = q.wind().gust_direction_nav();
  while (q.wind().gust_active()) q.step(command(0.0, 0.0, 0.0, hover));
  const Eigen::Vector2d moved = (q.state().p_nav_body_m - p_start).head<2>();
  // Rotor drag 0.35 1/s on a 3 m/s gust: ~0.5 m/s² at its peak, ~1 m moved.
  EXPECT_GT(moved.norm(), 0.3);
  EXPECT_GT(moved.normalized().dot(d.head<2>().normalized()), 0.95);
}

}  // namespace
}  // namespace navbox::sim
