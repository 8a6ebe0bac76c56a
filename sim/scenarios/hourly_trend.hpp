// Least-squares trend of the per-hour maxima of a long run: the evidence that
// a covariance is bounded is a slope indistinguishable from zero, which the
// comparison of two half maxima (two extremes of a stationary sequence) is not.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace navbox::sim {

struct Trend {
  double slope_per_h = 0.0;  ///< least-squares slope of value against hour
  double sigma_per_h = 0.0;  ///< its standard error (1 sigma) from the residuals
  int samples = 0;           ///< fewer than 3: no trend (both zero)
};

/// The trend of values[h], taken at the middle of hour h, over the first
/// `complete` hours (a partial last hour holds fewer peaks: left out).
inline Trend hourly_trend(const std::vector<double>& values, int complete) {
  Trend t;
  const int n = std::min(int(values.size()), complete);
  t.samples = n;
  if (n < 3) return t;
  double mean_x = 0.0, mean_y = 0.0;
  for (int h = 0; h < n; ++h) {
    mean_x += h + 0.5;
    mean_y += values[std::size_t(h)];
  }
  mean_x /= n;
  mean_y /= n;
  double sxx = 0.0, sxy = 0.0;
  for (int h = 0; h < n; ++h) {
    const double dx = h + 0.5 - mean_x;
    sxx += dx * dx;
    sxy += dx * (values[std::size_t(h)] - mean_y);
  }
  t.slope_per_h = sxy / sxx;
  double ssr = 0.0;
  for (int h = 0; h < n; ++h) {
    const double r = values[std::size_t(h)] - mean_y - t.slope_per_h * (h + 0.5 - mean_x);
    ssr += r * r;
  }
  t.sigma_per_h = std::sqrt(ssr / (n - 2) / sxx);
  return t;
}

}  // namespace navbox::sim
