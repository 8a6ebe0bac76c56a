// Moving one state of a UD factor to the peak of the triangle (the last
// logical index) by adjacent swaps, O(n^2) (Bierman 1977, §V.3 ordering of
// the states). A reference switch moves the reference there first, so that
// every pose re-expressed relative to it stays triangular (UdCovariance's
// peak hint). Storage as in ud_factor.hpp.
#pragma once

#include <Eigen/Core>

#include "rt_core/math/ud_factor.hpp"

namespace navbox::math {

template <typename S, int Capacity>
class UdPeakMover {
 public:
  /// Moves logical state p of the factor of size n to the last index (the
  /// peak), the states after it one up, as the adjacent swaps (p, p+1), ...,
  /// (n-2, n-1). A swap of x_i (row [1, a, t_i], d1) below x_{i+1} ([1, t_{i+1}],
  /// d2) gives d2' = d1 + a^2 d2 for x_i, d1' = d1 d2 / d2' and U(i, i+1) = b =
  /// a d2 / d2' for x_{i+1}; the tails stay, and every row above mixes its two
  /// columns as (c_i, c_{i+1}) -> (c_{i+1} - a c_i, (d1 / d2') c_i + b c_{i+1}).
  /// The moved row's tail is untouched by the swaps, so all parameters come
  /// first, then the column mixes of all rows, one column after the other.
  void move(UdFactor<S, Capacity>& u, UdDiagonal<S, Capacity>& d, int n, int p) {
    const int o = Capacity - n;
    if (p < 0 || p >= n - 1) return;
    S dm = d(o + p);
    S variance = dm;  // of the moved state
    for (int l = p + 1; l < n; ++l) variance += u(o + p, o + l) * u(o + p, o + l) * d(o + l);
    for (int i = p; i + 1 < n; ++i) {
      const S a = u(o + p, o + i + 1), d2 = d(o + i + 1);
      const S d2n = dm + a * a * d2;
      // Zero, or rounding noise of the moved state's variance (a noise
      // coupling of a state with no variance of its own): then a = 0, and
      // b = 1 / a would fill the factor with huge entries of tiny weight.
      const bool zero = !(d2n > kUdCancelled<S> * variance);
      swap_a_(i) = a;
      swap_b_(i) = zero ? S(0) : a * d2 / d2n;
      swap_c_(i) = zero ? S(1) : dm / d2n;
      newd_(i) = zero ? d2 : dm * d2 / d2n;
      dm = zero ? S(0) : d2n;
    }
    // Column by column, all rows at once (contiguous): the rows' chains are
    // independent, so they overlap instead of waiting on one multiply-add
    // after the other. Rows above p stay in place; a row k below p moves up
    // one and left one (logical (k, l) -> (k-1, l-1)) and joins at column k
    // with x = b(k-1). Column i is written only where column i+1 is read.
    auto column = [&](int l) { return ud_column(u, n, l); };
    S* __restrict xs = xs_.data();
    for (int k = 0; k < p; ++k) xs[k] = column(p)[k];
    for (int i = p; i + 1 < n; ++i) {
      const S a = swap_a_(i), b = swap_b_(i), c = swap_c_(i);
      if (i > p) {
        xs[i] = swap_b_(i - 1);
        column(i - 1)[i - 1] = S(1);
      }
      S* __restrict to = column(i);
      const S* __restrict from = column(i + 1);
      for (int k = 0; k < p; ++k) {
        const S y = from[k];
        to[k] = y - a * xs[k];
        xs[k] = c * xs[k] + b * y;
      }
      for (int k = p + 1; k <= i; ++k) {
        const S y = from[k];
        to[k - 1] = y - a * xs[k];
        xs[k] = c * xs[k] + b * y;
      }
    }
    xs[n - 1] = swap_b_(n - 2);
    column(n - 2)[n - 2] = S(1);
    S* last = column(n - 1);
    for (int k = 0; k < p; ++k) last[k] = xs[k];
    for (int k = p + 1; k < n; ++k) last[k - 1] = xs[k];
    u(o + n - 1, o + n - 1) = S(1);
    for (int i = p; i + 1 < n; ++i) d(o + i) = newd_(i);
    d(o + n - 1) = dm;
  }

 private:
  Eigen::Matrix<S, Capacity, 1> swap_a_, swap_b_, swap_c_, newd_, xs_;
};

}  // namespace navbox::math
