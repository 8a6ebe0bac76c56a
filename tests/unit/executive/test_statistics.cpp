// LogHistogram bins and quantiles against sorted data, ExecutionStats merge,
// ExecutionProbe begin/end and its cross-thread snapshot, DeadlineMonitor
// counts; none of the hot operations allocates.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "rt_core/executive/deadline_monitor.hpp"
#include "rt_core/executive/execution_probe.hpp"
#include "rt_core/executive/execution_stats.hpp"
#include "rt_core/executive/log_histogram.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace {

using navbox::executive::DeadlineMonitor;
using navbox::executive::DeadlineStats;
using navbox::executive::ExecutionProbe;
using navbox::executive::ExecutionStats;
using navbox::executive::LogHistogram;

TEST(ExecutiveLogHistogram, BinsTileTheRangeWithAtLeastEightPerOctave) {
  EXPECT_EQ(LogHistogram::bin_of(0), LogHistogram::kUnderflow);
  EXPECT_EQ(LogHistogram::bin_of(999), LogHistogram::kUnderflow);
  EXPECT_EQ(LogHistogram::bin_of(1000), 0u);
  EXPECT_GE(LogHistogram::highest_ns(), 100'000'000);  // covers 1 µs .. 100 ms
  EXPECT_EQ(LogHistogram::bin_of(LogHistogram::highest_ns()), LogHistogram::kOverflow);
  EXPECT_EQ(LogHistogram::bin_of(LogHistogram::highest_ns() - 1), LogHistogram::kRegularBins - 1);
  for (std::size_t b = 0; b < LogHistogram::kRegularBins; ++b) {
    const std::int64_t lo = LogHistogram::lower_edge_ns(b);
    const std::int64_t hi = LogHistogram::upper_edge_ns(b);
    ASSERT_LT(lo, hi);
    EXPECT_EQ(LogHistogram::bin_of(lo), b);
    EXPECT_EQ(LogHistogram::bin_of(hi - 1), b);
    if (b + 1 < LogHistogram::kRegularBins) {
      EXPECT_EQ(hi, LogHistogram::lower_edge_ns(b + 1));
    }
    EXPECT_LE(static_cast<double>(hi - lo) / static_cast<double>(lo), 0.125 + 1e-12);
  }
  // one octave = 8 bins
  EXPECT_EQ(LogHistogram::bin_of(2000) - LogHistogram::bin_of(1000), 8u);
}

