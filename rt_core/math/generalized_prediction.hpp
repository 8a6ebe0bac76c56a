// The generalized prediction of the Local Reference filter (Paper 4 eqs. 5-9):
//
//     P+ = Phi~ P Phi~^T + G~ Q G~^T,   Phi~ of size new_size x old_size, Q diagonal.
//
// It covers propagation, stochastic cloning, marginalization, augmentation of a
// potential reference frame (its measurement noise enters as T R T^T through G~)
// and reference switching, alone or all at once.
//
// Phi~ is described by rows of two kinds, which is what lets a covariance
// backend exploit structure:
//   - computed rows [0, computed_rows): x+_i = sum_s phi(i,s) x_s + sum_c g(i,c) w_c,
//     w_c ~ N(0, q_c) independent;
//   - copied rows [computed_rows, new_size): x+_i = x_{copy_from[i - computed_rows]},
//     noise free. Clones and potential reference frames that are constant
//     during the prediction are copied rows.
// A backend that keeps the copied rows at the peak of its triangle (the last
// old rows, in order) does not re-triangularize them.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace navbox::math {

template <typename S, int Capacity, int MaxNoise>
struct GeneralizedPrediction {
  int old_size = 0;
  int new_size = 0;
  int computed_rows = 0;
  int noise_count = 0;
  /// Rows [0, computed_rows), columns [0, old_size) are meaningful.
  Eigen::Matrix<S, Capacity, Capacity, Eigen::RowMajor> phi;
  /// Rows [0, computed_rows), columns [0, noise_count) are meaningful.
  Eigen::Matrix<S, Capacity, MaxNoise, Eigen::RowMajor> g;
  Eigen::Matrix<S, MaxNoise, 1> q;
  std::array<int, Capacity> copy_from{};
  /// Old states a backend may move to the peak of its triangle first, in this
  /// order: a hint that does not change the result. A reference switch names
  /// the reference's states, so that the rows it re-expresses relative to the
  /// reference stay triangular.
  static constexpr int kMaxPeakHint = 6;
  int peak_hint_count = 0;
  std::array<int, kMaxPeakHint> peak_hint{};

  /// Prepares an empty description: zero phi/g rows of the computed part.
  /// Cost is linear in old_size for a fixed number of computed rows.
  bool reset(int old_n, int new_n, int computed, int noise) {
    if (old_n < 0 || old_n > Capacity || new_n < 0 || new_n > Capacity || computed < 0 ||
        computed > new_n || noise < 0 || noise > MaxNoise) {
      return false;
    }
    old_size = old_n;
    new_size = new_n;
    computed_rows = computed;
    noise_count = noise;
    peak_hint_count = 0;
    for (int i = 0; i < computed; ++i) {
      phi.row(i).head(old_n).setZero();
      g.row(i).head(noise).setZero();
    }
    q.head(noise).setZero();
    return true;
  }

  /// Checks indices and noise values; a backend refuses an invalid description.
  [[nodiscard]] bool valid() const {
    if (old_size < 0 || old_size > Capacity || new_size < 0 || new_size > Capacity ||
        computed_rows < 0 || computed_rows > new_size || noise_count < 0 ||
        noise_count > MaxNoise) {
      return false;
    }
    for (int k = 0; k < noise_count; ++k) {
      if (!(q(k) >= S(0)) || !std::isfinite(static_cast<double>(q(k)))) return false;
    }
    for (int i = 0; i < new_size - computed_rows; ++i) {
      if (copy_from[static_cast<std::size_t>(i)] < 0 ||
          copy_from[static_cast<std::size_t>(i)] >= old_size) {
        return false;
      }
    }
    if (peak_hint_count < 0 || peak_hint_count > kMaxPeakHint) return false;
    for (int h = 0; h < peak_hint_count; ++h) {
      if (peak_hint[std::size_t(h)] < 0 || peak_hint[std::size_t(h)] >= old_size) return false;
    }
    // x * 0 is 0 for every finite x and NaN otherwise: one vectorized sum per row.
    for (int i = 0; i < computed_rows; ++i) {
      const S z = (phi.row(i).head(old_size).array() * S(0)).sum() +
                  (g.row(i).head(noise_count).array() * S(0)).sum();
      if (!(z == S(0))) return false;
    }
    return true;
  }
};

}  // namespace navbox::math
