// Storage of a fixed-capacity UD factor P = U D U^T, shared by UdCovariance
// and the operations on it: the active factor of size n lives in the
// bottom-right corner of the fixed arrays (logical index i at physical index
// Capacity - n + i), column major, so the column walks of Bierman's update,
// the Agee-Turner rank-one updates and the moves to the peak are contiguous
// and vectorize; rows are read with a stride. Only the upper triangle is
// meaningful (the unit diagonal is stored).
#pragma once

#include <Eigen/Core>
#include <limits>

namespace navbox::math {

template <typename S, int Capacity>
using UdFactor = Eigen::Matrix<S, Capacity, Capacity, Eigen::ColMajor>;

template <typename S, int Capacity>
using UdDiagonal = Eigen::Matrix<S, Capacity, 1>;

/// Logical column j of the factor of size n, from logical row 0 (contiguous).
template <typename S, int Capacity>
S* ud_column(UdFactor<S, Capacity>& u, int n, int j) {
  const int o = Capacity - n;
  return u.col(o + j).data() + o;
}

/// Share of what a pivot started from (a state's variance, a row's norm)
/// below which it is rounding noise and taken as zero.
template <typename S>
inline constexpr S kUdCancelled = S(8) * std::numeric_limits<S>::epsilon();

}  // namespace navbox::math
