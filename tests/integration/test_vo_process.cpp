// navbox-test-dds-link, part 3 (two processes): the test process plays
// navbox-rt (DdsLink + rings, a short simulated flight publishing camera
// poses and triggers on the real clock) against a REAL navbox-vo child
// (--source sim). Its delta poses must reach the in-ring and match the truth
// to the stated noise; a kill -9 of the child must be seen as lost
// liveliness within well under a second.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "sim/world/camera_geometry.hpp"
#include "rt_core/math/rotation.hpp"
#include "tests/common/dds_domain_lease.hpp"
#include "tests/integration/link_test_fixture.hpp"

extern char** environ;

namespace navbox::link {
namespace {

using test::LinkUnderTest;

constexpr double kSigmaPos = 0.01, kSigmaAtt = 0.02;  // what the child is told
constexpr double kDelayS = 0.05, kTriggerHz = 20.0, kKeyframeHoldS = 0.3;

class VoChild {
 public:
  VoChild() = default;
  VoChild(const VoChild&) = delete;
  VoChild& operator=(const VoChild&) = delete;
  ~VoChild() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  bool start(std::uint32_t domain) {
    // The child reads the test's config (loopback + this process' discovery
    // tag) from CYCLONEDDS_URI, as a daemon on a board reads its own.
    // clang-format off
    args_ = {NAVBOX_VO_EXE, "--source", "sim", "--domain", std::to_string(domain),
             "--f", std::to_string(kTriggerHz), "--delay", std::to_string(kDelayS),
             "--sigma-pos", std::to_string(kSigmaPos), "--sigma-att", std::to_string(kSigmaAtt),
             "--keyframe-hold", std::to_string(kKeyframeHoldS), "--seed", "7",
             "--stats-period", "0.5"};
    // clang-format on
    std::vector<char*> argv;
    for (auto& a : args_) argv.push_back(a.data());
    argv.push_back(nullptr);
    env_.clear();
    for (char** e = environ; *e != nullptr; ++e)
      if (std::string_view(*e).rfind("CYCLONEDDS_URI=", 0) != 0) env_.emplace_back(*e);
    env_.push_back("CYCLONEDDS_URI=" + test::test_config_xml());
    std::vector<char*> envp;
    for (auto& e : env_) envp.push_back(e.data());
    envp.push_back(nullptr);
    return posix_spawn(&pid_, NAVBOX_VO_EXE, nullptr, nullptr, argv.data(), envp.data()) == 0;
  }

