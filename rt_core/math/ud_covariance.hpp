// Fixed-capacity square-root UD covariance P = U D U^T (Bierman & Thornton):
// U unit upper triangular, D diagonal, capacity a compile-time constant,
// active size at run time. No operation forms P, no operation allocates.
//
// Storage (ud_factor.hpp) keeps the active factor in the bottom-right corner
// of the fixed arrays, column major. The last logical rows are the peak of the
// triangle; copied rows of a generalized prediction that form the old peak stay
// where they are in memory and are not re-triangularized, so propagation and
// cloning cost time linear in the number of clones and reference frames held
// above the main state.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "rt_core/math/generalized_prediction.hpp"
#include "rt_core/math/gram_schmidt_kernels.hpp"
#include "rt_core/math/ud_factor.hpp"
#include "rt_core/math/ud_factorize.hpp"
#include "rt_core/math/ud_marginalize.hpp"
#include "rt_core/math/ud_move_to_peak.hpp"

namespace navbox::math {

template <typename S, int Capacity, int MaxNoise>
class UdCovariance {
 public:
  using Scalar = S;
  using Prediction = GeneralizedPrediction<S, Capacity, MaxNoise>;
  using Vector = Eigen::Matrix<S, Capacity, 1>;
  using Dense = Eigen::Matrix<S, Capacity, Capacity>;
  static constexpr int kCapacity = Capacity;
  static constexpr int kMaxNoise = MaxNoise;
  static constexpr int kMaxMeasurement = 6;  ///< rows of one vector measurement
  /// Largest condition number (Frobenius; 3 for a rotation) of a triple's
  /// block that is unmixed: the unmixing divides by it, the triangularization
  /// does not, so worse-conditioned triples are triangularized.
  static constexpr S kMaxBlockCondition = S(30);

  UdCovariance() {
    u_.setZero();
    d_.setZero();
  }

  [[nodiscard]] int size() const { return n_; }

  /// P = diag(variances(0..n-1)). Refuses negative or non-finite variances.
  template <typename Derived>
  bool initialize_diagonal(const Eigen::MatrixBase<Derived>& variances, int n) {
    if (n < 0 || n > Capacity) return false;
    for (int i = 0; i < n; ++i) {
      if (!(variances(i) >= S(0)) || !std::isfinite(double(variances(i)))) return false;
    }
    n_ = n;
    const int o = offset();
    for (int i = 0; i < n; ++i) {
      u_.row(o + i).segment(o, n).setZero();
      u_(o + i, o + i) = S(1);
      d_(o + i) = S(variances(i));
    }
    return true;
  }

  /// UD factorization of a full symmetric positive semi-definite P.
  /// Refuses (and keeps the old factor) if P is not symmetric or not PSD.
  template <typename Derived>
  bool initialize(const Eigen::MatrixBase<Derived>& p) {
    const int n = int(p.rows());
    if (n != int(p.cols()) || n > Capacity) return false;
    // Factor into scratch first so that a refusal leaves the filter unchanged.
    auto uf = y_.template leftCols<Capacity>();
    if (!ud_factorize(p, n, uf, f_)) return false;
    n_ = n;
    const int o = offset();
    for (int i = 0; i < n; ++i) {
      d_(o + i) = f_(i);
      u_(o + i, o + i) = S(1);
      for (int j = i + 1; j < n; ++j) u_(o + i, o + j) = uf(i, j);
    }
    return true;
  }

  /// P = U diag(d) U^T from given factors: U n x n unit upper triangular
  /// (ones on the diagonal, zeros below it), d n entries. Refuses (and keeps
  /// the old factor) a U that is not square or not unit upper triangular, a
  /// d of another size, n beyond the capacity, a non-finite entry, or a
  /// negative d.
  template <typename DerivedU, typename DerivedD>
  bool set_factors(const Eigen::MatrixBase<DerivedU>& u, const Eigen::MatrixBase<DerivedD>& d) {
    const int n = int(u.rows());
    if (n != int(u.cols()) || n > Capacity || int(d.size()) != n) return false;
    for (int j = 0; j < n; ++j) {
      if (!(d(j) >= S(0)) || !std::isfinite(double(d(j)))) return false;
      for (int i = 0; i < n; ++i) {
        const double entry = double(u(i, j));
        if (!std::isfinite(entry) || (i == j && entry != 1.0) || (i > j && entry != 0.0))
          return false;
      }
    }
    n_ = n;
    const int o = offset();
    for (int i = 0; i < n; ++i) {
      d_(o + i) = S(d(i));
      for (int j = 0; j < n; ++j) u_(o + i, o + j) = S(u(i, j));
    }
    return true;
  }

