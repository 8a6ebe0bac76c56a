// OpenCV 4.6 StereoSGBM in its three modes, as the comparison for navbox's
// matcher: block 5, P1 = 8·5², P2 = 32·5², uniqueness 10 %, speckle filter
// (100 px, range 2), disp12MaxDiff 1. Result as float px, invalid = +inf.
#pragma once

#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace navbox::stereo::test {

struct OpencvMode {
  const char* name;
  int mode;
};

inline constexpr OpencvMode kOpencvModes[] = {{"opencv_hh", cv::StereoSGBM::MODE_HH},
                                              {"opencv_sgbm", cv::StereoSGBM::MODE_SGBM},
                                              {"opencv_3way", cv::StereoSGBM::MODE_SGBM_3WAY}};

inline cv::Ptr<cv::StereoSGBM> make_opencv_sgbm(int disparities, int mode) {
  constexpr int kBlock = 5;
  return cv::StereoSGBM::create(0, disparities, kBlock, 8 * kBlock * kBlock, 32 * kBlock * kBlock, 1, 63, 10,
                                100, 2, mode);
}

/// OpenCV's fixed-point result (16 × px, negative = invalid) as float px.
inline cv::Mat opencv_disparity_px(const cv::Mat& disparity_x16) {
  cv::Mat out(disparity_x16.size(), CV_32F);
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) {
      const int d = disparity_x16.at<std::int16_t>(y, x);
      out.at<float>(y, x) = d < 0 ? std::numeric_limits<float>::infinity() : static_cast<float>(d) / 16.0f;
    }
  }
  return out;
}

}  // namespace navbox::stereo::test
