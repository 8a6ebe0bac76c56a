#include "sim/render/gaussian_quantiles.hpp"

#include <cmath>
#include <numbers>

namespace navbox::sim {

namespace {

/// Φ⁻¹(p) by Newton's method on Φ(x) = erfc(−x/√2)/2 (a table built once).
double inverse_normal_cdf(double p) {
  double x = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double cdf = 0.5 * std::erfc(-x / std::numbers::sqrt2);
    const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
    const double step = (cdf - p) / pdf;
    x -= step;
    if (std::abs(step) < 1e-13) break;
  }
  return x;
}

}  // namespace

const std::array<float, 4096>& GaussianQuantiles::table() {
  static const std::array<float, 4096> t = [] {
    std::array<float, 4096> q{};
    for (std::size_t i = 0; i < 2048; ++i) {  // symmetric: Φ⁻¹(1 − p) = −Φ⁻¹(p)
      const auto x = static_cast<float>(inverse_normal_cdf((static_cast<double>(i) + 0.5) / 4096.0));
      q[i] = x;
      q[4095 - i] = -x;
    }
    return q;
  }();
  return t;
}

void GaussianQuantiles::seed_with(std::uint64_t seed) {
  for (std::uint64_t& s : s_) {  // splitmix64
    seed += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = seed;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    s = z ^ (z >> 31U);
  }
}

}  // namespace navbox::sim