  /// Scratch description for the next predict(); fill it after reset().
  Prediction& prediction() { return prediction_; }

  /// U+ D+ U+^T = Phi~ U D U^T Phi~^T + G~ Q G~^T by one modified weighted
  /// Gram-Schmidt triangularization of Y = [Phi~ U, G~], weights diag(D, Q),
  /// of the rows that change. Structure it exploits, in this order:
  ///   1. old states no row uses are marginalized by rank-one updates;
  ///   2. the peak hint moves old states to the peak (adjacent swaps);
  ///   3. the rows at the top that map one-to-one onto the old peak, in
  ///      order, are not triangularized: copies, and noise-free groups of
  ///      three rows that mix one old triple with states above it (a switch
  ///      re-expressing every pose relative to a reference at the peak).
  ///      Hinted old states that no row keeps (that reference) stay at the
  ///      peak as rows of their own and are marginalized afterwards.
  ///   4. the other rows are triangularized with their zero columns skipped.
  bool predict() {
    const Prediction& pr = prediction_;
    if (!pr.valid() || pr.old_size != n_) return false;
    const int new_size = pr.new_size;
    const int computed_rows = pr.computed_rows;  // rows of Phi~ and G~; the rest are copies
    const int noise_count = pr.noise_count;      // columns of G~, weights Q~
    list_nonzeros();
    remove_unused_states();
    apply_peak_hint();
    const int old_size = n_;  // columns of Phi~ U: the old states kept, weights D
    const Suffix suffix = find_suffix();
    // The new factor until the transient states go.
    const int size_with_transient = new_size + suffix.transient;
    const int triangularized_rows = suffix.first_row;  // rows [0, this) are triangularized
    const int peak_begin = suffix.first_position;      // old peak columns [peak_begin, old_size)
    const int peak_width = size_with_transient - triangularized_rows;
    const int old_offset = offset();
    const int new_offset = Capacity - size_with_transient;

    // Rows of Y, with the peak columns read off directly: their orthogonalized
    // rows are unit vectors, so U+(i, peak) is the entry of Y itself. Each row
    // carries the column interval [lo, hi) outside which it is zero: U is
    // triangular, so row s of U starts at column s, and only computed rows
    // carry noise.
    const int rows_built = suffix.blocks > 0
                               ? new_size
                               : triangularized_rows;  // copies of an unchanged peak need no row
    for (int i = 0; i < rows_built; ++i) {
      S* y_row = y_.row(i).data();
      const bool triangularized = i < triangularized_rows;
      const int first_column = triangularized ? 0 : peak_begin;
      for (int k = first_column; k < old_size + (triangularized ? noise_count : 0); ++k)
        y_row[k] = S(0);
      int first_nonzero = peak_begin;
      if (i < computed_rows) {
        const int* used_states = nonzero_.row(i).data();
        for (int q = 0; q < nonzero_count_(i); ++q) {
          const int old_state = used_states[q];
          const S phi_entry = pr.phi(i, old_state);
          const int place = pos_(old_state);
          first_nonzero = std::min(first_nonzero, place);
          for (int k = place; k < old_size; ++k) {
            y_row[k] += phi_entry * u_(old_offset + place, old_offset + k);  // a row: strided
          }
        }
        if (triangularized) {
          for (int k = 0; k < noise_count; ++k) y_row[old_size + k] = pr.g(i, k);
        }
      } else {
        const int place = pos_(pr.copy_from[std::size_t(i - computed_rows)]);
        first_nonzero = std::min(first_nonzero, place);
        for (int k = place; k < old_size; ++k) y_row[k] = u_(old_offset + place, old_offset + k);
      }
      lo_(i) = first_nonzero;
      hi_(i) = first_nonzero < peak_begin ? peak_begin : 0;
    }
    // The kept rows at the top: U+ is the (unmixed) Y itself, in place (their
    // old and new places are the same storage); copies of an unchanged peak
    // are already there.
    if (suffix.blocks > 0) {
      unmix_suffix_blocks(triangularized_rows, new_size, peak_begin, old_offset);
      for (int i = triangularized_rows; i < new_size; ++i) {
        const S* y_row = y_.row(i).data();
        for (int k = i + 1; k < size_with_transient; ++k) {
          u_(new_offset + i, new_offset + k) = y_row[peak_begin + k - triangularized_rows];
        }
        u_(new_offset + i, new_offset + i) = S(1);
      }
    }
    // Weights of the columns that take part in the triangularization (D of
    // the old states below the peak, then Q~); noise columns of zero
    // variance contribute nothing and are left out.
    for (int k = 0; k < peak_begin; ++k) w_(k) = d_(old_offset + k);
    int weighted_columns = peak_begin;
    for (int k = 0; k < noise_count; ++k) {
      if (pr.q(k) == S(0)) continue;
      noise_column_(weighted_columns - peak_begin) = k;
      w_(weighted_columns++) = pr.q(k);
    }
    // Peak block of U+ (rows [0, triangularized_rows), cols
    // [triangularized_rows, size_with_transient)) and compaction of the rest.
    for (int i = 0; i < triangularized_rows; ++i) {
      S* y_row = y_.row(i).data();
      for (int k = 0; k < peak_width; ++k) {
        u_(new_offset + i, new_offset + triangularized_rows + k) = y_row[peak_begin + k];
      }
      for (int k = peak_begin; k < weighted_columns; ++k) {
        y_row[k] = y_row[old_size + noise_column_(k - peak_begin)];
        if (y_row[k] != S(0)) {
          lo_(i) = std::min(lo_(i), k);
          hi_(i) = k + 1;
        }
      }
      if (hi_(i) == 0) lo_(i) = 0;  // an all-zero row
    }
    triangularize(triangularized_rows, weighted_columns, new_offset);
    n_ = size_with_transient;
    if (suffix.transient > 0) {
      for (int i = 0; i < size_with_transient; ++i) unused_(i) = int(i >= new_size);
      n_ = marginalizer_.remove(u_, d_, size_with_transient, unused_);
    }
    return true;
  }

