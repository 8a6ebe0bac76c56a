// The low-level state machine (Paper 2 §2.2, Fig. 4, Table 1; Paper 3 §4.5):
// one test per transition, Table 1 for every state, integrators only with the
// loop closed, emergency landing from every airborne state, the
// moved-while-landed reference reset, the transition log, no allocation.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <limits>

#include "rt_core/control/low_level_state_machine.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::control {
namespace {

using S = FlightState;
using C = FlightCommand;

/// A state machine with fusion and autopilot ready, driven by legal
/// commands from preparation to `target`; each step 1 s later.
class Machine {
 public:
  LowLevelStateMachine sm;
  double t_s = 0.0;

  void ready() {
    sm.set_fusion_ready(true);
    sm.set_autopilot_link_ok(true);
  }
  void ok(C c) {
    t_s += 1.0;
    ASSERT_EQ(sm.request(c, t_s), Refusal::kNone)
        << flight_command_name(c) << " in " << flight_state_name(sm.state());
  }
  void drive_to(S target) {
    ready();
    if (target == S::kPreparation) return;
    ok(C::kFinishPreparation);
    if (target == S::kPoweredOff) return;
    sm.acknowledge_reference_reset(Eigen::Vector3d::Zero());
    ok(C::kMotorsOn);
    if (target == S::kLanded) return;
    ok(C::kTakeOff);
    if (target == S::kTakingOff) return;
    if (target == S::kEmergencyLanding) {
      ok(C::kEmergencyLand);
      return;
    }
    t_s += 1.0;
    sm.on_takeoff_complete(t_s);
    if (target == S::kFlying) return;
    ok(C::kLand);
  }
};

void expect_last(const LowLevelStateMachine& sm, S from, S to, FlightEvent event) {
  ASSERT_GT(sm.transitions().size(), 0U);
  const Transition& t = sm.transitions().back();
  EXPECT_EQ(t.from, from);
  EXPECT_EQ(t.to, to);
  EXPECT_EQ(t.event, event);
  EXPECT_EQ(sm.state(), to);
}

TEST(StateMachine, StartsInPreparationWithEverythingOff) {
  LowLevelStateMachine sm;
  EXPECT_EQ(sm.state(), S::kPreparation);
  EXPECT_FALSE(sm.activation().fusion);
  EXPECT_FALSE(sm.activation().control);
  EXPECT_FALSE(sm.integrators_enabled());
  EXPECT_EQ(sm.transitions().size(), 0U);
}

TEST(StateMachineTransition, PreparationToPoweredOffInitializesFusionAndAsksReferenceReset) {
  Machine m;
  m.drive_to(S::kPreparation);
  m.ok(C::kFinishPreparation);
  expect_last(m.sm, S::kPreparation, S::kPoweredOff, FlightEvent::kCommand);
  EXPECT_EQ(m.sm.transitions().back().command, C::kFinishPreparation);
  EXPECT_TRUE(m.sm.activation().fusion);
  EXPECT_TRUE(m.sm.reference_reset_required());
}

TEST(StateMachineTransition, PoweredOffToPreparation) {
  Machine m;
  m.drive_to(S::kPoweredOff);
  m.ok(C::kPrepare);
  expect_last(m.sm, S::kPoweredOff, S::kPreparation, FlightEvent::kCommand);
}

TEST(StateMachineTransition, PoweredOffToLandedByMotorsOn) {
  Machine m;
  m.drive_to(S::kPoweredOff);
  m.ok(C::kMotorsOn);
  expect_last(m.sm, S::kPoweredOff, S::kLanded, FlightEvent::kCommand);
}

TEST(StateMachineTransition, LandedToPoweredOffByMotorsOff) {
  Machine m;
  m.drive_to(S::kLanded);
  m.ok(C::kMotorsOff);
  expect_last(m.sm, S::kLanded, S::kPoweredOff, FlightEvent::kCommand);
}

TEST(StateMachineTransition, LandedToTakingOffClosesTheLoop) {
  Machine m;
  m.drive_to(S::kLanded);
  EXPECT_FALSE(m.sm.integrators_enabled());
  m.ok(C::kTakeOff);
  expect_last(m.sm, S::kLanded, S::kTakingOff, FlightEvent::kCommand);
  EXPECT_TRUE(m.sm.activation().control);
  EXPECT_TRUE(m.sm.integrators_enabled());
}

TEST(StateMachineTransition, TakingOffToFlyingWhenHoverPointReached) {
  Machine m;
  m.drive_to(S::kTakingOff);
  m.sm.on_takeoff_complete(10.0);
  expect_last(m.sm, S::kTakingOff, S::kFlying, FlightEvent::kTakeoffComplete);
  EXPECT_DOUBLE_EQ(m.sm.transitions().back().t_s, 10.0);
  EXPECT_TRUE(m.sm.accepts_paths());
}

TEST(StateMachineTransition, TakingOffCancelledByLand) {
  Machine m;
  m.drive_to(S::kTakingOff);
  m.ok(C::kLand);
  expect_last(m.sm, S::kTakingOff, S::kLanding, FlightEvent::kCommand);
}

TEST(StateMachineTransition, FlyingToLanding) {
  Machine m;
  m.drive_to(S::kFlying);
  m.ok(C::kLand);
  expect_last(m.sm, S::kFlying, S::kLanding, FlightEvent::kCommand);
}

TEST(StateMachineTransition, FlyPathKeepsFlyingAndLogsNothing) {
  Machine m;
  m.drive_to(S::kFlying);
  const auto logged = m.sm.transitions().total();
  m.ok(C::kFlyPath);
  EXPECT_EQ(m.sm.state(), S::kFlying);
  EXPECT_EQ(m.sm.transitions().total(), logged);
}

TEST(StateMachineTransition, LandingToLandedOnTouchdown) {
  Machine m;
  m.drive_to(S::kLanding);
  m.sm.on_touchdown(20.0);
  expect_last(m.sm, S::kLanding, S::kLanded, FlightEvent::kTouchdown);
  EXPECT_FALSE(m.sm.integrators_enabled());
  EXPECT_TRUE(m.sm.fusion_ready());  // a normal landing keeps the fusion
}

TEST(StateMachineTransition, EmergencyLandingToPoweredOffOnTouchdownStopsMotorsAndReinitializes) {
  Machine m;
  m.drive_to(S::kFlying);
  m.sm.on_fusion_failure(FusionFailure::kFusionSilent, 9.0);
  m.sm.on_touchdown(15.0);
  expect_last(m.sm, S::kEmergencyLanding, S::kPoweredOff, FlightEvent::kTouchdown);
  EXPECT_FALSE(m.sm.fusion_ready());
  EXPECT_TRUE(m.sm.reference_reset_required());
  // The fusion must re-initialize before the motors may run again.
  EXPECT_EQ(m.sm.request(C::kMotorsOn, 16.0), Refusal::kFusionNotReady);
  m.sm.set_fusion_ready(true);
  EXPECT_EQ(m.sm.request(C::kMotorsOn, 17.0), Refusal::kNone);
}

class EmergencyFromAirborne : public ::testing::TestWithParam<S> {};

TEST_P(EmergencyFromAirborne, OnEveryFusionFailure) {
  for (std::size_t f = 0; f < kFusionFailureCount; ++f) {
    Machine m;
    m.drive_to(GetParam());
    const auto failure = static_cast<FusionFailure>(f);
    m.sm.on_fusion_failure(failure, 50.0);
    expect_last(m.sm, GetParam(), S::kEmergencyLanding, FlightEvent::kFusionFailure);
    EXPECT_EQ(m.sm.transitions().back().failure, failure);
    EXPECT_EQ(m.sm.counters().fusion_failures[f], 1U);
    // Table 1: control on (the emergency descent), fusion and waypoints off;
    // the position controller's integrators frozen.
    EXPECT_FALSE(m.sm.activation().fusion);
    EXPECT_TRUE(m.sm.activation().control);
    EXPECT_FALSE(m.sm.activation().waypoints);
    EXPECT_FALSE(m.sm.integrators_enabled());
  }
}

TEST_P(EmergencyFromAirborne, OnCommand) {
  Machine m;
  m.drive_to(GetParam());
  m.ok(C::kEmergencyLand);
  expect_last(m.sm, GetParam(), S::kEmergencyLanding, FlightEvent::kCommand);
}

INSTANTIATE_TEST_SUITE_P(States, EmergencyFromAirborne,
                         ::testing::Values(S::kTakingOff, S::kFlying, S::kLanding),
                         [](const auto& p) { return std::string(flight_state_name(p.param)); });

TEST(StateMachineEmergency, NoExitButTouchdown) {
  Machine m;
  m.drive_to(S::kFlying);
  m.sm.on_fusion_failure(FusionFailure::kNotFinite, 5.0);
  m.sm.on_takeoff_complete(6.0);                           // ignored
  m.sm.on_fusion_failure(FusionFailure::kImuSilent, 7.0);  // already there
  m.sm.set_fusion_ready(true);                             // changes nothing
  EXPECT_EQ(m.sm.state(), S::kEmergencyLanding);
  EXPECT_EQ(m.sm.counters().ignored_events, 2U);
  for (std::size_t c = 0; c < kFlightCommandCount; ++c) {
    EXPECT_EQ(m.sm.request(static_cast<C>(c), 8.0), Refusal::kEmergencyLandingActive);
  }
  EXPECT_EQ(m.sm.state(), S::kEmergencyLanding);
}

TEST(StateMachineGround, FailureOnTheGroundWithdrawsReadinessOnly) {
  Machine m;
  m.drive_to(S::kLanded);
  m.sm.on_fusion_failure(FusionFailure::kCovarianceBlowUp, 10.0);
  EXPECT_EQ(m.sm.state(), S::kLanded);
  EXPECT_EQ(m.sm.request(C::kTakeOff, 11.0), Refusal::kFusionNotReady);
  m.sm.set_fusion_ready(true);
  m.sm.on_fusion_failure(FusionFailure::kAutopilotLost, 12.0);
  EXPECT_TRUE(m.sm.fusion_ready());
  EXPECT_EQ(m.sm.request(C::kTakeOff, 13.0), Refusal::kAutopilotNotReady);
  EXPECT_EQ(m.sm.request(C::kMotorsOff, 14.0), Refusal::kNone);  // always possible on the ground
}

TEST(StateMachineGround, FailureInPreparationIsIgnored) {
  Machine m;
  m.drive_to(S::kPreparation);
  m.sm.on_fusion_failure(FusionFailure::kNotFinite, 1.0);
  EXPECT_EQ(m.sm.state(), S::kPreparation);
  EXPECT_TRUE(m.sm.fusion_ready());
  EXPECT_EQ(m.sm.counters().ignored_events, 1U);
}

TEST(StateMachine, EventsInTheWrongStateAreIgnoredAndCounted) {
  Machine m;
  m.drive_to(S::kFlying);
  m.sm.on_touchdown(10.0);         // flying: a touchdown event is a flight-logic error
  m.sm.on_takeoff_complete(11.0);  // already flying
  EXPECT_EQ(m.sm.state(), S::kFlying);
  EXPECT_EQ(m.sm.counters().ignored_events, 2U);
}

TEST(StateMachine, ActivationIsTable1ForEveryState) {
  struct Row {
    S state;
    bool fusion, control, waypoints;
  };
  // Paper 2 Table 1.
  const Row table[] = {{S::kPreparation, false, false, false},
                       {S::kPoweredOff, true, false, false},
                       {S::kLanded, true, false, false},
                       {S::kTakingOff, true, true, false},
                       {S::kFlying, true, true, true},
                       {S::kLanding, true, true, false},
                       {S::kEmergencyLanding, false, true, false}};
  for (const Row& row : table) {
    Machine m;
    m.drive_to(row.state);
    ASSERT_EQ(m.sm.state(), row.state);
    EXPECT_EQ(m.sm.activation().fusion, row.fusion) << flight_state_name(row.state);
    EXPECT_EQ(m.sm.activation().control, row.control) << flight_state_name(row.state);
    EXPECT_EQ(m.sm.activation().waypoints, row.waypoints) << flight_state_name(row.state);
    EXPECT_EQ(activation(row.state).fusion, row.fusion);
  }
}

TEST(StateMachine, IntegratorsOnlyWithTheLoopClosedAndAirborne) {
  const struct {
    S state;
    bool enabled;
  } rows[] = {{S::kPreparation, false},     {S::kPoweredOff, false}, {S::kLanded, false},
              {S::kTakingOff, true},        {S::kFlying, true},      {S::kLanding, true},
              {S::kEmergencyLanding, false}};
  for (const auto& row : rows) {
    Machine m;
    m.drive_to(row.state);
    EXPECT_EQ(m.sm.integrators_enabled(), row.enabled) << flight_state_name(row.state);
    // Never enabled where Table 1 has the control off.
    if (!m.sm.activation().control) {
      EXPECT_FALSE(m.sm.integrators_enabled());
    }
  }
}

TEST(StateMachineReference, MovedWhileLandedRequiresResetBeforeTakeOff) {
  Machine m;
  m.drive_to(S::kLanding);
  m.sm.on_touchdown(10.0);
  m.sm.on_landed_position(Eigen::Vector3d(4.0, 2.0, 0.0));  // rest position
  m.sm.on_landed_position(Eigen::Vector3d(4.1, 2.1, 0.0));  // 0.14 m: estimate jitter
  EXPECT_FALSE(m.sm.reference_reset_required());
  m.sm.on_landed_position(Eigen::Vector3d(4.5, 2.0, 0.0));  // 0.5 m: carried away
  EXPECT_TRUE(m.sm.reference_reset_required());
  EXPECT_EQ(m.sm.request(C::kTakeOff, 11.0), Refusal::kReferenceResetPending);
  EXPECT_EQ(m.sm.state(), S::kLanded);
  m.sm.acknowledge_reference_reset(Eigen::Vector3d(4.5, 2.0, 0.0));
  EXPECT_FALSE(m.sm.reference_reset_required());
  // The new rest position is where the reference was reset.
  m.sm.on_landed_position(Eigen::Vector3d(4.6, 2.0, 0.0));
  EXPECT_FALSE(m.sm.reference_reset_required());
  EXPECT_EQ(m.sm.request(C::kTakeOff, 12.0), Refusal::kNone);
}

TEST(StateMachineReference, MovedWhilePoweredOffIsSeenToo) {
  Machine m;
  m.drive_to(S::kPoweredOff);
  m.sm.acknowledge_reference_reset(Eigen::Vector3d::Zero());
  m.sm.on_landed_position(Eigen::Vector3d(0.0, 0.0, 0.31));
  EXPECT_TRUE(m.sm.reference_reset_required());
}

TEST(StateMachineReference, PositionsInTheAirAndNonFiniteOnesDoNotFlag) {
  Machine m;
  m.drive_to(S::kFlying);
  m.sm.on_landed_position(Eigen::Vector3d(100.0, 0.0, 5.0));
  EXPECT_FALSE(m.sm.reference_reset_required());
  m.ok(C::kLand);
  m.sm.on_touchdown(m.t_s += 1.0);
  m.sm.on_landed_position(Eigen::Vector3d(1.0, 0.0, 0.0));
  m.sm.on_landed_position(Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0));
  EXPECT_FALSE(m.sm.reference_reset_required());
  EXPECT_EQ(m.sm.counters().rejected_positions, 1U);
}

