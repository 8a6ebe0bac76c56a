// UdCovariance (production capacity 99, 40 noise channels) against the dense
// reference: U D U^T = P to 1e-9 (double) and 1e-4 (float, against the double
// reference of the same inputs) relative Frobenius, for every kind of
// generalized prediction of the Local Reference filter, scalar updates,
// read-outs and refusals.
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
namespace {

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

TYPED_TEST(UdCovarianceTest, InitializeDiagonal) {
  using S = TypeParam;
  for (int k = 0; k <= 14; ++k) {
    const int n = slot_index(k);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = std::pow(10.0, uniform(this->rng, -6.0, 2.0));
    v(0) = 0.0;  // zero variance is allowed
    ASSERT_TRUE(this->ud->initialize_diagonal(v.cast<S>(), n));
    ASSERT_TRUE(this->ref->initialize_diagonal(v, n));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n;
    EXPECT_TRUE(this->ud->valid());
  }
  const Eigen::MatrixXd before = snapshot(*this->ud);
  Eigen::VectorXd bad = Eigen::VectorXd::Ones(20);
  bad(7) = -1e-3;
  EXPECT_FALSE(this->ud->initialize_diagonal(bad.cast<S>(), 20));
  bad(7) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(this->ud->initialize_diagonal(bad.cast<S>(), 20));
  bad(7) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(this->ud->initialize_diagonal(bad.cast<S>(), 20));
  EXPECT_FALSE(this->ud->initialize_diagonal(Eigen::VectorXd::Ones(100).cast<S>(), 100));
  EXPECT_TRUE(identical(snapshot(*this->ud), before));
}

TYPED_TEST(UdCovarianceTest, InitializeFromFullPsd) {
  for (int trial = 0; trial < 30; ++trial) {
    const int n = trial < 15 ? slot_index(trial % 15) : uniform_int(this->rng, 3, kCapacity);
    // Every third P singular: duplicated states (as right after a clone) and
    // zero variances. (A generic rank-deficient P is not used: there the
    // unpivoted factorization's pivot round-off, ~eps * cond of the trailing
    // block, can exceed the refusal tolerance and it is refused.)
    const Eigen::MatrixXd p = trial % 3 == 2 ? random_singular_psd(this->rng, n, n / 3, n / 10)
                                             : random_psd(this->rng, n);
    ASSERT_NO_FATAL_FAILURE(this->init(p)) << "trial " << trial << " n=" << n;
    EXPECT_LT(this->err(), this->kTol) << "n=" << n;
    EXPECT_TRUE(this->ud->valid());
    for (int i = 0; i < n; ++i) {
      EXPECT_GE(this->ud->d(i), 0);
      for (int j = 0; j < i; ++j) ASSERT_EQ(this->ud->u(i, j), 0) << "U not upper triangular";
    }
  }
}

TYPED_TEST(UdCovarianceTest, InitializeRefusesInvalidAndKeepsOldFactor) {
  using S = TypeParam;
  this->init(random_psd(this->rng, 33));
  const Eigen::MatrixXd before = snapshot(*this->ud);
  const Eigen::MatrixXd good = random_psd(this->rng, 27);
  auto refuse = [&](const Eigen::MatrixXd& p, const char* what) {
    EXPECT_FALSE(this->ud->initialize(p.cast<S>())) << what;
    EXPECT_TRUE(identical(snapshot(*this->ud), before)) << what;
  };
  Eigen::MatrixXd p = good;
  p(3, 5) += 1e-2;
  refuse(p, "non-symmetric");
  p = good;
  p(20, 20) = -1e-3;
  refuse(p, "negative diagonal");
  // Indefinite with a clearly negative eigenvalue but a positive diagonal.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(good);
  Eigen::VectorXd lambda = es.eigenvalues();
  lambda(0) = -0.1 * lambda.maxCoeff();
  refuse(es.eigenvectors() * lambda.asDiagonal() * es.eigenvectors().transpose(), "indefinite");
  // Zero pivot with a non-zero coupling: [[1, 1], [1, 0]] hidden in a PSD P.
  p = Eigen::MatrixXd::Identity(10, 10);
  p(9, 9) = 0.0;
  p(2, 9) = p(9, 2) = 0.5;
  refuse(p, "indefinite, zero pivot");
  p = good;
  p(4, 6) = p(6, 4) = std::numeric_limits<double>::quiet_NaN();
  refuse(p, "NaN");
  p = good;
  p(1, 1) = std::numeric_limits<double>::infinity();
  refuse(p, "Inf");
  refuse(Eigen::MatrixXd::Identity(100, 100), "beyond capacity");
  EXPECT_FALSE(this->ud->initialize(Eigen::MatrixXd::Identity(4, 5).cast<S>()));
  EXPECT_TRUE(identical(snapshot(*this->ud), before));
}

TYPED_TEST(UdCovarianceTest, SetFactorsGivesUDUt) {
  using S = TypeParam;
  for (int n : {1, 15, 27, kCapacity}) {
    Eigen::MatrixXd u = Eigen::MatrixXd::Identity(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) u(i, j) = uniform(this->rng, -0.5, 0.5);
    }
    Eigen::VectorXd d(n);
    for (int i = 0; i < n; ++i) d(i) = std::pow(10.0, uniform(this->rng, -4.0, 1.0));
    d(0) = 0.0;  // zero variance is allowed
    // Round to S first, so that the reference holds exactly the factors set.
    const Eigen::MatrixXd us = u.cast<S>().template cast<double>();
    const Eigen::VectorXd ds = d.cast<S>().template cast<double>();
    ASSERT_TRUE(this->ud->set_factors(us.cast<S>(), ds.cast<S>())) << "n=" << n;
    const Eigen::MatrixXd p = us * ds.asDiagonal() * us.transpose();
    ASSERT_TRUE(this->ref->initialize(0.5 * (p + p.transpose())));
    EXPECT_EQ(this->ud->size(), n);
    EXPECT_LT(this->err(), this->kTol) << "n=" << n;
    EXPECT_TRUE(this->ud->valid());
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(this->ud->d(i), S(ds(i)));
      for (int j = 0; j < n; ++j) EXPECT_EQ(this->ud->u(i, j), S(us(i, j)));
    }
  }
}

