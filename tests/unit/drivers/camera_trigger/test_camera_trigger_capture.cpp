// CameraTriggerCapture: world exposures through the mock GPIO become trigger
// events with the world's sequence numbers; every kind of bad edge is
// counted and refused; a 10x trigger storm stays bounded; no allocation.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <random>
#include <thread>
#include <vector>

#include "drivers/camera_trigger/camera_trigger_capture.hpp"
#include "hal/mock/clock/virtual_clock.hpp"
#include "hal/mock/gpio/mock_gpio_edge_input.hpp"
#include "sim/world/camera_trigger.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::drivers {
namespace {

using hal::Edge;
using hal::EdgeEvent;
using mock::EdgeDetection;
using mock::GpioLineConfig;
using mock::MockGpioEdgeInput;
using mock::TimeMode;

constexpr double kRateHz = 9.5;
constexpr std::int64_t kTickNs = 1'000'000;
const std::int64_t kPeriodNs = std::llround(1e9 / kRateHz);

const std::array<TriggerLineConfig, 1> kCamera = {
    TriggerLineConfig{.line = 5, .active_edge = Edge::kRising, .camera_rate_hz = kRateHz}};

/// CLOCK_MONOTONIC for the real-time test (the product's clock is the Linux
/// port's; this test only needs the time base of the edge timestamps).
class MonotonicTestClock final : public hal::Clock {
 public:
  [[nodiscard]] std::int64_t now_ns() const override {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
  }
  hal::Status sleep_until_ns(std::int64_t) override {
    return hal::Status::failure(hal::Errc::kUnsupported, "test clock");
  }
};

/// The simulated world's trigger, ticked at 1 kHz with a still vehicle; the
/// virtual clock follows the world.
struct WorldTrigger {
  mock::VirtualClock clock;
  sim::CameraTrigger trigger{sim::CameraTriggerOptions{
      .line = 5, .rate_hz = kRateHz, .first_trigger_ns = 20'000'000, .history_capacity = 64}};
  sim::TruthState prev;
  sim::TruthState now;
  std::optional<hal::TriggerEvent> tick() {
    prev = now;
    now.t_ns += kTickNs;
    (void)clock.set_ns(now.t_ns);
    return trigger.update(prev, now);
  }
};

EdgeEvent edge_at(std::int64_t t_ns, std::uint32_t line_seqno, Edge edge = Edge::kRising,
                  std::uint32_t line = 5) {
  EdgeEvent e;
  e.t_ns = t_ns;
  e.line = line;
  e.edge = edge;
  e.seqno = line_seqno;
  e.line_seqno = line_seqno;
  return e;
}

TEST(CameraTriggerCapture, WorldExposuresBecomeTriggerEvents) {
  const std::array<GpioLineConfig, 1> request = {GpioLineConfig{.line = 5}};
  MockGpioEdgeInput gpio(request, TimeMode::kVirtual);
  WorldTrigger world;
  CameraTriggerCapture capture(kCamera, world.clock);
  ASSERT_EQ(capture.configuration_error(), nullptr);
  std::vector<hal::TriggerEvent> truth;
  std::vector<hal::TriggerEvent> out;
  for (int i = 0; i < 10'000; ++i) {  // 10 s
    if (auto ev = world.tick()) {
      truth.push_back(*ev);
      ASSERT_TRUE(gpio.inject_exposure(*ev));
    }
    hal::TriggerEvent exposure;
    hal::Status st;
    while (true) {
      const CaptureOutcome o = capture.step(gpio, 0, exposure, st);
      if (o == CaptureOutcome::kNoEdge) break;
      ASSERT_EQ(o, CaptureOutcome::kExposure);
      out.push_back(exposure);
    }
  }
  ASSERT_EQ(truth.size(), 95U);
  ASSERT_EQ(out.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_EQ(out[i].line, truth[i].line);
    EXPECT_EQ(out[i].seq, truth[i].seq);
    EXPECT_EQ(out[i].t_ns, truth[i].t_ns);
  }
  const TriggerLineCounters* c = capture.line_counters(5);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->accepted, 95U);
  EXPECT_EQ(c->missed_exposures, 0U);
  EXPECT_EQ(c->lost_edges, 0U);
}

