// Images for the matcher's tests: the Middlebury cones pair of tests/data,
// random textures and their shifted copies, and a helper that runs a matcher
// into a float disparity image.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <string>

#include "companion/stereo/grey_image_file.hpp"
#include "companion/stereo/sgm/disparity_conversion.hpp"
#include "companion/stereo/sgm/sgm_matcher.hpp"

namespace navbox::stereo::test {

struct ConesPair {
  cv::Mat left, right, truth_x4;
};

inline ConesPair load_cones() {
  const std::string dir = NAVBOX_STEREO_TEST_DATA_DIR "/middlebury/cones/";
  ConesPair p;
  if (!read_grey_image(dir + "im2.png", p.left).empty() || !read_grey_image(dir + "im6.png", p.right).empty() ||
      !read_grey_image(dir + "disp2.png", p.truth_x4).empty()) {
    return {};
  }
  return p;
}

/// Uniform random grey values, smoothed a little so that neighbours correlate.
inline cv::Mat random_texture(int width_px, int height_px, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> grey(0, 255);
  cv::Mat img(height_px, width_px, CV_8U);
  for (int y = 0; y < height_px; ++y) {
    for (int x = 0; x < width_px; ++x) img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(grey(rng));
  }
  return img;
}

/// The right view of a fronto-parallel plane at disparity d: right(x) = left(x + d);
/// the d right-most columns (seen only by the right camera) are new texture.
inline cv::Mat shifted_right_view(const cv::Mat& left, int d, std::uint32_t seed) {
  cv::Mat right = random_texture(left.cols, left.rows, seed);
  left.colRange(d, left.cols).copyTo(right.colRange(0, left.cols - d));
  return right;
}

inline cv::Mat match_x16(SgmMatcher& sgm, const cv::Mat& left, const cv::Mat& right) {
  cv::Mat d(left.rows, left.cols, CV_16S);
  DisparityX16View v = disparity_view(d);
  if (sgm.match(grey_view(left), grey_view(right), v) != MatchStatus::kOk) return {};
  return d;
}

inline cv::Mat to_float_px(cv::Mat& disparity_x16) {
  cv::Mat f(disparity_x16.size(), CV_32F);
  disparity_x16_to_float(disparity_view(disparity_x16), f.ptr<float>(0), static_cast<std::ptrdiff_t>(f.step1()));
  return f;
}

}  // namespace navbox::stereo::test
