// Runs a mission script (mission.hpp) one control period at a time: what the
// mission daemon does for the low-level system. Each line is executed once
// the previous one is done: a command or a path as soon as it was answered
// (a refusal is recorded with its reason and the script goes on, so that the
// flight shows what follows from it), a wait when its condition holds.
//
// Pilot is what takes the commands: control::FlightControl itself (virtual
// time, navbox-sim fly) or navbox-rt's main-thread end of the control
// thread's command ring. It needs
//   control::Refusal command(control::FlightCommand, double t_s);
//   control::PathCommandResult fly_path(std::span<const control::Waypoint>, double t_s);
//   control::FlightState state() const;
//   bool path_complete() const;
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "sim/mission/mission.hpp"

namespace navbox::sim {

class ScriptRunner {
 public:
  explicit ScriptRunner(const Mission& mission) : mission_(mission) {}

  [[nodiscard]] bool finished() const { return line_ >= mission_.script.size(); }
  /// "t s: what refused: why", one per refused line.
  [[nodiscard]] const std::vector<std::string>& refusals() const { return refusals_; }

  template <typename Pilot>
  void step(Pilot& pilot, double t_s) {
    while (!finished()) {
      const MissionAction& a = mission_.script[line_];
      bool done = true;
      switch (a.kind) {
        case MissionAction::Kind::kCommand:
          if (const control::Refusal r = pilot.command(a.command, t_s); r != control::Refusal::kNone) {
            refused(control::flight_command_name(a.command), control::refusal_name(r), t_s);
          }
          break;
        case MissionAction::Kind::kPath:
          if (const control::PathCommandResult r = pilot.fly_path(a.path, t_s); !r.accepted()) {
            refused("path", r.refusal != control::Refusal::kNone ? control::refusal_name(r.refusal)
                                                                 : control::path_refusal_name(r.path),
                    t_s);
          }
          break;
        case MissionAction::Kind::kWaitState: done = pilot.state() == a.state; break;
        case MissionAction::Kind::kWaitPathComplete: done = pilot.path_complete(); break;
        case MissionAction::Kind::kWaitSeconds:
          if (wait_until_s_ < 0.0) wait_until_s_ = t_s + a.seconds;
          done = t_s >= wait_until_s_;
          if (done) wait_until_s_ = -1.0;
          break;
      }
      if (!done) return;
      ++line_;
    }
  }

 private:
  void refused(const char* what, const char* why, double t_s) {
    char text[160];
    std::snprintf(text, sizeof text, "%.2f s: %s refused: %s", t_s, what, why);
    refusals_.emplace_back(text);
  }

  const Mission& mission_;
  std::size_t line_ = 0;
  double wait_until_s_ = -1.0;
  std::vector<std::string> refusals_;
};

}  // namespace navbox::sim
