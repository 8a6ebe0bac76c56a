// Camera trigger: schedule, sequence numbers and exact poses at the trigger instants.
#include <gtest/gtest.h>

#include "sim/world/camera_trigger.hpp"
#include "sim/world/thesis_flight.hpp"
#include "world_test_util.hpp"

namespace navbox::sim {
namespace {

using test::angle_between;
using test::Rk4Strapdown;

TEST(CameraTrigger, ScheduleAndSequence) {
  ThesisFlight flight(1, 1000.0);
  CameraTrigger trigger(
      CameraTriggerOptions{.line = 3, .rate_hz = 9.5, .first_trigger_ns = 20'000'000});
  std::uint64_t expected_seq = 1;
  while (flight.time_s() < 10.0) {
    flight.step();
    if (auto ev = trigger.update(flight.previous(), flight.state())) {
      EXPECT_EQ(ev->line, 3U);
      EXPECT_EQ(ev->seq, expected_seq);
      const auto nominal =
          20'000'000 + std::llround(static_cast<double>(expected_seq - 1) * 1e9 / 9.5);
      EXPECT_EQ(ev->t_ns, nominal);
      EXPECT_GT(ev->t_ns, flight.previous().t_ns);
      EXPECT_LE(ev->t_ns, flight.state().t_ns);
      ++expected_seq;
    }
  }
  EXPECT_EQ(expected_seq - 1, 95U);  // 9.5 Hz over (0.02, 10] s
  EXPECT_EQ(trigger.last_seq(), 95U);
}

TEST(CameraTrigger, PoseAtTriggerIsExact) {
  ThesisFlight flight(1, 180.0);  // long ticks, so the in-tick interpolation matters
  CameraTrigger trigger(CameraTriggerOptions{.rate_hz = 9.5});
  int checked = 0;
  while (flight.time_s() < 14.0) {  // through the flip
    flight.step();
    const TruthState prev = flight.previous();
    if (auto ev = trigger.update(prev, flight.state())) {
      const TruthState* at = trigger.truth_at(ev->seq);
      ASSERT_NE(at, nullptr);
      EXPECT_EQ(at->t_ns, ev->t_ns);
      Rk4Strapdown rk;
      rk.set(prev.p_nav_body_m, prev.v_nav_body_mps, prev.q_nav_body);
      const TruthState& now = flight.state();
      rk.step(now.omega_body_radps, now.f_body_mps2,
              static_cast<double>(ev->t_ns - prev.t_ns) * 1e-9, 50);
      EXPECT_LT((rk.p - at->p_nav_body_m).norm(), 1e-10);
      EXPECT_LT((rk.v - at->v_nav_body_mps).norm(), 1e-10);
      EXPECT_LT(angle_between(rk.attitude(), at->q_nav_body), 1e-10);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(CameraTrigger, HistoryIsABoundedRing) {
  CameraTrigger trigger(
      CameraTriggerOptions{.rate_hz = 100.0, .first_trigger_ns = 1, .history_capacity = 16});
  TruthState prev, now;
  for (int k = 1; k <= 40; ++k) {
    prev = now;
    now.t_ns = static_cast<std::int64_t>(k) * 10'000'000;
    now.p_nav_body_m.x() = k;
    ASSERT_TRUE(trigger.update(prev, now).has_value());
  }
  EXPECT_EQ(trigger.truth_at(24), nullptr);  // evicted
  EXPECT_EQ(trigger.truth_at(0), nullptr);
  EXPECT_EQ(trigger.truth_at(41), nullptr);  // not yet
  ASSERT_NE(trigger.truth_at(25), nullptr);
  ASSERT_NE(trigger.truth_at(40), nullptr);
  EXPECT_EQ(trigger.truth_at(40)->t_ns, 390'000'001);
}

}  // namespace
}  // namespace navbox::sim