TYPED_TEST(UdCovarianceTest, SetFactorsRefusesInvalidAndKeepsOldFactor) {
  using S = TypeParam;
  this->init(random_psd(this->rng, 33));
  const Eigen::MatrixXd before = snapshot(*this->ud);
  const int n = 12;
  Eigen::MatrixXd good_u = Eigen::MatrixXd::Identity(n, n);
  good_u(2, 7) = 0.3;
  const Eigen::VectorXd good_d = Eigen::VectorXd::Ones(n);
  auto refuse = [&](const Eigen::MatrixXd& u, const Eigen::VectorXd& d, const char* what) {
    EXPECT_FALSE(this->ud->set_factors(u.cast<S>(), d.cast<S>())) << what;
    EXPECT_TRUE(identical(snapshot(*this->ud), before)) << what;
  };
  Eigen::MatrixXd u = good_u;
  u(4, 4) = 2.0;
  refuse(u, good_d, "diagonal of U not 1");
  u = good_u;
  u(7, 2) = 1e-3;
  refuse(u, good_d, "nonzero below the diagonal");
  u = good_u;
  u(1, 9) = std::numeric_limits<double>::quiet_NaN();
  refuse(u, good_d, "NaN in U");
  Eigen::VectorXd d = good_d;
  d(5) = -1e-6;
  refuse(good_u, d, "negative d");
  d(5) = std::numeric_limits<double>::infinity();
  refuse(good_u, d, "Inf d");
  refuse(good_u, Eigen::VectorXd::Ones(n + 1), "d of another size");
  refuse(Eigen::MatrixXd::Identity(n, n + 1), good_d, "U not square");
  refuse(Eigen::MatrixXd::Identity(100, 100), Eigen::VectorXd::Ones(100), "beyond capacity");
}

