// MockCanBus: delivery to the other endpoints, acceptance filters as the
// kernel applies them, bounded RX queues, error states, bus-off and
// recovery, lost frames, disconnects, and blocking receives in real time.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "hal/mock/can/mock_can_bus.hpp"

namespace navbox::mock {
namespace {

using hal::CanFilter;
using hal::CanFrame;
using hal::CanState;
using hal::Errc;

CanFrame frame(std::uint32_t id, std::uint8_t first_byte = 0, bool extended = false) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.dlc = 1;
  f.data[0] = first_byte;
  return f;
}

TEST(MockCanBus, FramesReachTheOtherEndpointsNotTheSender) {
  MockCanBus bus(3);
  ASSERT_EQ(bus.configuration_error(), nullptr);
  ASSERT_TRUE(bus.endpoint(0).send(frame(0x123, 9), 0).ok());
  CanFrame got;
  for (std::size_t i : {1U, 2U}) {
    ASSERT_TRUE(bus.endpoint(i).receive(got, 0).ok());
    EXPECT_EQ(got.id, 0x123U);
    EXPECT_EQ(got.data[0], 9);
  }
  EXPECT_EQ(bus.endpoint(0).receive(got, 0).code, Errc::kTimeout);
  EXPECT_EQ(bus.counters(0).sent, 1U);
  EXPECT_EQ(bus.counters(1).received, 1U);
}

TEST(MockCanBus, AcceptanceFiltersLikeTheKernel) {
  MockCanBus bus(2);
  const std::array<CanFilter, 2> filters = {CanFilter{.id = 0x100, .mask = 0x7C0},
                                            CanFilter{.id = 0x105, .mask = 0x7FF}};
  ASSERT_TRUE(bus.endpoint(1).set_filters(filters).ok());
  for (std::uint32_t id : {0x0FFU, 0x100U, 0x105U, 0x13FU, 0x140U}) {
    ASSERT_TRUE(bus.endpoint(0).send(frame(id), 0).ok());
  }
  ASSERT_TRUE(bus.endpoint(0).send(frame(0x100, 0, true), 0).ok());  // extended: other kind
  std::vector<std::uint32_t> ids;
  CanFrame got;
  while (bus.endpoint(1).receive(got, 0).ok()) ids.push_back(got.id);
  // 0x105 matches both filters and is delivered once.
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{0x100, 0x105, 0x13F}));
  EXPECT_EQ(bus.counters(1).filtered_out, 3U);

  std::array<CanFilter, hal::CanBus::kMaxFilters + 1> too_many{};
  EXPECT_EQ(bus.endpoint(1).set_filters(too_many).code, Errc::kInvalidArgument);
  ASSERT_TRUE(bus.endpoint(1).set_filters({}).ok());  // empty: accept all
  ASSERT_TRUE(bus.endpoint(0).send(frame(0x7FF), 0).ok());
  EXPECT_TRUE(bus.endpoint(1).receive(got, 0).ok());
}

