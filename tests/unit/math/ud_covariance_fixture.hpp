// The fixture of the UdCovariance tests (test_ud_covariance.cpp,
// test_ud_prediction.cpp): the production capacity (99 states, 40 noise
// channels) beside the dense reference fed the same inputs, with the
// tolerance of each scalar type.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <vector>
#include <cmath>
#include <cstdlib>
#include <string>
#include <limits>
#include <memory>
#include <type_traits>

#include "rt_core/math/ud_covariance.hpp"
#include "sim/scenarios/dense_covariance.hpp"
#include "tests/unit/math/random_predictions.hpp"

namespace navbox::test {

constexpr int kCapacity = 99;
constexpr int kMaxNoise = 40;
template <typename S>
using Ud = math::UdCovariance<S, kCapacity, kMaxNoise>;
using Ref = reference::DenseCovariance<double, kCapacity, kMaxNoise>;

template <typename S>
class UdCovarianceTest : public ::testing::Test {
 protected:
  static constexpr double kTol = std::is_same_v<S, double> ? 1e-9 : 1e-4;

  void init(const Eigen::MatrixXd& p) {
    ASSERT_TRUE(ud->initialize(p.cast<S>()));
    ASSERT_TRUE(ref->initialize(p));
  }
  void predict(const PredictionSpec& s) {
    ASSERT_TRUE(apply(s, *ud));
    ASSERT_TRUE(apply(s, *ref));
  }
  /// Scalar update on both; delta_ud / delta_ref accumulate the corrections.
  bool update(const Eigen::VectorXd& h, double innovation, double r) {
    const Eigen::Matrix<S, Eigen::Dynamic, 1> hs = h.cast<S>();
    const bool a = ud->scalar_update(hs.data(), S(innovation), S(r), delta_ud.data());
    const bool b = ref->scalar_update(h.data(), innovation, r, delta_ref.data());
    EXPECT_EQ(a, b);
    return a;
  }
  [[nodiscard]] double err() const { return relative_error(*ud, *ref); }
  [[nodiscard]] double delta_err() const {
    const int n = ud->size();
    return (delta_ud.head(n).template cast<double>() - delta_ref.head(n)).norm() /
           std::max(delta_ref.head(n).norm(), 1e-300);
  }
  Eigen::VectorXd random_h(int n) {
    Eigen::VectorXd h = Eigen::VectorXd::Zero(n);
    const int nnz = uniform_int(rng, 1, std::min(n, 12));
    for (int k = 0; k < nnz; ++k) h(uniform_int(rng, 0, n - 1)) = uniform(rng, -1.0, 1.0);
    return h;
  }
  void reset_delta() {
    delta_ud.setZero();
    delta_ref.setZero();
  }

  // NAVBOX_TEST_SEED draws other random cases (stress runs); 1234 by default.
  Rng rng{std::getenv("NAVBOX_TEST_SEED") ? std::stoull(std::getenv("NAVBOX_TEST_SEED")) : 1234U};
  std::unique_ptr<Ud<S>> ud = std::make_unique<Ud<S>>();
  std::unique_ptr<Ref> ref = std::make_unique<Ref>();
  Eigen::Matrix<S, kCapacity, 1> delta_ud = Eigen::Matrix<S, kCapacity, 1>::Zero();
  Eigen::Matrix<double, kCapacity, 1> delta_ref = Eigen::Matrix<double, kCapacity, 1>::Zero();
};

using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(UdCovarianceTest, Scalars);

}  // namespace navbox::test
