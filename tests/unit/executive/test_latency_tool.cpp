// navbox-latency's pieces that can be checked without SCHED_FIFO: its
// cyclictest command line, the exact summary-line format, the -h histogram
// block written by one real measuring loop and read back by the plot reader,
// and the measuring loop's freedom from allocation.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cyclic_measurement.hpp"
#include "histogram_plot.hpp"
#include "latency_options.hpp"
#include "latency_report.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace {

using namespace navbox::latency;

LatencyOptions parse(std::vector<std::string> args) {
  args.insert(args.begin(), "navbox-latency");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return parse_latency_options(static_cast<int>(argv.size()), argv.data());
}

TEST(LatencyOptions, TheThesisInvocationAndCyclictestForms) {
  const LatencyOptions o = parse({"-t", "4", "-p", "75", "-h", "500", "-i", "1000"});
  EXPECT_EQ(o.threads, 4);
  EXPECT_EQ(o.priority, 75);
  EXPECT_EQ(o.histogram_us, 500);
  EXPECT_EQ(o.interval_us, 1000);
  const LatencyOptions b = parse({"-t", "-a", "3-5,0", "-D", "5m", "-l100", "-p80", "-m", "-q"});
  EXPECT_EQ(b.threads, -1) << "-t without a number: one per CPU";
  EXPECT_EQ(b.cpus, (std::vector<int>{3, 4, 5, 0}));
  EXPECT_DOUBLE_EQ(b.duration_s, 300.0);
  EXPECT_EQ(b.loops, 100u);
  EXPECT_EQ(b.priority, 80);
  EXPECT_TRUE(b.mlockall && b.quiet);
  const LatencyOptions c = parse({"-a", "-D", "2h", "--json", "x.json", "--load", "--with-filter"});
  EXPECT_TRUE(c.affinity_all);
  EXPECT_DOUBLE_EQ(c.duration_s, 7200.0);
  EXPECT_EQ(c.json_path, "x.json");
  EXPECT_TRUE(c.load && c.with_filter);
}

TEST(LatencyOptions, BadInputIsRefusedWithAMessage) {
  EXPECT_THROW(parse({"-p", "100"}), std::invalid_argument);
  EXPECT_THROW(parse({"-i", "abc"}), std::invalid_argument);
  EXPECT_THROW(parse({"-D", "3x"}), std::invalid_argument);
  EXPECT_THROW(parse({"-D", "-1"}), std::invalid_argument);
  EXPECT_THROW(parse({"--bogus"}), std::invalid_argument);
  EXPECT_THROW(parse({"-l"}), std::invalid_argument);
  EXPECT_THROW(parse({"--plot", "a.png"}), std::invalid_argument) << "--plot without --plot-input";
  EXPECT_THROW(parse({"--histfile", "h.txt"}), std::invalid_argument) << "--histfile without -h";
  try {
    parse({"-a", "5-3"});
    FAIL() << "a backwards range must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("5-3"), std::string::npos);
  }
}

TEST(LatencyReport, SummaryLineIsCyclictestsFormat) {
  CyclicSummary s;
  s.cycles = 10000;
  s.min_us = 3;
  s.act_us = 5;
  s.sum_us = 40000;
  s.max_us = 21;
  EXPECT_EQ(summary_line(0, 1234, 80, 1000, s),
            "T: 0 ( 1234) P:80 I:1000 C:  10000 Min:      3 Act:    5 Avg:    4 Max:      21");
}

TEST(LatencyReport, HistogramBlockRoundTripsThroughThePlotReader) {
  std::atomic<bool> stop{false};
  CyclicMeasurement m({.index = 0, .interval_ns = 200'000, .loops = 40, .histogram_us = 3}, stop);
  CyclicMeasurement::body(&m);  // in this thread, SCHED_OTHER: latencies mostly above 3 µs -> overflows
  ASSERT_EQ(m.failure(), nullptr);
  const CyclicSummary s = m.summary();
  EXPECT_EQ(s.cycles, 40u);
  std::uint64_t in_range = 0;
  for (auto c : m.histogram()) in_range += c;
  EXPECT_EQ(in_range + m.histogram_overflows(), 40u);
  EXPECT_EQ(m.monitor().local().wakeups, 40u);

  const auto path = std::filesystem::temp_directory_path() / "navbox-test-latency.hist";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::vector<ThreadResult> threads{{&m, 0, -1, false}};
  write_histogram(f, threads);
  std::fclose(f);
  const ParsedHistogram h = read_histogram_file(path.string());
  ASSERT_EQ(h.counts.size(), 1u);
  ASSERT_EQ(h.counts[0].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(h.counts[0][i], m.histogram()[i]);
  ASSERT_EQ(h.max_us.size(), 1u);
  EXPECT_EQ(h.max_us[0], s.max_us);
  EXPECT_EQ(h.min_us[0], s.min_us);
  ASSERT_EQ(h.overflows.size(), 1u);
  EXPECT_EQ(h.overflows[0], m.histogram_overflows());
  std::filesystem::remove(path);
}

TEST(LatencyReport, ReadsCyclictestOutputAndRejectsOtherFiles) {
  const auto path = std::filesystem::temp_directory_path() / "navbox-test-cyclictest.hist";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("# /dev/cpu_dma_latency set to 0us\n# Histogram\n000000 000000\t000001\n000001 000007\t000002\n"
               "# Total: 000000007 000000003\n# Min Latencies: 00001 00000\n# Avg Latencies: 00001 00001\n"
               "# Max Latencies: 00042 00001\n# Histogram Overflows: 00002 00000\n",
               f);
    std::fclose(f);
  }
  const ParsedHistogram h = read_histogram_file(path.string());
  ASSERT_EQ(h.counts.size(), 2u);
  EXPECT_EQ(h.counts[0][1], 7u);
  EXPECT_EQ(h.counts[1][0], 1u);
  EXPECT_EQ(h.max_us, (std::vector<long>{42, 1}));
  EXPECT_EQ(h.overflows[0], 2u);
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("T: 0 ( 1234) P:80 I:1000 C:  10000 Min:      3 Act:    5 Avg:    4 Max:      21\n", f);
    std::fclose(f);
  }
  EXPECT_THROW(read_histogram_file(path.string()), std::runtime_error);
  std::filesystem::remove(path);
  EXPECT_THROW(read_histogram_file(path.string()), std::runtime_error);
}

TEST(LatencyHotPaths, MeasuringLoopDoesNotAllocate) {
  std::atomic<bool> stop{false};
  CyclicMeasurement m({.index = 0, .interval_ns = 100'000, .loops = 50, .histogram_us = 100}, stop);
  navbox::executive::AllocationScope scope;
  CyclicMeasurement::body(&m);
  const std::size_t allocations = scope.allocations();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(m.summary().cycles, 50u);
}

}  // namespace
