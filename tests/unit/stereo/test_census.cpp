// Census 9×7 on tiny synthetic images against hand-computed bit vectors:
// bit order (row-major, centre skipped), "brighter than the centre" only,
// border pixels repeated.
#include <gtest/gtest.h>

#include <vector>

#include "companion/stereo/sgm/census_transform.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo::test {
namespace {

std::vector<std::uint64_t> census_of(const cv::Mat& img, CensusRowsFn fn) {
  std::vector<std::uint64_t> out(static_cast<std::size_t>(img.cols * img.rows));
  fn(grey_view(img), 0, img.rows, out.data());
  return out;
}

TEST(Census, BitOrderAndBrighterOnly) {
  cv::Mat img(7, 9, CV_8U, cv::Scalar(100));  // centre (4, 3)
  img.at<std::uint8_t>(0, 0) = 200;           // top-left: bit 0
  img.at<std::uint8_t>(6, 8) = 200;           // bottom-right: bit 61, the last
  img.at<std::uint8_t>(3, 5) = 101;           // right of centre: bit 27 + 4 = 31
  img.at<std::uint8_t>(3, 3) = 99;            // darker: no bit
  img.at<std::uint8_t>(1, 4) = 100;           // equal: no bit
  const std::uint64_t expected = (1ull << 0) | (1ull << 31) | (1ull << 61);
  EXPECT_EQ(census_of(img, census_rows_scalar)[3 * 9 + 4], expected);
}

TEST(Census, BorderColumnRepeats) {
  cv::Mat img(8, 16, CV_8U, cv::Scalar(10));
  img.col(0).setTo(50);
  const auto c = census_of(img, census_rows_scalar);
  // (0, 3): the centre is 50, nothing is brighter.
  EXPECT_EQ(c[3 * 16 + 0], 0u);
  // (1, 3): dx = -4 .. -1 all read column 0 (50 > 10) in each of the 7 rows.
  const std::uint64_t four = 0xf;
  const std::uint64_t expected = four | four << 9 | four << 18 | four << 27 | four << 35 | four << 44 | four << 53;
  EXPECT_EQ(c[3 * 16 + 1], expected);
}

TEST(Census, Sse2EqualsScalarOnRandomImage) {
  if (!simd_path_available(SimdPath::kSse2)) GTEST_SKIP() << "no SSE2 in this build";
  const cv::Mat img = random_texture(53, 11, 2);
  EXPECT_EQ(census_of(img, census_rows_sse2), census_of(img, census_rows_scalar));
}

}  // namespace
}  // namespace navbox::stereo::test
