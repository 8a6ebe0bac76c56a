// An accelerator process that dies: submit() and collect() return kDown
// within a bounded wait, the pairs in flight are counted lost, and the next
// submit() (or restart()) brings a fresh accelerator that matches correctly.
// The accelerator also leaves when SIGTERM asks it to and when its host
// disappears without closing the region (it then removes the region's name).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include "tests/unit/stereo/offload_test_support.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo::test {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

constexpr int kWidthPx = 160;
constexpr int kHeightPx = 96;
constexpr int kDisparities = 32;
constexpr std::int64_t kFiveSecondsNs = 5'000'000'000;

struct Fixture {
  cv::Mat left = random_texture(kWidthPx, kHeightPx, 11);
  cv::Mat right = shifted_right_view(left, 7, 12);
  cv::Mat disparity = disparity_image(left);
  OffloadSgmBackend backend{kWidthPx, kHeightPx, kDisparities, {}, accelerator_of_this_build()};

  BackendStatus collect(std::int64_t timeout_ns, DisparityStamp& stamp) {
    return backend.collect(timeout_ns, stamp, disparity_view(disparity));
  }
  /// One pair through the backend; its disparity must be the CPU backend's.
  void expect_matches_again(std::uint64_t trigger_seq) {
    ASSERT_EQ(backend.submit(pair_of(left, right, trigger_seq)), BackendStatus::kOk);
    DisparityStamp stamp;
    ASSERT_EQ(collect(kFiveSecondsNs, stamp), BackendStatus::kOk);
    EXPECT_EQ(stamp.trigger_seq, trigger_seq);
    EXPECT_EQ(pixels_differing(disparity, cpu_disparity(left, right, kDisparities, {})), 0);
  }
};

TEST(OffloadAcceleratorDown, KilledMidFlightIsDownThenTheNextSubmitRespawnsIt) {
  Fixture f;
  const pid_t first = f.backend.accelerator_pid();
  ASSERT_EQ(kill(first, SIGSTOP), 0);  // both pairs stay unmatched until the kill
  ASSERT_EQ(f.backend.submit(pair_of(f.left, f.right, 1)), BackendStatus::kOk);
  ASSERT_EQ(f.backend.submit(pair_of(f.left, f.right, 2)), BackendStatus::kOk);
  ASSERT_EQ(kill(first, SIGKILL), 0);

  DisparityStamp stamp;
  const auto t0 = Clock::now();
  EXPECT_EQ(f.collect(kFiveSecondsNs, stamp), BackendStatus::kDown);
  EXPECT_LT(Clock::now() - t0, milliseconds(1000)) << "collect waited for a dead accelerator";
  EXPECT_EQ(f.backend.pairs_lost(), 2u);
  EXPECT_EQ(f.backend.in_flight(), 0);
  EXPECT_TRUE(f.backend.down());
  EXPECT_NE(f.backend.down_reason().find("signal 9"), std::string::npos) << f.backend.down_reason();
  EXPECT_EQ(f.collect(kFiveSecondsNs, stamp), BackendStatus::kDown);
  EXPECT_TRUE(process_ended(first));

  f.expect_matches_again(3);
  EXPECT_FALSE(f.backend.down());
  EXPECT_EQ(f.backend.restarts(), 1u);
  EXPECT_NE(f.backend.accelerator_pid(), first);
  EXPECT_EQ(f.backend.pairs_lost(), 2u);
}

TEST(OffloadAcceleratorDown, KilledWhileIdleMakesSubmitDownAndRestartBringsItBack) {
  Fixture f;
  const pid_t first = f.backend.accelerator_pid();
  ASSERT_EQ(kill(first, SIGKILL), 0);
  ASSERT_TRUE(wait_until_ended(first, milliseconds(2000)));
  EXPECT_EQ(f.backend.submit(pair_of(f.left, f.right, 1)), BackendStatus::kDown);
  EXPECT_EQ(f.backend.pairs_lost(), 0u);
  ASSERT_EQ(f.backend.restart(), BackendStatus::kOk);
  EXPECT_EQ(f.backend.restarts(), 1u);
  f.expect_matches_again(2);
}

TEST(OffloadAcceleratorDown, RestartWithPairsInFlightCountsThemLost) {
  Fixture f;
  ASSERT_EQ(f.backend.submit(pair_of(f.left, f.right, 1)), BackendStatus::kOk);
  ASSERT_EQ(f.backend.restart(), BackendStatus::kOk);
  EXPECT_EQ(f.backend.pairs_lost(), 1u);
  DisparityStamp stamp;
  EXPECT_EQ(f.collect(0, stamp), BackendStatus::kEmpty);
  f.expect_matches_again(2);
}

TEST(OffloadAcceleratorDown, SigtermEndsTheAcceleratorCleanly) {
  Fixture f;
  const pid_t first = f.backend.accelerator_pid();
  ASSERT_EQ(f.backend.submit(pair_of(f.left, f.right, 1)), BackendStatus::kOk);
  DisparityStamp stamp;
  ASSERT_EQ(f.collect(kFiveSecondsNs, stamp), BackendStatus::kOk);
  ASSERT_EQ(kill(first, SIGTERM), 0);
  ASSERT_TRUE(wait_until_ended(first, milliseconds(2000)));
  EXPECT_EQ(f.backend.submit(pair_of(f.left, f.right, 2)), BackendStatus::kDown);
  EXPECT_NE(f.backend.down_reason().find("exit status 0"), std::string::npos)
      << f.backend.down_reason();
  f.expect_matches_again(3);
}

TEST(OffloadAcceleratorDown, AcceleratorLeavesAndRemovesTheRegionWhenItsHostDies) {
  int report[2];
  ASSERT_EQ(pipe(report), 0);
  const pid_t host = fork();
  ASSERT_GE(host, 0);
  if (host == 0) {
    // The host: start a backend, tell the parent its accelerator and region, die without teardown.
    close(report[0]);
    auto* backend =
        new OffloadSgmBackend(kWidthPx, kHeightPx, kDisparities, {}, accelerator_of_this_build());
    const pid_t accelerator = backend->accelerator_pid();
    char name[128] = {};
    backend->region_name().copy(name, sizeof name - 1);
    if (write(report[1], &accelerator, sizeof accelerator) != sizeof accelerator ||
        write(report[1], name, sizeof name) != sizeof name) {
      _exit(3);
    }
    _exit(0);
  }
  close(report[1]);
  pid_t accelerator = -1;
  char name[128] = {};
  const bool reported = read(report[0], &accelerator, sizeof accelerator) == sizeof accelerator &&
                        read(report[0], name, sizeof name) == sizeof name;
  close(report[0]);
  int host_status = 0;
  waitpid(host, &host_status, 0);
  ASSERT_TRUE(reported);
  ASSERT_TRUE(WIFEXITED(host_status) && WEXITSTATUS(host_status) == 0);

  EXPECT_TRUE(wait_until_ended(accelerator, milliseconds(3000)))
      << "the accelerator outlived its host";
  const auto until = Clock::now() + milliseconds(3000);
  while (shared_memory_exists(name) && Clock::now() < until)
    std::this_thread::sleep_for(milliseconds(5));
  EXPECT_FALSE(shared_memory_exists(name)) << name << " is left in /dev/shm";
}

}  // namespace
}  // namespace navbox::stereo::test