TYPED_TEST(UdCovarianceTest, Propagation) {
  for (int trial = 0; trial < 15; ++trial) {
    const int n = slot_index(trial);
    this->init(random_psd(this->rng, n));
    for (int step = 0; step < 5; ++step) {
      this->predict(random_propagation(this->rng, n));
      EXPECT_LT(this->err(), this->kTol) << "n=" << n << " step=" << step;
    }
  }
}

TYPED_TEST(UdCovarianceTest, CloneInPrediction) {
  for (int trial = 0; trial < 14; ++trial) {
    const int n = slot_index(trial);
    this->init(random_psd(this->rng, n));
    this->predict(random_clone_prediction(this->rng, n));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n;
    this->predict(random_propagation(this->rng, n + kSlot));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n;
  }
}

// Right after a noise-free clone over a tiny time the covariance is
// (near-)singular: the clone equals p and attitude of the main state. Inputs
// are rounded to S for the reference as well: 1 + 1e-6 f keeps only ~6 % of
// the 1e-6 f in float, so otherwise the problems themselves would differ.
TYPED_TEST(UdCovarianceTest, CloneNearSingular) {
  using S = TypeParam;
  const Eigen::MatrixXd zero_g = Eigen::MatrixXd::Zero(kMain, kMain);
  const Eigen::VectorXd zero_q = Eigen::VectorXd::Zero(kMain);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = slot_index(trial % 6);
    const bool exact = trial % 2 == 1;  // Phi = I and Q = 0: exactly singular
    this->init(random_psd(this->rng, n).template cast<S>().template cast<double>());
    this->reset_delta();
    const Eigen::MatrixXd phi1 =
        exact ? Eigen::MatrixXd::Identity(kMain, kMain) : tiny_transition(this->rng, 1e-6);
    const Eigen::MatrixXd phi2 =
        exact ? Eigen::MatrixXd::Identity(kMain, kMain) : tiny_transition(this->rng, 1e-6);
    const Eigen::VectorXd q2 = exact ? zero_q : random_q(this->rng, kMain, 1e-12);
    this->predict(rounded_to<S>(
        clone_prediction(n, phi1, phi2, zero_g, zero_q, randn(this->rng, kMain, kMain), q2)));
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial;
    EXPECT_TRUE(this->ud->valid());
    // Delta-pose-like updates on the (near-)singular difference main - clone.
    for (int a = 0; a < 3; ++a) {
      Eigen::VectorXd h = Eigen::VectorXd::Zero(n + kSlot);
      h(a) = 1.0;
      h(kMain + a) = -1.0;
      h(4) = 0.25;  // and a little of the velocity, which is not degenerate
      EXPECT_TRUE(this->update(h, 0x1p-7, 0x1p-13));  // exact in float
    }
    this->predict(rounded_to<S>(random_clone_prediction(this->rng, n + kSlot)));
    this->predict(rounded_to<S>(random_propagation(this->rng, n + 2 * kSlot)));
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial;
    // The correction in float: a float factor of P ~ 1 cannot hold the 1e-12
    // variance of main - clone (its U entries round at 6e-8), so the part of
    // the gain along that direction is coarse; P itself stays within 1e-4.
    const double delta_tol = std::is_same_v<S, double> ? 1e-8 : 3e-2;
    EXPECT_LT(this->delta_err(), delta_tol) << "trial " << trial;
    EXPECT_TRUE(this->ud->valid());
  }
}

TYPED_TEST(UdCovarianceTest, Marginalization) {
  for (int trial = 0; trial < 12; ++trial) {
    const int n = trial < 3 ? kCapacity : slot_index(uniform_int(this->rng, 1, 14));
    const int slots = slot_count(n);
    const int which[3] = {0, slots / 2, slots - 1};  // newest, middle, oldest
    this->init(random_psd(this->rng, n));
    this->predict(random_propagation(this->rng, n));
    this->predict(marginalization(n, which[trial % 3]));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n << " slot " << which[trial % 3];
    EXPECT_EQ(this->ud->size(), n - kSlot);
  }
}

