// FlightControl in closed loop (flight_control_rig.hpp): the nominal flow of
// Paper 2 Fig. 4, refusals reaching the sender, the reference reset after
// the vehicle was carried, and a reference switch without a transient.
#include "tests/unit/control/flight_control_rig.hpp"

namespace navbox::control {
namespace {

using namespace fc_test;

// ---------------------------------------------------------------------------
// The nominal flow.

TEST(FlightControlFlow, NominalFlightPreparationToMotorsOffIdleOnGroundHoverOneMetreUp) {
  PlantOptions plant;
  plant.external_force_nav_n = Eigen::Vector3d(0.3, -0.2, -0.4);  // light wind and payload
  const Eigen::Vector3d start(0.4, -0.3, 0.0);
  Rig rig(plant, start, 0.3, 7);
  rig.world.errors.sigma_p_m = 0.002;  // a slightly noisy fusion
  rig.world.errors.sigma_v_mps = 0.005;

  int ground_periods = 0, ground_not_idle = 0;
  auto ground_run = [&](double s) {
    const auto n = static_cast<int>(std::lround(s / kPeriod_s));
    for (int i = 0; i < n; ++i) {
      ++ground_periods;
      if (!motors_idle(rig.period())) ++ground_not_idle;
    }
  };

  EXPECT_EQ(rig.state(), FlightState::kPreparation);
  ground_run(0.5);
  ASSERT_EQ(rig.command(FlightCommand::kFinishPreparation), Refusal::kNone);
  EXPECT_EQ(rig.state(), FlightState::kPoweredOff);
  ground_run(0.5);
  EXPECT_TRUE(rig.fc.machine().fusion_ready());
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOn), Refusal::kNone);
  EXPECT_EQ(rig.state(), FlightState::kLanded);
  ground_run(0.5);

  const Eigen::Vector3d takeoff_point = rig.world.plant.p_nav_m();
  ASSERT_EQ(rig.command(FlightCommand::kTakeOff), Refusal::kNone);
  EXPECT_EQ(rig.state(), FlightState::kTakingOff);
  rig.period();  // the take-off's first period sets the hover point
  EXPECT_LT((rig.fc.generator().target_nav_m() - (takeoff_point + 1.0 * kUp)).norm(), 0.01)
      << "hover point " << rig.fc.generator().target_nav_m().transpose();
  double max_takeoff_thrust = 0.0;
  const double takeoff_t_s = rig.world.t_s();
  ASSERT_TRUE(rig.run_until(
      [&] {
        max_takeoff_thrust = std::max(max_takeoff_thrust, rig.command_sent.thrust_fraction);
        return rig.state() == FlightState::kFlying;
      },
      15.0));
  figure("takeoff_to_flying_s", rig.world.t_s() - takeoff_t_s);
  EXPECT_GT(max_takeoff_thrust, 0.5);  // the motors really lifted it
  const Eigen::Vector3d hover_point = rig.fc.generator().target_nav_m();
  EXPECT_LT((hover_point - (takeoff_point + 1.0 * kUp)).norm(), 0.01);
  EXPECT_NEAR(rig.world.plant.p_nav_m().z(), takeoff_point.z() + 1.0, 0.15);  // waypoint radius
  rig.run_for(3.0);
  const double hover_error_m = (rig.world.plant.p_nav_m() - hover_point).norm();
  figure("hover_error_after_3s_m", hover_error_m);
  EXPECT_LT(hover_error_m, 0.03);

  const std::array<Waypoint, 2> path{{
      {.p_nav_m = takeoff_point + Eigen::Vector3d(1.0, 0.0, 1.2), .yaw_rad = 0.8},
      {.p_nav_m = takeoff_point + Eigen::Vector3d(1.0, 1.0, 1.0), .yaw_rad = -0.4},
  }};
  const PathCommandResult accepted = rig.fly_path(path);
  EXPECT_TRUE(accepted.accepted());
  ASSERT_TRUE(rig.run_until([&] { return rig.fc.path_complete(); }, 30.0));
  EXPECT_EQ(rig.state(), FlightState::kFlying);
  EXPECT_LT((rig.world.plant.p_nav_m() - path[1].p_nav_m).norm(), 0.15);
  EXPECT_NEAR(wrap_pi(rig.world.plant.yaw_rad() - path[1].yaw_rad), 0.0, 0.1);

