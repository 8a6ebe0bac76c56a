// Ground-truth disparity of a rectified pair from the renderer's depth in the
// rectified left geometry (d_true = fx_rect · baseline / z_rect), the left
// pixels the right camera cannot see, and the matcher's scores against it.
//
// A pixel is scored when its ground truth is finite, the whole disparity
// range lies inside the right image (x ≥ disparities), its true disparity is
// inside the search range (d_true ≤ disparities − 1) and the right camera
// sees it (not occluded): no other left pixel of its row with a larger
// disparity lands on or left of its place in the right image.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/core.hpp>

#include "sim/render/stereo_frame.hpp"

namespace navbox::stereo::test {

/// CV_32F, +inf where z_rect is +inf.
inline cv::Mat disparity_truth_px(const sim::DepthImage& z_rect_m, double fx_rect_px,
                                  double baseline_m) {
  cv::Mat d(z_rect_m.height_px, z_rect_m.width_px, CV_32F);
  for (int v = 0; v < d.rows; ++v) {
    for (int u = 0; u < d.cols; ++u) {
      const double z = z_rect_m.at(u, v);
      d.at<float>(v, u) = std::isfinite(z) && z > 0.0
                              ? static_cast<float>(fx_rect_px * baseline_m / z)
                              : std::numeric_limits<float>::infinity();
    }
  }
  return d;
}

/// CV_8U, 1 where the left pixel is hidden from the right camera: some pixel
/// further right in its row, nearer to the cameras, lands at or left of it
/// in the right image (x − d smaller or equal).
inline cv::Mat right_occlusion_mask(const cv::Mat& d_true_px) {
  cv::Mat occluded(d_true_px.size(), CV_8U, cv::Scalar(0));
  for (int v = 0; v < d_true_px.rows; ++v) {
    double x_right_min = std::numeric_limits<double>::infinity();
    for (int u = d_true_px.cols - 1; u >= 0; --u) {
      const float d = d_true_px.at<float>(v, u);
      if (!std::isfinite(d)) continue;
      const double x_right = u - static_cast<double>(d);
      if (x_right >= x_right_min) occluded.at<std::uint8_t>(v, u) = 1;
      x_right_min = std::min(x_right_min, x_right);
    }
  }
  return occluded;
}

struct RenderedDisparityScores {
  long scored_px = 0;  ///< pixels scored (see the top of this file)
  long occluded_px =
      0;  ///< left out as hidden from the right camera (finite truth, x ≥ disparities)
  double density = 0.0;            ///< % of scored pixels with a valid estimate
  double bad1_valid = 0.0;         ///< % of valid estimates with |d − d_true| > 1 px
  double bad2_valid = 0.0;         ///< … > 2 px
  double bad1_all = 0.0;           ///< % of scored pixels invalid or with |d − d_true| > 1 px
  double mean_abs_error_px = 0.0;  ///< over the valid estimates
};

/// disparity_px: CV_32F, +inf where invalid (disparity_x16_to_float).
inline RenderedDisparityScores score_rendered_disparity(const cv::Mat& disparity_px,
                                                        const cv::Mat& d_true_px,
                                                        const cv::Mat& occluded, int disparities) {
  RenderedDisparityScores s;
  long valid = 0, bad1 = 0, bad2 = 0;
  double abs_error_sum = 0.0;
  for (int v = 0; v < d_true_px.rows; ++v) {
    for (int u = disparities; u < d_true_px.cols; ++u) {
      const float t = d_true_px.at<float>(v, u);
      if (!std::isfinite(t) || t > static_cast<float>(disparities - 1)) continue;
      if (occluded.at<std::uint8_t>(v, u) != 0) {
        ++s.occluded_px;
        continue;
      }
      ++s.scored_px;
      const float d = disparity_px.at<float>(v, u);
      if (!std::isfinite(d)) continue;
      ++valid;
      const double e = std::abs(static_cast<double>(d) - static_cast<double>(t));
      abs_error_sum += e;
      bad1 += e > 1.0 ? 1 : 0;
      bad2 += e > 2.0 ? 1 : 0;
    }
  }
  if (s.scored_px == 0) return s;
  const auto percent = [](long part, long whole) {
    return 100.0 * static_cast<double>(part) / static_cast<double>(whole);
  };
  s.density = percent(valid, s.scored_px);
  s.bad1_all = percent(bad1 + (s.scored_px - valid), s.scored_px);
  if (valid > 0) {
    s.bad1_valid = percent(bad1, valid);
    s.bad2_valid = percent(bad2, valid);
    s.mean_abs_error_px = abs_error_sum / static_cast<double>(valid);
  }
  return s;
}

}  // namespace navbox::stereo::test
