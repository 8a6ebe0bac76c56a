// The stereo loop's tests: an ideal side-by-side pair (identical pinhole
// cameras 0.1 m apart, no distortion) of a small size, and a textured view
// pair of a plane 8 px away for it.
#pragma once

#include <opencv2/core.hpp>

#include "companion/stereo/calibration/stereo_rectifier.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo::test {

inline constexpr int kLoopWidthPx = 160;
inline constexpr int kLoopHeightPx = 96;
inline constexpr int kLoopDisparities = 32;

inline StereoCalibration ideal_pair_calibration() {
  StereoCalibration c;
  c.K0 = c.K1 = cv::Matx33d(200, 0, 80, 0, 200, 48, 0, 0, 1);
  c.T_cam1_cam0(0, 3) = -0.1;
  c.image_size = {kLoopWidthPx, kLoopHeightPx};
  c.source = "ideal test pair";
  return c;
}

struct LoopViews {
  cv::Mat left = random_texture(kLoopWidthPx, kLoopHeightPx, 5);
  cv::Mat right = shifted_right_view(left, 8, 6);
};

}  // namespace navbox::stereo::test
