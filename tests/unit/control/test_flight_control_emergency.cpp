// FlightControl in closed loop (flight_control_rig.hpp): emergency landings
// on a fusion or autopilot-link failure (Paper 2 §2.2: level, raw altitude
// only, motors stop on the ground).
#include "tests/unit/control/flight_control_rig.hpp"

namespace navbox::control {
namespace {

using namespace fc_test;

enum class Fault : std::uint8_t { kNotFiniteEstimate, kFrozenFilterCycle, kAutopilotLink };

struct EmergencyRun {
  double detection_latency_s = kNaN;  ///< failure -> emergency landing
  std::optional<FusionFailure> failure;
  bool level_throughout = true;  ///< roll = pitch = yaw rate = 0 in every emergency period
  bool finite_throughout = true;
  double min_thrust = 1.0, max_thrust = 0.0;  ///< while descending
  bool touched_down = false;                  ///< the descent's own verdict
  double motors_stop_after_s = kNaN;          ///< failure -> powered off
  double altitude_at_failure_m = kNaN;
  bool stopped_on_ground = false;   ///< the plant was on the ground when the motors stopped
  double contact_speed_mps = kNaN;  ///< hardest contact after the failure
  bool idle_after = true;           ///< motors idle once powered off
  double descent_hover_fraction = kNaN;
  double true_hover_fraction = kNaN;
  std::uint64_t descent_bad_times = 0;  ///< EmergencyDescentCounters::bad_times at the end
  FlightState final_state = FlightState::kPreparation;
};

/// Autopilot failsafe while the link is down (drivers/autopilot_can/PROTOCOL.md:
/// level, thrust below hover).
constexpr AttitudeThrustCommand kAutopilotFailsafe{0.0, 0.0, 0.0, 0.45};
constexpr double kLinkDown_s = 0.3;

/// Armed, taken off and flown for hover_s: the state a failure hits.
[[nodiscard]] ::testing::AssertionResult airborne(Rig& rig, double hover_s) {
  ::testing::AssertionResult took_off = arm_and_take_off(rig);
  if (took_off) rig.run_for(hover_s);
  return took_off;
}

EmergencyRun fly_into(Fault fault, Rig& rig) {
  EmergencyRun run;
  run.true_hover_fraction = rig.world.plant.true_hover_fraction();
  const double t_fault = rig.world.t_s();
  run.altitude_at_failure_m = rig.world.plant.p_nav_m().z();
  rig.world.plant.forget_contacts();
  switch (fault) {
    case Fault::kNotFiniteEstimate:
      rig.world.faults.estimate_not_finite = true;
      break;
    case Fault::kFrozenFilterCycle:
      rig.world.faults.filter_frozen_at_s = t_fault;
      break;
    case Fault::kAutopilotLink:
      rig.world.faults.autopilot_link_lost = true;
      break;
  }
  const auto max_periods = static_cast<int>(40.0 / kPeriod_s);
  for (int k = 0; k < max_periods; ++k) {
    const double t = rig.world.t_s();
    const bool link_down = fault == Fault::kAutopilotLink && t < t_fault + kLinkDown_s;
    rig.world.faults.autopilot_link_lost = link_down;
    const AttitudeThrustCommand u =
        rig.period(kPeriod_s, link_down ? std::optional(kAutopilotFailsafe) : std::nullopt);
    run.finite_throughout = run.finite_throughout && finite(u);
    const FlightState s = rig.state();
    if (s == FlightState::kEmergencyLanding) {
      if (!std::isfinite(run.detection_latency_s)) {
        run.detection_latency_s = t - t_fault;
        run.descent_hover_fraction = rig.fc.descent().hover_thrust_fraction();
      }
      run.level_throughout = run.level_throughout && level(u);
      run.min_thrust = std::min(run.min_thrust, u.thrust_fraction);
      run.max_thrust = std::max(run.max_thrust, u.thrust_fraction);
    } else if (std::isfinite(run.detection_latency_s)) {  // left the emergency landing
      if (!std::isfinite(run.motors_stop_after_s)) {
        run.motors_stop_after_s = t - t_fault;
        run.stopped_on_ground = rig.world.plant.on_ground();
        run.touched_down = rig.fc.descent().touched_down();
        run.level_throughout = run.level_throughout && level(u);
      }
      run.idle_after = run.idle_after && motors_idle(u);
      if (t > t_fault + run.motors_stop_after_s + 1.0) break;  // 1 s powered off
    }
  }
  run.failure = rig.fc.last_failure();
  run.contact_speed_mps =
      rig.world.plant.contacts() > 0 ? rig.world.plant.max_contact_speed_mps() : kNaN;
  run.final_state = rig.state();
  run.descent_bad_times = rig.fc.descent().counters().bad_times;
  return run;
}

void expect_emergency_landing(const EmergencyRun& run, FusionFailure expected, const char* tag) {
  SCOPED_TRACE(tag);
  ASSERT_TRUE(std::isfinite(run.detection_latency_s)) << "no emergency landing";
  EXPECT_LE(run.detection_latency_s, 0.5);
  ASSERT_TRUE(run.failure.has_value());
  EXPECT_EQ(*run.failure, expected) << fusion_failure_name(*run.failure);
  EXPECT_TRUE(run.finite_throughout);
  EXPECT_TRUE(run.level_throughout);
  EXPECT_GT(run.min_thrust, 0.0);  // never dropped while descending
  EXPECT_LT(run.max_thrust, 1.0);
  EXPECT_NEAR(run.descent_hover_fraction, run.true_hover_fraction, 0.01);
  EXPECT_TRUE(run.touched_down);
  EXPECT_TRUE(run.stopped_on_ground) << "motors stopped in the air";
  EXPECT_EQ(run.final_state, FlightState::kPoweredOff);
  EXPECT_TRUE(run.idle_after);
  ASSERT_TRUE(std::isfinite(run.contact_speed_mps)) << "never reached the ground";
  EXPECT_LE(run.contact_speed_mps, 1.0);
  EXPECT_GT(run.altitude_at_failure_m, 0.8);  // it was really in the air
  const std::string prefix = std::string("emergency_") + tag + "_";
  figure((prefix + "detection_latency_s").c_str(), run.detection_latency_s);
  figure((prefix + "contact_speed_mps").c_str(), run.contact_speed_mps);
  figure((prefix + "motors_stop_after_s").c_str(), run.motors_stop_after_s);
  figure((prefix + "descent_hover_fraction").c_str(), run.descent_hover_fraction);
  figure((prefix + "descent_bad_times").c_str(), static_cast<double>(run.descent_bad_times));
}

TEST(FlightControlEmergency, NonFiniteEstimateAirborneLandsLevelOnRawAltitude) {
  Rig rig(payload_plant(), Eigen::Vector3d::Zero(), 0.0, 11);
  ASSERT_TRUE(airborne(rig, 3.0));
  const EmergencyRun run = fly_into(Fault::kNotFiniteEstimate, rig);
  expect_emergency_landing(run, FusionFailure::kNotFinite, "not_finite");
  EXPECT_LE(run.detection_latency_s, kPeriod_s);            // the cycle that sees it
  EXPECT_GT(rig.fc.descent().counters().samples_used, 0u);  // it flew on the barometer
}

TEST(FlightControlEmergency, FrozenFilterCycleAirborneLandsLevelOnRawAltitude) {
  Rig rig(payload_plant(), Eigen::Vector3d::Zero(), 0.0, 12);
  ASSERT_TRUE(airborne(rig, 3.0));
  const EmergencyRun run = fly_into(Fault::kFrozenFilterCycle, rig);
  expect_emergency_landing(run, FusionFailure::kFusionSilent, "frozen_filter");
  EXPECT_GT(run.detection_latency_s, 0.15);  // the silence threshold, not earlier
}

TEST(FlightControlEmergency, AutopilotLinkLostWhileFlyingEmergencyLands) {
  Rig rig(payload_plant(), Eigen::Vector3d::Zero(), 0.0, 13);
  ASSERT_TRUE(airborne(rig, 3.0));
  const EmergencyRun run = fly_into(Fault::kAutopilotLink, rig);
  expect_emergency_landing(run, FusionFailure::kAutopilotLost, "autopilot_link");
  EXPECT_LE(run.detection_latency_s, kPeriod_s);
}

TEST(FlightControlEmergency, AutopilotLinkLostOnTheGroundRefusesWithTheAutopilotReason) {
  // On the ground the state stays; motors on / take off are refused, and the
  // reason is the autopilot's (flight_state.hpp: kAutopilotNotReady), not the
  // fusion's, which is healthy. (Fails while FlightControl::supervise()
  // withdraws the fusion's readiness on any failure, kAutopilotLost included.)
  Rig rig;
  rig.run_for(0.2);
  ASSERT_EQ(rig.command(FlightCommand::kFinishPreparation), Refusal::kNone);
  rig.run_for(0.3);
  rig.world.faults.autopilot_link_lost = true;
  rig.run_for(0.3);
  EXPECT_EQ(rig.state(), FlightState::kPoweredOff);
  EXPECT_EQ(rig.command(FlightCommand::kMotorsOn), Refusal::kAutopilotNotReady);
  rig.world.faults.autopilot_link_lost = false;
  rig.run_for(0.1);
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOn), Refusal::kNone);
  rig.run_for(0.3);
  rig.world.faults.autopilot_link_lost = true;
  rig.run_for(0.3);
  EXPECT_EQ(rig.state(), FlightState::kLanded);
  EXPECT_TRUE(motors_idle(rig.command_sent));
  EXPECT_EQ(rig.command(FlightCommand::kTakeOff), Refusal::kAutopilotNotReady);
  rig.world.faults.autopilot_link_lost = false;
  rig.run_for(0.1);
  EXPECT_EQ(rig.command(FlightCommand::kTakeOff), Refusal::kNone);
}