TEST(MockCanBus, RefusesInvalidFrames) {
  MockCanBus bus(2);
  CanFrame f = frame(0x800);  // not an 11-bit id
  EXPECT_EQ(bus.endpoint(0).send(f, 0).code, Errc::kInvalidArgument);
  f = frame(0x100);
  f.dlc = 9;
  EXPECT_EQ(bus.endpoint(0).send(f, 0).code, Errc::kInvalidArgument);
  EXPECT_TRUE(bus.endpoint(0).send(frame(0x1FFF'FFFF, 0, true), 0).ok());
}

TEST(MockCanBus, BoundedRxQueueCountsOverflow) {
  MockCanBus bus(2, MockCanBusOptions{.rx_queue_depth = 4});
  for (std::uint8_t i = 0; i < 6; ++i) ASSERT_TRUE(bus.endpoint(0).send(frame(0x10, i), 0).ok());
  EXPECT_EQ(bus.endpoint(1).status().rx_overflows, 2U);
  CanFrame got;
  for (std::uint8_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(bus.endpoint(1).receive(got, 0).ok());
    EXPECT_EQ(got.data[0], i);  // the oldest are kept
  }
  EXPECT_EQ(bus.endpoint(1).receive(got, 0).code, Errc::kTimeout);
}

TEST(MockCanBus, ErrorFramesRaiseTheErrorState) {
  MockCanBus bus(2);
  bus.inject_error_frames(1, 12);  // REC 96
  EXPECT_EQ(bus.endpoint(1).status().state, CanState::kErrorWarning);
  EXPECT_EQ(bus.endpoint(1).status().error_frames, 12U);
  bus.inject_error_frames(1, 4);  // REC 128
  EXPECT_EQ(bus.endpoint(1).status().state, CanState::kErrorPassive);
  // Good receptions lower the counter again.
  for (int i = 0; i < 40; ++i) {
    ASSERT_TRUE(bus.endpoint(0).send(frame(0x10), 0).ok());
    CanFrame got;
    ASSERT_TRUE(bus.endpoint(1).receive(got, 0).ok());
  }
  EXPECT_EQ(bus.endpoint(1).status().state, CanState::kErrorActive);
  bus.set_error_passive(0, true);
  EXPECT_EQ(bus.endpoint(0).status().state, CanState::kErrorPassive);
  bus.set_error_passive(0, false);
  EXPECT_EQ(bus.endpoint(0).status().state, CanState::kErrorActive);
}

TEST(MockCanBus, BusOffRefusesTrafficUntilRecovered) {
  MockCanBus bus(2);
  bus.force_bus_off(0, /*persistent=*/true);
  EXPECT_EQ(bus.endpoint(0).status().state, CanState::kBusOff);
  EXPECT_EQ(bus.endpoint(0).status().bus_off_count, 1U);
  EXPECT_EQ(bus.endpoint(0).send(frame(0x10), 0).code, Errc::kBusOff);
  ASSERT_TRUE(bus.endpoint(1).send(frame(0x20), 0).ok());
  CanFrame got;
  EXPECT_EQ(bus.endpoint(0).receive(got, 0).code, Errc::kTimeout);  // receives nothing
  EXPECT_EQ(bus.endpoint(0).recover().code, Errc::kBusOff);         // the fault persists
  bus.clear_persistent_bus_off(0);
  ASSERT_TRUE(bus.endpoint(0).recover().ok());
  EXPECT_EQ(bus.endpoint(0).status().state, CanState::kErrorActive);
  EXPECT_TRUE(bus.endpoint(0).send(frame(0x10), 0).ok());
  EXPECT_TRUE(bus.endpoint(1).receive(got, 0).ok());
  EXPECT_TRUE(bus.endpoint(1).recover().ok());  // not bus-off: nothing to do
}

TEST(MockCanBus, LostFramesAndDisconnect) {
  MockCanBus bus(2);
  bus.lose_next_frames(1, 2);
  for (std::uint8_t i = 0; i < 3; ++i) ASSERT_TRUE(bus.endpoint(0).send(frame(0x10, i), 0).ok());
  CanFrame got;
  ASSERT_TRUE(bus.endpoint(1).receive(got, 0).ok());
  EXPECT_EQ(got.data[0], 2);
  EXPECT_EQ(bus.counters(1).lost_injected, 2U);

  bus.set_connected(0, false);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(bus.endpoint(0).send(frame(0x10), 0).ok());
  EXPECT_EQ(bus.endpoint(1).receive(got, 0).code, Errc::kTimeout);
  EXPECT_EQ(bus.endpoint(0).status().state, CanState::kErrorPassive);  // never ACKed
  ASSERT_TRUE(bus.endpoint(1).send(frame(0x30), 0).ok());
  EXPECT_EQ(bus.endpoint(0).receive(got, 0).code, Errc::kTimeout);
  EXPECT_EQ(bus.counters(0).unacknowledged, 20U);
  bus.set_connected(0, true);
  ASSERT_TRUE(bus.endpoint(0).send(frame(0x10), 0).ok());
  EXPECT_TRUE(bus.endpoint(1).receive(got, 0).ok());
}

TEST(MockCanBus, InvalidSegmentsAreRefused) {
  MockCanBus one(1);
  EXPECT_NE(one.configuration_error(), nullptr);
  EXPECT_EQ(one.endpoint(0).send(frame(0x10), 0).code, Errc::kClosed);
  MockCanBus deep(2, MockCanBusOptions{.rx_queue_depth = 1000});
  EXPECT_NE(deep.configuration_error(), nullptr);
}

TEST(MockCanBus, VirtualTimeReceiveNeverBlocks) {
  MockCanBus bus(2);
  const auto start = std::chrono::steady_clock::now();
  CanFrame got;
  EXPECT_EQ(bus.endpoint(1).receive(got, 1'000'000'000).code, Errc::kTimeout);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
}

TEST(MockCanBus, RealTimeReceiveBlocksUntilTimeoutOrFrame) {
  MockCanBus bus(2, MockCanBusOptions{.mode = TimeMode::kRealTime});
  CanFrame got;
  auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(bus.endpoint(1).receive(got, 20'000'000).code, Errc::kTimeout);
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(20));
  std::thread sender([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    (void)bus.endpoint(0).send(frame(0x42), 0);
  });
  start = std::chrono::steady_clock::now();
  const hal::Status st = bus.endpoint(1).receive(got, 5'000'000'000);
  const auto waited = std::chrono::steady_clock::now() - start;
  sender.join();
  ASSERT_TRUE(st.ok());
  EXPECT_EQ(got.id, 0x42U);
  EXPECT_LT(waited, std::chrono::seconds(2));
}

}  // namespace
}  // namespace navbox::mock
