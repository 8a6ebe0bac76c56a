// AutopilotLink end to end: the driver on one endpoint of a MockCanBus, the
// SimulatedAutopilot on another, and a rogue endpoint that injects corrupted
// frames. Lock-step: 1 ms ticks, the control loop (poll + send) at 100 Hz.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <thread>

#include "drivers/autopilot_can/autopilot_link.hpp"
#include "hal/mock/can/mock_can_bus.hpp"
#include "sim/devices/autopilot/simulated_autopilot.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::drivers {
namespace {

namespace ap = autopilot_can;
using mock::MockCanBus;
using mock::SimulatedAutopilot;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::size_t kNavbox = 0;
constexpr std::size_t kAutopilot = 1;
constexpr std::size_t kRogue = 2;

class AutopilotLinkTest : public ::testing::Test {
 protected:
  AutopilotLinkTest() : link(bus.endpoint(kNavbox)), autopilot(bus.endpoint(kAutopilot)) {}

  void SetUp() override {
    ASSERT_EQ(bus.configuration_error(), nullptr);
    ASSERT_TRUE(link.start().ok());
    ASSERT_TRUE(autopilot.start().ok());
  }

  /// Runs for duration_ns: autopilot every 1 ms, control loop every 10 ms.
  /// on_tick (optional) runs after each control cycle.
  void run(std::int64_t duration_ns, const std::function<void()>& on_tick = nullptr) {
    const std::int64_t end_ns = now_ns + duration_ns;
    while (now_ns < end_ns) {
      now_ns += kMs;
      autopilot.step(now_ns);
      if (now_ns % (10 * kMs) == 0) {
        link.poll(now_ns);
        if (sending) last_result = link.send_setpoint(setpoint);
        if (on_tick) on_tick();
      }
    }
  }

  void send_from_rogue(const hal::CanFrame& f) {
    ASSERT_TRUE(bus.endpoint(kRogue).send(f, 0).ok());
  }