TEST(FlightControlEmergency, LastFailureNamesTheFailureOfTheCurrentEmergency) {
  // Two flights in one life of the object: the first ends in an emergency
  // landing on a lost autopilot link, the second on a non-finite estimate.
  // (Fails while FlightControl::supervise() keeps the first failure forever.)
  Rig rig(payload_plant(), Eigen::Vector3d::Zero(), 0.0, 14);
  ASSERT_TRUE(airborne(rig, 2.0));
  const EmergencyRun first = fly_into(Fault::kAutopilotLink, rig);
  ASSERT_EQ(first.final_state, FlightState::kPoweredOff);
  ASSERT_EQ(rig.fc.last_failure(), std::optional(FusionFailure::kAutopilotLost));
  // Re-armed after the (healthy) fusion re-initialized on the ground.
  ASSERT_TRUE(airborne(rig, 2.0));
  const EmergencyRun second = fly_into(Fault::kNotFiniteEstimate, rig);
  EXPECT_EQ(second.final_state, FlightState::kPoweredOff);
  const Transition& t =
      rig.fc.machine().transitions().at(rig.fc.machine().transitions().size() - 2);
  EXPECT_EQ(t.to, FlightState::kEmergencyLanding);
  EXPECT_EQ(t.failure, FusionFailure::kNotFinite);  // the state machine knows
  EXPECT_EQ(rig.fc.last_failure(), std::optional(FusionFailure::kNotFinite))
      << "last_failure() still names the first flight's failure";
}

}  // namespace
}  // namespace navbox::control