  /// Bierman's scalar measurement update for z = h x + v, var(v) = r.
  /// `innovation` is z - h x at the current linearization point, `delta` the
  /// error-state estimate that receives K * innovation. Returns false and
  /// changes nothing if the innovation variance is not positive and finite.
  bool scalar_update(const S* h, S innovation, S r, S* delta) {
    const int n = n_;
    const int o = offset();
    // f = U^T h, row by row of U, skipping the zeros of h (measurement rows
    // touch a few states).
    f_.head(n).setZero();
    for (int i = 0; i < n; ++i) {
      const S hi = h[i];
      if (hi == S(0)) continue;
      f_(i) += hi;
      for (int j = i + 1; j < n; ++j) f_(j) += hi * u_(o + i, o + j);
    }
    S alpha = r;
    for (int j = 0; j < n; ++j) {
      v_(j) = d_(o + j) * f_(j);
      alpha += v_(j) * f_(j);
    }
    if (!(alpha > S(0)) || !std::isfinite(double(alpha)) || !(r >= S(0))) return false;
    alpha = r;
    for (int j = 0; j < n; ++j) {
      const S fj = f_(j);
      if (fj == S(0)) {
        k_(j) = S(0);
        continue;
      }
      const S vj = v_(j);
      const S beta = alpha;
      alpha += vj * fj;
      // beta == 0 (r == 0, nothing learnt yet): k_(0..j-1) are all zero, so
      // column j of U stays; alpha == 0 too only where d_j is already 0.
      const S lambda = beta > S(0) ? -fj / beta : S(0);
      if (alpha > S(0)) d_(o + j) *= beta / alpha;
      S* __restrict col = &u_(o, o + j);  // column j, contiguous
      S* __restrict kg = k_.data();
      for (int i = 0; i < j; ++i) {
        const S old = col[i];
        col[i] = old + kg[i] * lambda;
        kg[i] += old * vj;
      }
      k_(j) = vj;
    }
    const S gain_scale = innovation / alpha;
    for (int i = 0; i < n; ++i) delta[i] += k_(i) * gain_scale;
    return true;
  }

