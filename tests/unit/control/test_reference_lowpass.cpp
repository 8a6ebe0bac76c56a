// The reference filter lambda^M / (s + lambda)^M (reference_lowpass.hpp):
// unit DC gain, the step response of order M exactly, the exact step for a
// linearly moving input (against a fine Runge-Kutta solution of the chain),
// velocity and acceleration outputs that are the derivatives of the position
// output, |velocity| <= the input's speed, a bandwidth change that keeps the
// output derivatives, and the frame transform. For M = 4, 5, 6.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "rt_core/control/reference_lowpass.hpp"

namespace navbox::control {
namespace {

constexpr double kDt = 0.01;

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

/// Step response of lambda^M/(s+lambda)^M and its first derivative.
double step_response(int m, double lambda, double t) {
  double sum = 0.0;
  for (int k = 0; k < m; ++k) sum += std::pow(lambda * t, k) / factorial(k);
  return 1.0 - std::exp(-lambda * t) * sum;
}
double impulse_response(int m, double lambda, double t) {
  return lambda * std::exp(-lambda * t) * std::pow(lambda * t, m - 1) / factorial(m - 1);
}

template <typename T>
class ReferenceLowpassTest : public ::testing::Test {};
template <int M>
struct Order {
  static constexpr int value = M;
};
using Orders = ::testing::Types<Order<4>, Order<5>, Order<6>>;
TYPED_TEST_SUITE(ReferenceLowpassTest, Orders);

TYPED_TEST(ReferenceLowpassTest, UnitDcGainAndRampLagOfMOverLambda) {
  constexpr int M = TypeParam::value;
  ReferenceLowpass<M> f(2.0);
  f.reset(Eigen::Vector3d::Zero());
  const Eigen::Vector3d u(2.5, -1.0, 0.75);
  for (int k = 0; k < 3000; ++k) f.step(u, kDt);
  EXPECT_LT((f.position_nav_m() - u).norm(), 1e-12);
  EXPECT_LT(f.velocity_nav_mps().norm(), 1e-12);
  // A ramp r t is followed with the constant lag M r / lambda.
  const Eigen::Vector3d r(0.3, 0.1, -0.2);
  Eigen::Vector3d input = u;
  for (int k = 0; k < 3000; ++k) {
    input += kDt * r;
    f.step(input, kDt);
  }
  EXPECT_LT((f.position_nav_m() - (input - double(M) * r / 2.0)).norm(), 1e-10);
  EXPECT_LT((f.velocity_nav_mps() - r).norm(), 1e-10);
  EXPECT_LT(f.acceleration_nav_mps2().norm(), 1e-10);
}

TYPED_TEST(ReferenceLowpassTest, StepResponseIsThatOfOrderM) {
  constexpr int M = TypeParam::value;
  const double lambda = 3.0;
  ReferenceLowpass<M> f(lambda);
  f.reset(Eigen::Vector3d::Zero());
  f.set_input(Eigen::Vector3d::Ones());  // a step held from t = 0
  double worst = 0.0, worst_velocity = 0.0, differs_from_m_minus_1 = 0.0;
  for (int k = 1; k <= 500; ++k) {
    f.step(Eigen::Vector3d::Ones(), kDt);
    const double t = k * kDt;
    worst = std::max(worst, std::abs(f.position_nav_m().x() - step_response(M, lambda, t)));
    worst_velocity = std::max(worst_velocity,
                              std::abs(f.velocity_nav_mps().y() - impulse_response(M, lambda, t)));
    differs_from_m_minus_1 =
        std::max(differs_from_m_minus_1,
                 std::abs(step_response(M - 1, lambda, t) - step_response(M, lambda, t)));
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_LT(worst_velocity, 1e-12);
  EXPECT_GT(differs_from_m_minus_1, 0.05);  // the check tells the orders apart
}

/// Continuous chain with a piecewise-linear input, RK4 with 1000 substeps.
template <int M>
struct FineChain {
  std::array<double, M> x{};
  double lambda;
  void step(double u0, double u1, double dt) {
    const int n = 1000;
    const double h = dt / n;
    auto rate = [&](const std::array<double, M>& s, double u) {
      std::array<double, M> d{};
      d[0] = lambda * (u - s[0]);
      for (int i = 1; i < M; ++i)
        d[std::size_t(i)] = lambda * (s[std::size_t(i - 1)] - s[std::size_t(i)]);
      return d;
    };
    auto add = [](std::array<double, M> a, const std::array<double, M>& b, double c) {
      for (int i = 0; i < M; ++i) a[std::size_t(i)] += c * b[std::size_t(i)];
      return a;
    };
    for (int i = 0; i < n; ++i) {
      const double ua = u0 + (u1 - u0) * (i * h) / dt;
      const double um = u0 + (u1 - u0) * ((i + 0.5) * h) / dt;
      const double ub = u0 + (u1 - u0) * ((i + 1) * h) / dt;
      const auto k1 = rate(x, ua);
      const auto k2 = rate(add(x, k1, 0.5 * h), um);
      const auto k3 = rate(add(x, k2, 0.5 * h), um);
      const auto k4 = rate(add(x, k3, h), ub);
      for (int j = 0; j < M; ++j) {
        x[std::size_t(j)] += h / 6.0 *
                             (k1[std::size_t(j)] + 2.0 * k2[std::size_t(j)] +
                              2.0 * k3[std::size_t(j)] + k4[std::size_t(j)]);
      }
    }
  }
};

TYPED_TEST(ReferenceLowpassTest, StepIsExactForALinearlyMovingInput) {
  constexpr int M = TypeParam::value;
  const double lambda = 2.5;
  LowpassChain<M, 1> f(lambda);
  FineChain<M> fine{{}, lambda};
  double u = 0.0, worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double u_next = std::sin(0.05 * k) + 0.3 * (k % 7 == 0 ? 1.0 : 0.0);
    f.step(Eigen::Matrix<double, 1, 1>(u_next), kDt);
    fine.step(u, u_next, kDt);
    u = u_next;
    for (int i = 0; i < M; ++i) {
      worst = std::max(worst, std::abs(f.state(i)(0) - fine.x[std::size_t(i)]));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TYPED_TEST(ReferenceLowpassTest, VelocityAndAccelerationAreDerivativesOfThePosition) {
  constexpr int M = TypeParam::value;
  const double dt = 0.001;
  ReferenceLowpass<M> f(3.0);
  f.reset(Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> p, v, a;
  for (int k = 1; k <= 4000; ++k) {
    const double t = k * dt;
    f.step(Eigen::Vector3d(std::sin(1.3 * t), t * t, (t > 1.0 ? t - 1.0 : 0.0)), dt);
    p.push_back(f.position_nav_m());
    v.push_back(f.velocity_nav_mps());
    a.push_back(f.acceleration_nav_mps2());
  }
  double worst_v = 0.0, worst_a = 0.0;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    worst_v = std::max(worst_v, ((p[k + 1] - p[k - 1]) / (2.0 * dt) - v[k]).norm());
    worst_a = std::max(worst_a, ((v[k + 1] - v[k - 1]) / (2.0 * dt) - a[k]).norm());
  }
  // Central differences are O(dt^2) accurate.
  EXPECT_LT(worst_v, 1e-5);
  EXPECT_LT(worst_a, 1e-4);
}

TYPED_TEST(ReferenceLowpassTest, SpeedNeverExceedsTheInputsSpeed) {
  constexpr int M = TypeParam::value;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ReferenceLowpass<M> f(4.0);
  f.reset(Eigen::Vector3d::Zero());
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  const double v_max = 1.5;
  double worst = 0.0;
  Eigen::Vector3d dir = Eigen::Vector3d::UnitX();
  for (int k = 0; k < 20000; ++k) {
    // Legs of 5 s in random directions: 3 s at full speed, then random speeds.
    if (k % 500 == 0) dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double speed = k % 500 < 300 ? v_max : v_max * std::abs(u(rng));
    point += speed * kDt * dir;
    f.step(point, kDt);
    worst = std::max(worst, f.velocity_nav_mps().norm());
  }
  EXPECT_LE(worst, v_max * (1.0 + 1e-12));
  EXPECT_GT(worst, 0.9 * v_max);
}

TYPED_TEST(ReferenceLowpassTest, BandwidthChangeKeepsTheOutputDerivatives) {
  constexpr int M = TypeParam::value;
  LowpassChain<M, 3> f(2.0);
  for (int k = 1; k <= 150; ++k) {
    const double t = k * kDt;
    f.step(Eigen::Vector3d(t, std::sin(3.0 * t), -0.5 * t * t), kDt);
  }
  std::array<Eigen::Vector3d, M> before;
  for (int n = 0; n < M; ++n) before[std::size_t(n)] = f.derivative(n);
  f.set_bandwidth(0.7);
  EXPECT_EQ(f.bandwidth_radps(), 0.7);
  for (int n = 0; n < M; ++n) {
    EXPECT_LT((f.derivative(n) - before[std::size_t(n)]).norm(),
              1e-9 * (1.0 + before[std::size_t(n)].norm()))
        << "derivative " << n;
  }
}

TYPED_TEST(ReferenceLowpassTest, FrameChangeMovesEveryState) {
  constexpr int M = TypeParam::value;
  ReferenceLowpass<M> a(2.0), b(2.0);
  a.reset(Eigen::Vector3d(1.0, 2.0, 3.0));
  b.reset(Eigen::Vector3d(1.0, 2.0, 3.0));
  const Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p_ref(-2.0, 0.5, 1.0);
  Eigen::Vector3d input(1.0, 2.0, 3.0);
  for (int k = 0; k < 400; ++k) {
    input += Eigen::Vector3d(0.01, -0.005, 0.002 * std::sin(0.1 * k));
    a.step(input, kDt);
    if (k == 200) b.change_frame(r, p_ref);
    b.step(k >= 200 ? Eigen::Vector3d(r.transpose() * (input - p_ref)) : input, kDt);
    if (k >= 200) {
      ASSERT_LT((b.position_nav_m() - r.transpose() * (a.position_nav_m() - p_ref)).norm(), 1e-12);
      ASSERT_LT((b.velocity_nav_mps() - r.transpose() * a.velocity_nav_mps()).norm(), 1e-12);
      ASSERT_LT((b.acceleration_nav_mps2() - r.transpose() * a.acceleration_nav_mps2()).norm(),
                1e-12);
    }
  }
}

}  // namespace
}  // namespace navbox::control
