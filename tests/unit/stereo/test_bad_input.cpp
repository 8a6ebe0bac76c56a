// What the matcher refuses, and how: an unsupported setup throws
// std::invalid_argument saying what to do; images of another size give
// kSizeMismatch and leave the output untouched.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo::test {
namespace {

std::string setup_error(int w, int h, int d, const SgmOptions& o = {}) {
  try {
    SgmMatcher sgm(w, h, d, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

TEST(BadInput, DisparitiesNotAMultipleOf16) {
  EXPECT_NE(setup_error(64, 32, 50).find("multiple of 16"), std::string::npos);
  EXPECT_NE(setup_error(64, 32, 0).find("multiple of 16"), std::string::npos);
  EXPECT_NE(setup_error(640, 32, 512).find("multiple of 16"), std::string::npos);
}

TEST(BadInput, MoreDisparitiesThanColumns) {
  EXPECT_NE(setup_error(40, 32, 48).find("exceeds the image width"), std::string::npos);
}

TEST(BadInput, PenaltiesAndOptions) {
  EXPECT_NE(setup_error(64, 32, 16, {.p1 = 20, .p2_base = 10}).find("P1 < P2"), std::string::npos);
  EXPECT_NE(setup_error(64, 32, 16, {.p2_base = 192}).find("P2 <= 191"), std::string::npos);
  EXPECT_NE(setup_error(64, 32, 16, {.uniqueness_percent = 100}).find("uniqueness"), std::string::npos);
  EXPECT_NE(setup_error(64, 32, 16, {.threads = 0}).find("threads"), std::string::npos);
  EXPECT_NE(setup_error(8, 4, 16).find("too small"), std::string::npos);
  EXPECT_TRUE(setup_error(64, 32, 16).empty());
}

TEST(BadInput, UnavailableSimdPath) {
  const SimdPath missing = simd_path_available(SimdPath::kNeon) ? SimdPath::kSse2 : SimdPath::kNeon;
  if (simd_path_available(missing)) GTEST_SKIP() << "every path is available here";
  EXPECT_NE(setup_error(64, 32, 16, {.simd = missing}).find("not available"), std::string::npos);
}

TEST(BadInput, SizeMismatchIsReportedNotMatched) {
  SgmMatcher sgm(64, 32, 16);
  const cv::Mat left = random_texture(64, 32, 1);
  const cv::Mat other = random_texture(63, 32, 2);
  cv::Mat d(32, 64, CV_16S, cv::Scalar(7));
  DisparityX16View v = disparity_view(d);
  EXPECT_EQ(sgm.match(grey_view(left), grey_view(other), v), MatchStatus::kSizeMismatch);
  EXPECT_EQ(cv::countNonZero(d != 7), 0);
  cv::Mat small(31, 64, CV_16S);
  DisparityX16View vs = disparity_view(small);
  EXPECT_EQ(sgm.match(grey_view(left), grey_view(left), vs), MatchStatus::kSizeMismatch);
  EXPECT_NE(std::string(describe(MatchStatus::kSizeMismatch)).find("size"), std::string::npos);
}

}  // namespace
}  // namespace navbox::stereo::test
