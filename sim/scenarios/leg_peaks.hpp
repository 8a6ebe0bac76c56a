// The position 3-sigma peak of every leg between two reference switches, and
// whether the peaks of the second half of a long run come from the same
// distribution as those of the first. A bounded covariance is a stationary
// sequence of leg peaks: its halves agree in distribution (a two-sample
// Kolmogorov-Smirnov test), while their two maxima are extremes of the same
// spread and either one may be the larger.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace navbox::sim {

struct PeakSpread {
  int legs = 0;
  double median_m = 0.0;
  double sd_m = 0.0;
  double max_m = 0.0;
};

inline PeakSpread peak_spread(std::vector<double> peaks) {
  PeakSpread s;
  s.legs = int(peaks.size());
  if (peaks.empty()) return s;
  std::sort(peaks.begin(), peaks.end());
  const std::size_t n = peaks.size();
  s.median_m = n % 2 ? peaks[n / 2] : 0.5 * (peaks[n / 2 - 1] + peaks[n / 2]);
  s.max_m = peaks.back();
  double mean = 0.0;
  for (double p : peaks) mean += p / double(n);
  double ss = 0.0;
  for (double p : peaks) ss += (p - mean) * (p - mean);
  s.sd_m = n > 1 ? std::sqrt(ss / double(n - 1)) : 0.0;
  return s;
}

struct KsTest {
  double d = 0.0;  ///< largest distance between the two empirical distributions
  double p = 1.0;  ///< asymptotic probability of a distance this large from one distribution
};

/// Two-sample Kolmogorov-Smirnov test, with the asymptotic Kolmogorov
/// distribution and Stephens' small-sample correction of its argument.
inline KsTest ks_two_sample(std::vector<double> a, std::vector<double> b) {
  KsTest t;
  if (a.empty() || b.empty()) return t;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = double(a.size()), nb = double(b.size());
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
    t.d = std::max(t.d, std::abs(double(i) / na - double(j) / nb));
  }
  const double ne = std::sqrt(na * nb / (na + nb));
  const double lambda = (ne + 0.12 + 0.11 / ne) * t.d;
  double q = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * double(k * k) * lambda * lambda);
    q += (k % 2 ? 2.0 : -2.0) * term;
    if (term < 1e-12) break;
  }
  t.p = lambda < 1e-3 ? 1.0 : std::clamp(q, 0.0, 1.0);
  return t;
}

}  // namespace navbox::sim
