// vector_update (gate, decorrelation of a full R, scalar updates) on the UD
// covariance (float and double) and on the dense reference, against the
// textbook K = P H^T (H P H^T + R)^-1 in double.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>
#include <type_traits>

#include "rt_core/math/ud_covariance.hpp"
#include "rt_core/math/vector_update.hpp"
#include "sim/scenarios/dense_covariance.hpp"
#include "tests/unit/math/random_predictions.hpp"

namespace navbox::math {
// Readable statuses in gtest messages.
inline void PrintTo(UpdateStatus s, std::ostream* os) {
  constexpr const char* kNames[] = {"kApplied", "kNonFinite", "kNoiseNotSpd", "kGateRejected",
                                    "kNumericalFailure"};
  *os << kNames[static_cast<int>(s)];
}
}  // namespace navbox::math

namespace navbox::test {
namespace {

constexpr int kCapacity = 99;
constexpr int kMaxNoise = 40;
template <typename S>
using Ud = math::UdCovariance<S, kCapacity, kMaxNoise>;
using Ref = reference::DenseCovariance<double, kCapacity, kMaxNoise>;
using math::UpdateStatus;

struct Textbook {
  Eigen::MatrixXd p;
  Eigen::VectorXd delta;
  double chi2 = 0.0;
};

/// The textbook update of the error state: K = P H^T (H P H^T + R)^-1,
/// delta + K (y - H delta), Joseph-form P; chi2 = y^T S^-1 y.
Textbook textbook_update(const Eigen::MatrixXd& p, const Eigen::MatrixXd& h,
                         const Eigen::VectorXd& y, const Eigen::MatrixXd& r,
                         const Eigen::VectorXd& delta) {
  const Eigen::MatrixXd s = h * p * h.transpose() + r;
  const Eigen::MatrixXd s_inv = s.inverse();
  const Eigen::MatrixXd k = p * h.transpose() * s_inv;
  const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(p.rows(), p.cols()) - k * h;
  Textbook t;
  t.p = a * p * a.transpose() + k * r * k.transpose();
  t.delta = delta + k * (y - h * delta);
  t.chi2 = y.dot(s_inv * y);
  return t;
}

/// Full SPD R with correlations, scales 1e-3..1e-1.
Eigen::MatrixXd random_r(Rng& rng, int m) { return 1e-2 * random_psd(rng, m); }

/// Rows of a delta-pose-like measurement between slots a and b (6 rows), of
/// a PRF pose measurement against the main pose, or dense random rows.
Eigen::MatrixXd random_rows(Rng& rng, int n, int m, int kind) {
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m, n);
  const int slots = slot_count(n);
  if (kind == 0 && slots >= 2) {
    const int a = uniform_int(rng, 0, slots - 2), b = uniform_int(rng, a + 1, slots - 1);
    h.middleCols(slot_index(a), kSlot) = randn(rng, m, kSlot);
    h.middleCols(slot_index(b), kSlot) = -randn(rng, m, kSlot);
  } else if (kind == 1 && slots >= 1) {
    h.leftCols(kMain) = randn(rng, m, kSlot) * pose_selection();
    h.middleCols(slot_index(uniform_int(rng, 0, slots - 1)), kSlot) = randn(rng, m, kSlot);
  } else {
    h = randn(rng, m, n);
  }
  return h;
}

template <typename S>
class VectorUpdateTest : public ::testing::Test {
 protected:
  static constexpr double kTol = std::is_same_v<S, double> ? 1e-9 : 1e-4;
  using Rows = math::MeasurementRows<S, kCapacity>;
  using Vec6 = Eigen::Matrix<S, 6, 1>;
  using Mat6 = Eigen::Matrix<S, 6, 6>;
  using Delta = Eigen::Matrix<S, kCapacity, 1>;

  /// A P of size n with the structure of a running filter (clones inside).
  Eigen::MatrixXd make_p(int n) {
    EXPECT_TRUE(ud->initialize(random_psd(rng, kMain).cast<S>()));
    while (ud->size() < n) EXPECT_TRUE(apply(random_clone_prediction(rng, ud->size()), *ud));
    return dense_of(*ud);
  }