  rig.world.plant.forget_contacts();
  ASSERT_EQ(rig.command(FlightCommand::kLand), Refusal::kNone);
  EXPECT_EQ(rig.state(), FlightState::kLanding);
  const double land_t_s = rig.world.t_s();
  double contact_t_s = kNaN;
  ASSERT_TRUE(rig.run_until(
      [&] {
        if (rig.world.plant.on_ground() && !std::isfinite(contact_t_s))
          contact_t_s = rig.world.t_s();
        return rig.state() == FlightState::kLanded;
      },
      20.0));
  figure("land_to_touchdown_s", rig.world.t_s() - land_t_s);
  figure("contact_to_touchdown_s", rig.world.t_s() - contact_t_s);
  figure("landing_contact_speed_mps", rig.world.plant.max_contact_speed_mps());
  EXPECT_TRUE(motors_idle(rig.command_sent)) << "the touchdown period stops the motors";
  EXPECT_TRUE(rig.world.plant.on_ground());
  EXPECT_EQ(rig.world.plant.contacts(), 1);
  EXPECT_LT(rig.world.plant.max_contact_speed_mps(), 0.5);
  EXPECT_LT((rig.world.plant.p_nav_m().head<2>() - path[1].p_nav_m.head<2>()).norm(), 0.1);
  ground_run(1.0);
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOff), Refusal::kNone);
  EXPECT_EQ(rig.state(), FlightState::kPoweredOff);
  ground_run(0.5);
  EXPECT_EQ(ground_not_idle, 0) << "of " << ground_periods << " periods on the ground";

  // Fig. 4's path, each edge once.
  struct Edge {
    FlightState from, to;
    FlightEvent event;
  };
  const std::array<Edge, 7> expected{{
      {FlightState::kPreparation, FlightState::kPoweredOff, FlightEvent::kCommand},
      {FlightState::kPoweredOff, FlightState::kLanded, FlightEvent::kCommand},
      {FlightState::kLanded, FlightState::kTakingOff, FlightEvent::kCommand},
      {FlightState::kTakingOff, FlightState::kFlying, FlightEvent::kTakeoffComplete},
      {FlightState::kFlying, FlightState::kLanding, FlightEvent::kCommand},
      {FlightState::kLanding, FlightState::kLanded, FlightEvent::kTouchdown},
      {FlightState::kLanded, FlightState::kPoweredOff, FlightEvent::kCommand},
  }};
  const TransitionLog& log = rig.fc.machine().transitions();
  ASSERT_EQ(log.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(log.at(i).from, expected[i].from) << i;
    EXPECT_EQ(log.at(i).to, expected[i].to) << i;
    EXPECT_EQ(log.at(i).event, expected[i].event) << i;
  }
  EXPECT_FALSE(rig.fc.last_failure().has_value());
}

// ---------------------------------------------------------------------------
// Refusals.