// States no row uses are marginalized by rank-one updates before the
// triangularization, several sweeps of up to six at a time: any subset (the
// main state's, scattered, whole slots, all but one), singular factors
// included, with the main rows computed in the same prediction or not.
TYPED_TEST(UdCovarianceTest, MarginalizationOfAnySubset) {
  for (int trial = 0; trial < 24; ++trial) {
    const int n = trial < 4 ? kCapacity : slot_index(uniform_int(this->rng, 1, 14));
    this->init(trial % 3 == 2 ? random_singular_psd(this->rng, n, 4, 3) : random_psd(this->rng, n));
    const int keep_count = trial == 1 ? 1 : uniform_int(this->rng, 1, n - 1);
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[std::size_t(i)] = i;
    std::shuffle(order.begin(), order.end(), this->rng);
    std::vector<bool> kept(static_cast<std::size_t>(n), false);
    for (int i = 0; i < keep_count; ++i) kept[std::size_t(order[std::size_t(i)])] = true;
    PredictionSpec spec;
    spec.old_size = n;
    spec.g.resize(0, 0);
    spec.q.resize(0);
    const bool computed = trial % 2 == 0 && kept[0];
    spec.phi.resize(computed ? 1 : 0, n);
    if (computed) {  // one computed row from the kept states: x0 + 0.5 x_last kept
      spec.phi.setZero();
      spec.phi(0, 0) = 1.0;
      for (int i = n - 1; i > 0; --i) {
        if (kept[std::size_t(i)]) {
          spec.phi(0, i) = 0.5;
          break;
        }
      }
    }
    for (int i = computed ? 1 : 0; i < n; ++i) {
      if (kept[std::size_t(i)]) spec.copy_from.push_back(i);
    }
    spec.new_size = spec.computed() + int(spec.copy_from.size());
    this->predict(spec);
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial << " n=" << n << " kept " << keep_count;
    EXPECT_TRUE(this->ud->valid());
    EXPECT_EQ(this->ud->size(), spec.new_size);
  }
}

TYPED_TEST(UdCovarianceTest, PrfAugmentation) {
  for (int trial = 0; trial < 14; ++trial) {
    const int n = slot_index(trial);
    this->init(random_psd(this->rng, n));
    const int from = trial == 0 ? -1 : uniform_int(this->rng, -1, trial - 1);
    this->predict(prf_augmentation(this->rng, n, from));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n << " from " << from;
    this->predict(random_propagation(this->rng, n + kSlot));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n << " from " << from;
  }
}

TYPED_TEST(UdCovarianceTest, ReferenceSwitch) {
  for (int trial = 0; trial < 14; ++trial) {
    const int n = slot_index(trial + 1);
    this->init(random_psd(this->rng, n));
    const int to = uniform_int(this->rng, 0, trial);
    this->predict(reference_switch(this->rng, n, to));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n << " new reference " << to;
  }
}