  /// (H P H^T) for m rows of H (row-major, logical columns), m <= Rows.
  template <int Rows>
  void project(const Eigen::Matrix<S, Rows, Capacity, Eigen::RowMajor>& h, int m,
               Eigen::Matrix<S, Rows, Rows>& hph) const {
    static_assert(Rows <= kMaxMeasurement);
    const int n = n_;
    const int o = offset();
    for (int a = 0; a < m; ++a) {
      for (int k = 0; k < n; ++k) hu_(a, k) = S(0);
      for (int s = 0; s < n; ++s) {
        const S hs = h(a, s);
        if (hs == S(0)) continue;
        for (int k = s; k < n; ++k) hu_(a, k) += hs * u_(o + s, o + k);
      }
    }
    for (int a = 0; a < m; ++a) {
      hud_.head(n) = hu_.row(a).head(n).transpose().cwiseProduct(d_.segment(o, n));
      for (int b = 0; b <= a; ++b) {
        const S acc = hud_.head(n).dot(hu_.row(b).head(n).transpose());
        hph(a, b) = acc;
        hph(b, a) = acc;
      }
    }
  }

  [[nodiscard]] S covariance(int i, int j) const {
    const int o = offset();
    const int start = std::max(i, j);
    S acc = S(0);
    for (int k = start; k < n_; ++k) acc += u_(o + i, o + k) * d_(o + k) * u_(o + j, o + k);
    return acc;
  }

  [[nodiscard]] S variance(int i) const { return covariance(i, i); }

  template <int Rows, int Cols>
  void covariance_block(int i0, int j0, Eigen::Matrix<S, Rows, Cols>& out) const {
    for (int a = 0; a < Rows; ++a)
      for (int b = 0; b < Cols; ++b) out(a, b) = covariance(i0 + a, j0 + b);
  }

  /// Full P for tests and reports (O(n^3)); rows/cols [0, n) of `out`.
  void to_dense(Dense& out) const {
    for (int i = 0; i < n_; ++i)
      for (int j = i; j < n_; ++j) out(i, j) = out(j, i) = covariance(i, j);
  }

  [[nodiscard]] S u(int i, int j) const { return i == j ? S(1) : u_(offset() + i, offset() + j); }
  [[nodiscard]] S d(int i) const { return d_(offset() + i); }

  /// D >= 0 and every entry finite: the factor represents a valid PSD matrix.
  [[nodiscard]] bool valid() const {
    const int o = offset();
    for (int j = 0; j < n_; ++j) {
      if (!(d_(o + j) >= S(0)) || !std::isfinite(double(d_(o + j)))) return false;
      if (!u_.col(o + j).segment(o, j + 1).allFinite()) return false;
    }
    return true;
  }

 private:
  [[nodiscard]] int offset() const { return Capacity - n_; }

  /// Step 0 of predict(): the old states every computed row of phi uses, as
  /// a list per row (one pass over phi; the steps after it read the lists).
  void list_nonzeros() {
    const Prediction& pr = prediction_;
    for (int i = 0; i < pr.computed_rows; ++i) {
      const S* row = pr.phi.row(i).data();
      int* list = nonzero_.row(i).data();
      int count = 0;
      for (int old = 0; old < pr.old_size; ++old) {  // branch free
        list[count] = old;
        count += int(row[old] != S(0));
      }
      nonzero_count_(i) = count;
    }
  }

  /// Step 1 of predict(): old states that no computed row uses and no row
  /// copies are marginalized by rank-one updates of the rows below them (the
  /// rows above stay as they are, so copies above a removed state stay at the
  /// peak). pos_(s): where old state s is in the reduced factor, -1 once it
  /// is gone; state_at_ the inverse; kept_(s): some row copies s.
  void remove_unused_states() {
    const Prediction& pr = prediction_;
    const int c = pr.computed_rows, copies = pr.new_size - c;
    for (int s = 0; s < n_; ++s) kept_(s) = 0;
    for (int i = 0; i < copies; ++i) kept_(pr.copy_from[std::size_t(i)]) = 1;
    for (int s = 0; s < n_; ++s) unused_(s) = 1 - kept_(s);
    for (int i = 0; i < c; ++i) {
      for (int q = 0; q < nonzero_count_(i); ++q) unused_(nonzero_(i, q)) = 0;
    }
    for (int s = 0, kept = 0; s < n_; ++s) pos_(s) = unused_(s) ? -1 : kept++;
    n_ = marginalizer_.remove(u_, d_, n_, unused_);
    for (int s = 0; s < pr.old_size; ++s) {
      if (pos_(s) >= 0) state_at_(pos_(s)) = s;
    }
  }

