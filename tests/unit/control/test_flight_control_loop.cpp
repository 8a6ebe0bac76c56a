// FlightControl in closed loop (flight_control_rig.hpp): the integrators only
// with the loop closed, bad periods, and no allocation in step().
#include "tests/unit/control/flight_control_rig.hpp"

namespace navbox::control {
namespace {

using namespace fc_test;

TEST(FlightControlIntegrators, AttitudeIntegralHeldWhileLandedMovesWhenFlying) {
  Rig rig;
  rig.world.errors.roll_bias_rad = 0.04;  // the fusion's attitude is off ...
  rig.world.errors.a_bias_nav_mps2 = Eigen::Vector3d(0.2, -0.1, 0.1);  // ... and its acceleration
  rig.run_for(0.2);
  ASSERT_EQ(rig.command(FlightCommand::kFinishPreparation), Refusal::kNone);
  rig.run_for(0.5);
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOn), Refusal::kNone);
  bool zero_while_landed = true;
  for (int k = 0; k < 300; ++k) {
    rig.period();
    zero_while_landed = zero_while_landed &&
                        rig.fc.controller().attitude_integral_rad().isZero(0.0) &&
                        rig.fc.controller().disturbance_estimate_n().isZero(0.0);
  }
  EXPECT_TRUE(zero_while_landed);
  ASSERT_EQ(rig.command(FlightCommand::kTakeOff), Refusal::kNone);
  ASSERT_TRUE(rig.run_until([&] { return rig.state() == FlightState::kFlying; }, 15.0));
  rig.run_for(6.0);
  const Eigen::Vector2d flying = rig.fc.controller().attitude_integral_rad();
  figure("roll_integral_in_hover_rad", flying.x());
  EXPECT_GT(flying.norm(), 0.02);
  // It takes out the bias: commanded (sent minus integral) = estimated.
  EXPECT_NEAR(flying.x(), -0.04, 0.01);
  EXPECT_NEAR(rig.world.plant.roll_rad(), 0.0, 0.01);  // the vehicle is level

  ASSERT_TRUE(land(rig));
  const Eigen::Vector2d at_touchdown = rig.fc.controller().attitude_integral_rad();
  const Eigen::Vector3d h_at_touchdown = rig.fc.controller().disturbance_estimate_n();
  bool held_while_landed = true;
  for (int k = 0; k < 300; ++k) {
    rig.period();
    held_while_landed = held_while_landed &&
                        rig.fc.controller().attitude_integral_rad() == at_touchdown &&
                        rig.fc.controller().disturbance_estimate_n() == h_at_touchdown;
  }
  EXPECT_TRUE(held_while_landed);
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOff), Refusal::kNone);
  rig.run_for(0.2);
  EXPECT_TRUE(rig.fc.controller().attitude_integral_rad().isZero(0.0));
}

// ---------------------------------------------------------------------------
// Bad input.

TEST(FlightControlInput, NonFinitePeriodDuringTouchdownDoesNotStallTheLanding) {
  // One step() with a NaN dt while the landing reference presses on the
  // ground: the command is the held one (finite), and the touchdown is still
  // detected after its dwell. (Fails while FlightControl::watch_touchdown()
  // adds dt_s unchecked: one NaN makes the dwell NaN for as long as the
  // touchdown condition holds, and the vehicle presses on the ground.)
  Rig rig;
  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(1.0);
  ASSERT_EQ(rig.command(FlightCommand::kLand), Refusal::kNone);
  const FlightControlOptions options{};
  ASSERT_TRUE(rig.run_until(
      [&] {
        return rig.world.plant.on_ground() &&
               rig.inputs.fusion.estimate.p_nav_m.z() - rig.fc.reference().p_nav_m.z() >
                   options.touchdown_press_m + 0.02;
      },
      20.0));
  ASSERT_EQ(rig.state(), FlightState::kLanding);
  const AttitudeThrustCommand held = rig.period(kNaN);
  EXPECT_TRUE(finite(held));
  EXPECT_TRUE(rig.run_until([&] { return rig.state() == FlightState::kLanded; }, 3.0))
      << "still " << flight_state_name(rig.state()) << " 3 s after the bad period";
}

// ---------------------------------------------------------------------------
// Real-time discipline.

TEST(FlightControlRealTime, NoAllocationInStepOverAWholeFlight) {
  Rig rig(payload_plant(), Eigen::Vector3d(0.1, 0.2, 0.0), 0.2, 21);
  rig.world.errors.sigma_p_m = 0.002;
  const std::array<Waypoint, 3> path{{
      {.p_nav_m = Eigen::Vector3d(1.0, 0.2, 1.0), .yaw_rad = 0.5, .mode = FlightModeId::kFast},
      {.p_nav_m = Eigen::Vector3d(1.0, 1.2, 1.3), .yaw_rad = -0.5},
      {.p_nav_m = Eigen::Vector3d(0.0, 0.0, 1.0), .yaw_rad = 0.0, .mode = FlightModeId::kAccurate},
  }};
  std::array<bool, kFlightStateCount> visited{};
  auto run_until = [&](FlightState s, double max_s) {
    for (int k = 0; k < std::lround(max_s / kPeriod_s) && rig.state() != s; ++k) {
      rig.period();
      visited[static_cast<std::size_t>(rig.state())] = true;
    }
    return rig.state() == s;
  };
  bool ok = true;
  std::size_t allocations = 0, deallocations = 0;
  {
    executive::AllocationScope scope;
    for (int k = 0; k < 20; ++k) rig.period();
    ok = ok && rig.command(FlightCommand::kFinishPreparation) == Refusal::kNone;
    ok = ok && run_until(FlightState::kLanded, 0.3) == false;  // stays powered off
    ok = ok && rig.command(FlightCommand::kMotorsOn) == Refusal::kNone;
    for (int k = 0; k < 30; ++k) rig.period();
    ok = ok && rig.command(FlightCommand::kTakeOff) == Refusal::kNone;
    visited[static_cast<std::size_t>(rig.state())] = true;
    ok = ok && run_until(FlightState::kFlying, 15.0);
    ok = ok && rig.fly_path(path).accepted();
    for (int k = 0; k < 3000 && !rig.fc.path_complete(); ++k) rig.period();
    ok = ok && rig.fc.path_complete();
    ok = ok && rig.command(FlightCommand::kLand) == Refusal::kNone;
    ok = ok && run_until(FlightState::kLanded, 20.0);
    for (int k = 0; k < 30; ++k) rig.period();
    ok = ok && rig.command(FlightCommand::kTakeOff) == Refusal::kNone;
    ok = ok && run_until(FlightState::kFlying, 15.0);
    ok = ok && rig.command(FlightCommand::kEmergencyLand) == Refusal::kNone;
    visited[static_cast<std::size_t>(rig.state())] = true;
    ok = ok && run_until(FlightState::kPoweredOff, 40.0);
    allocations = scope.allocations();
    deallocations = scope.deallocations();
  }
  EXPECT_TRUE(ok);
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(deallocations, 0u);
  for (std::size_t s = 1; s < kFlightStateCount; ++s) {
    EXPECT_TRUE(visited[s]) << flight_state_name(static_cast<FlightState>(s));
  }
}

}  // namespace
}  // namespace navbox::control