// A switch-like prediction whose rows at the top are not triangularized:
// copies of the newest slots at the top, below them each other slot as two
// noise-free triples B x_i + C x_ref (B random and invertible, or singular
// for one triple, which must then be triangularized), the reference hinted to
// the peak and marginalized, the main state computed with noise; singular
// factors included.
TYPED_TEST(UdCovarianceTest, MixedTriplesBelowThePeak) {
  for (int trial = 0; trial < 24; ++trial) {
    const int slots = trial < 4 ? 14 : uniform_int(this->rng, 2, 14);
    const int n = slot_index(slots);
    this->init(trial % 3 == 2 ? random_singular_psd(this->rng, n, 4, 3) : random_psd(this->rng, n));
    const int reference = uniform_int(this->rng, 0, slots - 1);
    const int copied = uniform_int(this->rng, 0, slots - 1);  // of the other slots, the last ones
    const int singular_triple = trial % 4 == 1 ? uniform_int(this->rng, 0, 2 * slots) : -1;
    std::vector<int> others;
    for (int k = 0; k < slots; ++k) {
      if (k != reference) others.push_back(k);
    }
    const int mixed = int(others.size()) - std::min(copied, int(others.size()));
    PredictionSpec spec;
    spec.old_size = n;
    spec.new_size = n - kSlot;
    spec.phi = Eigen::MatrixXd::Zero(kMain + kSlot * mixed, n);
    spec.phi.topLeftCorner(kMain, kMain) = random_transition(this->rng);
    spec.phi.block(0, slot_index(reference), kMain, kSlot) = 0.3 * randn(this->rng, kMain, kSlot);
    spec.g = Eigen::MatrixXd::Zero(spec.phi.rows(), kMain);
    spec.g.topRows(kMain) = randn(this->rng, kMain, kMain);
    spec.q = random_q(this->rng, kMain, 1e-3);
    int triple = 0;
    for (int j = 0; j < mixed; ++j) {
      const int row = kMain + kSlot * j, col = slot_index(others[std::size_t(j)]);
      for (int h = 0; h < 2; ++h, ++triple) {
        Eigen::MatrixXd b = Eigen::MatrixXd::Identity(3, 3) + 0.5 * randn(this->rng, 3, 3);
        if (triple == singular_triple) b.row(2) = b.row(0) + b.row(1);
        spec.phi.block(row + 3 * h, col + 3 * h, 3, 3) = b;
        spec.phi.block(row + 3 * h, slot_index(reference), 3, kSlot) = 0.3 * randn(this->rng, 3, kSlot);
      }
    }
    for (int j = mixed; j < int(others.size()); ++j) {
      for (int a = 0; a < kSlot; ++a) spec.copy_from.push_back(slot_index(others[std::size_t(j)]) + a);
    }
    for (int a = 0; a < kSlot; ++a) spec.peak_hint.push_back(slot_index(reference) + a);
    this->predict(spec);
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial << " n=" << n << " reference " << reference
                                       << " copied " << copied << " singular " << singular_triple;
    EXPECT_TRUE(this->ud->valid());
    this->predict(random_propagation(this->rng, n - kSlot));
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial << " after a propagation";
  }
}

// The peak hint reorders the old factor (adjacent swaps) before the
// triangularization; the result must not depend on it: any states, in any
// order, repeated, the main state's, the peak's own, with and without
// zero-variance states.
TYPED_TEST(UdCovarianceTest, PeakHintChangesNothing) {
  for (int trial = 0; trial < 16; ++trial) {
    const int n = trial < 4 ? kCapacity : slot_index(uniform_int(this->rng, 0, 14));
    this->init(trial % 3 == 2 ? random_singular_psd(this->rng, n, 3, 2) : random_psd(this->rng, n));
    PredictionSpec spec = trial % 2 == 0 ? random_propagation(this->rng, n)
                                         : marginalization(n, uniform_int(this->rng, 0, std::max(0, slot_count(n) - 1)));
    if (slot_count(n) == 0 && trial % 2 == 1) spec = random_propagation(this->rng, n);
    const int hints = uniform_int(this->rng, 1, 6);
    for (int h = 0; h < hints; ++h) spec.peak_hint.push_back(uniform_int(this->rng, 0, n - 1));
    if (trial == 5) spec.peak_hint = {n - 1, n - 1, 0};
    this->predict(spec);
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial << " n=" << n;
    EXPECT_TRUE(this->ud->valid());
  }
}

