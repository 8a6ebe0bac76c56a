// Accumulators for estimation errors against truth: RMSE per axis, the share
// of samples inside the filter's 3-sigma bound, and NEES normalized by the
// block dimension (1 for an ideal filter).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace navbox::sim {

class BlockStatistics {
 public:
  /// error: estimate minus truth; covariance: the filter's 3x3 block.
  void add(const Eigen::Vector3d& error, const Eigen::Matrix3d& covariance) {
    for (int i = 0; i < 3; ++i) {
      sum_sq_[std::size_t(i)] += error(i) * error(i);
      const double sigma = std::sqrt(std::max(0.0, covariance(i, i)));
      inside_ += std::abs(error(i)) <= 3.0 * sigma ? 1 : 0;
      if (sigma > 0.0) axis_nees_sum_[std::size_t(i)] += (error(i) / sigma) * (error(i) / sigma);
    }
    Eigen::LDLT<Eigen::Matrix3d> ldlt(covariance);
    if (ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() > 0.0) {
      nees_sum_ += error.dot(ldlt.solve(error)) / 3.0;
      ++nees_count_;
    }
    norm_sq_sum_ += error.squaredNorm();
    ++count_;
  }

  [[nodiscard]] std::array<double, 3> rmse() const {
    std::array<double, 3> r{};
    for (std::size_t i = 0; i < 3; ++i) r[i] = count_ ? std::sqrt(sum_sq_[i] / double(count_)) : 0.0;
    return r;
  }
  /// RMS of the error norm.
  [[nodiscard]] double rmse_norm() const { return count_ ? std::sqrt(norm_sq_sum_ / double(count_)) : 0.0; }
  [[nodiscard]] double within_3sigma() const { return count_ ? double(inside_) / double(3 * count_) : 0.0; }
  [[nodiscard]] double nees_mean() const { return nees_count_ ? nees_sum_ / double(nees_count_) : 0.0; }
  [[nodiscard]] long long count() const { return count_; }
  /// Mean of error_i^2 / sigma_i^2 per axis (1 for an ideal filter): shows
  /// which axis a block's NEES comes from (yaw, for attitude).
  [[nodiscard]] std::array<double, 3> axis_nees() const {
    std::array<double, 3> r{};
    for (std::size_t i = 0; i < 3; ++i) r[i] = count_ ? axis_nees_sum_[i] / double(count_) : 0.0;
    return r;
  }

 private:
  std::array<double, 3> sum_sq_{};
  std::array<double, 3> axis_nees_sum_{};
  double norm_sq_sum_ = 0.0;
  long long inside_ = 0;
  double nees_sum_ = 0.0;
  long long nees_count_ = 0;
  long long count_ = 0;
};

}  // namespace navbox::sim