  MockCanBus bus{3};
  AutopilotLink link;
  SimulatedAutopilot autopilot;
  std::int64_t now_ns = 0;
  bool sending = true;
  ap::AttitudeThrustSetpoint setpoint{
      .roll_rad = 0.1, .pitch_rad = -0.2, .yaw_rate_radps = 0.5, .thrust_fraction = 0.6};
  SetpointResult last_result = SetpointResult::kSent;
};

TEST_F(AutopilotLinkTest, LostUntilTheFirstHeartbeat) {
  link.poll(0);
  EXPECT_EQ(link.link_state().state, LinkState::kLost);
  EXPECT_TRUE(link.link_state().has(LinkReason::kNoHeartbeatYet));
}

TEST_F(AutopilotLinkTest, SetpointsArriveScaledAndTheLinkIsOk) {
  run(500 * kMs);
  EXPECT_EQ(link.link_state().state, LinkState::kOk) << link.link_state().reasons;
  autopilot.step(now_ns + kMs);  // the autopilot reads the last setpoint
  EXPECT_EQ(autopilot.mode(), ap::AutopilotMode::kTracking);
  const ap::AttitudeThrustSetpoint& got = autopilot.last_setpoint();
  EXPECT_NEAR(got.roll_rad, 0.1, ap::kAngleLsbRad / 2);
  EXPECT_NEAR(got.pitch_rad, -0.2, ap::kAngleLsbRad / 2);
  EXPECT_NEAR(got.yaw_rate_radps, 0.5, ap::kYawRateLsbRadps / 2);
  EXPECT_NEAR(got.thrust_fraction, 0.6, ap::kThrustLsb / 2);
  EXPECT_EQ(autopilot.counters().setpoints_accepted, link.counters().setpoints_sent);
  EXPECT_EQ(autopilot.counters().setpoints_lost, 0U);
  EXPECT_EQ(link.counters().setpoints_sent, 50U);
  // Status at 50 Hz and heartbeat at 10 Hz reached the driver.
  EXPECT_GE(link.counters().status_accepted, 24U);
  EXPECT_GE(link.counters().heartbeats_accepted, 4U);
  EXPECT_EQ(link.autopilot().battery_mv, 16'000);
  EXPECT_EQ(link.autopilot().mode, ap::AutopilotMode::kTracking);
  // The echo is the setpoint sent one control cycle earlier or the last one.
  const auto behind =
      static_cast<std::uint8_t>(link.next_setpoint_seq() - 1 - link.autopilot().setpoint_echo_seq);
  EXPECT_LE(behind, 2);
}

TEST_F(AutopilotLinkTest, OutOfRangeSetpointsAreSaturatedAndNanRefused) {
  run(100 * kMs);
  setpoint = {.roll_rad = 2.0, .pitch_rad = -2.0, .yaw_rate_radps = 10.0, .thrust_fraction = 1.2};
  run(10 * kMs);
  EXPECT_EQ(last_result, SetpointResult::kSentSaturated);
  run(10 * kMs);
  EXPECT_NEAR(autopilot.last_setpoint().roll_rad, 0.785, 1e-9);
  EXPECT_NEAR(autopilot.last_setpoint().pitch_rad, -0.785, 1e-9);
  EXPECT_NEAR(autopilot.last_setpoint().yaw_rate_radps, 3.14, 1e-9);
  EXPECT_NEAR(autopilot.last_setpoint().thrust_fraction, 1.0, 1e-9);
  EXPECT_EQ(link.counters().setpoints_saturated, 2U);

  const std::uint64_t sent = link.counters().setpoints_sent;
  const std::uint8_t seq = link.next_setpoint_seq();
  EXPECT_EQ(link.send_setpoint({.roll_rad = std::numeric_limits<double>::quiet_NaN()}),
            SetpointResult::kRefusedNotFinite);
  EXPECT_EQ(link.send_setpoint({.thrust_fraction = std::numeric_limits<double>::infinity()}),
            SetpointResult::kRefusedNotFinite);
  EXPECT_EQ(link.counters().setpoints_not_finite, 2U);
  EXPECT_EQ(link.counters().setpoints_sent, sent);
  EXPECT_EQ(link.next_setpoint_seq(), seq);  // nothing consumed: no gap at the autopilot
  run(50 * kMs);
  EXPECT_EQ(autopilot.counters().setpoints_lost, 0U);
}

TEST_F(AutopilotLinkTest, HeartbeatLossIsReportedLostWithinTheTimeout) {
  run(500 * kMs);
  ASSERT_EQ(link.link_state().state, LinkState::kOk);
  autopilot.set_heartbeat_enabled(false);
  const std::int64_t last_heartbeat_ns = link.autopilot().last_heartbeat_ns;
  std::int64_t lost_at_ns = -1;
  run(600 * kMs, [&] {
    if (lost_at_ns < 0 && link.link_state().state == LinkState::kLost) lost_at_ns = now_ns;
  });
  ASSERT_GT(lost_at_ns, 0);
  EXPECT_TRUE(link.link_state().has(LinkReason::kHeartbeatTimeout));
  // Heartbeat timeout 300 ms; the driver polls every 10 ms; the heartbeat
  // itself was seen up to one poll after it was sent.
  EXPECT_GT(lost_at_ns - last_heartbeat_ns, 300 * kMs);
  EXPECT_LE(lost_at_ns - last_heartbeat_ns, 310 * kMs);
  EXPECT_EQ(link.counters().heartbeat_timeouts, 1U);
  autopilot.set_heartbeat_enabled(true);
  run(200 * kMs);
  EXPECT_EQ(link.link_state().state, LinkState::kOk);
}

TEST_F(AutopilotLinkTest, SetpointLossPutsTheAutopilotIntoFailsafe) {
  run(300 * kMs);
  sending = false;
  run(40 * kMs);
  EXPECT_EQ(autopilot.mode(), ap::AutopilotMode::kTracking);  // 50 ms not yet over
  run(30 * kMs);
  EXPECT_EQ(autopilot.mode(), ap::AutopilotMode::kFailsafe);
  EXPECT_EQ(autopilot.failsafe_reason(), ap::FailsafeReason::kSetpointTimeout);
  const ap::AttitudeThrustSetpoint flown = autopilot.applied_command();
  EXPECT_EQ(flown.roll_rad, 0.0);
  EXPECT_EQ(flown.pitch_rad, 0.0);
  EXPECT_EQ(flown.yaw_rate_radps, 0.0);
  EXPECT_LT(flown.thrust_fraction, 0.5);  // below hover: it descends
  run(30 * kMs);
  EXPECT_EQ(link.link_state().state, LinkState::kDegraded);
  EXPECT_TRUE(link.link_state().has(LinkReason::kAutopilotFailsafe));
  EXPECT_EQ(link.autopilot().failsafe_reason, ap::FailsafeReason::kSetpointTimeout);
  sending = true;
  run(50 * kMs);  // 5 setpoints: still recovering
  EXPECT_EQ(autopilot.mode(), ap::AutopilotMode::kFailsafe);
  EXPECT_EQ(autopilot.failsafe_reason(), ap::FailsafeReason::kRecovering);
  run(100 * kMs);
  EXPECT_EQ(autopilot.mode(), ap::AutopilotMode::kTracking);
  EXPECT_EQ(link.link_state().state, LinkState::kOk);
  EXPECT_EQ(autopilot.counters().failsafe_entries, 1U);
}

TEST_F(AutopilotLinkTest, BusOffIsReportedAndRecovered) {
  run(300 * kMs);
  bus.force_bus_off(kNavbox, /*persistent=*/true);
  run(10 * kMs);
  EXPECT_EQ(last_result, SetpointResult::kBusOff);
  EXPECT_EQ(link.link_state().state, LinkState::kLost);
  EXPECT_TRUE(link.link_state().has(LinkReason::kBusOff));
  EXPECT_EQ(link.counters().bus_off, 1U);
  run(300 * kMs);
  EXPECT_TRUE(link.link_state().has(LinkReason::kBusOff));
  EXPECT_GE(link.counters().recover_attempts, 3U);  // every 100 ms
  EXPECT_LE(link.counters().recover_attempts, 5U);
  EXPECT_EQ(autopilot.mode(), ap::AutopilotMode::kFailsafe);  // no setpoints meanwhile
  bus.clear_persistent_bus_off(kNavbox);
  run(400 * kMs);
  EXPECT_EQ(link.link_state().state, LinkState::kOk) << link.link_state().reasons;
  EXPECT_EQ(autopilot.mode(), ap::AutopilotMode::kTracking);
  EXPECT_EQ(link.counters().bus_off, 1U);
  EXPECT_GT(link.counters().send_failures, 0U);
}

TEST_F(AutopilotLinkTest, CorruptedFramesAreCountedAndIgnored) {
  run(300 * kMs);
  ASSERT_EQ(link.link_state().state, LinkState::kOk);
  const AutopilotLinkCounters before = link.counters();

  ap::StatusMessage liar;
  liar.seq = 77;
  liar.mode = ap::AutopilotMode::kFailsafe;
  liar.battery_mv = 1;
  hal::CanFrame f;
  ap::encode_status(liar, f);
  f.data[7] ^= 0x5A;  // bad CRC
  send_from_rogue(f);
  ap::encode_status(liar, f);
  f.dlc = 7;  // wrong length
  send_from_rogue(f);
  ap::encode_status(liar, f);
  f.data[1] = 9;  // mode out of range, CRC recomputed
  f.data[7] = ap::frame_crc(f);
  send_from_rogue(f);
  hal::CanFrame unknown;
  unknown.id = 0x130;  // inside the protocol block, unassigned
  unknown.dlc = 2;
  send_from_rogue(unknown);
  hal::CanFrame outside;
  outside.id = 0x200;  // outside the block: the kernel filter drops it
  outside.dlc = 1;
  send_from_rogue(outside);
  // Replay the autopilot's last heartbeat (the rogue heard it on the bus).
  hal::CanFrame heard;
  hal::CanFrame last_heartbeat;
  bool have_heartbeat = false;
  while (bus.endpoint(kRogue).receive(heard, 0).ok()) {
    if (heard.id == ap::kHeartbeatId) {
      last_heartbeat = heard;
      have_heartbeat = true;
    }
  }
  ASSERT_TRUE(have_heartbeat);
  send_from_rogue(last_heartbeat);
  link.poll(now_ns);

  const AutopilotLinkCounters& c = link.counters();
  EXPECT_EQ(c.bad_crc - before.bad_crc, 1U);
  EXPECT_EQ(c.wrong_length - before.wrong_length, 1U);
  EXPECT_EQ(c.out_of_range - before.out_of_range, 1U);
  EXPECT_EQ(c.unknown_id - before.unknown_id, 1U);
  EXPECT_EQ(c.bad_sequence - before.bad_sequence, 1U);
  EXPECT_EQ(c.heartbeats_accepted, before.heartbeats_accepted);
  EXPECT_EQ(link.autopilot().battery_mv, 16'000);  // the liar changed nothing
  EXPECT_EQ(link.autopilot().mode, ap::AutopilotMode::kTracking);
  EXPECT_EQ(link.link_state().state, LinkState::kOk);
  run(200 * kMs);
  EXPECT_EQ(link.link_state().state, LinkState::kOk);
  EXPECT_EQ(link.counters().bad_sequence, c.bad_sequence);  // the real stream stays in order
}

TEST_F(AutopilotLinkTest, CorruptedSetpointsAreRefusedByTheAutopilot) {
  run(100 * kMs);
  autopilot.step(now_ns);  // drain the link's last setpoint
  const std::uint64_t accepted = autopilot.counters().setpoints_accepted;
  ap::SetpointMessage msg;
  msg.seq = link.next_setpoint_seq();
  msg.counts.thrust = 4000;
  hal::CanFrame f;
  ap::encode_setpoint(msg, f);
  hal::CanFrame bad = f;
  bad.data[3] ^= 0x01;
  send_from_rogue(bad);
  bad = f;
  bad.dlc = 6;
  send_from_rogue(bad);
  autopilot.step(now_ns);
  EXPECT_EQ(autopilot.counters().bad_crc, 1U);
  EXPECT_EQ(autopilot.counters().wrong_length, 1U);
  EXPECT_EQ(autopilot.counters().setpoints_accepted, accepted);
  EXPECT_NEAR(autopilot.last_setpoint().thrust_fraction, 0.6, 1e-3);
}

TEST_F(AutopilotLinkTest, LostFramesShowAsSequenceGaps) {
  run(300 * kMs);
  bus.lose_next_frames(kNavbox, 3);  // status, heartbeat and status of t = 301..321 ms
  run(200 * kMs);                    // the next heartbeat shows its gap at 401 ms
  EXPECT_EQ(link.counters().lost_frames, 3U);
  EXPECT_EQ(link.counters().bad_sequence, 0U);
  EXPECT_EQ(link.link_state().state, LinkState::kOk);
}

TEST_F(AutopilotLinkTest, ControllerErrorsDegradeTheLink) {
  run(300 * kMs);
  bus.set_error_passive(kNavbox, true);
  run(10 * kMs);
  EXPECT_EQ(link.link_state().state, LinkState::kDegraded);
  EXPECT_TRUE(link.link_state().has(LinkReason::kBusErrors));
  bus.set_error_passive(kNavbox, false);
  bus.inject_error_frames(kNavbox, 5);
  run(10 * kMs);
  EXPECT_EQ(link.link_state().state, LinkState::kOk);
  EXPECT_EQ(link.counters().error_frames, 5U);
}

TEST_F(AutopilotLinkTest, DisconnectIsLinkLossAndReconnectRecovers) {
  run(300 * kMs);
  bus.set_connected(kNavbox, false);
  run(150 * kMs);
  EXPECT_EQ(link.link_state().state, LinkState::kDegraded);  // status timed out first
  EXPECT_TRUE(link.link_state().has(LinkReason::kStatusTimeout));
  run(250 * kMs);
  EXPECT_EQ(link.link_state().state, LinkState::kLost);
  EXPECT_TRUE(link.link_state().has(LinkReason::kHeartbeatTimeout));
  EXPECT_EQ(autopilot.mode(), ap::AutopilotMode::kFailsafe);
  bus.set_connected(kNavbox, true);
  run(400 * kMs);
  EXPECT_EQ(link.link_state().state, LinkState::kOk) << link.link_state().reasons;
  EXPECT_EQ(autopilot.mode(), ap::AutopilotMode::kTracking);
}

TEST_F(AutopilotLinkTest, ProtocolVersionMismatchIsLinkLoss) {
  run(300 * kMs);
  autopilot.set_heartbeat_enabled(false);
  ap::HeartbeatMessage hb;
  hb.protocol_version = ap::kProtocolVersion + 1;
  hal::CanFrame f;
  ap::encode_heartbeat(hb, f);
  send_from_rogue(f);
  link.poll(now_ns);
  EXPECT_EQ(link.link_state().state, LinkState::kLost);
  EXPECT_TRUE(link.link_state().has(LinkReason::kVersionMismatch));
  EXPECT_EQ(link.counters().version_mismatch, 1U);
}

TEST_F(AutopilotLinkTest, TenThousandPollsDoNotAllocate) {
  run(300 * kMs);  // warm-up outside the scope
  std::uint64_t polls = 0;
  executive::AllocationScope scope;
  for (int i = 0; i < 10'000; ++i) {
    now_ns += kMs;
    autopilot.step(now_ns);
    link.poll(now_ns);
    ++polls;
    if (i % 10 == 0) (void)link.send_setpoint(setpoint);
  }
  const std::size_t allocations = scope.allocations();
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(polls, 10'000U);
  EXPECT_EQ(link.link_state().state, LinkState::kOk);
}

// Real time: the autopilot steps in its own thread on the steady clock, the
// control loop polls and sends at 100 Hz in this one.
TEST(AutopilotLinkRealTime, AutopilotThreadAndControlLoop) {
  MockCanBus bus(2, mock::MockCanBusOptions{.mode = mock::TimeMode::kRealTime});
  AutopilotLink link(bus.endpoint(kNavbox));
  SimulatedAutopilot autopilot(bus.endpoint(kAutopilot));
  ASSERT_TRUE(link.start().ok());
  ASSERT_TRUE(autopilot.start().ok());
  const auto t0 = std::chrono::steady_clock::now();
  auto ns_since = [&] {
    return std::int64_t{
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
            .count()};
  };
  std::atomic<bool> stop{false};
  std::thread ap_thread([&] {
    while (!stop.load()) {
      autopilot.step(ns_since());
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  for (int k = 0; k < 40; ++k) {  // 400 ms
    std::this_thread::sleep_until(t0 + std::chrono::milliseconds(10 * (k + 1)));
    link.poll(ns_since());
    (void)link.send_setpoint({.roll_rad = 0.05, .thrust_fraction = 0.55});
  }
  stop.store(true);
  ap_thread.join();
  EXPECT_EQ(link.link_state().state, LinkState::kOk) << link.link_state().reasons;
  EXPECT_EQ(autopilot.mode(), ap::AutopilotMode::kTracking);
  EXPECT_NEAR(autopilot.last_setpoint().roll_rad, 0.05, ap::kAngleLsbRad);
  EXPECT_GT(link.counters().heartbeats_accepted, 2U);
}

}  // namespace
}  // namespace navbox::drivers
