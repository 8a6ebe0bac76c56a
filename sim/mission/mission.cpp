#include "sim/mission/mission.hpp"

#include <stdexcept>

namespace navbox::sim {

namespace {

using control::FlightCommand;
using control::FlightModeId;
using control::FlightState;
using Kind = MissionAction::Kind;

MissionAction command(FlightCommand c) { return {.kind = Kind::kCommand, .command = c}; }
MissionAction wait_state(FlightState s) { return {.kind = Kind::kWaitState, .state = s}; }
MissionAction wait_s(double s) { return {.kind = Kind::kWaitSeconds, .seconds = s}; }
MissionAction path(std::vector<control::Waypoint> w) { return {.kind = Kind::kPath, .path = std::move(w)}; }
MissionAction wait_path() { return {.kind = Kind::kWaitPathComplete}; }

control::Waypoint wp(double x, double y, double z, double yaw_rad, FlightModeId mode) {
  return {.p_nav_m = Eigen::Vector3d(x, y, z), .yaw_rad = yaw_rad, .mode = mode};
}

/// Preparation → powered off (the fusion initializes at rest) → motors on →
/// take off → flying.
void take_off(Mission& m) {
  m.script.push_back(wait_s(0.5));
  m.script.push_back(command(FlightCommand::kFinishPreparation));
  m.script.push_back(wait_s(1.0));
  m.script.push_back(command(FlightCommand::kMotorsOn));
  m.script.push_back(wait_s(0.5));
  m.script.push_back(command(FlightCommand::kTakeOff));
  m.script.push_back(wait_state(FlightState::kFlying));
}

/// Land → landed → motors off.
void land(Mission& m) {
  m.script.push_back(command(FlightCommand::kLand));
  m.script.push_back(wait_state(FlightState::kLanded));
  m.script.push_back(wait_s(0.5));
  m.script.push_back(command(FlightCommand::kMotorsOff));
}

Mission square() {
  Mission m{.name = "square", .description = "hover, a 2 m square at 1 m (careful), land"};
  take_off(m);
  m.script.push_back(wait_s(2.0));
  m.script.push_back(path({wp(2, 0, 1, 0, FlightModeId::kCareful), wp(2, 2, 1, 0, FlightModeId::kCareful),
                           wp(0, 2, 1, 0, FlightModeId::kCareful), wp(0, 0, 1, 0, FlightModeId::kCareful)}));
  m.script.push_back(wait_path());
  m.script.push_back(wait_s(2.0));
  land(m);
  m.timeout_s = 90.0;
  return m;
}

Mission hop() {
  Mission m{.name = "hop", .description = "take off to 1 m, hover 3 s, land (the shortest closed-loop flight)"};
  take_off(m);
  m.script.push_back(wait_s(3.0));
  land(m);
  m.timeout_s = 40.0;
  return m;
}

Mission window() {
  Mission m{.name = "window",
            .description = "a 1.8 m corridor and a 1.25 m window (centre 1.2 m high) for a 0.77 m vehicle "
                           "(Paper 3 §5.4), accurate through the window"};
  m.obstacles = ObstacleCourse::corridor_with_window(1.0, 8.0, 1.8, 4.5, 1.25, 1.2);
  take_off(m);
  m.script.push_back(path({wp(0.5, 0, 1.2, 0, FlightModeId::kCareful), wp(3.5, 0, 1.2, 0, FlightModeId::kFast),
                           wp(5.5, 0, 1.2, 0, FlightModeId::kAccurate),
                           wp(7.0, 0, 1.2, 0, FlightModeId::kCareful)}));
  m.script.push_back(wait_path());
  m.script.push_back(wait_s(1.0));
  land(m);
  m.timeout_s = 90.0;
  return m;
}

Mission gusts() {
  Mission m{.name = "gusts", .description = "outdoor: 2 m/s wind, gusts up to 4 m/s and turbulence, a 4 m square "
                                            "at 2 m (fast)"};
  m.wind = WindOptions::gusty_outdoor();
  take_off(m);
  m.script.push_back(path({wp(0, 0, 2, 0, FlightModeId::kCareful), wp(4, 0, 2, 0, FlightModeId::kFast),
                           wp(4, 4, 2, 0, FlightModeId::kFast), wp(0, 4, 2, 0, FlightModeId::kFast),
                           wp(0, 0, 2, 0, FlightModeId::kFast)}));
  m.script.push_back(wait_path());
  m.script.push_back(wait_s(2.0));
  land(m);
  m.timeout_s = 120.0;
  return m;
}

/// The square at 1.5 m with a failure injected while flying the second side.
Mission failsafe(MissionEvent::Kind failure, const char* name, const char* description) {
  Mission m{.name = name, .description = description};
  take_off(m);
  m.script.push_back(path({wp(2, 0, 1.5, 0, FlightModeId::kCareful), wp(2, 2, 1.5, 0, FlightModeId::kCareful),
                           wp(0, 2, 1.5, 0, FlightModeId::kCareful), wp(0, 0, 1.5, 0, FlightModeId::kCareful)}));
  m.script.push_back(wait_path());
  land(m);
  m.events.push_back({.kind = failure, .t_s = 14.0});
  m.timeout_s = 60.0;
  return m;
}

Mission disturbance(double mass_kg) {
  Mission m{.name = "disturbance",
            .description = "hover at 1 m; at 10 s a constant 2 m/s^2 horizontal disturbance (x) starts"};
  take_off(m);
  m.script.push_back(wait_s(18.0));
  land(m);
  m.events.push_back({.kind = MissionEvent::Kind::kDisturbanceStep, .t_s = 10.0,
                      .force_nav_n = Eigen::Vector3d(2.0 * mass_kg, 0.0, 0.0)});
  m.timeout_s = 60.0;
  return m;
}

Mission reference_switch() {
  Mission m{.name = "switch",
            .description = "a straight 4 m flight at 1 m with an LR-INS reference switch (yaw only) half way"};
  take_off(m);
  m.script.push_back(path({wp(4, 0, 1, 0, FlightModeId::kCareful), wp(4, 1, 1, 0, FlightModeId::kCareful)}));
  m.script.push_back(wait_path());
  land(m);
  m.events.push_back({.kind = MissionEvent::Kind::kReferenceSwitch, .t_s = 9.0});
  m.timeout_s = 60.0;
  return m;
}

}  // namespace

const std::vector<std::string>& mission_names() {
  static const std::vector<std::string> names = {"square", "window", "gusts", "failsafe", "failsafe-fusion",
                                                 "disturbance", "switch", "hop"};
  return names;
}

Mission make_mission(const std::string& name, double vehicle_mass_kg) {
  if (name == "square") return square();
  if (name == "window") return window();
  if (name == "gusts") return gusts();
  if (name == "failsafe") {
    return failsafe(MissionEvent::Kind::kOdometryFailure, "failsafe",
                    "the square at 1.5 m; at 14 s the odometry dies (the fusion runs on IMU and barometer alone "
                    "and diverges): emergency landing on the raw barometric altitude");
  }
  if (name == "failsafe-fusion") {
    return failsafe(MissionEvent::Kind::kFusionFailure, "failsafe-fusion",
                    "the square at 1.5 m; at 14 s the fusion dies (no more filter cycles): emergency landing");
  }
  if (name == "disturbance") return disturbance(vehicle_mass_kg);
  if (name == "switch") return reference_switch();
  if (name == "hop") return hop();
  std::string known;
  for (const auto& n : mission_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown mission '" + name + "' (known: " + known + ")");
}

}  // namespace navbox::sim