  /// Step 2: the old states named by the hint go to the peak, in order.
  /// Those no row copies are the transient states of step 3.
  void apply_peak_hint() {
    const Prediction& pr = prediction_;
    const int n = n_;
    for (int s = 0; s < pr.old_size; ++s) hinted_(s) = 0;
    for (int h = 0; h < pr.peak_hint_count; ++h) {
      const int moved = pr.peak_hint[std::size_t(h)];
      hinted_(moved) = 1;
      const int p = pos_(moved);
      if (p < 0) continue;
      mover_.move(u_, d_, n, p);
      for (int q = p; q + 1 < n; ++q) pos_(state_at_(q) = state_at_(q + 1)) = q;
      pos_(state_at_(n - 1) = moved) = n - 1;
    }
  }

  /// The rows at the top of the new factor that are not triangularized:
  /// rows [first_row, new_size) onto old places [first_position, n - transient),
  /// then `transient` old states at the peak, hinted there, that no row keeps.
  struct Suffix {
    int first_row = 0;
    int first_position = 0;
    int transient = 0;
    int blocks = 0;  ///< groups of three mixed rows among them
  };

  /// Step 3: scans the new rows from the last down. A copy of the old state at
  /// the expected place extends the suffix; so do three noise-free computed
  /// rows whose states are the expected old triple (with a well-conditioned
  /// 3 x 3 block) and states above it. Without such a group the plain rule
  /// applies: copies of the unchanged old peak, no transient states.
  Suffix find_suffix() const {
    const Prediction& pr = prediction_;
    const int n = n_, m = pr.new_size, c = pr.computed_rows;
    Suffix plain;
    int t = 0;
    while (t < m - c && pos_(pr.copy_from[std::size_t(m - c - 1 - t)]) == n - 1 - t) ++t;
    plain.first_row = m - t;
    plain.first_position = n - t;
    Suffix sx;
    while (sx.transient < n && hinted_(state_at_(n - 1 - sx.transient)) &&
           !kept_(state_at_(n - 1 - sx.transient))) {
      ++sx.transient;
    }
    if (m + sx.transient > Capacity) return plain;
    int i = m - 1, e = n - sx.transient - 1;
    for (;;) {
      if (i >= c && e >= 0 && pos_(pr.copy_from[std::size_t(i - c)]) == e) {
        --i;
        --e;
      } else if (i < c && i >= 2 && e >= 2 && mixes_one_triple(i - 2, e - 2)) {
        i -= 3;
        e -= 3;
        ++sx.blocks;
      } else {
        break;
      }
    }
    if (sx.blocks == 0) return plain;
    sx.first_row = i + 1;
    sx.first_position = e + 1;
    return sx;
  }

  /// Rows [row0, row0 + 3) are noise free, use old states at places >= pos0
  /// only, and their block on the places [pos0, pos0 + 3) is well conditioned.
  bool mixes_one_triple(int row0, int pos0) const {
    const Prediction& pr = prediction_;
    Eigen::Matrix<S, 3, 3> b;
    for (int a = 0; a < 3; ++a) {
      for (int k = 0; k < pr.noise_count; ++k) {
        if (pr.g(row0 + a, k) != S(0) && pr.q(k) != S(0)) return false;
      }
      for (int q = 0; q < nonzero_count_(row0 + a); ++q) {
        if (pos_(nonzero_(row0 + a, q)) < pos0) return false;
      }
      for (int k = 0; k < 3; ++k) b(a, k) = pr.phi(row0 + a, state_at_(pos0 + k));
    }
    // A condition number <= kMaxBlockCondition also keeps |det| above
    // 1e-3 of the largest entry cubed; det != 0 only guards the inverse.
    if (b.determinant() == S(0)) return false;
    return b.norm() * b.inverse().norm() <= kMaxBlockCondition;  // Frobenius, >= the 2-norm condition
  }