TEST(FlightControlCommands, RefusalsOfTheStateMachineReachTheSenderUnchanged) {
  Rig rig;
  const StateMachineCounters& counters = rig.fc.machine().counters();
  auto expect_refused = [&](FlightCommand c, Refusal expected) {
    const FlightState before = rig.state();
    const std::uint64_t n_before = counters.refused(expected);
    EXPECT_EQ(rig.command(c), expected)
        << flight_command_name(c) << " in " << flight_state_name(before);
    EXPECT_EQ(rig.state(), before);
    EXPECT_EQ(counters.refused(expected), n_before + 1) << "the state machine's own refusal";
  };
  rig.run_for(0.2);
  expect_refused(FlightCommand::kTakeOff, Refusal::kNotLanded);
  expect_refused(FlightCommand::kMotorsOn, Refusal::kNotPoweredOff);
  ASSERT_EQ(rig.command(FlightCommand::kFinishPreparation), Refusal::kNone);
  rig.run_for(0.3);
  expect_refused(FlightCommand::kTakeOff, Refusal::kNotLanded);  // powered off
  expect_refused(FlightCommand::kLand, Refusal::kNotAirborne);
  expect_refused(FlightCommand::kEmergencyLand, Refusal::kNotAirborne);
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOn), Refusal::kNone);
  rig.run_for(0.3);

  // A path while landed: the state machine's reason; the generator never saw it.
  const std::array<Waypoint, 1> one{{{.p_nav_m = Eigen::Vector3d(1.0, 0.0, 1.0)}}};
  const PathCommandResult landed_path = rig.fly_path(one);
  EXPECT_EQ(landed_path.refusal, Refusal::kNotFlying);
  EXPECT_EQ(landed_path.path, PathRefusal::kNone);
  EXPECT_FALSE(landed_path.accepted());
  EXPECT_EQ(rig.state(), FlightState::kLanded);
  EXPECT_EQ(
      rig.fc.generator().counters().accepted_paths + rig.fc.generator().counters().refused_paths,
      0u);
  // kFlyPath without a path (a command message) is refused, nothing changes.
  EXPECT_EQ(rig.command(FlightCommand::kFlyPath), Refusal::kUnknownCommand);
  EXPECT_EQ(rig.state(), FlightState::kLanded);
  expect_refused(FlightCommand::kMotorsOn, Refusal::kNotPoweredOff);
  // A command earlier than the last event.
  EXPECT_EQ(rig.fc.command(FlightCommand::kTakeOff, rig.world.t_s() - 1.0), Refusal::kBadTime);
  EXPECT_EQ(rig.fc.command(FlightCommand::kTakeOff, kNaN), Refusal::kBadTime);
  EXPECT_EQ(rig.state(), FlightState::kLanded);

  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(1.0);
  const Eigen::Vector3d target = rig.fc.generator().target_nav_m();
  const std::uint64_t paths_before = rig.fc.generator().counters().accepted_paths;
  // An empty path while flying: the state machine accepts, the generator refuses.
  const PathCommandResult empty = rig.fly_path(std::span<const Waypoint>{});
  EXPECT_EQ(empty.refusal, Refusal::kNone);
  EXPECT_EQ(empty.path, PathRefusal::kEmpty);
  EXPECT_FALSE(empty.accepted());
  std::array<Waypoint, ReferenceGenerator::kMaxWaypoints + 1> too_long{};
  EXPECT_EQ(rig.fly_path(too_long).path, PathRefusal::kTooLong);
  std::array<Waypoint, 2> bad{
      {{.p_nav_m = Eigen::Vector3d(1.0, 0.0, 1.0)}, {.p_nav_m = Eigen::Vector3d(kNaN, 0.0, 1.0)}}};
  EXPECT_EQ(rig.fly_path(bad).path, PathRefusal::kNotFinite);
  EXPECT_EQ(rig.fc.generator().counters().accepted_paths, paths_before);
  EXPECT_EQ(rig.fc.generator().activity(), ReferenceActivity::kHold);
  EXPECT_EQ(rig.fc.generator().target_nav_m(), target);
  EXPECT_EQ(rig.state(), FlightState::kFlying);
  EXPECT_EQ(rig.command(FlightCommand::kFlyPath), Refusal::kUnknownCommand);
  expect_refused(FlightCommand::kMotorsOff, Refusal::kNotLanded);
  expect_refused(FlightCommand::kTakeOff, Refusal::kNotLanded);
  rig.run_for(1.0);  // nothing of it disturbed the hover
  EXPECT_EQ(rig.state(), FlightState::kFlying);
  EXPECT_LT((rig.world.plant.p_nav_m() - target).norm(), 0.05);
  ASSERT_TRUE(land(rig));
  expect_refused(FlightCommand::kLand, Refusal::kNotAirborne);
}

// ---------------------------------------------------------------------------
// Reference reset (Paper 3 §4.5).

