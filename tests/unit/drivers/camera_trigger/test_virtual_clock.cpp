// VirtualClock: lock-step time only moves forward, sleeps jump ahead.
#include <gtest/gtest.h>

#include "hal/mock/clock/virtual_clock.hpp"

namespace navbox::mock {
namespace {

TEST(VirtualClock, SleepUntilFutureJumpsThere) {
  VirtualClock clock(1'000);
  EXPECT_EQ(clock.now_ns(), 1'000);
  EXPECT_TRUE(clock.sleep_until_ns(5'000).ok());
  EXPECT_EQ(clock.now_ns(), 5'000);
}

TEST(VirtualClock, SleepUntilPastReturnsAtOnce) {
  VirtualClock clock(5'000);
  EXPECT_TRUE(clock.sleep_until_ns(4'000).ok());
  EXPECT_EQ(clock.now_ns(), 5'000);
}

TEST(VirtualClock, SetAndAdvanceRefuseGoingBackwards) {
  VirtualClock clock;
  EXPECT_TRUE(clock.set_ns(100).ok());
  EXPECT_TRUE(clock.advance_ns(50).ok());
  EXPECT_EQ(clock.now_ns(), 150);
  const hal::Status back = clock.set_ns(149);
  EXPECT_EQ(back.code, hal::Errc::kInvalidArgument);
  EXPECT_EQ(clock.advance_ns(-1).code, hal::Errc::kInvalidArgument);
  EXPECT_EQ(clock.now_ns(), 150);
}

TEST(VirtualClock, PeriodicLoopDoesNotDrift) {
  VirtualClock clock;
  std::int64_t next_ns = 0;
  for (int i = 0; i < 1000; ++i) {
    next_ns += 1'000'000;
    ASSERT_TRUE(clock.sleep_until_ns(next_ns).ok());
  }
  EXPECT_EQ(clock.now_ns(), 1'000'000'000);
}

}  // namespace
}  // namespace navbox::mock
