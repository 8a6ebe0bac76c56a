// SpscRing and Seqlock under two real threads hammering each other for about
// 0.3 s: FIFO order, no loss while not full, counted drops when full, no torn
// seqlock reads (a checksum inside the payload), no allocation on the hot
// operations.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

#include "rt_core/estimation/direct_state.hpp"
#include "rt_core/executive/seqlock.hpp"
#include "rt_core/executive/spsc_ring.hpp"
#include "rt_core/executive/allocation_counter.hpp"

// The imu thread's payload: Eigen members are not trivially copyable, but a
// fixed-size Eigen object is its bytes, so it is opted in.
template <>
struct navbox::executive::SeqlockPayload<navbox::estimation::DirectState<double>> : std::true_type {};

namespace {

using navbox::executive::Seqlock;
using navbox::executive::SpscRing;
using Clock = std::chrono::steady_clock;

constexpr auto kHammer = std::chrono::milliseconds(150);

struct Message {
  std::uint64_t seq = 0;
  std::array<std::uint64_t, 5> payload{};
};

Message make_message(std::uint64_t seq) {
  Message m;
  m.seq = seq;
  for (std::size_t i = 0; i < m.payload.size(); ++i) m.payload[i] = seq * 0x9E3779B97F4A7C15ULL + i;
  return m;
}

TEST(ExecutiveSpscRing, SingleThreadFifoFullAndEmpty) {
  SpscRing<Message, 8> ring;
  Message out;
  EXPECT_FALSE(ring.try_pop(out));
  for (std::uint64_t i = 0; i < 8; ++i) EXPECT_TRUE(ring.try_push(make_message(i)));
  EXPECT_FALSE(ring.try_push(make_message(99))) << "full ring must refuse";
  EXPECT_EQ(ring.size_approx(), 8u);
  for (std::uint64_t i = 0; i < 8; ++i) {
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out.seq, i);
  }
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_EQ(ring.size_approx(), 0u);
}

// The producer retries until the consumer makes room: nothing may be lost or
// reordered; every item must arrive intact.
TEST(ExecutiveSpscRing, TwoThreadsNoLossWhenProducerWaits) {
  static SpscRing<Message, 64> ring;
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> produced{0};
  std::thread producer([&] {
    std::uint64_t seq = 0;
    while (!stop.load(std::memory_order_relaxed)) {
      if (ring.try_push(make_message(seq))) ++seq;
    }
    produced.store(seq);
  });
  std::uint64_t expected = 0;
  std::uint64_t bad = 0;
  // At least kHammer, longer (up to 1 s) on a loaded machine until 5000 items crossed.
  const auto start = Clock::now();
  Message m;
  auto drain = [&] {
    while (ring.try_pop(m)) {
      if (m.seq != expected || m.payload[4] != make_message(expected).payload[4]) ++bad;
      expected = m.seq + 1;
    }
  };
  while (Clock::now() < start + kHammer || (expected < 5000 && Clock::now() < start + std::chrono::seconds(1))) drain();
  stop.store(true);
  producer.join();
  drain();
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(expected, produced.load());
  EXPECT_GT(expected, 100u);
}

// The producer never waits: it counts the refused pushes. Every item either
// arrived (in order) or was counted as a drop.
TEST(ExecutiveSpscRing, TwoThreadsDropsAreCountedWhenFull) {
  static SpscRing<Message, 16> ring;
  std::atomic<bool> stop{false};
  std::uint64_t attempts = 0;
  std::uint64_t drops = 0;
  std::thread producer([&] {
    while (!stop.load(std::memory_order_relaxed)) {
      if (!ring.try_push(make_message(attempts))) ++drops;
      ++attempts;
    }
  });
  std::uint64_t received = 0;
  std::uint64_t last = 0;
  std::atomic<std::uint64_t> sink{0};
  bool ordered = true;
  Message m;
  const auto until = Clock::now() + kHammer;
  while (Clock::now() < until) {
    if (ring.try_pop(m)) {
      if (received > 0 && m.seq <= last) ordered = false;
      last = m.seq;
      ++received;
    }
    for (int spin = 0; spin < 200; ++spin) sink.fetch_add(1, std::memory_order_relaxed);  // a slow consumer
  }
  stop.store(true);
  producer.join();
  while (ring.try_pop(m)) {
    if (received > 0 && m.seq <= last) ordered = false;
    last = m.seq;
    ++received;
  }
  EXPECT_TRUE(ordered);
  EXPECT_GT(drops, 0u) << "a slow consumer must make the ring overflow";
  EXPECT_EQ(received + drops, attempts);
}

