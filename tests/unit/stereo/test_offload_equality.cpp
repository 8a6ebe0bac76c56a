// The offload backend's disparity equals the in-process backend's bit for
// bit with the same options, segment filter included (the card matches, the
// host filters): Middlebury cones, 752×480 EuRoC pairs rectified from their
// own sensor.yaml files, and a textured
// pair of odd size whose right and bottom edges lie inside the card's
// 1024×508 window, where padding would take part in a match if it could.
#include <gtest/gtest.h>

#include <vector>

#include "companion/stereo/calibration/euroc_sensor_yaml.hpp"
#include "companion/stereo/calibration/stereo_rectifier.hpp"
#include "companion/stereo/source/euroc_stereo_dataset.hpp"
#include "tests/unit/stereo/fixture_files.hpp"
#include "tests/unit/stereo/offload_test_support.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo::test {
namespace {

struct Pair {
  cv::Mat left, right;
};

/// The pair seen in a mirror: the right view becomes the left one.
Pair mirrored(const Pair& pair) {
  Pair m;
  cv::flip(pair.right, m.left, 1);
  cv::flip(pair.left, m.right, 1);
  return m;
}

/// Submits every pair with two in flight, collects them oldest first and
/// checks each disparity against the CPU backend's.
void expect_equal_to_cpu(const std::vector<Pair>& pairs, int disparities,
                         const SgmOptions& options) {
  const cv::Mat& first = pairs.front().left;
  OffloadSgmBackend offload(first.cols, first.rows, disparities, options,
                            accelerator_of_this_build());
  std::vector<cv::Mat> out;
  std::size_t submitted = 0;
  while (out.size() < pairs.size()) {
    while (submitted < pairs.size() && offload.in_flight() < offload.pipeline_depth()) {
      ASSERT_EQ(
          offload.submit(pair_of(pairs[submitted].left, pairs[submitted].right, 100 + submitted)),
          BackendStatus::kOk);
      ++submitted;
    }
    cv::Mat d = disparity_image(first);
    DisparityStamp stamp;
    ASSERT_EQ(offload.collect(5'000'000'000, stamp, disparity_view(d)), BackendStatus::kOk);
    EXPECT_EQ(stamp.trigger_seq, 100 + out.size());
    out.push_back(d);
  }
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const cv::Mat cpu = cpu_disparity(pairs[i].left, pairs[i].right, disparities, options);
    ASSERT_FALSE(cpu.empty());
    EXPECT_GT(valid_pixels(cpu), cpu.rows * cpu.cols / 3)
        << "pair " << i << ": too few matches to compare";
    EXPECT_EQ(pixels_differing(out[i], cpu), 0) << "pair " << i;
    // The right-most columns: where a padded window would differ first.
    const cv::Rect right_edge(cpu.cols - 16, 0, 16, cpu.rows);
    EXPECT_EQ(pixels_differing(out[i](right_edge), cpu(right_edge)), 0) << "pair " << i;
  }
}

TEST(OffloadEquality, MiddleburyConesEqualsCpuBackend) {
  const ConesPair cones = load_cones();
  ASSERT_FALSE(cones.left.empty()) << "tests/data/middlebury/cones is missing";
  const Pair pair{cones.left, cones.right};
  expect_equal_to_cpu({pair, mirrored(pair)}, 64, {.threads = 1});
}

TEST(OffloadEquality, RectifiedEurocPairsEqualCpuBackendOnTwoThreads) {
  const auto mav0 = testing::euroc_mav0();
  if (mav0.empty())
    GTEST_SKIP() << "no EuRoC excerpt at " << NAVBOX_SHARED_DATA_DIR << "/euroc/V1_01_micro";
  const StereoRectifier rectifier(read_euroc_calibration(mav0.string()));
  const EurocStereoDataset dataset(mav0.string());
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < 2; ++i) {
    cv::Mat raw_left, raw_right;
    std::string why;
    ASSERT_TRUE(dataset.load(i * 40, raw_left, raw_right, why)) << why;
    Pair p;
    rectifier.rectify_left(raw_left, p.left);
    rectifier.rectify_right(raw_right, p.right);
    pairs.push_back(p);
  }
  ASSERT_EQ(pairs[0].left.cols, 752);
  ASSERT_EQ(pairs[0].left.rows, 480);
  expect_equal_to_cpu(pairs, 128, {.threads = 2});
}

TEST(OffloadEquality, OddSizedTextureWithOtherOptionsEqualsCpuBackend) {
  const cv::Mat left = random_texture(333, 211, 5);
  const Pair pair{left, shifted_right_view(left, 11, 6)};
  const SgmOptions options{.p1 = 8,
                           .p2_base = 96,
                           .uniqueness_percent = 5,
                           .subpixel = false,
                           .lr_max_diff_px = 2,
                           .segment_min_size_px = 40,
                           .segment_max_step_px = 2};
  expect_equal_to_cpu({pair, mirrored(pair), pair}, 48, options);
}

}  // namespace
}  // namespace navbox::stereo::test