TEST(StateMachineLog, RecordsAWholeFlightInOrder) {
  Machine m;
  m.drive_to(S::kLanding);
  m.sm.on_touchdown(m.t_s += 1.0);
  m.ok(C::kMotorsOff);
  const S expected[][2] = {{S::kPreparation, S::kPoweredOff}, {S::kPoweredOff, S::kLanded},
                           {S::kLanded, S::kTakingOff},       {S::kTakingOff, S::kFlying},
                           {S::kFlying, S::kLanding},         {S::kLanding, S::kLanded},
                           {S::kLanded, S::kPoweredOff}};
  const auto& log = m.sm.transitions();
  ASSERT_EQ(log.size(), std::size(expected));
  double t_prev = -1.0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    EXPECT_EQ(log.at(i).from, expected[i][0]) << i;
    EXPECT_EQ(log.at(i).to, expected[i][1]) << i;
    EXPECT_GT(log.at(i).t_s, t_prev);
    t_prev = log.at(i).t_s;
    if (i > 0) {
      EXPECT_EQ(log.at(i).from, log.at(i - 1).to);
    }
  }
  EXPECT_DOUBLE_EQ(m.sm.state_since_s(), log.back().t_s);
}

TEST(StateMachineLog, KeepsTheLastTransitionsWhenFull) {
  Machine m;
  m.drive_to(S::kPoweredOff);
  const std::size_t cycles = TransitionLog::kCapacity;  // 2 transitions each
  for (std::size_t i = 0; i < cycles; ++i) {
    m.ok(C::kMotorsOn);
    m.ok(C::kMotorsOff);
  }
  const auto& log = m.sm.transitions();
  EXPECT_EQ(log.size(), TransitionLog::kCapacity);
  EXPECT_EQ(log.total(), 1 + 2 * cycles);
  EXPECT_DOUBLE_EQ(log.back().t_s, m.t_s);
  EXPECT_EQ(log.back().to, S::kPoweredOff);
  EXPECT_EQ(log.at(0).to, S::kLanded);  // the oldest kept: a motors on
  for (std::size_t i = 1; i < log.size(); ++i) EXPECT_GT(log.at(i).t_s, log.at(i - 1).t_s);
}