struct Checked {
  std::uint64_t version = 0;
  std::array<double, 13> values{};
  std::uint64_t checksum = 0;
};

Checked make_checked(std::uint64_t version) {
  Checked c;
  c.version = version;
  std::uint64_t sum = version;
  for (std::size_t i = 0; i < c.values.size(); ++i) {
    c.values[i] = static_cast<double>(version) * 0.5 + static_cast<double>(i);
    sum = sum * 31 + static_cast<std::uint64_t>(c.values[i]);
  }
  c.checksum = sum;
  return c;
}

bool consistent(const Checked& c) { return make_checked(c.version).checksum == c.checksum && c.values[12] == make_checked(c.version).values[12]; }

TEST(ExecutiveSeqlock, SingleThreadRoundTrip) {
  Seqlock<Checked> lock;
  Checked out;
  ASSERT_TRUE(lock.try_read(out));
  EXPECT_EQ(out.version, 0u);
  lock.write(make_checked(7));
  lock.read(out);
  EXPECT_EQ(out.version, 7u);
  EXPECT_TRUE(consistent(out));
  EXPECT_EQ(lock.version(), 2u);  // constructor's write + one
}

// One writer, two readers, no pause anywhere: every accepted copy has a valid
// checksum and versions never go backwards for a reader.
TEST(ExecutiveSeqlock, TwoThreadsNoTornReads) {
  static Seqlock<Checked> lock(make_checked(0));  // the initial value is consistent too
  std::atomic<bool> stop{false};
  std::uint64_t written = 0;
  std::thread writer([&] {
    while (!stop.load(std::memory_order_relaxed)) lock.write(make_checked(++written));
  });
  std::atomic<std::uint64_t> torn{0};
  std::atomic<std::uint64_t> backwards{0};
  std::atomic<std::uint64_t> accepted{0};
  std::atomic<std::uint64_t> refused{0};
  auto reader = [&] {
    std::uint64_t last = 0;
    Checked c;
    const auto until = Clock::now() + kHammer;
    while (Clock::now() < until) {
      if (!lock.try_read(c, 4)) {
        refused.fetch_add(1);
        continue;
      }
      accepted.fetch_add(1);
      if (!consistent(c)) torn.fetch_add(1);
      if (c.version < last) backwards.fetch_add(1);
      last = c.version;
    }
  };
  std::thread second_reader(reader);
  reader();
  second_reader.join();
  stop.store(true);
  writer.join();
  EXPECT_EQ(torn.load(), 0u);
  EXPECT_EQ(backwards.load(), 0u);
  EXPECT_GT(accepted.load(), 100u);
  EXPECT_GT(written, 100u);
  std::printf("seqlock: %llu writes, %llu accepted reads, %llu refused after 4 attempts\n",
              static_cast<unsigned long long>(written), static_cast<unsigned long long>(accepted.load()),
              static_cast<unsigned long long>(refused.load()));
}

// A read that gives up leaves the caller's previous copy untouched.
TEST(ExecutiveSeqlock, BoundedReadGivesUpWithoutTouchingOutput) {
  Seqlock<Checked> lock(make_checked(3));
  Checked out = make_checked(1);
  EXPECT_FALSE(lock.try_read(out, 0)) << "zero attempts cannot succeed";
  EXPECT_EQ(out.version, 1u);
}

TEST(ExecutiveSeqlock, CarriesTheDirectState) {
  navbox::estimation::DirectState<double> x;
  x.p_nav_body_m << 1.0, 2.0, 3.0;
  x.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  x.gyro_bias_radps << 1e-3, -2e-3, 3e-3;
  Seqlock<navbox::estimation::DirectState<double>> lock(x);
  navbox::estimation::DirectState<double> y;
  ASSERT_TRUE(lock.try_read(y));
  EXPECT_EQ(y.p_nav_body_m, x.p_nav_body_m);
  EXPECT_EQ(y.q_nav_body.coeffs(), x.q_nav_body.coeffs());
  EXPECT_EQ(y.gyro_bias_radps, x.gyro_bias_radps);
}

TEST(ExecutiveHotPaths, RingAndSeqlockDoNotAllocate) {
  auto ring = std::make_unique<SpscRing<Message, 32>>();
  auto lock = std::make_unique<Seqlock<Checked>>();
  Message m = make_message(1);
  Checked c = make_checked(2);
  bool ok = true;
  navbox::executive::AllocationScope scope;
  for (int i = 0; i < 100; ++i) {
    ok = ring->try_push(m) && ok;
    ok = ring->try_pop(m) && ok;
    lock->write(c);
    ok = lock->try_read(c) && ok;
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(ok);
}

}  // namespace
