// MockGpioEdgeInput: kernel-like sequence numbers, edge detection, bounded
// FIFO with drop-newest overflow, and both time modes.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "hal/mock/gpio/mock_gpio_edge_input.hpp"

namespace navbox::mock {
namespace {

using hal::Edge;
using hal::EdgeEvent;
using hal::Errc;

constexpr std::array<GpioLineConfig, 2> kTwoLines = {
    GpioLineConfig{.line = 3, .detection = EdgeDetection::kRising},
    GpioLineConfig{.line = 7, .detection = EdgeDetection::kBoth}};

TEST(MockGpio, SequenceNumbersPerRequestAndPerLine) {
  MockGpioEdgeInput gpio(kTwoLines, TimeMode::kVirtual);
  ASSERT_TRUE(gpio.valid());
  EXPECT_EQ(gpio.event_buffer_size(), 32U);  // 16 per requested line
  EXPECT_TRUE(gpio.inject_edge(10, 3, Edge::kRising));
  EXPECT_TRUE(gpio.inject_edge(20, 7, Edge::kFalling));
  EXPECT_TRUE(gpio.inject_edge(30, 3, Edge::kRising));
  EXPECT_TRUE(gpio.inject_edge(40, 7, Edge::kRising));
  const std::array<std::array<std::uint32_t, 3>, 4> expected = {
      {{3, 1, 1}, {7, 2, 1}, {3, 3, 2}, {7, 4, 2}}};  // line, seqno, line_seqno
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EdgeEvent ev;
    ASSERT_TRUE(gpio.wait_edge(0, ev).ok());
    EXPECT_EQ(ev.t_ns, static_cast<std::int64_t>(10 * (i + 1)));
    EXPECT_EQ(ev.line, expected[i][0]);
    EXPECT_EQ(ev.seqno, expected[i][1]);
    EXPECT_EQ(ev.line_seqno, expected[i][2]);
  }
  EdgeEvent ev;
  EXPECT_EQ(gpio.wait_edge(0, ev).code, Errc::kTimeout);
}

TEST(MockGpio, OnlyRequestedLinesAndDetectedEdges) {
  MockGpioEdgeInput gpio(kTwoLines, TimeMode::kVirtual);
  EXPECT_FALSE(gpio.inject_edge(1, 3, Edge::kFalling));  // line 3 detects rising only
  EXPECT_FALSE(gpio.inject_edge(2, 4, Edge::kRising));   // not requested
  EXPECT_EQ(gpio.counters().edges_not_detected, 1U);
  EXPECT_EQ(gpio.counters().unrequested_lines, 1U);
  EXPECT_EQ(gpio.counters().events_queued, 0U);
  gpio.inject_glitch(100, 7, 5, Edge::kRising);  // both edges detected on line 7
  gpio.inject_glitch(200, 3, 5, Edge::kRising);  // only the rising one on line 3
  EdgeEvent ev;
  ASSERT_TRUE(gpio.wait_edge(0, ev).ok());
  EXPECT_EQ(ev.edge, Edge::kRising);
  EXPECT_EQ(ev.t_ns, 100);
  ASSERT_TRUE(gpio.wait_edge(0, ev).ok());
  EXPECT_EQ(ev.edge, Edge::kFalling);
  EXPECT_EQ(ev.t_ns, 105);
  ASSERT_TRUE(gpio.wait_edge(0, ev).ok());
  EXPECT_EQ(ev.line, 3U);
  EXPECT_EQ(ev.t_ns, 200);
  EXPECT_EQ(gpio.wait_edge(0, ev).code, Errc::kTimeout);
}

TEST(MockGpio, FullFifoDropsNewestAndLeavesSeqnoGap) {
  const std::array<GpioLineConfig, 1> one = {GpioLineConfig{.line = 1}};
  MockGpioEdgeInput gpio(one, TimeMode::kVirtual);
  ASSERT_EQ(gpio.event_buffer_size(), 16U);
  for (int i = 1; i <= 20; ++i) gpio.inject_edge(i, 1, Edge::kRising);
  EXPECT_EQ(gpio.counters().events_queued, 16U);
  EXPECT_EQ(gpio.counters().events_dropped, 4U);
  EdgeEvent ev;
  for (std::uint32_t i = 1; i <= 16; ++i) {
    ASSERT_TRUE(gpio.wait_edge(0, ev).ok());
    EXPECT_EQ(ev.seqno, i);  // the oldest 16 are kept
    EXPECT_EQ(ev.line_seqno, i);
  }
  EXPECT_TRUE(gpio.inject_edge(21, 1, Edge::kRising));
  ASSERT_TRUE(gpio.wait_edge(0, ev).ok());
  EXPECT_EQ(ev.seqno, 21U);  // 17..20 were dropped: a gap of 4
  EXPECT_EQ(ev.line_seqno, 21U);
}

TEST(MockGpio, MalformedRecordIsReportedInStreamOrder) {
  const std::array<GpioLineConfig, 1> one = {GpioLineConfig{.line = 1}};
  MockGpioEdgeInput gpio(one, TimeMode::kVirtual);
  gpio.inject_edge(1, 1, Edge::kRising);
  ASSERT_TRUE(gpio.inject_malformed_record());
  gpio.inject_edge(2, 1, Edge::kRising);
  EdgeEvent ev;
  EXPECT_TRUE(gpio.wait_edge(0, ev).ok());
  EXPECT_EQ(gpio.wait_edge(0, ev).code, Errc::kMalformed);
  ASSERT_TRUE(gpio.wait_edge(0, ev).ok());
  EXPECT_EQ(ev.t_ns, 2);
}

TEST(MockGpio, InvalidRequestsAreRefused) {
  const std::array<GpioLineConfig, 2> twice = {GpioLineConfig{.line = 2},
                                               GpioLineConfig{.line = 2}};
  MockGpioEdgeInput dup(twice, TimeMode::kVirtual);
  EXPECT_FALSE(dup.valid());
  EXPECT_NE(dup.configuration_error(), nullptr);
  EdgeEvent ev;
  EXPECT_EQ(dup.wait_edge(0, ev).code, Errc::kClosed);
  EXPECT_FALSE(dup.inject_edge(1, 2, Edge::kRising));

  MockGpioEdgeInput none(std::span<const GpioLineConfig>{}, TimeMode::kVirtual);
  EXPECT_FALSE(none.valid());
  const std::array<GpioLineConfig, 1> one = {GpioLineConfig{.line = 1}};
  MockGpioEdgeInput huge(one, TimeMode::kVirtual, 1000);
  EXPECT_FALSE(huge.valid());
}

TEST(MockGpio, VirtualModeNeverBlocks) {
  const std::array<GpioLineConfig, 1> one = {GpioLineConfig{.line = 1}};
  MockGpioEdgeInput gpio(one, TimeMode::kVirtual);
  const auto start = std::chrono::steady_clock::now();
  EdgeEvent ev;
  EXPECT_EQ(gpio.wait_edge(5'000'000'000, ev).code, Errc::kTimeout);
  EXPECT_EQ(gpio.wait_edge(-1, ev).code, Errc::kTimeout);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
}

TEST(MockGpio, RealTimeWaitTimesOut) {
  const std::array<GpioLineConfig, 1> one = {GpioLineConfig{.line = 1}};
  MockGpioEdgeInput gpio(one, TimeMode::kRealTime);
  const auto start = std::chrono::steady_clock::now();
  EdgeEvent ev;
  EXPECT_EQ(gpio.wait_edge(20'000'000, ev).code, Errc::kTimeout);
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, std::chrono::milliseconds(20));
  EXPECT_LT(waited, std::chrono::milliseconds(500));
}

TEST(MockGpio, RealTimeWaitWakesOnInjection) {
  const std::array<GpioLineConfig, 1> one = {GpioLineConfig{.line = 1}};
  MockGpioEdgeInput gpio(one, TimeMode::kRealTime);
  std::thread world([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    gpio.inject_edge(42, 1, Edge::kRising);
  });
  const auto start = std::chrono::steady_clock::now();
  EdgeEvent ev;
  const hal::Status st = gpio.wait_edge(5'000'000'000, ev);
  const auto waited = std::chrono::steady_clock::now() - start;
  world.join();
  ASSERT_TRUE(st.ok());
  EXPECT_EQ(ev.t_ns, 42);
  EXPECT_LT(waited, std::chrono::seconds(2));
}

// A producer thread floods a blocking consumer: every event is either
// delivered in order or dropped, and the drops are exactly the seqno gaps.
TEST(MockGpio, ConcurrentProducerConsumerKeepsSequenceAccounting) {
  const std::array<GpioLineConfig, 1> one = {GpioLineConfig{.line = 1}};
  MockGpioEdgeInput gpio(one, TimeMode::kRealTime);
  constexpr std::uint32_t kEdges = 20'000;
  std::atomic<bool> done{false};
  std::thread world([&] {
    for (std::uint32_t i = 1; i <= kEdges; ++i) {
      gpio.inject_edge(i, 1, Edge::kRising);
      if (i % 64 == 0) std::this_thread::yield();
    }
    done.store(true);
  });
  std::uint64_t delivered = 0;
  std::uint64_t gaps = 0;
  std::uint32_t last = 0;
  bool ordered = true;
  for (;;) {
    EdgeEvent ev;
    const hal::Status st = gpio.wait_edge(2'000'000, ev);
    if (st.ok()) {
      ++delivered;
      if (ev.seqno <= last) ordered = false;
      gaps += ev.seqno - last - 1;
      last = ev.seqno;
      if (static_cast<std::uint32_t>(ev.t_ns) != ev.seqno) ordered = false;
    } else if (done.load()) {
      if (!gpio.wait_edge(0, ev).ok()) break;
      ++delivered;  // one raced in after the timeout
      gaps += ev.seqno - last - 1;
      last = ev.seqno;
    }
  }
  world.join();
  EXPECT_TRUE(ordered);
  gaps += kEdges - last;  // dropped after the last delivered one
  EXPECT_EQ(delivered + gaps, kEdges);
  EXPECT_EQ(gaps, gpio.counters().events_dropped);
  EXPECT_EQ(delivered, gpio.counters().events_queued);
}

}  // namespace
}  // namespace navbox::mock
