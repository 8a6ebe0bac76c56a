// `navbox-sim fly`: a mission flown closed loop in virtual time. The
// controller is fed by the LR-INS estimate, never by the truth:
//
//   SimulatedQuadrotor (1 kHz truth: autopilot attitude loop, motors, rigid
//   body, drag, wind, ground) ─► ImuModel (ADIS16407) ─► LR-INS ◄─ baro,
//   camera trigger + keyframe VO (14.6 Hz, 0.1 s delay)
//   LR-INS estimate ─► FlightControl (100 Hz: state machine, reference,
//   position controller, fusion monitor, emergency descent) ─► AutopilotLink
//   (the real driver) ─► MockCanBus ─► SimulatedAutopilot ─► the vehicle.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/mission/mission.hpp"
#include "sim/scenarios/tum_trajectory.hpp"

namespace navbox::sim {

struct FlyConfig {
  std::string mission = "square";
  std::uint64_t seed = 1;
  bool observer = true;       ///< the disturbance observer of eq. 50
  bool events = true;         ///< false: the mission's events are not injected (baseline runs)
  double camera_hz = 14.6;    ///< Paper 3 §4.1: 14.6 Hz stereo
  double vo_delay_s = 0.1;
  bool record = false;        ///< keep time series for the figure and the TUM trajectories
};

/// Time series at the control rate (only when FlyConfig::record).
struct FlySeries {
  std::vector<double> t_s, state, tracking_error_m, estimate_error_m, thrust, clearance_m;
  std::array<std::vector<double>, 3> p_true, p_est, p_ref;
  /// In the world frame of the truth; the estimate once the fusion runs.
  TumTrajectory truth_poses, estimate_poses, reference_poses;
};

struct FlyResult {
  std::string mission;
  double tracking_rms_m = 0.0;          ///< |reference - estimate| RMS while flying (control loop closed)
  double tracking_max_m = 0.0;
  double max_truth_deviation_m = 0.0;   ///< max |reference - truth| while flying
  double estimate_rms_m = 0.0;          ///< |estimate - truth| RMS while the fusion is active, before any failure
  double min_clearance_m = 0.0;         ///< +inf without obstacles
  double touchdown_speed_mps = 0.0;     ///< true vertical speed of the hardest touchdown
  double emergency_latency_s = -1.0;    ///< failure injection → emergency landing (-1: none)
  double disturbance_max_deviation_m = -1.0;  ///< after a disturbance step: max |truth - hover point|
  double disturbance_final_error_m = -1.0;    ///< mean |reference - estimate| over the last 2 s before landing
  bool mission_complete = false;        ///< the script ran to its end before the timeout
  bool crashed = false;                 ///< a collision or a touchdown faster than 2 m/s
  std::vector<std::string> states;      ///< the states visited, in order
  std::vector<std::string> refusals;    ///< commands the state machine refused, with reasons
  std::vector<std::string> failures;    ///< fusion failures the monitor reported
  std::vector<std::pair<double, std::string>> timeline;  ///< (t_s, state) at each transition
  double final_truth_p_m[3] = {0.0, 0.0, 0.0};
  std::uint64_t control_allocations = 0;  ///< heap allocations in FlightControl's step and command calls
  double flight_s = 0.0, wall_s = 0.0;
  FlySeries series;
  std::vector<std::array<double, 3>> truth_track;  ///< truth at the control rate (for switch comparisons)
};

FlyResult run_fly(const FlyConfig& config);

}  // namespace navbox::sim