TYPED_TEST(UdCovarianceTest, FullCapacity) {
  const int n = kCapacity - kSlot;
  this->init(random_psd(this->rng, n));
  this->predict(random_clone_prediction(this->rng, n));
  ASSERT_EQ(this->ud->size(), kCapacity);
  EXPECT_LT(this->err(), this->kTol);
  for (int step = 0; step < 3; ++step) this->predict(random_propagation(this->rng, kCapacity));
  EXPECT_LT(this->err(), this->kTol);
  // No room for another slot: the description itself is refused.
  const PredictionSpec beyond = random_clone_prediction(this->rng, kCapacity);
  EXPECT_FALSE(apply(beyond, *this->ud));
  EXPECT_EQ(this->ud->size(), kCapacity);
  this->predict(reference_switch(this->rng, kCapacity, 13));
  this->predict(prf_augmentation(this->rng, kCapacity - kSlot, 4));
  EXPECT_LT(this->err(), this->kTol);
  this->predict(marginalization(kCapacity, 13));
  EXPECT_LT(this->err(), this->kTol);
}

// Long random sequences of every operation mixed with scalar updates, up to
// and at full capacity.
TYPED_TEST(UdCovarianceTest, LongRandomSequences) {
  for (int seed = 0; seed < 4; ++seed) {
    this->rng.seed(std::uint64_t(seed) * 7919U + 1U);
    this->init(random_psd(this->rng, slot_index(6)));
    this->reset_delta();
    double worst = 0.0;
    int largest = 0;
    constexpr int kSteps = 100;
    for (int step = 0; step < kSteps; ++step) {
      const int n = this->ud->size();
      const int slots = slot_count(n);
      const int op = uniform_int(this->rng, 0, 9);  // drifts up to capacity
      if (op <= 1) {
        this->predict(random_propagation(this->rng, n));
      } else if (op == 2 || op >= 8) {
        if (slots == 14) {
          this->predict(marginalization(n, 13));
          this->predict(random_clone_prediction(this->rng, n - kSlot));
        } else {
          this->predict(random_clone_prediction(this->rng, n));
        }
      } else if (op == 3 && slots > 0) {
        this->predict(marginalization(n, uniform_int(this->rng, 0, slots - 1)));
      } else if (op == 4 && slots < 14) {
        this->predict(prf_augmentation(this->rng, n, uniform_int(this->rng, -1, slots - 1)));
      } else if (op == 5 && slots > 1) {
        this->predict(reference_switch(this->rng, n, uniform_int(this->rng, 0, slots - 1)));
        this->reset_delta();  // the error state was transformed as well
      } else {
        for (int u = 0; u < 3; ++u) {
          EXPECT_TRUE(this->update(this->random_h(n), uniform(this->rng, -0.1, 0.1),
                                   uniform(this->rng, 1e-4, 1e-1)));
        }
        EXPECT_LT(this->delta_err(), this->kTol * 10) << "seed " << seed << " step " << step;
      }
      if (step % 3 == 0 || step == kSteps - 1) {  // O(n^3) each: every third step
        worst = std::max(worst, this->err());
        ASSERT_LT(worst, this->kTol) << "seed " << seed << " step " << step << " n=" << n;
      }
      largest = std::max(largest, this->ud->size());
    }
    EXPECT_EQ(largest, kCapacity) << "seed " << seed;
    EXPECT_TRUE(this->ud->valid());
  }
}

TYPED_TEST(UdCovarianceTest, ScalarUpdateMatchesJoseph) {
  for (int trial = 0; trial < 20; ++trial) {
    const int n = slot_index(trial % 15);
    this->init(trial % 4 == 3 ? random_singular_psd(this->rng, n, n / 3, 2)
                              : random_psd(this->rng, n));
    this->reset_delta();
    this->delta_ud.head(n).setConstant(0.5);
    this->delta_ref.head(n).setConstant(0.5);
    for (int u = 0; u < 6; ++u) {
      const Eigen::VectorXd h = u % 2 ? this->random_h(n) : Eigen::VectorXd(randn(this->rng, n, 1));
      const double r = u == 5 ? 0.0 : uniform(this->rng, 1e-3, 1.0);  // r = 0: perfect
      ASSERT_TRUE(this->update(h, uniform(this->rng, -1.0, 1.0), r));
      EXPECT_LT(this->err(), this->kTol) << "trial " << trial << " update " << u;
      EXPECT_LT(this->delta_err(), this->kTol) << "trial " << trial << " update " << u;
      ASSERT_TRUE(this->ud->valid());
    }
  }
}

