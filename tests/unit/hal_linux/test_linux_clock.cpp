// LinuxClock: monotonic, absolute sleeps reach their target, EINTR resumes
// the sleep, no allocation.
#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <thread>

#include "hal/linux/linux_clock.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::hal::linux_port {
namespace {

TEST(HalLinuxClock, MonotonicAndSleepReachesTarget) {
  LinuxClock clock;
  const std::int64_t t0 = clock.now_ns();
  const std::int64_t target = t0 + 2'000'000;
  ASSERT_TRUE(clock.sleep_until_ns(target).ok());
  const std::int64_t t1 = clock.now_ns();
  EXPECT_GE(t1, target);
  EXPECT_LT(t1 - target, 50'000'000) << "woke far too late";
}

TEST(HalLinuxClock, PastTargetReturnsAtOnce) {
  LinuxClock clock;
  const std::int64_t t0 = clock.now_ns();
  ASSERT_TRUE(clock.sleep_until_ns(t0 - 1'000'000).ok());
  ASSERT_TRUE(clock.sleep_until_ns(-5).ok());
  EXPECT_LT(clock.now_ns() - t0, 5'000'000);
}

void ignore_signal(int) {}

TEST(HalLinuxClock, SignalsDoNotShortenTheSleep) {
  struct sigaction sa {};
  sa.sa_handler = &ignore_signal;  // no SA_RESTART: clock_nanosleep returns EINTR
  struct sigaction old {};
  ASSERT_EQ(sigaction(SIGUSR1, &sa, &old), 0);

  LinuxClock clock;
  const pthread_t sleeper = pthread_self();
  std::atomic<bool> done{false};
  std::thread interrupter([&] {
    while (!done.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(3));
      if (!done.load()) pthread_kill(sleeper, SIGUSR1);
    }
  });
  const std::int64_t target = clock.now_ns() + 40'000'000;
  const Status s = clock.sleep_until_ns(target);
  const std::int64_t woke = clock.now_ns();
  done = true;
  interrupter.join();
  sigaction(SIGUSR1, &old, nullptr);
  ASSERT_TRUE(s.ok());
  EXPECT_GE(woke, target);
  EXPECT_GE(clock.interrupted_sleeps(), 1u);
}

TEST(HalLinuxClock, NoAllocation) {
  LinuxClock clock;
  executive::AllocationScope scope;
  const std::int64_t t = clock.now_ns();
  const Status s = clock.sleep_until_ns(t + 100'000);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(s.ok());
}

}  // namespace
}  // namespace navbox::hal::linux_port
