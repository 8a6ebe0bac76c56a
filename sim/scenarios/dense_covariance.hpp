// The naive dense-P EKF covariance, kept in the tests as the reference every
// UD operation is checked against and as the "naive" variant of the precision
// experiment. Same interface as math::UdCovariance; P is stored explicitly,
// prediction is Phi~ P Phi~^T + G~ Q G~^T, updates use the Joseph form.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "rt_core/math/generalized_prediction.hpp"

namespace navbox::reference {

template <typename S, int Capacity, int MaxNoise>
class DenseCovariance {
 public:
  using Scalar = S;
  using Prediction = math::GeneralizedPrediction<S, Capacity, MaxNoise>;
  using Dense = Eigen::Matrix<S, Capacity, Capacity>;
  static constexpr int kCapacity = Capacity;
  static constexpr int kMaxNoise = MaxNoise;
  static constexpr int kMaxMeasurement = 6;

  DenseCovariance() { p_.setZero(); }

  [[nodiscard]] int size() const { return n_; }

  template <typename Derived>
  bool initialize_diagonal(const Eigen::MatrixBase<Derived>& variances, int n) {
    if (n < 0 || n > Capacity) return false;
    n_ = n;
    p_.topLeftCorner(n, n).setZero();
    for (int i = 0; i < n; ++i) p_(i, i) = S(variances(i));
    return true;
  }

  template <typename Derived>
  bool initialize(const Eigen::MatrixBase<Derived>& p) {
    n_ = int(p.rows());
    p_.topLeftCorner(n_, n_) = p.template cast<S>();
    return true;
  }

  Prediction& prediction() { return prediction_; }

  bool predict() {
    const Prediction& pr = prediction_;
    if (!pr.valid() || pr.old_size != n_) return false;
    const int n = n_, m = pr.new_size, c = pr.computed_rows, nq = pr.noise_count;
    // Explicit Phi~ (m x n) and G~ (m x nq), then the textbook products.
    phi_.topLeftCorner(m, n).setZero();
    g_.topLeftCorner(m, nq).setZero();
    for (int i = 0; i < c; ++i) {
      phi_.row(i).head(n) = pr.phi.row(i).head(n);
      g_.row(i).head(nq) = pr.g.row(i).head(nq);
    }
    for (int i = c; i < m; ++i) phi_(i, pr.copy_from[std::size_t(i - c)]) = S(1);
    for (int i = 0; i < m; ++i) {
      for (int k = 0; k < n; ++k) {
        S acc = S(0);
        for (int s = 0; s < n; ++s) acc += phi_(i, s) * p_(s, k);
        tmp_(i, k) = acc;
      }
    }
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) {
        S acc = S(0);
        for (int k = 0; k < n; ++k) acc += tmp_(i, k) * phi_(j, k);
        for (int k = 0; k < nq; ++k) acc += g_(i, k) * pr.q(k) * g_(j, k);
        out_(i, j) = acc;
      }
    }
    p_.topLeftCorner(m, m) = out_.topLeftCorner(m, m);
    n_ = m;
    return true;
  }

  /// Scalar update in Joseph form: P = (I - k h) P (I - k h)^T + k r k^T.
  bool scalar_update(const S* h, S innovation, S r, S* delta) {
    const int n = n_;
    for (int i = 0; i < n; ++i) {
      S acc = S(0);
      for (int k = 0; k < n; ++k) acc += p_(i, k) * h[k];
      b_(i) = acc;  // P h^T
    }
    S hph = S(0);
    for (int i = 0; i < n; ++i) hph += h[i] * b_(i);
    const S s = hph + r;
    if (!(s > S(0)) || !std::isfinite(double(s))) return false;
    for (int i = 0; i < n; ++i) k_(i) = b_(i) / s;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        p_(i, j) = p_(i, j) - k_(i) * b_(j) - b_(i) * k_(j) + k_(i) * hph * k_(j) +
                   k_(i) * r * k_(j);
      }
    }
    for (int i = 0; i < n; ++i) delta[i] += k_(i) * innovation;
    return true;
  }

  template <int Rows>
  void project(const Eigen::Matrix<S, Rows, Capacity, Eigen::RowMajor>& h, int m,
               Eigen::Matrix<S, Rows, Rows>& hph) const {
    const int n = n_;
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b) {
        S acc = S(0);
        for (int i = 0; i < n; ++i) {
          if (h(a, i) == S(0)) continue;
          for (int j = 0; j < n; ++j) acc += h(a, i) * p_(i, j) * h(b, j);
        }
        hph(a, b) = acc;
      }
    }
  }

  [[nodiscard]] S covariance(int i, int j) const { return p_(i, j); }
  [[nodiscard]] S variance(int i) const { return p_(i, i); }

  template <int Rows, int Cols>
  void covariance_block(int i0, int j0, Eigen::Matrix<S, Rows, Cols>& out) const {
    out = p_.template block<Rows, Cols>(i0, j0);
  }

  void to_dense(Dense& out) const { out.topLeftCorner(n_, n_) = p_.topLeftCorner(n_, n_); }

  /// Finite with a non-negative diagonal (cheap check, every cycle).
  [[nodiscard]] bool valid() const {
    for (int i = 0; i < n_; ++i) {
      if (!(p_(i, i) >= S(0))) return false;
    }
    return p_.topLeftCorner(n_, n_).allFinite();
  }

  /// Smallest eigenvalue of the symmetric part, relative to the largest
  /// diagonal entry (report-time check; allocates).
  [[nodiscard]] double min_relative_eigenvalue() const {
    const Eigen::MatrixXd p = p_.topLeftCorner(n_, n_).template cast<double>();
    const Eigen::MatrixXd sym = 0.5 * (p + p.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(sym, Eigen::EigenvaluesOnly);
    return es.eigenvalues().minCoeff() / std::max(1e-300, sym.diagonal().maxCoeff());
  }

 private:
  int n_ = 0;
  Eigen::Matrix<S, Capacity, Capacity> p_;
  Prediction prediction_;
  Eigen::Matrix<S, Capacity, Capacity, Eigen::RowMajor> phi_, tmp_, out_;
  Eigen::Matrix<S, Capacity, MaxNoise, Eigen::RowMajor> g_;
  Eigen::Matrix<S, Capacity, 1> b_, k_;
};

}  // namespace navbox::reference