  /// Rows [r, m) of y_ (columns from s0) are block upper triangular: copies
  /// (1 x 1, unit) and triples with an invertible 3 x 3 block B. With
  /// Bd = blockdiag(B) and B D_B B^T = W Dt W^T, Y D Y^T = (Y Bd^-1 W) Dt (.)^T:
  /// every row below a triple (those to triangularize included) gets, in the
  /// triple's columns, its coefficients on the triple's pivots V = W^-1 B,
  /// which a 3-row weighted Gram-Schmidt of B gives together with W and Dt:
  /// c_j = (y D_B V_j^T) / Dt_j (y B^-1 W without an inverse); the triple's
  /// own block becomes W and its D becomes Dt. O(n^2) in all.
  void unmix_suffix_blocks(int r, int m, int s0, int o_old) {
    const Prediction& pr = prediction_;
    const int c = pr.computed_rows;
    constexpr S kTiny = std::numeric_limits<S>::min();
    int i = m - 1, e = s0 + (m - r) - 1;  // the suffix from the top, rows and places in step
    while (i >= r) {
      if (i >= c && pos_(pr.copy_from[std::size_t(i - c)]) == e) {
        --i;
        --e;
        continue;
      }
      const int row0 = i - 2, pos0 = e - 2;
      const Eigen::Matrix<S, 3, 1> db = d_.template segment<3>(o_old + pos0);
      Eigen::Matrix<S, 3, 3> v, w = Eigen::Matrix<S, 3, 3>::Identity();
      Eigen::Matrix<S, 3, 1> dt, inv;
      for (int j = 2; j >= 0; --j) {
        for (int k = 0; k < 3; ++k) v(j, k) = y_(row0 + j, pos0 + k);
        const S before = v.row(j).cwiseProduct(db.transpose()).dot(v.row(j));
        for (int l = 2; l > j; --l) {
          w(j, l) = v.row(j).cwiseProduct(db.transpose()).dot(v.row(l)) * inv(l);
          v.row(j) -= w(j, l) * v.row(l);
        }
        dt(j) = v.row(j).cwiseProduct(db.transpose()).dot(v.row(j));
        // A pivot that cancels to rounding noise is zero: 1 / noise would
        // scale noise into the coefficients.
        inv(j) = dt(j) > kTiny && dt(j) > kUdCancelled<S> * before ? S(1) / dt(j) : S(0);
      }
      const Eigen::Matrix<S, 3, 3> to_coef = db.asDiagonal() * v.transpose() * inv.asDiagonal();
      for (int k = 0; k < row0; ++k) {
        S* yk = y_.row(k).data() + pos0;
        const Eigen::Matrix<S, 1, 3> coef = Eigen::Matrix<S, 1, 3>(yk[0], yk[1], yk[2]) * to_coef;
        yk[0] = coef(0);
        yk[1] = coef(1);
        yk[2] = coef(2);
      }
      for (int a = 0; a < 3; ++a) {
        for (int k = 0; k < 3; ++k) y_(row0 + a, pos0 + k) = w(a, k);
        d_(o_old + pos0 + a) = inv(a) > S(0) ? dt(a) : S(0);
      }
      i -= 3;
      e -= 3;
    }
  }

  /// Widens row i's nonzero interval [lo, hi) by [begin, end).
  void widen(int i, int begin, int end) {
    if (hi_(i) <= lo_(i)) {
      lo_(i) = begin;
      hi_(i) = end;
    } else {
      lo_(i) = std::min(lo_(i), begin);
      hi_(i) = std::max(hi_(i), end);
    }
  }

