// The offload backend's double-buffered pipeline: two pairs in flight,
// oldest first with its trigger sequence, kBusy at depth, kEmpty, kTimeout
// while the card holds a pair, size checks, the 1024×508 window limit, no
// allocation per frame on the host, and no shared memory or process left
// behind.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <limits>

#include "rt_core/executive/allocation_counter.hpp"
#include "tests/unit/stereo/offload_test_support.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo::test {
namespace {

constexpr int kWidthPx = 160;
constexpr int kHeightPx = 96;
constexpr int kDisparities = 32;
constexpr std::int64_t kFiveSecondsNs = 5'000'000'000;

struct Images {
  cv::Mat left_a = random_texture(kWidthPx, kHeightPx, 1);
  cv::Mat right_a = shifted_right_view(left_a, 5, 2);
  cv::Mat left_b = random_texture(kWidthPx, kHeightPx, 3);
  cv::Mat right_b = shifted_right_view(left_b, 12, 4);
};

OffloadSgmBackend make_backend() {
  return OffloadSgmBackend(kWidthPx, kHeightPx, kDisparities, {}, accelerator_of_this_build());
}

/// Names of the shared-memory objects this process has made.
int regions_of_this_process() {
  const std::string prefix = "navbox-stereo-offload-" + std::to_string(getpid()) + "-";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    if (entry.path().filename().string().starts_with(prefix)) ++count;
  }
  return count;
}

TEST(OffloadPipeline, CollectsOldestFirstWithItsTriggerSeq) {
  const Images im;
  OffloadSgmBackend backend = make_backend();
  EXPECT_EQ(backend.pipeline_depth(), 2);
  EXPECT_STREQ(backend.name(), "offload");
  ASSERT_EQ(backend.submit(pair_of(im.left_a, im.right_a, 41)), BackendStatus::kOk);
  ASSERT_EQ(backend.submit(pair_of(im.left_b, im.right_b, 42)), BackendStatus::kOk);
  EXPECT_EQ(backend.in_flight(), 2);

  cv::Mat first = disparity_image(im.left_a), second = disparity_image(im.left_a);
  DisparityStamp stamp_first, stamp_second;
  ASSERT_EQ(backend.collect(kFiveSecondsNs, stamp_first, disparity_view(first)),
            BackendStatus::kOk);
  EXPECT_EQ(backend.in_flight(), 1);
  ASSERT_EQ(backend.collect(kFiveSecondsNs, stamp_second, disparity_view(second)),
            BackendStatus::kOk);
  EXPECT_EQ(stamp_first.trigger_seq, 41u);
  EXPECT_EQ(stamp_first.exposure_start_ns, 41 * 50'000'000);
  EXPECT_EQ(stamp_second.trigger_seq, 42u);
  EXPECT_GT(stamp_first.match_ms, 0.0);
  EXPECT_GE(stamp_second.match_ms, backend.last_card_match_ms());
  EXPECT_EQ(pixels_differing(first, cpu_disparity(im.left_a, im.right_a, kDisparities, {})), 0);
  EXPECT_EQ(pixels_differing(second, cpu_disparity(im.left_b, im.right_b, kDisparities, {})), 0);
  EXPECT_NE(pixels_differing(first, second), 0) << "the two pairs must give different disparities";
}

TEST(OffloadPipeline, BusyAtDepthAndEmptyWithNothingInFlight) {
  const Images im;
  OffloadSgmBackend backend = make_backend();
  cv::Mat d = disparity_image(im.left_a);
  DisparityStamp stamp;
  EXPECT_EQ(backend.collect(kFiveSecondsNs, stamp, disparity_view(d)), BackendStatus::kEmpty);
  ASSERT_EQ(backend.submit(pair_of(im.left_a, im.right_a, 1)), BackendStatus::kOk);
  ASSERT_EQ(backend.submit(pair_of(im.left_a, im.right_a, 2)), BackendStatus::kOk);
  EXPECT_EQ(backend.submit(pair_of(im.left_a, im.right_a, 3)), BackendStatus::kBusy);
  EXPECT_EQ(backend.in_flight(), 2);
  ASSERT_EQ(backend.collect(kFiveSecondsNs, stamp, disparity_view(d)), BackendStatus::kOk);
  EXPECT_EQ(stamp.trigger_seq, 1u);
  ASSERT_EQ(backend.submit(pair_of(im.left_a, im.right_a, 3)), BackendStatus::kOk);
  for (std::uint64_t seq : {2u, 3u}) {  // the longest timeout there is: wait until it is matched
    ASSERT_EQ(backend.collect(std::numeric_limits<std::int64_t>::max(), stamp, disparity_view(d)),
              BackendStatus::kOk);
    EXPECT_EQ(stamp.trigger_seq, seq);
  }
  EXPECT_EQ(backend.collect(0, stamp, disparity_view(d)), BackendStatus::kEmpty);
}

TEST(OffloadPipeline, TimeoutWhileTheCardHoldsThePairKeepsItInFlight) {
  const Images im;
  OffloadSgmBackend backend = make_backend();
  ASSERT_EQ(kill(backend.accelerator_pid(), SIGSTOP), 0);
  ASSERT_EQ(backend.submit(pair_of(im.left_a, im.right_a, 9)), BackendStatus::kOk);
  cv::Mat d = disparity_image(im.left_a);
  DisparityStamp stamp;
  EXPECT_EQ(backend.collect(0, stamp, disparity_view(d)), BackendStatus::kTimeout);
  EXPECT_EQ(backend.collect(30'000'000, stamp, disparity_view(d)), BackendStatus::kTimeout);
  EXPECT_EQ(backend.in_flight(), 1);
  ASSERT_EQ(kill(backend.accelerator_pid(), SIGCONT), 0);
  ASSERT_EQ(backend.collect(kFiveSecondsNs, stamp, disparity_view(d)), BackendStatus::kOk);
  EXPECT_EQ(stamp.trigger_seq, 9u);
  EXPECT_GE(stamp.match_ms, 30.0);
}

