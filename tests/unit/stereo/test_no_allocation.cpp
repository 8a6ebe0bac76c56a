// match() allocates nothing after construction (the project's counting
// allocator, per thread). With one thread every stage — census, cost, both
// sweeps, winner-takes-all, segment filter — runs on the calling thread and
// is counted; with two, the calling thread's share and the pool's dispatch
// are counted (the worker runs the same stage code as the one-thread case).
#include <gtest/gtest.h>

#include "rt_core/executive/allocation_counter.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo::test {
namespace {

void expect_no_allocation(int threads, SimdPath path) {
  const cv::Mat left = random_texture(200, 48, 31);
  const cv::Mat right = shifted_right_view(left, 9, 32);
  cv::Mat d(left.rows, left.cols, CV_16S);
  const DisparityX16View out = disparity_view(d);
  const GreyImageView l = grey_view(left);
  const GreyImageView r = grey_view(right);
  SgmMatcher sgm(left.cols, left.rows, 32, {.threads = threads, .simd = path});
  ASSERT_EQ(sgm.match(l, r, out), MatchStatus::kOk);
  navbox::executive::AllocationScope scope;
  const MatchStatus a = sgm.match(l, r, out);
  const MatchStatus b = sgm.match(l, r, out);
  const std::size_t allocations = scope.allocations();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(a, MatchStatus::kOk);
  EXPECT_EQ(b, MatchStatus::kOk);
}

TEST(NoAllocation, MatchOnOneThreadAllocatesNothing) {
  expect_no_allocation(1, SimdPath::kAuto);
  expect_no_allocation(1, SimdPath::kScalar);
}

TEST(NoAllocation, MatchOnTwoThreadsAllocatesNothingOnTheCallingThread) {
  expect_no_allocation(2, SimdPath::kAuto);
}

}  // namespace
}  // namespace navbox::stereo::test
