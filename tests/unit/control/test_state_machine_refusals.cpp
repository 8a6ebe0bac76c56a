// Every command in every state (Paper 2 Fig. 4): the legal ones lead where
// the figure says, every other one is refused with its reason and changes
// nothing (state, log, readiness). Plus the readiness interlocks, bad times,
// unknown commands and the refusal counters.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <limits>
#include <ostream>
#include <string>
#include <tuple>

#include "rt_core/control/low_level_state_machine.hpp"

namespace navbox::control {

// Readable parameters in test names and failure messages.
void PrintTo(FlightState s, std::ostream* os) { *os << flight_state_name(s); }
void PrintTo(FlightCommand c, std::ostream* os) { *os << flight_command_name(c); }

namespace {

using S = FlightState;
using C = FlightCommand;
using R = Refusal;

/// Ready machine in `target`, reached by legal commands at t = 1, 2, ...
LowLevelStateMachine machine_in(S target, double& t_s) {
  LowLevelStateMachine sm;
  sm.set_fusion_ready(true);
  sm.set_autopilot_link_ok(true);
  auto go = [&](C c) { EXPECT_EQ(sm.request(c, t_s += 1.0), R::kNone); };
  if (target == S::kPreparation) return sm;
  go(C::kFinishPreparation);
  sm.acknowledge_reference_reset(Eigen::Vector3d::Zero());
  if (target == S::kPoweredOff) return sm;
  go(C::kMotorsOn);
  if (target == S::kLanded) return sm;
  go(C::kTakeOff);
  if (target == S::kTakingOff) return sm;
  if (target == S::kEmergencyLanding) {
    sm.on_fusion_failure(FusionFailure::kInnovationMonitor, t_s += 1.0);
    return sm;
  }
  sm.on_takeoff_complete(t_s += 1.0);
  if (target == S::kFlying) return sm;
  go(C::kLand);
  return sm;
}

struct Expected {
  R refusal;
  S next;  ///< state after the command (the same one when refused)
};

/// The figure, written out: row = state, column = command in FlightCommand order
/// (finish preparation, motors on, motors off, take off, land, fly path,
/// prepare, emergency land).
Expected expected(S s, C c) {
  const auto col = static_cast<std::size_t>(c);
  switch (s) {
    case S::kPreparation: {
      const Expected row[] = {{R::kNone, S::kPoweredOff}, {R::kNotPoweredOff, s},
                              {R::kNotLanded, s},         {R::kNotLanded, s},
                              {R::kNotAirborne, s},       {R::kNotFlying, s},
                              {R::kNotPoweredOff, s},     {R::kNotAirborne, s}};
      return row[col];
    }
    case S::kPoweredOff: {
      const Expected row[] = {{R::kNotInPreparation, s},   {R::kNone, S::kLanded},
                              {R::kNotLanded, s},          {R::kNotLanded, s},
                              {R::kNotAirborne, s},        {R::kNotFlying, s},
                              {R::kNone, S::kPreparation}, {R::kNotAirborne, s}};
      return row[col];
    }
    case S::kLanded: {
      const Expected row[] = {{R::kNotInPreparation, s},  {R::kNotPoweredOff, s},
                              {R::kNone, S::kPoweredOff}, {R::kNone, S::kTakingOff},
                              {R::kNotAirborne, s},       {R::kNotFlying, s},
                              {R::kNotPoweredOff, s},     {R::kNotAirborne, s}};
      return row[col];
    }
    case S::kTakingOff: {
      const Expected row[] = {{R::kNotInPreparation, s}, {R::kNotPoweredOff, s},
                              {R::kNotLanded, s},        {R::kNotLanded, s},
                              {R::kNone, S::kLanding},   {R::kNotFlying, s},
                              {R::kNotPoweredOff, s},    {R::kNone, S::kEmergencyLanding}};
      return row[col];
    }
    case S::kFlying: {
      const Expected row[] = {{R::kNotInPreparation, s}, {R::kNotPoweredOff, s},
                              {R::kNotLanded, s},        {R::kNotLanded, s},
                              {R::kNone, S::kLanding},   {R::kNone, S::kFlying},
                              {R::kNotPoweredOff, s},    {R::kNone, S::kEmergencyLanding}};
      return row[col];
    }
    case S::kLanding: {
      const Expected row[] = {{R::kNotInPreparation, s}, {R::kNotPoweredOff, s},
                              {R::kNotLanded, s},        {R::kNotLanded, s},
                              {R::kAlreadyLanding, s},   {R::kNotFlying, s},
                              {R::kNotPoweredOff, s},    {R::kNone, S::kEmergencyLanding}};
      return row[col];
    }
    case S::kEmergencyLanding:
      return {R::kEmergencyLandingActive, s};
  }
  return {R::kUnknownCommand, s};
}

class EveryCommandInEveryState : public ::testing::TestWithParam<std::tuple<S, C>> {};

TEST_P(EveryCommandInEveryState, ActsAsFigure4Says) {
  const auto [state, command] = GetParam();
  double t_s = 0.0;
  LowLevelStateMachine sm = machine_in(state, t_s);
  ASSERT_EQ(sm.state(), state);
  const Expected want = expected(state, command);
  const auto logged = sm.transitions().total();
  const bool fusion_ready = sm.fusion_ready();
  const bool reset_required = sm.reference_reset_required();

  const R got = sm.request(command, t_s + 1.0);

  EXPECT_EQ(got, want.refusal) << refusal_name(got) << " instead of " << refusal_name(want.refusal);
  EXPECT_EQ(sm.state(), want.next);
  if (want.refusal != R::kNone) {
    EXPECT_EQ(sm.transitions().total(), logged);  // nothing changed
    EXPECT_EQ(sm.fusion_ready(), fusion_ready);
    EXPECT_EQ(sm.reference_reset_required(), reset_required);
    EXPECT_DOUBLE_EQ(sm.state_since_s(),
                     sm.transitions().size() ? sm.transitions().back().t_s : 0.0);
    EXPECT_EQ(sm.counters().refused(want.refusal), 1U);
    EXPECT_EQ(sm.counters().refused_total(), 1U);
  } else {
    EXPECT_EQ(sm.counters().refused_total(), 0U);
    if (want.next != state) {
      ASSERT_EQ(sm.transitions().total(), logged + 1);
      EXPECT_EQ(sm.transitions().back().command, command);
      EXPECT_DOUBLE_EQ(sm.transitions().back().t_s, t_s + 1.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Figure4, EveryCommandInEveryState,
    ::testing::Combine(::testing::Values(S::kPreparation, S::kPoweredOff, S::kLanded, S::kTakingOff,
                                         S::kFlying, S::kLanding, S::kEmergencyLanding),
                       ::testing::Values(C::kFinishPreparation, C::kMotorsOn, C::kMotorsOff,
                                         C::kTakeOff, C::kLand, C::kFlyPath, C::kPrepare,
                                         C::kEmergencyLand)),
    [](const auto& p) {
      return std::string(flight_state_name(std::get<0>(p.param))) + "_" +
             flight_command_name(std::get<1>(p.param));
    });

TEST(StateMachineRefusal, MotorsOnNeedsFusionAndAutopilot) {
  double t_s = 0.0;
  LowLevelStateMachine sm = machine_in(S::kPoweredOff, t_s);
  sm.set_fusion_ready(false);
  EXPECT_EQ(sm.request(C::kMotorsOn, 10.0), R::kFusionNotReady);
  sm.set_fusion_ready(true);
  sm.set_autopilot_link_ok(false);
  EXPECT_EQ(sm.request(C::kMotorsOn, 11.0), R::kAutopilotNotReady);
  EXPECT_EQ(sm.state(), S::kPoweredOff);
  EXPECT_EQ(sm.counters().refused(R::kFusionNotReady), 1U);
  EXPECT_EQ(sm.counters().refused(R::kAutopilotNotReady), 1U);
  sm.set_autopilot_link_ok(true);
  EXPECT_EQ(sm.request(C::kMotorsOn, 12.0), R::kNone);
}

TEST(StateMachineRefusal, TakeOffNeedsFusionAutopilotAndReference) {
  double t_s = 0.0;
  LowLevelStateMachine sm = machine_in(S::kLanded, t_s);
  sm.set_fusion_ready(false);
  EXPECT_EQ(sm.request(C::kTakeOff, 10.0), R::kFusionNotReady);
  sm.set_fusion_ready(true);
  sm.set_autopilot_link_ok(false);
  EXPECT_EQ(sm.request(C::kTakeOff, 11.0), R::kAutopilotNotReady);
  sm.set_autopilot_link_ok(true);
  sm.on_landed_position(Eigen::Vector3d::Zero());
  sm.on_landed_position(Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_EQ(sm.request(C::kTakeOff, 12.0), R::kReferenceResetPending);
  EXPECT_EQ(sm.state(), S::kLanded);
  sm.acknowledge_reference_reset(Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_EQ(sm.request(C::kTakeOff, 13.0), R::kNone);
}

TEST(StateMachineRefusal, TakeOffRightAfterPreparationNeedsTheReferenceReset) {
  LowLevelStateMachine sm;
  sm.set_fusion_ready(true);
  sm.set_autopilot_link_ok(true);
  ASSERT_EQ(sm.request(C::kFinishPreparation, 1.0), R::kNone);
  ASSERT_EQ(sm.request(C::kMotorsOn, 2.0), R::kNone);
  EXPECT_EQ(sm.request(C::kTakeOff, 3.0), R::kReferenceResetPending);
}

TEST(StateMachineRefusal, BadTimesAreRefused) {
  double t_s = 0.0;
  LowLevelStateMachine sm = machine_in(S::kLanded, t_s);
  EXPECT_EQ(sm.request(C::kTakeOff, std::numeric_limits<double>::quiet_NaN()), R::kBadTime);
  EXPECT_EQ(sm.request(C::kTakeOff, std::numeric_limits<double>::infinity()), R::kBadTime);
  EXPECT_EQ(sm.request(C::kTakeOff, t_s - 0.5), R::kBadTime);  // before the last event
  EXPECT_EQ(sm.state(), S::kLanded);
  EXPECT_EQ(sm.counters().refused(R::kBadTime), 3U);
  EXPECT_EQ(sm.request(C::kTakeOff, t_s), R::kNone);  // the same time is fine
}

TEST(StateMachineRefusal, UnknownCommandValuesAreRefused) {
  double t_s = 0.0;
  LowLevelStateMachine sm = machine_in(S::kFlying, t_s);
  EXPECT_EQ(sm.request(static_cast<C>(kFlightCommandCount), t_s + 1.0), R::kUnknownCommand);
  EXPECT_EQ(sm.request(static_cast<C>(200), t_s + 1.0), R::kUnknownCommand);
  EXPECT_EQ(sm.state(), S::kFlying);
  EXPECT_EQ(sm.counters().refused(R::kUnknownCommand), 2U);
}

TEST(StateMachineRefusal, EveryReasonHasADistinctName) {
  for (std::size_t i = 0; i < kRefusalCount; ++i) {
    const std::string a = refusal_name(static_cast<R>(i));
    EXPECT_NE(a, "unknown");
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(a, refusal_name(static_cast<R>(j)));
  }
  EXPECT_STREQ(refusal_name(static_cast<R>(kRefusalCount)), "unknown");
  for (std::size_t i = 0; i < kFlightStateCount; ++i) {
    EXPECT_STRNE(flight_state_name(static_cast<S>(i)), "unknown");
  }
  for (std::size_t i = 0; i < kFusionFailureCount; ++i) {
    EXPECT_STRNE(fusion_failure_name(static_cast<FusionFailure>(i)), "unknown");
  }
}

}  // namespace
}  // namespace navbox::control