TEST(ExecutiveExecutionStats, QuantilesMatchSortedDataWithinOneBin) {
  std::mt19937_64 rng(42);
  std::lognormal_distribution<double> dist(std::log(20'000.0), 1.0);  // ~20 µs median, long tail
  ExecutionStats stats;
  std::vector<std::int64_t> samples;
  for (int i = 0; i < 20'000; ++i) {
    const auto v = static_cast<std::int64_t>(dist(rng)) + 200;
    samples.push_back(v);
    stats.record(v);
  }
  std::sort(samples.begin(), samples.end());
  EXPECT_EQ(stats.count, samples.size());
  EXPECT_EQ(stats.min_ns, samples.front());
  EXPECT_EQ(stats.max_ns, samples.back());
  double sum = 0;
  for (auto v : samples) sum += static_cast<double>(v);
  EXPECT_NEAR(stats.mean_ns(), sum / static_cast<double>(samples.size()), 1e-6 * sum);
  for (double q : {0.01, 0.1, 0.5, 0.9, 0.99, 0.999, 1.0}) {
    auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
    const std::int64_t exact = samples[rank - 1];
    const std::int64_t got = stats.quantile_ns(q);
    EXPECT_GE(got, exact) << "q=" << q;
    EXPECT_LE(static_cast<double>(got), std::max(1000.0, static_cast<double>(exact) * 1.125) + 1.0) << "q=" << q;
  }
  EXPECT_EQ(stats.quantile_ns(1.0), samples.back());
  EXPECT_EQ(stats.p50_ns(), stats.quantile_ns(0.5));
}

TEST(ExecutiveExecutionStats, MergeEqualsRecordingEverything) {
  ExecutionStats a, b, all;
  for (std::int64_t v = 500; v < 3'000'000; v = v * 3 / 2 + 7) {
    ((v & 1) ? a : b).record(v);
    all.record(v);
  }
  a.merge(b);
  EXPECT_EQ(a.count, all.count);
  EXPECT_EQ(a.min_ns, all.min_ns);
  EXPECT_EQ(a.max_ns, all.max_ns);
  EXPECT_EQ(a.sum_ns, all.sum_ns);
  for (std::size_t i = 0; i < LogHistogram::kBins; ++i) EXPECT_EQ(a.histogram.count(i), all.histogram.count(i));
  ExecutionStats empty;
  a.merge(empty);
  EXPECT_EQ(a.min_ns, all.min_ns);
  EXPECT_EQ(empty.quantile_ns(0.5), 0);
}

TEST(ExecutiveExecutionStats, NegativeDurationsAreCountedNotRecorded) {
  ExecutionStats s;
  s.record(-5);
  s.record(2000);
  EXPECT_EQ(s.count, 1u);
  EXPECT_EQ(s.rejected_negative, 1u);
  EXPECT_EQ(s.min_ns, 2000);
}

TEST(ExecutiveExecutionProbe, BeginEndWithPassedTimeAndUnpairedEnd) {
  ExecutionProbe probe;
  probe.begin(1'000);
  probe.end(41'000);
  probe.begin(100'000);
  probe.end(110'000);
  probe.end(200'000);  // no begin
  EXPECT_EQ(probe.local().execution.count, 2u);
  EXPECT_EQ(probe.local().execution.max_ns, 40'000);
  EXPECT_EQ(probe.local().execution.min_ns, 10'000);
  EXPECT_EQ(probe.local().unpaired_end, 1u);
  ExecutionProbe::Snapshot snap;
  ASSERT_TRUE(probe.snapshot(snap));
  EXPECT_EQ(snap.execution.count, 2u);
  EXPECT_EQ(snap.unpaired_end, 1u);
}

TEST(ExecutiveExecutionProbe, MonotonicClockMeasuresRealWork) {
  ExecutionProbe probe;
  volatile double x = 1.0;
  for (int i = 0; i < 50; ++i) {
    probe.begin();
    for (int k = 0; k < 20'000; ++k) x = x * 1.0000001 + 1e-9;
    probe.end();
  }
  EXPECT_EQ(probe.local().execution.count, 50u);
  EXPECT_GT(probe.local().execution.min_ns, 0);
  EXPECT_LE(probe.local().execution.min_ns, probe.local().execution.max_ns);
}

TEST(ExecutiveExecutionProbe, PublishEveryNAndCrossThreadSnapshot) {
  auto probe = std::make_unique<ExecutionProbe>(10);
  for (int i = 0; i < 9; ++i) probe->record(1000 + i);
  ExecutionProbe::Snapshot snap;
  ASSERT_TRUE(probe->snapshot(snap));
  EXPECT_EQ(snap.execution.count, 0u) << "not yet published";
  probe->record(5000);
  ASSERT_TRUE(probe->snapshot(snap));
  EXPECT_EQ(snap.execution.count, 10u);

  // writer records 1 µs..; a reader's snapshot is self-consistent: the
  // histogram total equals the count.
  auto live = std::make_unique<ExecutionProbe>();
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    std::int64_t v = 1000;
    while (!stop.load(std::memory_order_relaxed)) live->record(v = (v % 5'000'000) + 977);
  });
  int inconsistent = 0;
  int taken = 0;
  for (int i = 0; i < 20'000; ++i) {
    if (!live->snapshot(snap)) continue;
    ++taken;
    if (snap.execution.histogram.total() != snap.execution.count) ++inconsistent;
  }
  stop.store(true);
  writer.join();
  EXPECT_EQ(inconsistent, 0);
  EXPECT_GT(taken, 100);
}

TEST(ExecutiveDeadlineMonitor, CountsLateWakeupsOverrunsAndLateness) {
  DeadlineMonitor m({.period_ns = 1'000'000, .late_threshold_ns = 50'000});
  // release 0: woke 10 µs late, step ended well inside the period
  EXPECT_EQ(m.on_wakeup(0, 10'000), 10'000);
  EXPECT_FALSE(m.on_step_end(0, 300'000));
  // release 1: woke 80 µs late (late), ended 200 µs after its deadline
  m.on_wakeup(1'000'000, 1'080'000);
  EXPECT_TRUE(m.on_step_end(1'000'000, 2'200'000));
  m.on_skipped(1);
  // release 3: clock fault, woke before the release
  m.on_wakeup(3'000'000, 2'999'000);
  EXPECT_FALSE(m.on_step_end(3'000'000, 3'100'000));
  const DeadlineStats& s = m.local();
  EXPECT_EQ(s.wakeups, 3u);
  EXPECT_EQ(s.late_wakeups, 1u);
  EXPECT_EQ(s.early_wakeups, 1u);
  EXPECT_EQ(s.overruns, 1u);
  EXPECT_EQ(s.skipped_periods, 1u);
  EXPECT_EQ(s.max_lateness_ns, 200'000);
  EXPECT_EQ(s.wakeup_latency.count, 2u);
  EXPECT_EQ(s.wakeup_latency.max_ns, 80'000);
  DeadlineStats snap;
  ASSERT_TRUE(m.snapshot(snap));
  EXPECT_EQ(snap.overruns, 1u);
  EXPECT_EQ(snap.wakeup_latency.count, 2u);
}

TEST(ExecutiveHotPaths, ProbeAndMonitorDoNotAllocate) {
  auto probe = std::make_unique<ExecutionProbe>();
  auto monitor = std::make_unique<DeadlineMonitor>(navbox::executive::DeadlineMonitorOptions{});
  auto snap = std::make_unique<ExecutionProbe::Snapshot>();
  auto dsnap = std::make_unique<DeadlineStats>();
  bool ok = true;
  navbox::executive::AllocationScope scope;
  for (std::int64_t i = 0; i < 200; ++i) {
    probe->begin();
    probe->end();
    probe->record(i * 1000);
    monitor->on_wakeup(i * 1'000'000, i * 1'000'000 + 5'000);
    monitor->on_step_end(i * 1'000'000, i * 1'000'000 + 50'000);
    ok = probe->snapshot(*snap) && ok;
    ok = monitor->snapshot(*dsnap) && ok;
  }
  ok = snap->execution.p99_ns() >= 0 && ok;
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(ok);
}

}  // namespace
