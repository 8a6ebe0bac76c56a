// Accuracy on Middlebury 2003 cones (quarter size, 64 disparities) against
// OpenCV 4.6 StereoSGBM's three modes in the same run: navbox's bad-2 over
// all ground-truth pixels holds a bound a little above its measured value
// and is no worse than OpenCV's best mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tests/unit/stereo/disparity_scores.hpp"
#include "tests/unit/stereo/opencv_sgbm_reference.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo::test {
namespace {

// Measured with the default options: bad-2 all 18.22 %, bad-1 all 18.79 %,
// density 83.81 % (OpenCV's best bad-2 all: 22.48 %, MODE_SGBM).
constexpr double kBad2AllBoundPercent = 19.0;
constexpr double kBad1AllBoundPercent = 19.5;
constexpr double kDensityBoundPercent = 83.0;

void print_row(const char* name, const DisparityScores& s) {
  std::printf("%-14s bad-1 all %6.2f %%  bad-2 all %6.2f %%  bad-1 valid %6.2f %%  bad-2 valid %6.2f %%  density %6.2f %%\n",
              name, s.bad1_all, s.bad2_all, s.bad1_valid, s.bad2_valid, s.density);
}

TEST(MiddleburyCones, NavboxBad2AllHoldsItsBoundAndBeatsOpencvBest) {
  ConesPair cones = load_cones();
  ASSERT_FALSE(cones.left.empty()) << "tests/data/middlebury/cones is missing";
  SgmMatcher sgm(cones.left.cols, cones.left.rows, 64, SgmOptions{});
  cv::Mat d16 = match_x16(sgm, cones.left, cones.right);
  ASSERT_FALSE(d16.empty());
  const DisparityScores navbox = score_disparity(to_float_px(d16), cones.truth_x4);
  print_row("navbox", navbox);

  double opencv_best_bad2_all = 100.0;
  for (const OpencvMode& m : kOpencvModes) {
    cv::Mat cv16;
    make_opencv_sgbm(64, m.mode)->compute(cones.left, cones.right, cv16);
    const DisparityScores s = score_disparity(opencv_disparity_px(cv16), cones.truth_x4);
    print_row(m.name, s);
    opencv_best_bad2_all = std::min(opencv_best_bad2_all, s.bad2_all);
  }
  EXPECT_LE(navbox.bad2_all, opencv_best_bad2_all);
  EXPECT_LE(navbox.bad2_all, kBad2AllBoundPercent);
  EXPECT_LE(navbox.bad1_all, kBad1AllBoundPercent);
  EXPECT_GE(navbox.density, kDensityBoundPercent);
}

}  // namespace
}  // namespace navbox::stereo::test