TEST(CameraTriggerCapture, RejectsUnconfiguredLineWrongEdgeAndTimeBackwards) {
  mock::VirtualClock clock;
  CameraTriggerCapture capture(kCamera, clock);
  hal::TriggerEvent out;
  EXPECT_EQ(capture.classify(edge_at(1'000, 1, Edge::kRising, 9), out), CaptureOutcome::kRejected);
  EXPECT_EQ(capture.rejected(TriggerRejection::kUnconfiguredLine), 1U);
  EXPECT_EQ(capture.classify(edge_at(kPeriodNs, 1), out), CaptureOutcome::kExposure);
  EXPECT_EQ(out.seq, 1U);
  EXPECT_EQ(capture.classify(edge_at(kPeriodNs + 100, 2, Edge::kFalling), out),
            CaptureOutcome::kRejected);
  EXPECT_EQ(capture.rejected(TriggerRejection::kWrongEdge), 1U);
  EXPECT_EQ(capture.classify(edge_at(kPeriodNs - 5, 3), out), CaptureOutcome::kRejected);
  EXPECT_EQ(capture.rejected(TriggerRejection::kTimeBackwards), 1U);
  EXPECT_EQ(capture.classify(edge_at(2 * kPeriodNs, 4), out), CaptureOutcome::kExposure);
  EXPECT_EQ(out.seq, 2U);
  EXPECT_EQ(capture.line_counters(5)->lost_edges, 0U);
}

TEST(CameraTriggerCapture, TooSoonAndOffScheduleEdgesAreRejected) {
  mock::VirtualClock clock;
  CameraTriggerCapture capture(kCamera, clock);
  hal::TriggerEvent out;
  const std::int64_t t0 = 1'000'000'000;
  ASSERT_EQ(capture.classify(edge_at(t0, 1), out), CaptureOutcome::kExposure);
  EXPECT_EQ(capture.classify(edge_at(t0 + kPeriodNs / 2, 2), out), CaptureOutcome::kRejected);
  EXPECT_EQ(capture.rejected(TriggerRejection::kTooSoon), 1U);
  EXPECT_EQ(capture.classify(edge_at(t0 + 3 * kPeriodNs / 2, 3), out), CaptureOutcome::kRejected);
  EXPECT_EQ(capture.rejected(TriggerRejection::kOffSchedule), 1U);
  // Within the +-10 % window of slot 2 but not on time: held until the
  // window closes, then handed on with seq by slot number.
  const std::int64_t late = t0 + 2 * kPeriodNs + kPeriodNs / 20;
  EXPECT_EQ(capture.classify(edge_at(late, 4), out), CaptureOutcome::kPending);
  EXPECT_FALSE(capture.flush(t0 + 2 * kPeriodNs + kPeriodNs / 10 - 1000, out));
  ASSERT_TRUE(capture.flush(t0 + 2 * kPeriodNs + kPeriodNs / 10 + 1000, out));
  EXPECT_EQ(out.seq, 3U);  // exposure 2 was never seen: counted as missed
  EXPECT_EQ(out.t_ns, late);
  EXPECT_EQ(capture.line_counters(5)->missed_exposures, 1U);
}

TEST(CameraTriggerCapture, LostKernelEdgesKeepSeqEqualToExposureCount) {
  const std::array<GpioLineConfig, 1> request = {GpioLineConfig{.line = 5}};
  MockGpioEdgeInput gpio(request, TimeMode::kVirtual, 4);  // tiny kernel FIFO
  WorldTrigger world;
  CameraTriggerCapture capture(kCamera, world.clock);
  std::vector<hal::TriggerEvent> out;
  auto drain = [&] {
    hal::TriggerEvent exposure;
    hal::Status st;
    for (;;) {
      const CaptureOutcome o = capture.step(gpio, 0, exposure, st);
      if (o == CaptureOutcome::kNoEdge) return;
      if (o == CaptureOutcome::kExposure) out.push_back(exposure);
    }
  };
  // The trigger thread stalls for the first 6 exposures: 2 are dropped.
  std::uint64_t injected = 0;
  while (injected < 6) {
    if (auto ev = world.tick()) {
      gpio.inject_exposure(*ev);
      ++injected;
    }
  }
  drain();
  ASSERT_EQ(out.size(), 4U);
  while (injected < 10) {
    if (auto ev = world.tick()) {
      gpio.inject_exposure(*ev);
      ++injected;
      drain();
    }
  }
  ASSERT_EQ(out.size(), 8U);
  EXPECT_EQ(out[3].seq, 4U);
  EXPECT_EQ(out[4].seq, 7U);  // exposures 5 and 6 were lost in the kernel FIFO
  EXPECT_EQ(out[7].seq, 10U);
  EXPECT_EQ(out[4].t_ns, world.trigger.truth_at(7)->t_ns);
  const TriggerLineCounters* c = capture.line_counters(5);
  EXPECT_EQ(c->lost_edges, 2U);
  EXPECT_EQ(c->missed_exposures, 2U);
  EXPECT_EQ(capture.counters().request_seqno_gaps, 2U);
}

TEST(CameraTriggerCapture, CameraPauseRelocksWithoutSkippingSeq) {
  mock::VirtualClock clock;
  CameraTriggerCapture capture(kCamera, clock);
  hal::TriggerEvent out;
  std::uint32_t n = 0;
  for (int k = 0; k < 5; ++k) {
    ASSERT_EQ(capture.classify(edge_at(k * kPeriodNs + 1, ++n), out), CaptureOutcome::kExposure);
  }
  // Camera stopped for 3 s, restarted with another phase.
  const std::int64_t restart = 4 * kPeriodNs + 3'000'000'000 + kPeriodNs / 3;
  ASSERT_EQ(capture.classify(edge_at(restart, ++n), out), CaptureOutcome::kExposure);
  EXPECT_EQ(out.seq, 6U);
  ASSERT_EQ(capture.classify(edge_at(restart + kPeriodNs, ++n), out), CaptureOutcome::kExposure);
  EXPECT_EQ(out.seq, 7U);
  EXPECT_EQ(capture.line_counters(5)->relocks, 1U);
}

TEST(CameraTriggerCapture, TracksSlowClockDriftBetweenCameraAndBox) {
  mock::VirtualClock clock;
  CameraTriggerCapture capture(kCamera, clock);
  hal::TriggerEvent out;
  // Camera clock 200 ppm fast; 2000 exposures (3.5 min): 42 ms of drift,
  // four times the acceptance half-window.
  const double period = static_cast<double>(kPeriodNs) * (1.0 - 200e-6);
  for (std::uint32_t k = 0; k < 2000; ++k) {
    const auto t = static_cast<std::int64_t>(std::llround(k * period)) + 1;
    ASSERT_EQ(capture.classify(edge_at(t, k + 1), out), CaptureOutcome::kExposure) << k;
    ASSERT_EQ(out.seq, k + 1U);
  }
}

// Spurious edges at 10x the camera rate (random phase, 50 us pulses, both
// polarities reach the driver) on top of the real exposures.
TEST(CameraTriggerCapture, TenfoldTriggerStormIsBoundedAndKeepsSeq) {
  const std::array<GpioLineConfig, 1> request = {
      GpioLineConfig{.line = 5, .detection = EdgeDetection::kBoth}};
  MockGpioEdgeInput gpio(request, TimeMode::kVirtual);
  WorldTrigger world;
  CameraTriggerCapture capture(kCamera, world.clock);
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> glitch_gap_s(10.0 * kRateHz);
  std::vector<hal::TriggerEvent> truth;
  std::vector<hal::TriggerEvent> out;
  std::int64_t next_glitch_ns = -1;
  std::uint64_t glitches = 0;
  for (int i = 0; i < 20'000; ++i) {  // 20 s
    const auto ev = world.tick();
    // Edges reach the kernel in time order: glitches before the exposure first.
    auto glitches_until = [&](std::int64_t t_ns) {
      while (next_glitch_ns >= 0 && next_glitch_ns <= t_ns) {
        gpio.inject_glitch(next_glitch_ns, 5, 50'000);
        ++glitches;
        next_glitch_ns += std::llround(glitch_gap_s(rng) * 1e9) + 1;
      }
    };
    if (ev) {
      glitches_until(ev->t_ns - 1);
      truth.push_back(*ev);
      gpio.inject_exposure(*ev);
      gpio.inject_edge(ev->t_ns + 200'000, 5, Edge::kFalling);            // end of the strobe
      if (next_glitch_ns < 0) next_glitch_ns = ev->t_ns + kPeriodNs / 7;  // storm after lock
    }
    glitches_until(world.now.t_ns);
    hal::TriggerEvent exposure;
    hal::Status st;
    for (;;) {
      const CaptureOutcome o = capture.step(gpio, 0, exposure, st);
      if (o == CaptureOutcome::kNoEdge) break;
      ASSERT_NE(o, CaptureOutcome::kDeviceError);
      if (o == CaptureOutcome::kExposure) out.push_back(exposure);
    }
  }
  hal::TriggerEvent last;
  if (capture.flush(world.now.t_ns + kPeriodNs, last)) out.push_back(last);
  ASSERT_EQ(gpio.counters().events_dropped, 0U);
  ASSERT_GT(glitches, 1500U);  // ~95 Hz over ~20 s
  // Bounded: one output per exposure, never two closer than (1 - 2 tolerance)
  // periods.
  EXPECT_EQ(out.size(), truth.size());
  for (std::size_t i = 1; i < out.size(); ++i) {
    EXPECT_GT(out[i].seq, out[i - 1].seq);
    EXPECT_GE(out[i].t_ns - out[i - 1].t_ns, kPeriodNs * 8 / 10);
  }
  // Every output names the exposure it belongs to (the companion's image
  // counter); it is the real edge, or a glitch within the on-time band
  // (0.5 % of the period) that came just before it.
  std::size_t exact = 0;
  for (const auto& e : out) {
    ASSERT_GE(e.seq, 1U);
    ASSERT_LE(e.seq, truth.size());
    const auto& t = truth[e.seq - 1];
    EXPECT_LE(std::llabs(e.t_ns - t.t_ns), kPeriodNs / 200 + 1) << e.seq;
    if (e.t_ns == t.t_ns) ++exact;
  }
  EXPECT_GE(exact, out.size() * 9 / 10);
  const TriggerLineCounters* c = capture.line_counters(5);
  const std::uint64_t rejected =
      (*c)[TriggerRejection::kTooSoon] + (*c)[TriggerRejection::kOffSchedule] +
      (*c)[TriggerRejection::kWrongEdge] + (*c)[TriggerRejection::kSuperseded];
  EXPECT_GT((*c)[TriggerRejection::kTooSoon], glitches / 2);
  EXPECT_GT((*c)[TriggerRejection::kSuperseded], 0U);
  EXPECT_EQ((*c)[TriggerRejection::kTimeBackwards], 0U);
  EXPECT_EQ(c->accepted + rejected, gpio.counters().events_queued);
  EXPECT_EQ(c->accepted, out.size());
}

// Two cameras on two lines of one request, different rates and polarities:
// independent sequences; request-wide seqno gaps are counted once.
TEST(CameraTriggerCapture, TwoCamerasOnOneRequest) {
  const std::array<GpioLineConfig, 2> request = {
      GpioLineConfig{.line = 5, .detection = EdgeDetection::kBoth},
      GpioLineConfig{.line = 6, .detection = EdgeDetection::kBoth}};
  MockGpioEdgeInput gpio(request, TimeMode::kVirtual);
  const std::array<TriggerLineConfig, 2> cameras = {
      TriggerLineConfig{.line = 5, .active_edge = Edge::kRising, .camera_rate_hz = 10.0},
      TriggerLineConfig{.line = 6, .active_edge = Edge::kFalling, .camera_rate_hz = 25.0}};
  mock::VirtualClock clock;
  CameraTriggerCapture capture(cameras, clock);
  ASSERT_EQ(capture.configuration_error(), nullptr);
  std::vector<hal::TriggerEvent> line5;
  std::vector<hal::TriggerEvent> line6;
  for (std::int64_t t = 1'000'000; t <= 1'000'000'000; t += 1'000'000) {
    (void)clock.set_ns(t);
    if (t % 100'000'000 == 0) gpio.inject_glitch(t, 5, 100'000, Edge::kRising);
    if (t % 40'000'000 == 0) gpio.inject_glitch(t, 6, 100'000, Edge::kFalling);
    hal::TriggerEvent e;
    hal::Status st;
    for (CaptureOutcome o; (o = capture.step(gpio, 0, e, st)) != CaptureOutcome::kNoEdge;) {
      if (o != CaptureOutcome::kExposure) continue;
      (e.line == 5 ? line5 : line6).push_back(e);
    }
  }
  ASSERT_EQ(line5.size(), 10U);
  ASSERT_EQ(line6.size(), 25U);
  for (std::size_t i = 0; i < line5.size(); ++i) {
    EXPECT_EQ(line5[i].seq, i + 1);
    EXPECT_EQ(line5[i].t_ns, std::int64_t(i + 1) * 100'000'000);
  }
  for (std::size_t i = 0; i < line6.size(); ++i) {
    EXPECT_EQ(line6[i].seq, i + 1);
    EXPECT_EQ(line6[i].t_ns, std::int64_t(i + 1) * 40'000'000);
  }
  // The other polarity of each pulse is refused on each line.
  EXPECT_EQ(capture.line_counters(5)->rejected[std::size_t(TriggerRejection::kWrongEdge)], 10U);
  EXPECT_EQ(capture.line_counters(6)->rejected[std::size_t(TriggerRejection::kWrongEdge)], 25U);
  EXPECT_EQ(capture.counters().request_seqno_gaps, 0U);
  EXPECT_STREQ(trigger_rejection_name(TriggerRejection::kTooSoon), "too_soon");
}

TEST(CameraTriggerCapture, DeviceErrorsAreCounted) {
  const std::array<GpioLineConfig, 1> request = {GpioLineConfig{.line = 5}};
  MockGpioEdgeInput gpio(request, TimeMode::kVirtual);
  mock::VirtualClock clock;
  CameraTriggerCapture capture(kCamera, clock);
  ASSERT_TRUE(gpio.inject_malformed_record());
  hal::TriggerEvent exposure;
  hal::Status st;
  EXPECT_EQ(capture.step(gpio, 0, exposure, st), CaptureOutcome::kDeviceError);
  EXPECT_EQ(st.code, hal::Errc::kMalformed);
  EXPECT_EQ(capture.counters().malformed_records, 1U);
  EXPECT_EQ(capture.counters().device_errors, 1U);
  EXPECT_EQ(capture.step(gpio, 0, exposure, st), CaptureOutcome::kNoEdge);
}

TEST(CameraTriggerCapture, InvalidConfigurationsAreNamed) {
  mock::VirtualClock clock;
  EXPECT_NE(CameraTriggerCapture(std::span<const TriggerLineConfig>{}, clock).configuration_error(),
            nullptr);
  const std::array<TriggerLineConfig, 2> twice = {TriggerLineConfig{.line = 1},
                                                  TriggerLineConfig{.line = 1}};
  EXPECT_NE(CameraTriggerCapture(twice, clock).configuration_error(), nullptr);
  const std::array<TriggerLineConfig, 1> no_rate = {
      TriggerLineConfig{.line = 1, .camera_rate_hz = std::nan("")}};
  CameraTriggerCapture bad_rate(no_rate, clock);
  EXPECT_NE(bad_rate.configuration_error(), nullptr);
  hal::TriggerEvent out;
  EXPECT_EQ(bad_rate.classify(edge_at(1, 1, Edge::kRising, 1), out), CaptureOutcome::kRejected);
  EXPECT_NE(CameraTriggerCapture(kCamera, clock, CameraTriggerOptions{.tolerance = 0.5})
                .configuration_error(),
            nullptr);
}

TEST(CameraTriggerCapture, NoAllocationPerEvent) {
  const std::array<GpioLineConfig, 1> request = {
      GpioLineConfig{.line = 5, .detection = EdgeDetection::kBoth}};
  MockGpioEdgeInput gpio(request, TimeMode::kVirtual);
  mock::VirtualClock clock;
  CameraTriggerCapture capture(kCamera, clock);
  std::uint64_t exposures = 0;
  std::uint64_t steps = 0;
  executive::AllocationScope scope;
  for (std::int64_t k = 0; k < 10'000; ++k) {
    const std::int64_t t = 1'000 + k * kPeriodNs;
    (void)clock.set_ns(t);
    gpio.inject_edge(t, 5, Edge::kRising);
    gpio.inject_glitch(t + kPeriodNs / 3, 5, 10'000);
    hal::TriggerEvent exposure;
    hal::Status st;
    CaptureOutcome o;
    while ((o = capture.step(gpio, 0, exposure, st)) != CaptureOutcome::kNoEdge) {
      ++steps;
      if (o == CaptureOutcome::kExposure) ++exposures;
    }
  }
  const std::size_t allocations = scope.allocations();
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(exposures, 10'000U);
  EXPECT_EQ(steps, 30'000U);
}

// Real time: a world thread raises exposures at 100 Hz on the monotonic
// clock (stamped on the camera's schedule, as the kernel stamps the hardware
// edge); the trigger thread blocks in step() and sees each one once. The
// last edge is 2 ms off schedule: it is handed on when its window closes on
// the real clock, with no further edge to close it.
TEST(CameraTriggerCapture, RealTimeCaptureThread) {
  const std::array<GpioLineConfig, 1> request = {GpioLineConfig{.line = 5}};
  MockGpioEdgeInput gpio(request, TimeMode::kRealTime);
  const std::array<TriggerLineConfig, 1> fast = {
      TriggerLineConfig{.line = 5, .camera_rate_hz = 100.0}};
  MonotonicTestClock clock;
  CameraTriggerCapture capture(fast, clock, CameraTriggerOptions{.tolerance = 0.3});
  constexpr int kExposures = 21;
  constexpr std::int64_t kT = 10'000'000;
  const std::int64_t t0 = clock.now_ns() + 5'000'000;
  std::thread world([&] {
    for (int k = 0; k < kExposures; ++k) {
      const std::int64_t t = t0 + k * kT + (k == kExposures - 1 ? 2'000'000 : 0);
      while (clock.now_ns() < t) std::this_thread::sleep_for(std::chrono::microseconds(200));
      gpio.inject_edge(t, 5, Edge::kRising);
    }
  });
  std::vector<hal::TriggerEvent> out;
  for (int tries = 0; tries < 200 && out.size() < std::size_t(kExposures); ++tries) {
    hal::TriggerEvent exposure;
    hal::Status st;
    if (capture.step(gpio, 100'000'000, exposure, st) == CaptureOutcome::kExposure) {
      out.push_back(exposure);
    }
  }
  const std::int64_t done_ns = clock.now_ns();
  world.join();
  ASSERT_EQ(out.size(), std::size_t(kExposures));
  for (int k = 0; k < kExposures; ++k) EXPECT_EQ(out[std::size_t(k)].seq, std::uint64_t(k + 1));
  const std::int64_t last_window_end = t0 + (kExposures - 1) * kT + 3 * kT / 10;
  EXPECT_EQ(out.back().t_ns, t0 + (kExposures - 1) * kT + 2'000'000);
  EXPECT_GT(done_ns, last_window_end);  // held until its window closed
  EXPECT_LT(done_ns, last_window_end + 500'000'000);
}

}  // namespace
}  // namespace navbox::drivers
