// Marginalization of states out of a UD factor P = U D U^T by Agee-Turner
// rank-one updates (Bierman 1977, §V.3; Thornton & Bierman 1977).
//
// Removing state k leaves every row above it untouched (their covariances do
// not involve column k) and drops the term d_k u_k u_k^T, u_k = U(0..k-1, k),
// from the rows below: adding it back is a positive rank-one update of the
// factor of those rows, O(k^2) instead of the O(n^3) re-triangularization of
// every row below k. It is numerically stable (the weight c stays >= 0).
//
// Storage as in ud_factor.hpp: the column walks are contiguous.
#pragma once

#include <Eigen/Core>

#include "rt_core/math/ud_factor.hpp"

namespace navbox::math {

template <typename S, int Capacity>
class UdMarginalizer {
 public:
  using Factor = UdFactor<S, Capacity>;
  using Diagonal = UdDiagonal<S, Capacity>;

  /// Removes the states [0, n) flagged in `removed` from the factor of size n
  /// and compacts the rest into the corner in order. Returns the new size.
  template <typename Flags>
  int remove(Factor& u, Diagonal& d, int n, const Flags& removed) {
    bool any = false;
    for (int k = n - 1; k >= 0; --k) {  // the last first: the rows above k are final
      if (!removed(k)) continue;
      update_below(u, d, n, k, removed);
      any = true;
    }
    return any ? compact(u, d, n, removed) : n;
  }

 private:
  /// U D U^T += d_k a a^T over the rows below k, a = U(0..k-1, k), column by
  /// column from k - 1 down (Agee-Turner); each column's rows are
  /// independent, so they overlap. Columns k and above of removed states are
  /// stale until the compaction.
  template <typename Flags>
  void update_below(Factor& u, Diagonal& d, int n, int k, const Flags& removed) {
    const int o = Capacity - n;
    auto column = [&](int j) { return ud_column(u, n, j); };
    S c = d(o + k);
    S* __restrict a = a_.data();
    const S* colk = column(k);
    for (int i = 0; i < k; ++i) a[i] = colk[i];
    for (int j = k - 1; j >= 0 && c > S(0); --j) {
      const S p = a[j];
      S& dj = d(o + j);
      const S dbar = dj + c * p * p;
      if (!(dbar > S(0))) continue;
      if (dj < c * p * p) {
        // The pivot is mostly the removed state's: if it is rounding noise
        // next to state j's whole variance (j is a copy or a combination of
        // the states above; p is zero in exact arithmetic) it is dropped, or
        // it would become a column a / p of huge entries.
        S variance = dbar;
        for (int l = j + 1; l < n; ++l) {
          if (l >= k && removed(l)) continue;
          const S ujl = column(l)[j];
          variance += ujl * ujl * d(o + l);
        }
        if (dbar <= kUdCancelled<S> * variance) continue;
      }
      const S b = c * p / dbar;
      c *= dj / dbar;
      dj = dbar;
      S* __restrict col = column(j);
      for (int i = 0; i < j; ++i) {
        a[i] -= p * col[i];
        col[i] += b * a[i];
      }
    }
  }

  /// Kept states move to their new logical places; rows and columns only move
  /// towards higher physical indices, so columns from the last down and rows
  /// from the last down never overwrite what is still to be read.
  template <typename Flags>
  int compact(Factor& u, Diagonal& d, int n, const Flags& removed) {
    const int o = Capacity - n;
    int kept = 0;
    for (int i = 0; i < n; ++i) {
      if (!removed(i)) place_(kept++) = i;
    }
    const int on = Capacity - kept;
    for (int b = kept - 1; b >= 0; --b) {
      const S* src = u.col(o + place_(b)).data();
      S* dst = u.col(on + b).data();
      dst[on + b] = S(1);
      for (int a = b - 1; a >= 0; --a) dst[on + a] = src[o + place_(a)];
    }
    for (int a = kept - 1; a >= 0; --a) d(on + a) = d(o + place_(a));
    return kept;
  }

  Eigen::Matrix<int, Capacity, 1> place_;
  Eigen::Matrix<S, Capacity, 1> a_;
};

}  // namespace navbox::math
