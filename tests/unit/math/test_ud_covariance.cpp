// UdCovariance (production capacity 99, 40 noise channels) against the dense
// reference: U D U^T = P to 1e-9 (double) and 1e-4 (float, against the double
// reference of the same inputs) relative Frobenius, for initialization from
// variances, a full P or given factors, scalar updates, read-outs and
// refusals. The generalized predictions are in test_ud_prediction.cpp.
#include "tests/unit/math/ud_covariance_fixture.hpp"

namespace navbox::test {
namespace {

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