  math::UpdateResult run(const Eigen::MatrixXd& h, const Eigen::VectorXd& y,
                         const Eigen::MatrixXd& r, double gate, const Eigen::VectorXd& delta0,
                         Delta& delta) {
    const int m = int(h.rows()), n = int(h.cols());
    Rows hs = Rows::Zero();
    hs.topLeftCorner(m, n) = h.cast<S>();
    Vec6 ys = Vec6::Zero();
    ys.head(m) = y.cast<S>();
    Mat6 rs = Mat6::Identity();
    rs.topLeftCorner(m, m) = r.cast<S>();
    delta.setZero();
    delta.head(n) = delta0.cast<S>();
    return math::vector_update(*ud, hs, m, ys, rs, gate, delta);
  }

  Rng rng{99};
  std::unique_ptr<Ud<S>> ud = std::make_unique<Ud<S>>();
};

using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(VectorUpdateTest, Scalars);

TYPED_TEST(VectorUpdateTest, DecorrelatedFullRMatchesTextbook) {
  auto dense = std::make_unique<Ref>();
  for (int trial = 0; trial < 24; ++trial) {
    const int n = slot_index(2 + trial % 13);
    const int m = 1 + trial % 6;
    const Eigen::MatrixXd p = this->make_p(n);
    const Eigen::MatrixXd h = random_rows(this->rng, n, m, trial % 3);
    const Eigen::VectorXd y = 0.1 * randn(this->rng, m, 1);
    const Eigen::MatrixXd r = random_r(this->rng, m);
    const Eigen::VectorXd delta0 =
        trial % 2 ? Eigen::VectorXd(0.01 * randn(this->rng, n, 1)) : Eigen::VectorXd::Zero(n);
    const Textbook tb = textbook_update(p, h, y, r, delta0);

    typename TestFixture::Delta delta;
    const math::UpdateResult res = this->run(h, y, r, 0.0, delta0, delta);
    ASSERT_EQ(res.status, UpdateStatus::kApplied) << "trial " << trial;
    EXPECT_NEAR(res.chi2, tb.chi2, this->kTol * std::max(1.0, tb.chi2));
    EXPECT_LT((dense_of(*this->ud) - tb.p).norm(), this->kTol * tb.p.norm()) << "trial " << trial;
    EXPECT_LT((delta.head(n).template cast<double>() - tb.delta).norm(),
              this->kTol * std::max(tb.delta.norm(), 1e-12))
        << "trial " << trial;

    // The dense reference through the same vector_update, in double.
    ASSERT_TRUE(dense->initialize(p));
    math::MeasurementRows<double, kCapacity> hd = math::MeasurementRows<double, kCapacity>::Zero();
    hd.topLeftCorner(m, n) = h;
    Eigen::Matrix<double, 6, 1> yd = Eigen::Matrix<double, 6, 1>::Zero();
    yd.head(m) = y;
    Eigen::Matrix<double, 6, 6> rd = Eigen::Matrix<double, 6, 6>::Identity();
    rd.topLeftCorner(m, m) = r;
    Eigen::Matrix<double, kCapacity, 1> dd = Eigen::Matrix<double, kCapacity, 1>::Zero();
    dd.head(n) = delta0;
    ASSERT_EQ(math::vector_update(*dense, hd, m, yd, rd, 0.0, dd).status, UpdateStatus::kApplied);
    EXPECT_LT((dense_of(*dense) - tb.p).norm(), 1e-9 * tb.p.norm());
    EXPECT_LT((dd.head(n) - tb.delta).norm(), 1e-9 * std::max(tb.delta.norm(), 1e-12));
  }
}

TYPED_TEST(VectorUpdateTest, GateChi2AndOutlierRejection) {
  for (int trial = 0; trial < 12; ++trial) {
    const int n = slot_index(2 + trial);
    const int m = trial % 2 ? 6 : 3;
    const Eigen::MatrixXd p = this->make_p(n);
    const Eigen::MatrixXd h = random_rows(this->rng, n, m, trial % 3);
    const Eigen::MatrixXd r = random_r(this->rng, m);
    const Eigen::MatrixXd s = h * p * h.transpose() + r;
    const Eigen::LLT<Eigen::MatrixXd> s_chol(s);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    // An inlier (about 1 sigma) and an outlier (20 sigma per axis).
    const Eigen::MatrixXd l = s_chol.matrixL();
    const Eigen::VectorXd inlier = l * randn(this->rng, m, 1);
    const Eigen::VectorXd outlier = 20.0 * l * Eigen::VectorXd::Ones(m);
    const double chi2_in = inlier.dot(s.ldlt().solve(inlier));
    const double chi2_out = outlier.dot(s.ldlt().solve(outlier));
    const double gate = 16.81;  // chi2(6) at 99 %
    ASSERT_GT(chi2_out, gate);

    const Eigen::MatrixXd before = snapshot(*this->ud);
    typename TestFixture::Delta delta;
    math::UpdateResult res = this->run(h, outlier, r, gate, zero, delta);
    EXPECT_EQ(res.status, UpdateStatus::kGateRejected);
    EXPECT_NEAR(res.chi2, chi2_out, this->kTol * chi2_out);
    EXPECT_TRUE(identical(snapshot(*this->ud), before));
    EXPECT_TRUE(delta.isZero(0));
    // Just beyond and just within a gate set at the inlier's own chi2.
    res = this->run(h, inlier, r, chi2_in * 0.999, zero, delta);
    EXPECT_EQ(res.status, UpdateStatus::kGateRejected);
    EXPECT_TRUE(identical(snapshot(*this->ud), before));
    EXPECT_TRUE(delta.isZero(0));
    res = this->run(h, inlier, r, chi2_in * 1.001, zero, delta);
    EXPECT_EQ(res.status, UpdateStatus::kApplied);
    EXPECT_NEAR(res.chi2, chi2_in, this->kTol * std::max(1.0, chi2_in));
    const Textbook tb = textbook_update(p, h, inlier, r, zero);
    EXPECT_LT((dense_of(*this->ud) - tb.p).norm(), this->kTol * tb.p.norm());
  }
}

TYPED_TEST(VectorUpdateTest, InvalidInputsChangeNothing) {
  const int n = slot_index(4);
  const int m = 6;
  this->make_p(n);
  const Eigen::MatrixXd h = random_rows(this->rng, n, m, 0);
  const Eigen::MatrixXd r = random_r(this->rng, m);
  const Eigen::VectorXd y = 0.01 * randn(this->rng, m, 1);
  const Eigen::VectorXd delta0 = Eigen::VectorXd::Constant(n, 0.5);
  const Eigen::MatrixXd before = snapshot(*this->ud);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto expect = [&](const Eigen::MatrixXd& hh, const Eigen::VectorXd& yy, const Eigen::MatrixXd& rr,
                    UpdateStatus status, const char* what) {
    typename TestFixture::Delta delta;
    EXPECT_EQ(this->run(hh, yy, rr, 0.0, delta0, delta).status, status) << what;
    EXPECT_TRUE(identical(snapshot(*this->ud), before)) << what;
    EXPECT_TRUE((delta.head(n).template cast<double>().array() == 0.5).all()) << what;
  };
  Eigen::MatrixXd bad_r = r;
  bad_r(1, 4) += 1e-3;
  expect(h, y, bad_r, UpdateStatus::kNoiseNotSpd, "non-symmetric R");
  // Small variances (rad^2), 3 rows: asymmetry relative to R itself.
  bad_r = 1e-6 * r.topLeftCorner(3, 3);
  bad_r(1, 2) += 1e-7;  // in the upper triangle, which a Cholesky never reads
  expect(h.topRows(3), y.head(3), bad_r, UpdateStatus::kNoiseNotSpd, "non-symmetric small R");
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(r);
  Eigen::VectorXd lambda = es.eigenvalues();
  lambda(0) = -lambda(0);
  expect(h, y, es.eigenvectors() * lambda.asDiagonal() * es.eigenvectors().transpose(),
         UpdateStatus::kNoiseNotSpd, "indefinite R");
  bad_r = r;
  bad_r.row(2).setZero();
  bad_r.col(2).setZero();
  expect(h, y, bad_r, UpdateStatus::kNoiseNotSpd, "singular R");
  expect(h, y, Eigen::MatrixXd::Zero(m, m), UpdateStatus::kNoiseNotSpd, "zero R");
  bad_r = r;
  bad_r(2, 2) = -bad_r(2, 2);
  expect(h, y, bad_r, UpdateStatus::kNoiseNotSpd, "negative variance");
  bad_r = r;
  bad_r(0, 3) = bad_r(3, 0) = nan;
  expect(h, y, bad_r, UpdateStatus::kNonFinite, "NaN R");
  Eigen::VectorXd bad_y = y;
  bad_y(5) = nan;
  expect(h, bad_y, r, UpdateStatus::kNonFinite, "NaN residual");
  bad_y(5) = inf;
  expect(h, bad_y, r, UpdateStatus::kNonFinite, "Inf residual");
  Eigen::MatrixXd bad_h = h;
  bad_h(3, slot_index(1) + 2) = nan;
  expect(bad_h, y, r, UpdateStatus::kNonFinite, "NaN H");
  bad_h(3, slot_index(1) + 2) = -inf;
  expect(bad_h, y, r, UpdateStatus::kNonFinite, "Inf H");
}

// H P H^T overflows: the innovation covariance is not finite.
TYPED_TEST(VectorUpdateTest, OverflowIsNumericalFailure) {
  using S = TypeParam;
  const int n = 27;
  const double huge = double(std::numeric_limits<S>::max()) * 1e-3;
  ASSERT_TRUE(
      this->ud->initialize_diagonal(Eigen::Matrix<S, Eigen::Dynamic, 1>::Constant(n, S(huge)), n));
  const Eigen::MatrixXd before = snapshot(*this->ud);
  const Eigen::MatrixXd h = 1e3 * Eigen::MatrixXd::Ones(2, n);
  typename TestFixture::Delta delta;
  const auto res = this->run(h, Eigen::VectorXd::Ones(2), 1e-2 * Eigen::MatrixXd::Identity(2, 2),
                             0.0, Eigen::VectorXd::Zero(n), delta);
  EXPECT_EQ(res.status, UpdateStatus::kNumericalFailure);
  EXPECT_TRUE(identical(snapshot(*this->ud), before));
  EXPECT_TRUE(delta.isZero(0));
}

// Delta-pose updates interleaved with clone / propagation / marginalization at
// capacity, UD against the dense reference through the same vector_update.
TYPED_TEST(VectorUpdateTest, SequenceAgainstDense) {
  using S = TypeParam;
  auto dense = std::make_unique<Ref>();
  const Eigen::MatrixXd p0 = random_psd(this->rng, kCapacity - kSlot);
  ASSERT_TRUE(this->ud->initialize(p0.cast<S>()));
  ASSERT_TRUE(dense->initialize(p0));
  Eigen::Matrix<S, kCapacity, 1> d_ud = Eigen::Matrix<S, kCapacity, 1>::Zero();
  Eigen::Matrix<double, kCapacity, 1> d_ref = Eigen::Matrix<double, kCapacity, 1>::Zero();
  for (int step = 0; step < 30; ++step) {
    const int n = this->ud->size();
    PredictionSpec spec = n < kCapacity
                              ? random_clone_prediction(this->rng, n)
                              : (step % 3 ? random_propagation(this->rng, n)
                                          : marginalization(n, uniform_int(this->rng, 0, 13)));
    ASSERT_TRUE(apply(spec, *this->ud));
    ASSERT_TRUE(apply(spec, *dense));
    const int nn = this->ud->size();
    const Eigen::MatrixXd h = random_rows(this->rng, nn, 6, step % 2);
    const Eigen::MatrixXd r = random_r(this->rng, 6);
    const Eigen::VectorXd y = 0.05 * randn(this->rng, 6, 1);
    math::MeasurementRows<S, kCapacity> h_ud = math::MeasurementRows<S, kCapacity>::Zero();
    math::MeasurementRows<double, kCapacity> h_ref =
        math::MeasurementRows<double, kCapacity>::Zero();
    h_ref.leftCols(nn) = h;
    h_ud = h_ref.cast<S>();
    const Eigen::Matrix<double, 6, 1> y_ref = y;
    const Eigen::Matrix<double, 6, 6> r_ref = r;
    const auto a = math::vector_update(*this->ud, h_ud, 6, Eigen::Matrix<S, 6, 1>(y_ref.cast<S>()),
                                       Eigen::Matrix<S, 6, 6>(r_ref.cast<S>()), 1e9, d_ud);
    const auto b = math::vector_update(*dense, h_ref, 6, y_ref, r_ref, 1e9, d_ref);
    ASSERT_EQ(a.status, UpdateStatus::kApplied);
    ASSERT_EQ(b.status, UpdateStatus::kApplied);
    EXPECT_NEAR(a.chi2, b.chi2, this->kTol * std::max(1.0, b.chi2));
    ASSERT_LT(relative_error(*this->ud, *dense), this->kTol) << "step " << step;
    EXPECT_LT((d_ud.head(nn).template cast<double>() - d_ref.head(nn)).norm(),
              this->kTol * 10 * std::max(d_ref.head(nn).norm(), 1e-12));
  }
}

}  // namespace
}  // namespace navbox::test