TEST(StateMachineTime, EventsWithBadTimesAreStillApplied) {
  Machine m;
  m.drive_to(S::kFlying);
  const double t_last = m.t_s;  // the take-off complete event
  m.sm.on_fusion_failure(FusionFailure::kNotFinite, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(m.sm.state(), S::kEmergencyLanding);
  EXPECT_DOUBLE_EQ(m.sm.transitions().back().t_s, t_last);
  m.sm.on_touchdown(0.0);  // earlier than everything
  EXPECT_EQ(m.sm.state(), S::kPoweredOff);
  EXPECT_DOUBLE_EQ(m.sm.transitions().back().t_s, t_last);
  EXPECT_EQ(m.sm.counters().bad_event_times, 2U);
}

TEST(StateMachineNoAlloc, CommandsEventsAndLogWrapDoNotAllocate) {
  Machine m;
  m.drive_to(S::kPoweredOff);
  std::size_t allocations = 0;
  {
    executive::AllocationScope scope;
    for (int i = 0; i < 100; ++i) {
      m.t_s += 1.0;
      (void)m.sm.request(C::kMotorsOn, m.t_s);
      (void)m.sm.request(C::kTakeOff, m.t_s);
      m.sm.on_takeoff_complete(m.t_s);
      (void)m.sm.request(C::kFlyPath, m.t_s);
      m.sm.on_fusion_failure(FusionFailure::kOdometryLost, m.t_s);
      (void)m.sm.request(C::kLand, m.t_s);  // refused
      m.sm.on_touchdown(m.t_s);
      m.sm.set_fusion_ready(true);
      m.sm.on_landed_position(Eigen::Vector3d(1.0, 2.0, 0.0));
      m.sm.acknowledge_reference_reset(Eigen::Vector3d(1.0, 2.0, 0.0));
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_GT(m.sm.transitions().total(), TransitionLog::kCapacity);
}

}  // namespace
}  // namespace navbox::control