  /// Signal the child and reap it; returns its wait status.
  int stop(int signal) {
    int status = 0;
    kill(pid_, signal);
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_ = -1;
  std::vector<std::string> args_, env_;
};

/// Waits until the child's delta-pose writer is alive and its readers of
/// trigger and camera pose have matched our writers.
bool wait_for_child(LinkUnderTest& rt) {
  return rt.poll_until(
      [&] {
        return rt.link->companion().alive && rt.link->matched_readers(LinkTopic::kTrigger) > 0 &&
               rt.link->matched_readers(LinkTopic::kSimCameraPose) > 0;
      },
      8.0);
}

TEST(DdsLinkWithVoProcess, DeltaPosesFromTheChildMatchTheTruthToTheStatedNoise) {
  const navbox::test::DdsDomainLease lease;
  const std::uint32_t domain = lease.id();
  LinkUnderTest rt;
  ASSERT_TRUE(rt.open(domain).ok()) << rt.link->error_detail();
  VoChild child;
  ASSERT_TRUE(child.start(domain)) << "cannot start " << NAVBOX_VO_EXE;
  ASSERT_TRUE(wait_for_child(rt)) << "navbox-vo not discovered on domain " << domain << " with config " << rt.link->options().config_xml;

  // The flight: kTriggers exposures at kTriggerHz on the real clock.
  constexpr int kTriggers = 30;
  const estimation::CameraExtrinsics extrinsics = sim::default_camera_extrinsics();
  std::map<std::uint64_t, sim::CameraPose> truth;
  std::map<std::uint64_t, std::int64_t> trigger_ns;
  std::vector<estimation::DeltaPose> received;
  std::vector<double> latency_s;
  const std::int64_t t0_ns = test::monotonic_ns();
  const auto period_ns = std::int64_t(1e9 / kTriggerHz);
  std::uint64_t seq = 0;
  auto drain = [&] {
    estimation::DeltaPose d;
    while (rt.delta_poses.try_pop(d)) {
      received.push_back(d);
      latency_s.push_back(double(test::monotonic_ns() - trigger_ns[d.seq_end]) * 1e-9);
    }
  };
  const std::int64_t end_ns = t0_ns + kTriggers * period_ns + std::int64_t((kDelayS + 0.5) * 1e9);
  while (test::monotonic_ns() < end_ns && received.size() < std::size_t(kTriggers - 1)) {
    const std::int64_t now_ns = test::monotonic_ns();
    if (seq < std::uint64_t(kTriggers) && now_ns >= t0_ns + std::int64_t(seq) * period_ns) {
      ++seq;
      const double t_s = double(now_ns - t0_ns) * 1e-9;
      const test::FlightPose f = test::flight_pose(t_s);
      sim::TruthState body;
      body.p_nav_body_m = f.p_nav_body_m;
      body.q_nav_body = f.q_nav_body;
      const sim::CameraPose cam = sim::camera_pose(body, extrinsics);
      truth[seq] = cam;
      trigger_ns[seq] = now_ns;
      SimCameraPose pose;
      pose.line = 0;
      pose.seq = seq;
      pose.t_ns = now_ns;
      pose.p_nav_cam_m = cam.p_nav_cam_m;
      pose.q_nav_cam = cam.q_nav_cam;
      ASSERT_TRUE(rt.sim_camera_poses.try_push(pose));
      ASSERT_TRUE(rt.triggers.try_push({0, seq, now_ns}));
    }
    rt.link->poll_once(now_ns);
    drain();
    rt.link->wait_for_input(1'000'000);
  }
  rt.link->poll_once(test::monotonic_ns());
  drain();

  // Every trigger after the first gives one delta pose, in order.
  ASSERT_EQ(received.size(), std::size_t(kTriggers - 1));
  double sum_sq = 0.0, max_abs = 0.0, max_latency = 0.0, min_latency = 1e9;
  int keyframe_switches = 0;
  for (std::size_t i = 0; i < received.size(); ++i) {
    const estimation::DeltaPose& d = received[i];
    EXPECT_EQ(d.seq_end, i + 2);
    ASSERT_TRUE(truth.count(d.seq_start) && truth.count(d.seq_end));
    const sim::CameraPose rel = sim::relative_pose(truth[d.seq_start], truth[d.seq_end]);
    const Eigen::Vector3d e_p = (d.p_c1_c2 - rel.p_nav_cam_m) / kSigmaPos;
    const Eigen::Vector3d e_att =
        math::rotation_vector_from_quat<double>(d.q_c1_c2 * rel.q_nav_cam.conjugate()) / kSigmaAtt;
    for (int k = 0; k < 3; ++k) {
      sum_sq += e_p(k) * e_p(k) + e_att(k) * e_att(k);
      max_abs = std::max({max_abs, std::abs(e_p(k)), std::abs(e_att(k))});
      EXPECT_NEAR(d.covariance(k, k), kSigmaPos * kSigmaPos, 1e-12);
      EXPECT_NEAR(d.covariance(k + 3, k + 3), kSigmaAtt * kSigmaAtt, 1e-12);
    }
    EXPECT_EQ(d.keyframe_count, 1);
    if (d.keyframes[0] == d.seq_end) ++keyframe_switches;
    max_latency = std::max(max_latency, latency_s[i]);
    min_latency = std::min(min_latency, latency_s[i]);
  }
  const double rms = std::sqrt(sum_sq / double(6 * received.size()));
  std::printf(
      "[ measured ] %zu delta poses: normalized error RMS %.2f, max %.2f sigma; "
      "latency trigger->in-ring %.0f..%.0f ms (VO delay %.0f ms); keyframe switches %d\n",
      received.size(), rms, max_abs, min_latency * 1e3, max_latency * 1e3, kDelayS * 1e3,
      keyframe_switches);
  EXPECT_GT(rms, 0.6);  // noise is really there, at the stated level
  EXPECT_LT(rms, 1.4);
  EXPECT_LT(max_abs, 5.0);
  EXPECT_GE(min_latency, kDelayS - 0.002);  // released no earlier than the sensor's delay
  EXPECT_LT(max_latency, kDelayS + 0.25);
  EXPECT_GE(keyframe_switches, 3);  // ~0.3 s hold over 1.5 s
  EXPECT_EQ(rt.link->counters().rejections.total(), 0u);
  EXPECT_EQ(rt.link->counters().delta_pose_ring_drops, 0u);

  // Clean stop on SIGTERM; the writer's deletion shows up as lost liveliness.
  const int status = child.stop(SIGTERM);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "wait status " << status;
  EXPECT_TRUE(rt.poll_until([&] { return !rt.link->companion().alive; }, 1.0));
}

TEST(DdsLinkWithVoProcess, KillNineOfTheChildIsSeenAsLostLivelinessWithinASecond) {
  const navbox::test::DdsDomainLease lease;
  const std::uint32_t domain = lease.id();
  LinkUnderTest rt;
  ASSERT_TRUE(rt.open(domain).ok()) << rt.link->error_detail();
  VoChild child;
  ASSERT_TRUE(child.start(domain));
  ASSERT_TRUE(wait_for_child(rt)) << "navbox-vo not discovered on domain " << domain << " with config " << rt.link->options().config_xml;
  ASSERT_EQ(rt.link->companion().losses, 0u);

  const std::int64_t kill_ns = test::monotonic_ns();
  const int status = child.stop(SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  ASSERT_TRUE(rt.poll_until([&] { return !rt.link->companion().alive; }, 2.0))
      << "liveliness still alive 2 s after kill -9";
  const double detection_s = double(rt.link->companion().lost_at_ns - kill_ns) * 1e-9;
  std::printf("[ measured ] kill -9 -> liveliness lost after %.0f ms (lease %.0f ms)\n",
              detection_s * 1e3, double(rt.link->options().qos.liveliness_lease_ns) * 1e-6);
  EXPECT_EQ(rt.link->companion().losses, 1u);
  EXPECT_LT(detection_s, 1.0);
  EXPECT_GT(detection_s, 0.0);
}

}  // namespace
}  // namespace navbox::link
