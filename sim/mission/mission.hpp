// The missions of `navbox-sim fly` and `navbox-rt-sim --mission`: what the
// mission daemon would send to the low-level system (commands and paths, in
// order, each after the state the previous one leads to), and what the world
// does to the vehicle meanwhile (wind, a step disturbance, failures, a
// reference switch). Positions are in the navigation frame N at start-up
// (z up, the take-off point at the origin).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/vehicle/wind_model.hpp"
#include "rt_core/control/flight_state.hpp"
#include "rt_core/control/flight_control.hpp"
#include "sim/mission/obstacle_course.hpp"

namespace navbox::sim {

/// One line of a mission script. The runner executes a line once the
/// previous one is done: a command or a path when it is accepted, a wait when
/// its condition holds.
struct MissionAction {
  enum class Kind { kCommand, kPath, kWaitState, kWaitPathComplete, kWaitSeconds };
  Kind kind = Kind::kWaitSeconds;
  control::FlightCommand command = control::FlightCommand::kFinishPreparation;
  std::vector<control::Waypoint> path;
  control::FlightState state = control::FlightState::kPreparation;
  double seconds = 0.0;
};

/// Something the world does at a time (mission time, s).
struct MissionEvent {
  enum class Kind {
    kDisturbanceStep,  ///< a constant external force from now on (force_nav_n)
    kOdometryFailure,  ///< the VO stops delivering delta poses
    kFusionFailure,    ///< the filter dies: no more cycles, the estimate freezes
    kReferenceSwitch,  ///< LR-INS switch into the current pose (yaw only)
  };
  Kind kind = Kind::kDisturbanceStep;
  double t_s = 0.0;
  Eigen::Vector3d force_nav_n = Eigen::Vector3d::Zero();
};

struct Mission {
  std::string name;
  std::string description;
  std::vector<MissionAction> script;
  std::vector<MissionEvent> events;
  WindOptions wind = WindOptions::calm();
  ObstacleCourse obstacles;
  double timeout_s = 120.0;  ///< the run ends here whatever the script says
};

/// The names make_mission() knows, for --help and errors.
const std::vector<std::string>& mission_names();
/// Throws std::invalid_argument for an unknown name (the message lists them).
Mission make_mission(const std::string& name, double vehicle_mass_kg);

}  // namespace navbox::sim
