// A fronto-parallel random texture shifted by a known disparity: the matcher
// recovers it for at least 99 % of the pixels seen by both cameras, on every
// path of this build.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo::test {
namespace {

double recovered_share(SimdPath path, int threads, int disparity) {
  const cv::Mat left = random_texture(320, 96, 21);
  const cv::Mat right = shifted_right_view(left, disparity, 22);
  SgmMatcher sgm(left.cols, left.rows, 64, {.threads = threads, .simd = path});
  cv::Mat d16 = match_x16(sgm, left, right);
  const cv::Mat d = to_float_px(d16);
  int seen = 0, right_px = 0;
  for (int y = 0; y < d.rows; ++y) {
    for (int x = disparity; x < d.cols; ++x) {
      ++seen;
      const float v = d.at<float>(y, x);
      right_px += std::isfinite(v) && std::abs(v - static_cast<float>(disparity)) <= 0.5f;
    }
  }
  return static_cast<double>(right_px) / seen;
}

TEST(ShiftedTexture, ConstantDisparityRecoveredOnEveryPath) {
  for (SimdPath p : {SimdPath::kScalar, SimdPath::kSse2, SimdPath::kAvx2, SimdPath::kNeon}) {
    if (!simd_path_available(p)) continue;
    EXPECT_GE(recovered_share(p, 2, 23), 0.99) << simd_path_name(p);
  }
}

TEST(ShiftedTexture, LargestDisparityOfTheRange) {
  EXPECT_GE(recovered_share(SimdPath::kAuto, 1, 63), 0.99);
}

}  // namespace
}  // namespace navbox::stereo::test