  /// Modified weighted Gram-Schmidt of rows [0, r) of y_ (columns [0, width),
  /// weights w_, row i zero outside [lo_(i), hi_(i))), from the last row
  /// upwards, into rows and columns [0, r) of U+ and D+ at offset o. Dots and
  /// subtractions run over the intersection and the support of the pivot
  /// only, and the subtraction of pivot j is fused with the dot product for
  /// pivot j - 1, so each row is swept once per pivot.
  void triangularize(int r, int width, int o) {
    namespace gs = gram_schmidt;
    if (r == 0) return;
    S* wy = wy_.data();
    wy_.head(width).setZero();
    int plo = 0, phi = 0;  // nonzero interval of the weighted pivot row in wy_
    auto load_pivot = [&](int j) {
      const S* yj = y_.row(j).data();
      for (int k = plo; k < phi; ++k) wy[k] = S(0);
      plo = lo_(j);
      phi = hi_(j);
      for (int k = plo; k < phi; ++k) wy[k] = w_(k) * yj[k];
      return gs::dot(wy, yj, plo, phi);
    };
    auto dot_with_pivot = [&](int i) {
      return gs::dot(y_.row(i).data(), wy, std::max(lo_(i), plo), std::min(hi_(i), phi));
    };
    // Each row's weighted norm before orthogonalization: a pivot that cancels
    // below kUdCancelled of it is rounding noise (a dependent row) and is zero,
    // or its U+ column would be noise divided by noise.
    for (int i = 0; i < r; ++i) {
      const S* yi = y_.row(i).data();
      S acc = S(0);
      for (int k = lo_(i); k < hi_(i); ++k) acc += w_(k) * yi[k] * yi[k];
      norm0_(i) = acc;
    }
    int j = r - 1;
    S dj = load_pivot(j);
    for (int i = 0; i < j; ++i) coef_(i) = dot_with_pivot(i);
    for (;;) {
      // Column j of U+ (coef_ turns from dot products into U+(i, j)) and D+(j).
      const bool degenerate = !(dj > std::numeric_limits<S>::min()) || dj <= kUdCancelled<S> * norm0_(j);
      const S inv = degenerate ? S(0) : S(1) / dj;
      d_(o + j) = degenerate ? S(0) : dj;
      u_(o + j, o + j) = S(1);
      for (int i = 0; i < j; ++i) {
        coef_(i) *= inv;
        u_(o + i, o + j) = coef_(i);
      }
      if (j == 0) break;
      const S* vj = y_.row(j).data();
      const int vlo = lo_(j), vhi = hi_(j);
      if (coef_(j - 1) != S(0)) {  // the next pivot row is complete first
        gs::axpy(y_.row(j - 1).data(), coef_(j - 1), vj, vlo, vhi);
        widen(j - 1, vlo, vhi);
      }
      dj = load_pivot(j - 1);
      // Rows above: minus pivot j (on its support), dot with pivot j - 1 (on
      // its support), four rows per sweep over the union of both supports;
      // outside a row's own support the terms are exact zeros.
      const int begin = std::min(vlo, plo), end = std::max(vhi, phi);
      constexpr int kGroup = 4;
      int i = 0;
      for (; i + kGroup <= j - 1; i += kGroup) {
        S* rows[kGroup];
        for (int g = 0; g < kGroup; ++g) {
          rows[g] = y_.row(i + g).data();
          if (coef_(i + g) != S(0)) widen(i + g, vlo, vhi);
        }
        gs::axpy_dot_rows<S, kGroup>(rows, coef_.data() + i, vj, wy, begin, end, coef_.data() + i);
      }
      for (; i < j - 1; ++i) {
        S* row = y_.row(i).data();
        if (coef_(i) != S(0)) widen(i, vlo, vhi);
        gs::axpy_dot_rows<S, 1>(&row, coef_.data() + i, vj, wy, begin, end, coef_.data() + i);
      }
      --j;
    }
  }

  int n_ = 0;
  UdFactor<S, Capacity> u_;
  UdDiagonal<S, Capacity> d_;
  Prediction prediction_;
  // Scratch, owned so that no operation allocates or uses shared static storage.
  Eigen::Matrix<S, Capacity, Capacity + MaxNoise, Eigen::RowMajor> y_;
  Eigen::Matrix<S, Capacity + MaxNoise, 1> w_;
  Eigen::Matrix<S, Capacity + MaxNoise, 1> wy_;
  Eigen::Matrix<int, MaxNoise, 1> noise_column_;
  Eigen::Matrix<int, Capacity, 1> lo_, hi_;  ///< nonzero column interval of each row of y_
  Eigen::Matrix<S, Capacity, 1> coef_;       ///< dot products with the pivot, then U+(i, pivot)
  Eigen::Matrix<S, Capacity, 1> norm0_;      ///< weighted norm of each row of y_ before triangularization
  Eigen::Matrix<int, Capacity, 1> pos_, state_at_;  ///< old state <-> place after peak hints
  Eigen::Matrix<int, Capacity, Capacity, Eigen::RowMajor> nonzero_;  ///< old states of each computed row
  Eigen::Matrix<int, Capacity, 1> nonzero_count_;
  Eigen::Matrix<int, Capacity, 1> unused_;  ///< old states no row of the prediction uses
  Eigen::Matrix<int, Capacity, 1> kept_;    ///< old states a row copies
  Eigen::Matrix<int, Capacity, 1> hinted_;  ///< old states the peak hint names
  UdMarginalizer<S, Capacity> marginalizer_;
  UdPeakMover<S, Capacity> mover_;
  Eigen::Matrix<S, Capacity, 1> f_, v_, k_;
  mutable Eigen::Matrix<S, kMaxMeasurement, Capacity, Eigen::RowMajor> hu_;
  mutable Eigen::Matrix<S, Capacity, 1> hud_;
};

}  // namespace navbox::math
