// Middlebury scores of a float disparity image (+infinity = invalid) against
// a ground truth PNG of 4 × disparity (0 = unknown): bad-1 and bad-2 over all
// ground-truth pixels (invalid counts as bad) and over the valid estimates,
// and the density of valid estimates.
#pragma once

#include <cmath>
#include <opencv2/core.hpp>

namespace navbox::stereo::test {

struct DisparityScores {
  double bad1_all = 0.0;
  double bad2_all = 0.0;
  double bad1_valid = 0.0;
  double bad2_valid = 0.0;
  double density = 0.0;
};

inline DisparityScores score_disparity(const cv::Mat& disparity_px, const cv::Mat& truth_x4) {
  long known = 0, valid = 0, bad1_valid = 0, bad2_valid = 0;
  for (int y = 0; y < truth_x4.rows; ++y) {
    for (int x = 0; x < truth_x4.cols; ++x) {
      const int t = truth_x4.at<std::uint8_t>(y, x);
      if (t == 0) continue;
      ++known;
      const float d = disparity_px.at<float>(y, x);
      if (!std::isfinite(d)) continue;
      ++valid;
      const double err = std::abs(static_cast<double>(d) - t / 4.0);
      bad1_valid += err > 1.0;
      bad2_valid += err > 2.0;
    }
  }
  DisparityScores s;
  const long invalid = known - valid;
  s.bad1_all = 100.0 * static_cast<double>(bad1_valid + invalid) / static_cast<double>(known);
  s.bad2_all = 100.0 * static_cast<double>(bad2_valid + invalid) / static_cast<double>(known);
  s.bad1_valid = valid > 0 ? 100.0 * static_cast<double>(bad1_valid) / static_cast<double>(valid) : 100.0;
  s.bad2_valid = valid > 0 ? 100.0 * static_cast<double>(bad2_valid) / static_cast<double>(valid) : 100.0;
  s.density = 100.0 * static_cast<double>(valid) / static_cast<double>(known);
  return s;
}

}  // namespace navbox::stereo::test
