// Inner loops of the modified weighted Gram-Schmidt triangularization
// (UdCovariance::predict) on rows of contiguous scalars, vectorized through
// Eigen's packet layer (SSE2/AVX on x86, NEON on ARM, scalar elsewhere) with
// independent partial sums: a plain loop is one serial chain of dependent
// adds, because GCC keeps the floating-point order.
//
// axpy_dot_rows fuses the two sweeps that one-pass MGS makes over a row for
// two consecutive pivots: the subtraction of pivot j and the dot product with
// the weighted next pivot j-1, so every row is read once per pivot.
#pragma once

#include <Eigen/Core>

namespace navbox::math::gram_schmidt {

/// sum_k a[k] b[k] over [begin, end).
template <typename S>
S dot(const S* a, const S* b, int begin, int end) {
  if (end <= begin) return S(0);
  using Map = Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>>;
  return Map(a + begin, end - begin).dot(Map(b + begin, end - begin));
}

/// y[k] -= u v[k] over [begin, end).
template <typename S>
void axpy(S* y, S u, const S* v, int begin, int end) {
  if (end <= begin) return;
  using Map = Eigen::Map<Eigen::Matrix<S, Eigen::Dynamic, 1>>;
  using ConstMap = Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>>;
  Map(y + begin, end - begin) -= u * ConstMap(v + begin, end - begin);
}

/// For each of kRows rows: y[k] -= u v[k], then dot = sum_k y[k] wv[k], in one
/// sweep over [begin, end). The rows share the loads of v and wv and their
/// sums are independent chains. The caller guarantees v and wv are zero
/// wherever only the other applies.
template <typename S, int kRows>
void axpy_dot_rows(S* const* y, const S* u, const S* v, const S* wv, int begin, int end,
                   S* dots) {
  namespace ei = Eigen::internal;
  using P = typename ei::packet_traits<S>::type;
  constexpr int kLanes = ei::packet_traits<S>::size;
  int k = begin;
  S tail[kRows];
  for (int r = 0; r < kRows; ++r) tail[r] = S(0);
  if constexpr (kLanes > 1) {
    P pu[kRows], acc[kRows];
    for (int r = 0; r < kRows; ++r) {
      pu[r] = ei::pset1<P>(u[r]);
      acc[r] = ei::pset1<P>(S(0));
    }
    for (; k + kLanes <= end; k += kLanes) {
      const P pv = ei::ploadu<P>(v + k), pw = ei::ploadu<P>(wv + k);
      for (int r = 0; r < kRows; ++r) {
        const P yr = ei::psub(ei::ploadu<P>(y[r] + k), ei::pmul(pu[r], pv));
        ei::pstoreu(y[r] + k, yr);
        acc[r] = ei::padd(acc[r], ei::pmul(yr, pw));
      }
    }
    for (int r = 0; r < kRows; ++r) tail[r] = ei::predux(acc[r]);
  }
  for (; k < end; ++k) {
    for (int r = 0; r < kRows; ++r) {
      y[r][k] -= u[r] * v[k];
      tail[r] += y[r][k] * wv[k];
    }
  }
  for (int r = 0; r < kRows; ++r) dots[r] = tail[r];
}

}  // namespace navbox::math::gram_schmidt