TYPED_TEST(UdCovarianceTest, RefusedScalarUpdateChangesNothing) {
  using S = TypeParam;
  const int n = 39;
  this->init(random_psd(this->rng, n));
  this->predict(random_propagation(this->rng, n));
  const Eigen::MatrixXd before = snapshot(*this->ud);
  const Eigen::Matrix<S, Eigen::Dynamic, 1> h = randn(this->rng, n, 1).template cast<S>();
  Eigen::Matrix<S, Eigen::Dynamic, 1> zero_h = Eigen::Matrix<S, Eigen::Dynamic, 1>::Zero(n);
  Eigen::Matrix<S, Eigen::Dynamic, 1> nan_h = h;
  nan_h(3) = std::numeric_limits<S>::quiet_NaN();
  Eigen::Matrix<S, kCapacity, 1> delta = Eigen::Matrix<S, kCapacity, 1>::Constant(S(0.25));
  const S nan = std::numeric_limits<S>::quiet_NaN();
  EXPECT_FALSE(this->ud->scalar_update(h.data(), S(1), S(-1e-3), delta.data()));  // r < 0
  EXPECT_FALSE(this->ud->scalar_update(h.data(), S(1), S(-1e6), delta.data()));
  EXPECT_FALSE(this->ud->scalar_update(h.data(), S(1), nan, delta.data()));
  EXPECT_FALSE(this->ud->scalar_update(nan_h.data(), S(1), S(1), delta.data()));
  EXPECT_FALSE(this->ud->scalar_update(zero_h.data(), S(1), S(0), delta.data()));  // 0 variance
  EXPECT_TRUE(identical(snapshot(*this->ud), before));
  EXPECT_TRUE((delta.array() == S(0.25)).all());
}

TYPED_TEST(UdCovarianceTest, ReadOuts) {
  using S = TypeParam;
  const int n = kCapacity - kSlot;
  this->init(random_psd(this->rng, n));
  this->predict(random_clone_prediction(this->rng, n));
  this->predict(reference_switch(this->rng, kCapacity, 3));
  const int m = this->ud->size();
  const double scale = dense_of(*this->ref).diagonal().maxCoeff();
  for (int i = 0; i < m; ++i) {
    EXPECT_NEAR(this->ud->variance(i), this->ref->variance(i), this->kTol * 10 * scale);
    const int j = uniform_int(this->rng, 0, m - 1);
    EXPECT_NEAR(this->ud->covariance(i, j), this->ref->covariance(i, j), this->kTol * 10 * scale);
    EXPECT_NEAR(this->ud->covariance(i, j), this->ud->covariance(j, i),
                8 * std::numeric_limits<S>::epsilon() * scale);
  }
  Eigen::Matrix<S, 6, 6> b_ud;
  Eigen::Matrix<double, 6, 6> b_ref;
  for (int k = 0; k < 3; ++k) {
    const int i0 = slot_index(uniform_int(this->rng, 0, slot_count(m) - 1));
    this->ud->template covariance_block<6, 6>(i0, 0, b_ud);
    this->ref->template covariance_block<6, 6>(i0, 0, b_ref);
    EXPECT_LT((b_ud.template cast<double>() - b_ref).norm(), this->kTol * 10 * b_ref.norm());
  }
  Eigen::Matrix<S, 3, 2> small_ud;
  Eigen::Matrix<double, 3, 2> small_ref;
  this->ud->template covariance_block<3, 2>(6, 40, small_ud);
  this->ref->template covariance_block<3, 2>(6, 40, small_ref);
  EXPECT_LT((small_ud.template cast<double>() - small_ref).norm(), this->kTol * 10 * scale);
  EXPECT_LT((dense_of(*this->ud) - dense_of(*this->ref)).norm(),
            this->kTol * dense_of(*this->ref).norm());
  // project: H P H^T for m = 1..6 rows.
  for (int rows = 1; rows <= 6; ++rows) {
    Eigen::Matrix<S, 6, kCapacity, Eigen::RowMajor> h_ud =
        Eigen::Matrix<S, 6, kCapacity, Eigen::RowMajor>::Zero();
    Eigen::Matrix<double, 6, kCapacity, Eigen::RowMajor> h_ref =
        Eigen::Matrix<double, 6, kCapacity, Eigen::RowMajor>::Zero();
    h_ref.topLeftCorner(rows, m) = randn(this->rng, rows, m);
    h_ud = h_ref.cast<S>();
    Eigen::Matrix<S, 6, 6> hph_ud = Eigen::Matrix<S, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 6> hph_ref = Eigen::Matrix<double, 6, 6>::Zero();
    this->ud->project(h_ud, rows, hph_ud);
    this->ref->project(h_ref, rows, hph_ref);
    EXPECT_LT((hph_ud.template cast<double>() - hph_ref).norm(), this->kTol * 10 * hph_ref.norm());
  }
}

