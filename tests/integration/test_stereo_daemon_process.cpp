// navbox-test-stereo-daemon: a real navbox-stereo run child replays the
// EuRoC excerpt as fast as it can and the test process subscribes its DDS
// topics: every pair arrives exactly once on left_rect and disparity, in
// trigger order, with the right size, encoding and calibration, and depth
// every 5th pair (the first 3 pairs in sanitized builds). A SIGINT stops
// a paced replay cleanly with its report.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "messages/loopback_config.hpp"
#include "tests/common/dds_domain_lease.hpp"
#include "tests/integration/stereo_image_subscriber.hpp"

extern char** environ;

namespace navbox::stereo::test {
namespace {

constexpr std::size_t kExcerptPairs = 95;
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
// Sanitized builds match a pair in seconds (ThreadSanitizer: ~6 s on this
// machine): the first pairs only, with more time.
constexpr std::size_t kPairsToReplay = 3;
constexpr std::size_t kPairsBeforeSigint = 1;
constexpr int kRunLimitS = 50;
#else
constexpr std::size_t kPairsToReplay = kExcerptPairs;
constexpr std::size_t kPairsBeforeSigint = 3;
constexpr int kRunLimitS = 28;
#endif
constexpr int kDepthEvery = 5;
/// Valid disparities per frame measured on the excerpt (128 disparities,
/// default matcher options): 77-78 %.
constexpr double kMinDensityPercent = 70.0;

std::string excerpt_dir() { return std::string(NAVBOX_SHARED_DATA_DIR) + "/euroc/V1_01_micro"; }

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// The child, its output in a file, CYCLONEDDS_URI set to the test's config.
class StereoDaemonChild {
 public:
  ~StereoDaemonChild() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  bool start(const std::vector<std::string>& args, const std::string& config_xml,
             const std::string& log_path) {
    args_ = args;
    std::vector<char*> argv;
    for (auto& a : args_) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (char** e = environ; *e != nullptr; ++e)
      if (std::string_view(*e).rfind("CYCLONEDDS_URI=", 0) != 0) env_.emplace_back(*e);
    env_.push_back("CYCLONEDDS_URI=" + config_xml);
    std::vector<char*> envp;
    for (auto& e : env_) envp.push_back(e.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    const bool ok =
        posix_spawn(&pid_, args_[0].c_str(), &actions, nullptr, argv.data(), envp.data()) == 0;
    posix_spawn_file_actions_destroy(&actions);
    return ok;
  }

  void signal(int sig) const {
    if (pid_ > 0) kill(pid_, sig);
  }

  /// The exit status once the child has ended, -1 while it runs.
  int poll_exit() {
    if (pid_ <= 0) return status_;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    return pid_ > 0 ? -1 : status_;
  }

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  std::vector<std::string> args_, env_;
};

TEST(StereoDaemonProcess, EveryEurocPairArrivesOnceInOrderOnLeftRectAndDisparity) {
  if (!std::filesystem::exists(excerpt_dir() + "/mav0/cam0/data.csv")) {
    GTEST_SKIP() << "no EuRoC excerpt at " << excerpt_dir() << " (set NAVBOX_SHARED_DATA_DIR)";
  }
  const navbox::test::DdsDomainLease lease;
  const std::string config =
      link::loopback_config_xml(20, "navbox-test-" + std::to_string(getpid()));
  StereoImageSubscriber subscriber;
  ASSERT_TRUE(subscriber.open(lease.id(), config, 256).ok());

  const std::string out = ::testing::TempDir() + "navbox-stereo-run-" + std::to_string(getpid());
  StereoDaemonChild child;
  ASSERT_TRUE(
      child.start({NAVBOX_STEREO_EXE, "run", "--source", "euroc", excerpt_dir(),
                   "--as-fast-as-possible", "--domain", lease.str(), "--depth-every",
                   std::to_string(kDepthEvery), "--json", out + ".json", "--wait-for-reader", "10",
                   "--progress-every", "0", "--max-pairs", std::to_string(kPairsToReplay)},
                  config, out + ".log"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kRunLimitS);
  int exit_status = -1;
  auto drain_until = std::chrono::steady_clock::time_point::max();
  while (std::chrono::steady_clock::now() < deadline) {
    subscriber.take();
    if (exit_status < 0 && (exit_status = child.poll_exit()) >= 0) {
      drain_until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    }
    if (std::chrono::steady_clock::now() > drain_until) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  subscriber.take();
  const std::string log = read_file(out + ".log");
  ASSERT_EQ(exit_status, 0) << "navbox-stereo run did not end cleanly within the test's time:\n"
                            << log;

  ASSERT_EQ(subscriber.left.size(), kPairsToReplay) << log;
  ASSERT_EQ(subscriber.disparity.size(), kPairsToReplay) << log;
  double min_density = 100.0;
  for (std::size_t i = 0; i < kPairsToReplay; ++i) {
    const ReceivedImage& l = subscriber.left[i];
    const ReceivedImage& d = subscriber.disparity[i];
    EXPECT_EQ(l.trigger_seq, i);
    EXPECT_EQ(d.trigger_seq, i);
    EXPECT_EQ(l.encoding, "mono8");
    EXPECT_EQ(d.encoding, "16SC1");
    EXPECT_EQ(l.frame_id, "cam0_rect");
    EXPECT_EQ(l.width, 752u);
    EXPECT_EQ(l.height, 480u);
    EXPECT_EQ(d.width, 752u);
    EXPECT_EQ(d.height, 480u);
    EXPECT_EQ(l.step, 752u);
    EXPECT_EQ(d.step, 2u * 752u);
    EXPECT_EQ(l.bytes, 752u * 480u);
    EXPECT_EQ(d.bytes, 2u * 752u * 480u);
    EXPECT_FLOAT_EQ(d.delta_d_px, 1.0f / 16.0f);
    EXPECT_GT(d.fx_px, 300.0f);
    EXPECT_NEAR(d.baseline_m, 0.110, 0.005);  // EuRoC's MT9V034 pair
    min_density = std::min(min_density, d.density_percent);
  }
  EXPECT_GT(min_density, kMinDensityPercent);

  const std::size_t depth_expected = (kPairsToReplay + kDepthEvery - 1) / kDepthEvery;
  ASSERT_EQ(subscriber.depth.size(), depth_expected) << log;
  for (std::size_t k = 0; k < depth_expected; ++k) {
    EXPECT_EQ(subscriber.depth[k].trigger_seq, k * kDepthEvery);
    EXPECT_EQ(subscriber.depth[k].encoding, "32FC1");
    EXPECT_EQ(subscriber.depth[k].bytes, 4u * 752u * 480u);
    EXPECT_GT(subscriber.depth[k].density_percent, kMinDensityPercent);
  }

  const nlohmann::json report = nlohmann::json::parse(read_file(out + ".json"));
  EXPECT_EQ(report["frames_in"], kPairsToReplay);
  EXPECT_EQ(report["frames_out"], kPairsToReplay);
  EXPECT_EQ(report["lost_total"], 0);
  EXPECT_EQ(report["frames"].size(), kPairsToReplay);
  std::printf("navbox-stereo run over DDS: %.1f Hz, latency p50 %.1f ms, min density %.1f %%\n",
              report["rate_hz"].get<double>(), report["latency_ms"]["p50"].get<double>(),
              min_density);
}

TEST(StereoDaemonProcess, SigintStopsAPacedReplayCleanlyWithItsReport) {
  if (!std::filesystem::exists(excerpt_dir() + "/mav0/cam0/data.csv")) {
    GTEST_SKIP() << "no EuRoC excerpt at " << excerpt_dir() << " (set NAVBOX_SHARED_DATA_DIR)";
  }
  const navbox::test::DdsDomainLease lease;
  const std::string config =
      link::loopback_config_xml(20, "navbox-test-" + std::to_string(getpid()));
  StereoImageSubscriber subscriber;
  ASSERT_TRUE(subscriber.open(lease.id(), config, 256).ok());
  const std::string out = ::testing::TempDir() + "navbox-stereo-sigint-" + std::to_string(getpid());
  StereoDaemonChild child;
  ASSERT_TRUE(
      child.start({NAVBOX_STEREO_EXE, "run", "--source", "euroc", excerpt_dir(), "--rate", "4",
                   "--domain", lease.str(), "--json", out + ".json", "--wait-for-reader", "10"},
                  config, out + ".log"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kRunLimitS);
  while (subscriber.disparity.size() < kPairsBeforeSigint &&
         std::chrono::steady_clock::now() < deadline) {
    subscriber.take();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GE(subscriber.disparity.size(), kPairsBeforeSigint) << read_file(out + ".log");
  child.signal(SIGINT);
  int exit_status = -1;
  const auto stop_deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(kRunLimitS / 4);
  while ((exit_status = child.poll_exit()) < 0 &&
         std::chrono::steady_clock::now() < stop_deadline) {
    subscriber.take();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  subscriber.take();
  const std::string log = read_file(out + ".log");
  ASSERT_EQ(exit_status, 0) << log;
  const nlohmann::json report = nlohmann::json::parse(read_file(out + ".json"));
  EXPECT_LT(report["frames_in"].get<std::size_t>(), kExcerptPairs);  // stopped early
  EXPECT_EQ(report["frames_out"].get<std::size_t>(), subscriber.disparity.size());
  // Only a pair still being matched when the stop's wait ran out may be lost.
  EXPECT_EQ(report["lost_total"], report["lost"]["stopped"]);
  for (std::size_t i = 1; i < subscriber.disparity.size(); ++i) {
    EXPECT_GT(subscriber.disparity[i].trigger_seq, subscriber.disparity[i - 1].trigger_seq);
  }
  EXPECT_NE(log.find("navbox-stereo (end)"), std::string::npos) << log;
}

}  // namespace
}  // namespace navbox::stereo::test