TEST(FlightControlReference, CarriedWhileLandedTakesOffAboveTheNewSpotWithoutTransient) {
  Rig rig;
  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(1.0);
  ASSERT_TRUE(land(rig));
  rig.run_for(0.5);
  const Eigen::Vector3d old_spot = rig.world.plant.p_nav_m();
  EXPECT_FALSE(rig.fc.machine().reference_reset_required());
  EXPECT_LT((rig.fc.generator().target_nav_m().head<2>() - old_spot.head<2>()).norm(), 0.05);

  // Carried 1 m sideways within 1 s, motors on (landed).
  const Eigen::Vector3d new_spot = old_spot + Eigen::Vector3d(0.0, 1.0, 0.0);
  for (int k = 1; k <= 100; ++k) {
    rig.world.plant.carry_to(old_spot + (k / 100.0) * (new_spot - old_spot));
    EXPECT_TRUE(motors_idle(rig.period()));
  }
  rig.run_for(0.5);
  EXPECT_EQ(rig.state(), FlightState::kLanded);
  // Reset while still landed, each time the estimate had moved more than
  // moved_threshold_m from the last rest position: the reference followed the
  // carried vehicle to within that threshold.
  const double threshold_m = LowLevelStateMachineOptions{}.moved_threshold_m;
  EXPECT_FALSE(rig.fc.machine().reference_reset_required());
  EXPECT_GT((rig.fc.reference().p_nav_m - old_spot).norm(), 1.0 - threshold_m);
  EXPECT_LE((rig.fc.reference().p_nav_m - new_spot).norm(), threshold_m);
  figure("carried_landed_reference_to_new_spot_m", (rig.fc.reference().p_nav_m - new_spot).norm());

  ASSERT_EQ(rig.command(FlightCommand::kTakeOff), Refusal::kNone);
  double max_plant_xy_m = 0.0, max_reference_xy_m = 0.0, max_tilt_rad = 0.0;
  rig.period();  // the take-off's first period: the reference starts at the new spot
  ASSERT_TRUE(rig.run_until(
      [&] {
        max_plant_xy_m =
            std::max(max_plant_xy_m, (rig.world.plant.p_nav_m() - new_spot).head<2>().norm());
        max_reference_xy_m =
            std::max(max_reference_xy_m, (rig.fc.reference().p_nav_m - new_spot).head<2>().norm());
        max_tilt_rad = std::max(max_tilt_rad,
                                std::hypot(rig.command_sent.roll_rad, rig.command_sent.pitch_rad));
        return rig.state() == FlightState::kFlying;
      },
      15.0));
  figure("carried_takeoff_max_xy_excursion_m", max_plant_xy_m);
  figure("carried_takeoff_max_tilt_rad", max_tilt_rad);
  EXPECT_LT((rig.fc.generator().target_nav_m() - (new_spot + kUp)).norm(), 1e-9);
  EXPECT_LT(max_reference_xy_m, 1e-9);
  EXPECT_LT(max_plant_xy_m, 0.02);
  EXPECT_LT(max_tilt_rad, 0.02);  // no lean toward the old spot
  rig.run_for(2.0);
  EXPECT_LT((rig.world.plant.p_nav_m() - (new_spot + kUp)).norm(), 0.03);
}

// ---------------------------------------------------------------------------
// Reference switch.

/// The estimate as the fusion reports it after a switch x' = R^T (x - p_ref).
FlightControlInputs in_switched_frame(FlightControlInputs in, const Eigen::Matrix3d& r,
                                      const Eigen::Vector3d& p_ref) {
  EstimateSample& e = in.fusion.estimate;
  e.p_nav_m = r.transpose() * (e.p_nav_m - p_ref);
  e.v_nav_mps = r.transpose() * e.v_nav_mps;
  e.a_nav_mps2 = r.transpose() * e.a_nav_mps2;
  e.q_nav_body = Eigen::Quaterniond(r.transpose()) * e.q_nav_body;
  return in;
}

