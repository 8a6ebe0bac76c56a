// Left–right check and small-segment filter on synthetic disparity rows and
// images.
#include <gtest/gtest.h>

#include <vector>

#include "companion/stereo/sgm/consistency_check.hpp"
#include "companion/stereo/sgm/segment_filter.hpp"

namespace navbox::stereo::test {
namespace {

constexpr std::int16_t px(int d) { return static_cast<std::int16_t>(d * kDisparityScale); }

TEST(LeftRightCheck, KeepsConsistentAndInvalidatesTheRest) {
  // Right view: disparity 2 everywhere except right pixel 4 (disparity 6).
  std::vector<std::int16_t> right(10, 2);
  right[4] = 6;
  std::vector<std::int16_t> left = {kInvalidDisparityX16, px(1), px(2), px(3), px(2), px(4),
                                    px(2), static_cast<std::int16_t>(px(2) + 7), px(5), px(2)};
  check_left_right_row(left.data(), 10, right.data(), 1);
  EXPECT_EQ(left[0], kInvalidDisparityX16);  // stays invalid
  EXPECT_EQ(left[1], px(1));                 // right[0] = 2, |2 - 1| ≤ 1
  EXPECT_EQ(left[2], px(2));
  EXPECT_EQ(left[3], px(3));                 // right[0] = 2
  EXPECT_EQ(left[4], px(2));
  EXPECT_EQ(left[5], kInvalidDisparityX16);  // right[1] = 2, |2 - 4| > 1
  EXPECT_EQ(left[6], kInvalidDisparityX16);  // right[4] = 6, |6 - 2| > 1
  EXPECT_EQ(left[7], px(2) + 7);             // 2 7/16 rounds to 2: right[5] = 2
  EXPECT_EQ(left[8], kInvalidDisparityX16);  // right[3] = 2, |2 - 5| > 1
  EXPECT_EQ(left[9], px(2));
}

TEST(SegmentFilter, RemovesSmallSegmentsKeepsLargeAndSloped) {
  constexpr int w = 40, h = 30;
  std::vector<std::int16_t> img(w * h, px(10));
  DisparityX16View v{img.data(), w, h, w};
  // A slope: one px more every 4 columns on rows 20..29 — one connected region.
  for (int y = 20; y < h; ++y) {
    for (int x = 0; x < w; ++x) v.row(y)[x] = px(20 + x / 4);
  }
  // A 3×3 island of 30 px in the sea of 10, and a lone pixel of 50.
  for (int y = 5; y < 8; ++y) {
    for (int x = 5; x < 8; ++x) v.row(y)[x] = px(30);
  }
  v.row(2)[30] = px(50);
  SegmentFilter filter(w, h);
  EXPECT_EQ(filter.apply(v, 20, kDisparityScale), 10);
  EXPECT_EQ(v.row(6)[6], kInvalidDisparityX16);
  EXPECT_EQ(v.row(2)[30], kInvalidDisparityX16);
  EXPECT_EQ(v.row(0)[0], px(10));
  EXPECT_EQ(v.row(25)[39], px(29));
  // A second frame through the same buffers: nothing left to remove.
  EXPECT_EQ(filter.apply(v, 20, kDisparityScale), 0);
}

}  // namespace
}  // namespace navbox::stereo::test
