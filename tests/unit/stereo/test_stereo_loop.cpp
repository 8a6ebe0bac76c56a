// The stereo daemon's loop on scripted sources and a backend that fails on
// command: every pair published once in trigger order with the pipeline
// kept full, and each kind of bad input counted while the loop runs on.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "companion/stereo/daemon/stereo_loop.hpp"
#include "companion/stereo/matcher/cpu_sgm_backend.hpp"
#include "tests/unit/stereo/failing_disparity_backend.hpp"
#include "tests/unit/stereo/recording_stereo_output.hpp"
#include "tests/unit/stereo/scripted_frame_source.hpp"
#include "tests/unit/stereo/stereo_loop_fixture.hpp"

namespace navbox::stereo::test {
namespace {

using Seqs = std::vector<std::uint64_t>;

struct LoopUnderTest {
  LoopViews views;
  ScriptedFrameSource source{views.left, views.right};
  StereoRectifier rectifier{ideal_pair_calibration()};
  RecordingStereoOutput output;
  StereoOutput* outputs[1] = {&output};

  StereoLoopOptions options() const {
    StereoLoopOptions o;
    o.progress_period_s = 0.0;
    return o;
  }
  StereoLoopCounters run_to_end(DisparityBackend& backend) {
    StereoLoop loop(source, rectifier, backend, outputs, options());
    while (loop.step()) {
    }
    EXPECT_EQ(loop.in_flight(), 0);
    return loop.counters();
  }
};

CpuSgmBackend cpu_backend() {
  return {kLoopWidthPx, kLoopHeightPx, kLoopDisparities, {.threads = 1}};
}

TEST(StereoLoop, PublishesEveryPairOnceInTriggerOrder) {
  LoopUnderTest t;
  for (std::uint64_t s = 0; s < 10; ++s) t.source.add_pair(s);
  CpuSgmBackend backend = cpu_backend();
  const StereoLoopCounters c = t.run_to_end(backend);
  EXPECT_EQ(t.output.trigger_seq, (Seqs{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(c.pairs_in, 10u);
  EXPECT_EQ(c.pairs_out, 10u);
  EXPECT_EQ(c.lost_total(), 0u);
  EXPECT_EQ(t.source.released(), 10);
  for (const double d : t.output.density_percent) EXPECT_GT(d, 50.0);
}

TEST(StereoLoop, RectifiesAndSubmitsTheNextPairBeforeCollectingOfADepthOneBackend) {
  LoopUnderTest t;
  std::vector<std::string> log;
  for (std::uint64_t s = 0; s < 3; ++s) t.source.add_pair(s);
  t.source.log_to(&log);
  FailingDisparityBackend backend(kLoopWidthPx, kLoopHeightPx, kLoopDisparities, 1);
  backend.log_to(&log);
  t.run_to_end(backend);
  EXPECT_EQ(log, (std::vector<std::string>{"next 0", "submit 0", "next 1", "collect 0", "submit 1",
                                           "next 2", "collect 1", "submit 2", "collect 2"}));
}

TEST(StereoLoop, KeepsTwoPairsInFlightInADepthTwoBackend) {
  LoopUnderTest t;
  std::vector<std::string> log;
  for (std::uint64_t s = 0; s < 4; ++s) t.source.add_pair(s);
  t.source.log_to(&log);
  FailingDisparityBackend backend(kLoopWidthPx, kLoopHeightPx, kLoopDisparities, 2);
  backend.log_to(&log);
  t.run_to_end(backend);
  EXPECT_EQ(log, (std::vector<std::string>{"next 0", "submit 0", "next 1", "submit 1", "next 2",
                                           "collect 0", "submit 2", "next 3", "collect 1",
                                           "submit 3", "collect 2", "collect 3"}));
  EXPECT_EQ(t.output.trigger_seq, (Seqs{0, 1, 2, 3}));
}

TEST(StereoLoopBadInput, FramesOfTheWrongSizeOrFormatAreCountedDrops) {
  LoopUnderTest t;
  t.source.add_pair(0);
  t.source.add_wrong_size_pair(1);
  t.source.add_grey16_pair(2);
  t.source.add_pair(3);
  CpuSgmBackend backend = cpu_backend();
  ::testing::internal::CaptureStderr();
  const StereoLoopCounters c = t.run_to_end(backend);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(t.output.trigger_seq, (Seqs{0, 3}));
  EXPECT_EQ(c.lost_by(LossReason::kBadFormat), 2u);
  EXPECT_EQ(c.pairs_in, 4u);
  EXPECT_EQ(t.source.released(), 4);
  EXPECT_NE(err.find("give the calibration of this camera pair"), std::string::npos) << err;
}

TEST(StereoLoopBadInput, RepeatedOrOlderTriggersAreDroppedAndNeverPublishedTwice) {
  LoopUnderTest t;
  for (const std::uint64_t s : {0, 1, 1, 0, 2, 5, 3, 5, 6}) t.source.add_pair(s);
  CpuSgmBackend backend = cpu_backend();
  const StereoLoopCounters c = t.run_to_end(backend);
  EXPECT_EQ(t.output.trigger_seq, (Seqs{0, 1, 2, 5, 6}));
  EXPECT_EQ(c.lost_by(LossReason::kDuplicateTrigger), 2u);   // 1, 5
  EXPECT_EQ(c.lost_by(LossReason::kOutOfOrderTrigger), 2u);  // 0, 3
  EXPECT_EQ(c.missing_triggers, 2u);                         // 3 and 4 never came in order
}

TEST(StereoLoopBadInput, LeftAndRightOfDifferentTriggersAreDropped) {
  LoopUnderTest t;
  t.source.add_pair(0, 0);
  t.source.add_pair(1, 2);
  t.source.add_pair(2, 2);
  CpuSgmBackend backend = cpu_backend();
  const StereoLoopCounters c = t.run_to_end(backend);
  EXPECT_EQ(t.output.trigger_seq, (Seqs{0, 2}));
  EXPECT_EQ(c.lost_by(LossReason::kTriggerMismatch), 1u);
}

TEST(StereoLoopBadInput, ACameraThatStopsAndComesBackIsFollowedAndItsGapCounted) {
  LoopUnderTest t;
  t.source.add_pair(0);
  t.source.add_pair(1);
  t.source.add_timeouts(5, 30);
  t.source.add_pair(7);
  t.source.add_pair(8);
  CpuSgmBackend backend = cpu_backend();
  const StereoLoopCounters c = t.run_to_end(backend);
  EXPECT_EQ(t.output.trigger_seq, (Seqs{0, 1, 7, 8}));
  EXPECT_EQ(c.source_timeouts, 5u);
  EXPECT_EQ(c.missing_triggers, 5u);
  EXPECT_GE(c.longest_source_gap_ms, 5 * 30.0);
  EXPECT_EQ(c.lost_total(), 0u);
}

TEST(StereoLoopBadInput, SourceReadErrorsAreCountedAndTheLoopGoesOn) {
  LoopUnderTest t;
  t.source.add_pair(0);
  t.source.add_error();
  t.source.add_pair(2);
  CpuSgmBackend backend = cpu_backend();
  ::testing::internal::CaptureStderr();
  const StereoLoopCounters c = t.run_to_end(backend);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(t.output.trigger_seq, (Seqs{0, 2}));
  EXPECT_EQ(c.lost_by(LossReason::kSourceError), 1u);
  EXPECT_NE(err.find("scripted read error"), std::string::npos) << err;
}

TEST(StereoLoopBadInput, ABackendThatGoesDownLosesItsPairsIsLoggedOnceAndTheLoopRunsOn) {
  LoopUnderTest t;
  constexpr std::uint64_t kPairs = 12;
  for (std::uint64_t s = 0; s < kPairs; ++s) t.source.add_pair(s);
  FailingDisparityBackend backend(kLoopWidthPx, kLoopHeightPx, kLoopDisparities, 2);
  backend.go_down_after(4);  // the 4th submit (pair 3) finds it down, pair 2 in flight
  StereoLoop loop(t.source, t.rectifier, backend, t.outputs, t.options());
  ::testing::internal::CaptureStderr();
  while (loop.counters().lost_by(LossReason::kBackendDown) < 5 && loop.step()) {
  }
  backend.come_back();
  while (loop.step()) {
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  const StereoLoopCounters& c = loop.counters();
  EXPECT_EQ(c.backend_down_events, 1u);
  EXPECT_EQ(c.lost_by(LossReason::kBackendDown), 5u);  // 2 in flight, 3..6 offered while down
  EXPECT_EQ(c.pairs_out + c.lost_total(), kPairs);
  EXPECT_EQ(t.output.trigger_seq, (Seqs{0, 1, 7, 8, 9, 10, 11}));
  std::size_t down_lines = 0;
  for (std::size_t at = err.find("is down"); at != std::string::npos;
       at = err.find("is down", at + 1))
    ++down_lines;
  EXPECT_EQ(down_lines, 1u) << err;
  EXPECT_NE(err.find("takes pairs again"), std::string::npos) << err;
}

TEST(StereoLoop, StopsCapturingAfterMaxPairs) {
  LoopUnderTest t;
  t.source.endless(0);
  CpuSgmBackend backend = cpu_backend();
  StereoLoopOptions o = t.options();
  o.max_pairs = 5;
  StereoLoop loop(t.source, t.rectifier, backend, t.outputs, o);
  while (loop.step()) {
  }
  EXPECT_EQ(t.output.trigger_seq, (Seqs{0, 1, 2, 3, 4}));
}

TEST(StereoLoop, AStopDrainsThePairsInFlight) {
  LoopUnderTest t;
  t.source.endless(0);
  FailingDisparityBackend backend(kLoopWidthPx, kLoopHeightPx, kLoopDisparities, 2);
  StereoLoop loop(t.source, t.rectifier, backend, t.outputs, t.options());
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop = true;
  });
  loop.run(stop);
  stopper.join();
  const StereoLoopCounters& c = loop.counters();
  EXPECT_GT(c.pairs_out, 2u);
  EXPECT_EQ(c.pairs_out, c.pairs_in);
  EXPECT_EQ(loop.in_flight(), 0);
  for (std::size_t i = 0; i < t.output.trigger_seq.size(); ++i)
    EXPECT_EQ(t.output.trigger_seq[i], i);
}

}  // namespace
}  // namespace navbox::stereo::test
