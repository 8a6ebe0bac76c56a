// Is the filter covariance still a valid PSD matrix? Cheap checks every cycle
// (finite, D >= 0 or diag(P) >= 0) and an eigenvalue check of the naive
// dense P every 1000 cycles.
#pragma once

#include <Eigen/Eigenvalues>
#include <type_traits>

namespace navbox::sim {

class CovarianceHealth {
 public:
  template <typename Cov>
  bool check(const Cov& cov, long long tick) const {
    if (!cov.valid()) return false;
    if constexpr (requires { cov.min_relative_eigenvalue(); }) {
      if (tick % 1000 == 0) {
        // Relative to the largest variance; float rounding allows ~1e-6.
        return cov.min_relative_eigenvalue() > -1e-5;
      }
    }
    return true;
  }
};

}  // namespace navbox::sim
