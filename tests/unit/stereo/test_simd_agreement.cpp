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

// Random previous path rows (each pixel with its true minimum), costs and
// intensities; 48 disparities exercise AVX2's last 16-wide block.
struct RandomSweepRow {
  static constexpr int kW = 37;
  static constexpr int kD = 48;
  std::vector<std::uint8_t> prev[3], cost, image, image_prev, zero, p2_of_step;
  std::vector<std::uint8_t> prev_min[3];

  explicit RandomSweepRow(std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> byte(0, 255), c(0, 64);
    const int stride = path_stride(kD);
    for (int k = 0; k < 3; ++k) {
      prev[k].assign(static_cast<std::size_t>(kW * stride), kPathCostGuard);
      prev_min[k].assign(kW, 255);
      for (int x = 0; x < kW; ++x) {
        for (int d = 0; d < kD; ++d) {
          const auto v = static_cast<std::uint8_t>(byte(rng));
          prev[k][static_cast<std::size_t>(x * stride + kPathOffset + d)] = v;
          prev_min[k][x] = std::min(prev_min[k][x], v);
        }
      }
    }
    for (int i = 0; i < kW * kD; ++i) cost.push_back(static_cast<std::uint8_t>(c(rng)));
    for (int x = 0; x < kW; ++x) {
      image.push_back(static_cast<std::uint8_t>(byte(rng)));
      image_prev.push_back(static_cast<std::uint8_t>(byte(rng)));
    }
    zero.assign(static_cast<std::size_t>(stride), kPathCostGuard);
    std::fill_n(zero.begin() + kPathOffset, kD, std::uint8_t{0});
    for (int g = 0; g < 256; ++g) p2_of_step.push_back(static_cast<std::uint8_t>(std::max(11, 191 / (g + 1))));
  }

  struct Result {
    std::vector<std::uint8_t> cur[3], cur_min[3];
    std::vector<std::int16_t> sum;
    bool operator==(const Result&) const = default;
  };

  Result run(const SgmKernels& k, bool first_write, bool first_row) const {
    const int stride = path_stride(kD);
    const PathRowParams params{kW, kD, 10, p2_of_step.data(), zero.data() + kPathOffset};
    Result r;
    SweepRow row;
    row.cost = cost.data();
    row.image = image.data();
    row.image_prev = first_row ? nullptr : image_prev.data();
    for (int i = 0; i < 3; ++i) {
      r.cur[i].assign(static_cast<std::size_t>(kW * stride), kPathCostGuard);
      r.cur_min[i].assign(kW, 0);
      row.prev[i] = prev[i].data() + kPathOffset;
      row.prev_min[i] = prev_min[i].data();
      row.cur[i] = r.cur[i].data() + kPathOffset;
      row.cur_min[i] = r.cur_min[i].data();
    }
    r.sum.assign(kW * kD, 7);
    row.sum = r.sum.data();
    row.first_write = first_write;
    k.sweep_row(row, params);
    std::vector<std::uint8_t> scratch(static_cast<std::size_t>(2 * stride), kPathCostGuard);
    k.horizontal_paths(cost.data(), image.data(), scratch.data(), r.sum.data(), params);
    return r;
  }
};

TEST(SimdAgreement, PathRowsEqualScalar) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const RandomSweepRow input(seed);
    for (bool first_write : {false, true}) {
      for (bool first_row : {false, true}) {
        const auto ref = input.run(sgm_kernels(SimdPath::kScalar), first_write, first_row);
        for (SimdPath p : vector_paths()) {
          ASSERT_TRUE(input.run(sgm_kernels(p), first_write, first_row) == ref)
              << simd_path_name(p) << " seed " << seed << " first_write " << first_write;
        }
      }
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
