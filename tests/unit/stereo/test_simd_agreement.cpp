// Every SIMD path of this build and CPU (SSE2, AVX2, NEON) gives disparities
// bit-identical to the scalar reference, kernel by kernel on random inputs
// and end to end on cones and a random texture; two threads give the same
// result as one.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "companion/stereo/sgm/census_transform.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo::test {
namespace {

std::vector<SimdPath> vector_paths() {
  std::vector<SimdPath> paths;
  for (SimdPath p : {SimdPath::kSse2, SimdPath::kAvx2, SimdPath::kNeon}) {
    if (simd_path_available(p)) paths.push_back(p);
  }
  return paths;
}

TEST(SimdAgreement, SomeVectorPathIsTested) { EXPECT_FALSE(vector_paths().empty()); }

TEST(SimdAgreement, CensusAndMatchingCostEqualScalar) {
  const cv::Mat img = random_texture(77, 13, 5);
  const cv::Mat img2 = random_texture(77, 13, 6);
  std::vector<std::uint64_t> ref(77 * 13), ref2(77 * 13);
  census_rows_scalar(grey_view(img), 0, 13, ref.data());
  census_rows_scalar(grey_view(img2), 0, 13, ref2.data());
  std::vector<std::uint8_t> cost_ref(77 * 64);
  matching_cost_row_scalar(ref.data(), ref2.data(), 77, 64, cost_ref.data());
  for (SimdPath p : vector_paths()) {
    const SgmKernels k = sgm_kernels(p);
    std::vector<std::uint64_t> got(77 * 13);
    k.census_rows(grey_view(img), 0, 13, got.data());
    EXPECT_EQ(got, ref) << simd_path_name(p);
    std::vector<std::uint8_t> cost(77 * 64);
    k.matching_cost_row(ref.data(), ref2.data(), 77, 64, cost.data());
    EXPECT_EQ(cost, cost_ref) << simd_path_name(p);
  }
}

TEST(SimdAgreement, PathStepEqualsScalar) {
  constexpr int kD = 48;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> path_cost(0, 3000), cost(0, 64), p2(11, 3000);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::int16_t> prev(path_stride(kD), kPathCostGuard);
    int prev_min = kPathCostGuard;
    for (int d = 0; d < kD; ++d) {
      prev[kPathOffset + d] = static_cast<std::int16_t>(path_cost(rng));
      prev_min = std::min<int>(prev_min, prev[kPathOffset + d]);
    }
    std::vector<std::uint8_t> c(kD);
    for (auto& v : c) v = static_cast<std::uint8_t>(cost(rng));
    const int penalty2 = p2(rng);
    std::vector<std::int16_t> cur_ref(path_stride(kD), kPathCostGuard), sum_ref(kD, 100);
    const int min_ref = aggregate_step_scalar(prev.data() + kPathOffset, prev_min, c.data(), 10, penalty2, kD,
                                              cur_ref.data() + kPathOffset, sum_ref.data());
    for (SimdPath p : vector_paths()) {
      std::vector<std::int16_t> cur(path_stride(kD), kPathCostGuard), sum(kD, 100);
      const int m = sgm_kernels(p).aggregate_step(prev.data() + kPathOffset, prev_min, c.data(), 10, penalty2,
                                                  kD, cur.data() + kPathOffset, sum.data());
      ASSERT_EQ(m, min_ref) << simd_path_name(p);
      ASSERT_EQ(cur, cur_ref) << simd_path_name(p);
      ASSERT_EQ(sum, sum_ref) << simd_path_name(p);
    }
  }
}

void expect_paths_agree(const cv::Mat& left, const cv::Mat& right, int disparities, int threads) {
  SgmMatcher scalar(left.cols, left.rows, disparities, {.threads = 1, .simd = SimdPath::kScalar});
  const cv::Mat ref = match_x16(scalar, left, right);
  ASSERT_FALSE(ref.empty());
  for (SimdPath p : vector_paths()) {
    SgmMatcher sgm(left.cols, left.rows, disparities, {.threads = threads, .simd = p});
    const cv::Mat got = match_x16(sgm, left, right);
    ASSERT_FALSE(got.empty());
    EXPECT_EQ(cv::countNonZero(got != ref), 0) << simd_path_name(p) << ", " << threads << " threads";
  }
}

TEST(SimdAgreement, ConesBitIdenticalToScalarOneAndTwoThreads) {
  const ConesPair cones = load_cones();
  ASSERT_FALSE(cones.left.empty());
  expect_paths_agree(cones.left, cones.right, 64, 1);
  expect_paths_agree(cones.left, cones.right, 64, 2);
}

TEST(SimdAgreement, RandomTextureWith128DisparitiesBitIdenticalToScalar) {
  const cv::Mat left = random_texture(300, 60, 11);
  expect_paths_agree(left, shifted_right_view(left, 37, 12), 128, 2);
}

}  // namespace
}  // namespace navbox::stereo::test