TEST(OffloadPipeline, WrongSizesAreRefused) {
  const Images im;
  OffloadSgmBackend backend = make_backend();
  const cv::Mat small = random_texture(kWidthPx - 1, kHeightPx, 8);
  EXPECT_EQ(backend.submit(pair_of(small, im.right_a, 1)), BackendStatus::kSizeMismatch);
  EXPECT_EQ(backend.submit(pair_of(im.left_a, small, 1)), BackendStatus::kSizeMismatch);
  EXPECT_EQ(backend.in_flight(), 0);
  ASSERT_EQ(backend.submit(pair_of(im.left_a, im.right_a, 1)), BackendStatus::kOk);
  cv::Mat wrong = disparity_image(small);
  DisparityStamp stamp;
  EXPECT_EQ(backend.collect(kFiveSecondsNs, stamp, disparity_view(wrong)),
            BackendStatus::kSizeMismatch);
  EXPECT_EQ(backend.in_flight(), 1);
  cv::Mat d = disparity_image(im.left_a);
  EXPECT_EQ(backend.collect(kFiveSecondsNs, stamp, disparity_view(d)), BackendStatus::kOk);
}

TEST(OffloadPipeline, ImagesLargerThanTheWindowAreRefusedAtConstruction) {
  const int regions_before = regions_of_this_process();
  for (const auto& [w, h] : {std::pair{1025, 480}, std::pair{752, 509}, std::pair{1280, 720}}) {
    try {
      OffloadSgmBackend backend(w, h, 128, {}, accelerator_of_this_build());
      ADD_FAILURE() << w << "x" << h << " was accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("1024x508"), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("crop or scale"), std::string::npos) << error.what();
    }
  }
  EXPECT_NO_THROW(OffloadSgmBackend(1024, 508, 64, {}, accelerator_of_this_build()));
  EXPECT_EQ(regions_of_this_process(), regions_before);
}

TEST(OffloadPipeline, MissingAcceleratorProgramIsRefusedAtConstruction) {
  OffloadOptions options;
  options.accelerator_path = "/nonexistent/navbox-stereo-accel";
  EXPECT_THROW(OffloadSgmBackend(kWidthPx, kHeightPx, kDisparities, {}, options),
               std::invalid_argument);
  EXPECT_THROW(OffloadSgmBackend(kWidthPx, kHeightPx, 7, {}, accelerator_of_this_build()),
               std::invalid_argument);
}

TEST(OffloadPipeline, AnAcceleratorThatEndsBeforeReadyFailsConstruction) {
  const int regions_before = regions_of_this_process();
  OffloadOptions options;
  options.accelerator_path = "/bin/false";
  try {
    OffloadSgmBackend backend(kWidthPx, kHeightPx, kDisparities, {}, options);
    ADD_FAILURE() << "a backend without an accelerator was built";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("exit status 1"), std::string::npos) << error.what();
  }
  EXPECT_EQ(regions_of_this_process(), regions_before);
}

TEST(OffloadPipeline, SubmitAndCollectAllocateNothingOnTheHost) {
  const Images im;
  OffloadSgmBackend backend = make_backend();
  cv::Mat d = disparity_image(im.left_a);
  const DisparityX16View out = disparity_view(d);
  const RectifiedPair a = pair_of(im.left_a, im.right_a, 1);
  const RectifiedPair b = pair_of(im.left_b, im.right_b, 2);
  DisparityStamp stamp;
  ASSERT_EQ(backend.submit(a), BackendStatus::kOk);
  ASSERT_EQ(backend.collect(kFiveSecondsNs, stamp, out), BackendStatus::kOk);

  BackendStatus statuses[9] = {};
  navbox::executive::AllocationScope scope;
  statuses[0] = backend.submit(a);
  for (int i = 0; i < 4; ++i) {
    statuses[1 + 2 * i] = backend.submit(i % 2 == 0 ? b : a);
    statuses[2 + 2 * i] = backend.collect(kFiveSecondsNs, stamp, out);
  }
  const std::size_t allocations = scope.allocations();
  EXPECT_EQ(allocations, 0u);
  for (BackendStatus status : statuses) EXPECT_EQ(status, BackendStatus::kOk);
}

TEST(OffloadPipeline, DestructionRemovesTheRegionAndEndsTheAccelerator) {
  std::string region;
  pid_t accelerator = -1;
  {
    OffloadSgmBackend backend = make_backend();
    region = backend.region_name();
    accelerator = backend.accelerator_pid();
    EXPECT_TRUE(shared_memory_exists(region)) << region;
    EXPECT_FALSE(process_ended(accelerator));
  }
  EXPECT_FALSE(shared_memory_exists(region)) << region << " is left in /dev/shm";
  EXPECT_TRUE(process_ended(accelerator));
  EXPECT_EQ(kill(accelerator, 0), -1) << "the accelerator was not reaped";
}

}  // namespace
}  // namespace navbox::stereo::test