TYPED_TEST(UdCovarianceTest, InvalidPredictionRefused) {
  const int n = slot_index(4);
  this->init(random_psd(this->rng, n));
  const Eigen::MatrixXd before = snapshot(*this->ud);
  const Eigen::MatrixXd dense_before = dense_of(*this->ref);
  auto refuse = [&](PredictionSpec s, auto&& spoil, const char* what) {
    ASSERT_TRUE(fill(s, this->ud->prediction()));
    ASSERT_TRUE(fill(s, this->ref->prediction()));
    spoil(this->ud->prediction());
    spoil(this->ref->prediction());
    EXPECT_FALSE(this->ud->prediction().valid()) << what;
    EXPECT_FALSE(this->ud->predict()) << what;
    EXPECT_FALSE(this->ref->predict()) << what;
    EXPECT_TRUE(identical(snapshot(*this->ud), before)) << what;
    EXPECT_TRUE(identical(dense_of(*this->ref), dense_before)) << what;
  };
  const PredictionSpec prop = random_propagation(this->rng, n);
  refuse(
      prop, [](auto& p) { p.copy_from[2] = -1; }, "negative copy index");
  refuse(
      prop, [&](auto& p) { p.copy_from[0] = n; }, "copy index beyond old size");
  refuse(
      prop, [](auto& p) { p.q(4) = -1e-9; }, "negative q");
  refuse(
      prop, [](auto& p) { p.q(4) = std::numeric_limits<double>::quiet_NaN(); }, "NaN q");
  refuse(
      prop, [](auto& p) { p.q(4) = std::numeric_limits<double>::infinity(); }, "Inf q");
  refuse(
      prop, [](auto& p) { p.phi(3, 7) = std::numeric_limits<double>::quiet_NaN(); }, "NaN phi");
  refuse(
      prop, [](auto& p) { p.g(1, 2) = std::numeric_limits<double>::infinity(); }, "Inf g");
  refuse(
      prop, [](auto& p) { p.computed_rows = p.new_size + 1; }, "computed > new size");
  refuse(
      prop, [](auto& p) { p.noise_count = kMaxNoise + 1; }, "too much noise");
  // A description for another old size.
  ASSERT_TRUE(fill(random_propagation(this->rng, n + kSlot), this->ud->prediction()));
  EXPECT_TRUE(this->ud->prediction().valid());
  EXPECT_FALSE(this->ud->predict());
  EXPECT_TRUE(identical(snapshot(*this->ud), before));
  // reset() refuses impossible sizes.
  auto& pr = this->ud->prediction();
  EXPECT_FALSE(pr.reset(n, kCapacity + 1, 15, 15));
  EXPECT_FALSE(pr.reset(n, n, n + 1, 15));
  EXPECT_FALSE(pr.reset(n, n, 15, kMaxNoise + 1));
  EXPECT_FALSE(pr.reset(-1, n, 15, 15));
}

}  // namespace
}  // namespace navbox::test