TEST(FlightControlReference, ReferenceSwitchInHoverLeavesTheCommandUnchanged) {
  // Wind and an autopilot roll error, so that observer and integrators hold
  // non-zero states that the switch must carry over.
  PlantOptions plant;
  plant.external_force_nav_n = Eigen::Vector3d(0.8, -0.5, -0.3);
  plant.autopilot_roll_offset_rad = 0.03;
  World world(plant, Eigen::Vector3d(0.2, 0.1, 0.0), 0.4, 3);
  FlightControl a{FlightControlOptions{}}, b{FlightControlOptions{}};
  bool switched = false;
  const double yaw_shift_rad = 0.5;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw_shift_rad, kUp).toRotationMatrix();
  const Eigen::Vector3d p_ref(0.7, -0.4, 0.2);
  double max_diff_before = 0.0, max_diff_after = 0.0, max_reference_diff_m = 0.0;
  int state_mismatches = 0, periods_after = 0;
  auto period = [&] {
    const FlightControlInputs in = world.sense();
    const AttitudeThrustCommand ua = a.step(in, kPeriod_s);
    const AttitudeThrustCommand ub =
        b.step(switched ? in_switched_frame(in, r, p_ref) : in, kPeriod_s);
    if (switched) {
      max_diff_after = std::max(max_diff_after, max_difference(ua, ub));
      const Eigen::Vector3d rb = r * b.reference().p_nav_m + p_ref;  // back in a's frame
      max_reference_diff_m = std::max(max_reference_diff_m, (rb - a.reference().p_nav_m).norm());
      ++periods_after;
    } else {
      max_diff_before = std::max(max_diff_before, max_difference(ua, ub));
    }
    if (a.state() != b.state()) ++state_mismatches;
    world.advance(ua);
  };
  auto both = [&](FlightCommand c) {
    const Refusal ra = a.command(c, world.t_s());
    const Refusal rb = b.command(c, world.t_s());
    EXPECT_EQ(ra, rb);
    return ra;
  };
  auto run_until = [&](auto done, double max_s) {
    for (int k = 0; k < std::lround(max_s / kPeriod_s); ++k) {
      if (done()) return true;
      period();
    }
    return done();
  };
  for (int k = 0; k < 20; ++k) period();
  ASSERT_EQ(both(FlightCommand::kFinishPreparation), Refusal::kNone);
  for (int k = 0; k < 30; ++k) period();
  ASSERT_EQ(both(FlightCommand::kMotorsOn), Refusal::kNone);
  for (int k = 0; k < 30; ++k) period();
  ASSERT_EQ(both(FlightCommand::kTakeOff), Refusal::kNone);
  ASSERT_TRUE(run_until([&] { return a.state() == FlightState::kFlying; }, 15.0));
  for (int k = 0; k < 300; ++k) period();  // hover: observer and integrators settle
  EXPECT_EQ(max_diff_before, 0.0);
  EXPECT_GT(a.controller().disturbance_estimate_n().head<2>().norm(), 0.5);
  EXPECT_GT(std::abs(a.controller().attitude_integral_rad().x()), 0.01);

  b.on_reference_switch(r, p_ref);
  switched = true;
  for (int k = 0; k < 200; ++k) period();  // hover on
  const std::array<Waypoint, 2> path_a{{
      {.p_nav_m = Eigen::Vector3d(1.2, 0.6, 1.4), .yaw_rad = -0.6},
      {.p_nav_m = Eigen::Vector3d(0.0, 1.0, 1.0), .yaw_rad = 1.2},
  }};
  std::array<Waypoint, 2> path_b = path_a;
  for (Waypoint& w : path_b) {
    w.p_nav_m = r.transpose() * (w.p_nav_m - p_ref);
    w.yaw_rad = wrap_pi(w.yaw_rad - yaw_shift_rad);
  }
  EXPECT_TRUE(a.fly_path(path_a, world.t_s()).accepted());
  EXPECT_TRUE(b.fly_path(path_b, world.t_s()).accepted());
  ASSERT_TRUE(run_until([&] { return a.path_complete(); }, 30.0));
  EXPECT_TRUE(b.path_complete());
  ASSERT_EQ(both(FlightCommand::kLand), Refusal::kNone);
  ASSERT_TRUE(run_until([&] { return a.state() == FlightState::kLanded; }, 20.0));
  for (int k = 0; k < 20; ++k) period();
  figure("switch_max_command_difference", max_diff_after);
  figure("switch_max_reference_difference_m", max_reference_diff_m);
  figure("switch_periods_compared", periods_after);
  EXPECT_EQ(b.state(), FlightState::kLanded);
  EXPECT_EQ(state_mismatches, 0);
  EXPECT_LT(max_diff_after, 1e-6);
  EXPECT_LT(max_reference_diff_m, 1e-6);
}

}  // namespace
}  // namespace navbox::control
