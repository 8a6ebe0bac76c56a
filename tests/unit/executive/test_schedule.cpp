// PeriodicTimer release schedule and overrun skipping, and Watchdog timeouts
// and re-arming, both in virtual time (FakeClock); neither allocates.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <memory>

#include "rt_core/executive/deadline_monitor.hpp"
#include "rt_core/executive/periodic_timer.hpp"
#include "rt_core/executive/watchdog.hpp"
#include "rt_core/executive/allocation_counter.hpp"
#include "tests/unit/executive/fake_clock.hpp"

namespace {

using navbox::executive::PeriodicTimer;
using navbox::executive::Release;
using navbox::executive::Watchdog;
using navbox::executive::WatchdogEvent;
using navbox::executive::WatchdogEventKind;
using navbox::test::FakeClock;

constexpr std::int64_t kMs = 1'000'000;

TEST(ExecutivePeriodicTimer, AbsoluteScheduleDoesNotDrift) {
  FakeClock clock(5 * kMs);
  clock.wake_latency_ns = 30'000;  // every wake-up 30 µs late
  PeriodicTimer timer(clock, kMs);
  timer.start();
  Release r;
  for (std::uint64_t k = 0; k < 1000; ++k) {
    ASSERT_TRUE(timer.wait_next(r).ok());
    EXPECT_EQ(r.index, k);
    EXPECT_EQ(r.release_ns, 6 * kMs + static_cast<std::int64_t>(k) * kMs);
    EXPECT_EQ(r.wake_ns - r.release_ns, 30'000);
    EXPECT_EQ(r.skipped, 0u);
    clock.work(200'000);
  }
  EXPECT_EQ(timer.skipped_total(), 0u);
}

TEST(ExecutivePeriodicTimer, OverrunSkipsMissedPeriodsWithoutBurst) {
  FakeClock clock(0);
  PeriodicTimer timer(clock, kMs);
  timer.start(kMs);
  navbox::executive::DeadlineMonitor monitor({.period_ns = kMs, .late_threshold_ns = 100'000});
  Release r;
  ASSERT_TRUE(timer.wait_next(r).ok());  // release 0 at 1 ms
  EXPECT_EQ(r.release_ns, kMs);
  monitor.on_wakeup(r.release_ns, r.wake_ns);
  clock.work(3 * kMs + 500'000);  // step ends at 4.5 ms: releases at 2, 3, 4 ms are past
  EXPECT_TRUE(monitor.on_step_end(r.release_ns, clock.now_ns()));
  ASSERT_TRUE(timer.wait_next(r).ok());
  EXPECT_EQ(r.skipped, 3u);
  EXPECT_EQ(r.index, 4u);
  EXPECT_EQ(r.release_ns, 5 * kMs) << "sleeps to the next future release, keeps the phase";
  EXPECT_EQ(r.wake_ns, 5 * kMs);
  monitor.on_skipped(r.skipped);
  // next step short: back on schedule, one release per period
  clock.work(100'000);
  ASSERT_TRUE(timer.wait_next(r).ok());
  EXPECT_EQ(r.release_ns, 6 * kMs);
  EXPECT_EQ(r.skipped, 0u);
  EXPECT_EQ(timer.skipped_total(), 3u);
  EXPECT_EQ(monitor.local().skipped_periods, 3u);
  EXPECT_EQ(monitor.local().overruns, 1u);
  EXPECT_EQ(monitor.local().max_lateness_ns, 2 * kMs + 500'000);
}

TEST(ExecutivePeriodicTimer, EndingExactlyOnTheNextReleaseIsNotAnOverrun) {
  FakeClock clock(0);
  PeriodicTimer timer(clock, kMs);
  timer.start(kMs);
  Release r;
  ASSERT_TRUE(timer.wait_next(r).ok());
  clock.work(kMs);  // ends at 2 ms, exactly the next release
  ASSERT_TRUE(timer.wait_next(r).ok());
  EXPECT_EQ(r.skipped, 0u);
  EXPECT_EQ(r.release_ns, 2 * kMs);
}

TEST(ExecutivePeriodicTimer, ErrorsAreReported) {
  FakeClock clock(0);
  PeriodicTimer not_started(clock, kMs);
  Release r;
  EXPECT_EQ(not_started.wait_next(r).code, navbox::hal::Errc::kInvalidArgument);
  PeriodicTimer bad_period(clock, 0);
  bad_period.start(0);
  EXPECT_EQ(bad_period.wait_next(r).code, navbox::hal::Errc::kInvalidArgument);
  PeriodicTimer timer(clock, kMs);
  timer.start(kMs);
  clock.fail_next_sleep = true;
  const auto st = timer.wait_next(r);
  EXPECT_EQ(st.code, navbox::hal::Errc::kIo);
  EXPECT_EQ(st.sys_errno, 4);
  ASSERT_TRUE(timer.wait_next(r).ok()) << "a failed sleep does not consume the release";
  EXPECT_EQ(r.release_ns, kMs);
}

TEST(ExecutiveWatchdog, SilentOnceThenRecoveredAndRearmed) {
  Watchdog<4> dog;
  const int imu = dog.add_source("imu", 5 * kMs, 0);
  const int filter = dog.add_source("filter", 20 * kMs, 0);
  ASSERT_EQ(imu, 0);
  ASSERT_EQ(filter, 1);
  std::array<WatchdogEvent, 4> ev{};
  std::int64_t t = 0;
  // both beat every ms for 50 ms: no event
  for (; t < 50 * kMs; t += kMs) {
    dog.heartbeat(imu);
    dog.heartbeat(filter);
    EXPECT_EQ(dog.check(t, ev), 0u);
  }
  // imu goes silent; filter keeps beating
  std::size_t silent_events = 0;
  std::int64_t silence_reported_at = 0;
  for (; t < 70 * kMs; t += kMs) {
    dog.heartbeat(filter);
    const std::size_t n = dog.check(t, ev);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(ev[i].source, imu);
      EXPECT_EQ(ev[i].kind, WatchdogEventKind::kSilent);
      EXPECT_GE(ev[i].silent_for_ns, 5 * kMs);
      EXPECT_LT(ev[i].silent_for_ns, 6 * kMs);
      silence_reported_at = ev[i].at_ns;
      ++silent_events;
    }
  }
  EXPECT_EQ(silent_events, 1u) << "a silence is reported once, not every check";
  EXPECT_EQ(silence_reported_at, 54 * kMs);  // last beat seen at 49 ms
  EXPECT_TRUE(dog.silent(0));
  // imu comes back
  dog.heartbeat(imu);
  ASSERT_EQ(dog.check(t, ev), 1u);
  EXPECT_EQ(ev[0].kind, WatchdogEventKind::kRecovered);
  EXPECT_EQ(ev[0].silent_for_ns, t - 49 * kMs);
  EXPECT_FALSE(dog.silent(0));
  // re-armed: silent again after a new timeout
  t += kMs;
  std::size_t n = 0;
  for (int i = 0; i < 10 && n == 0; ++i, t += kMs) {
    dog.heartbeat(filter);
    n = dog.check(t, ev);
  }
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(ev[0].kind, WatchdogEventKind::kSilent);
  EXPECT_EQ(ev[0].source, imu);
}

TEST(ExecutiveWatchdog, BadInputIsRejectedAndCounted) {
  Watchdog<1> dog;
  EXPECT_EQ(dog.add_source("bad", 0, 0), Watchdog<1>::kNoSource);
  EXPECT_EQ(dog.add_source("imu", kMs, 0), 0);
  EXPECT_EQ(dog.add_source("full", kMs, 0), Watchdog<1>::kNoSource);
  dog.heartbeat(3);
  dog.heartbeat(-1);
  EXPECT_EQ(dog.rejected_heartbeats(), 2u);
  std::array<WatchdogEvent, 0> none{};
  EXPECT_EQ(dog.check(10 * kMs, none), 0u) << "no room: nothing reported";
  EXPECT_FALSE(dog.silent(0)) << "and the state is kept for the next check";
  std::array<WatchdogEvent, 1> one{};
  EXPECT_EQ(dog.check(10 * kMs, one), 1u);
  EXPECT_STREQ(dog.name(0), "imu");
}

TEST(ExecutiveHotPaths, TimerAndWatchdogDoNotAllocate) {
  auto clock = std::make_unique<FakeClock>(0);
  auto timer = std::make_unique<PeriodicTimer>(*clock, kMs);
  auto dog = std::make_unique<Watchdog<8>>();
  const int id = dog->add_source("imu", 3 * kMs, 0);
  timer->start();
  std::array<WatchdogEvent, 8> ev{};
  Release r;
  bool ok = true;
  std::size_t events = 0;
  navbox::executive::AllocationScope scope;
  for (int i = 0; i < 200; ++i) {
    ok = timer->wait_next(r).ok() && ok;
    if (i < 100) dog->heartbeat(id);
    events += dog->check(clock->now_ns(), ev);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(ok);
  EXPECT_EQ(events, 1u);
}

}  // namespace
