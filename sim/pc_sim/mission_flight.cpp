#include "sim/pc_sim/mission_flight.hpp"

#include <cmath>
#include <cstdio>

namespace navbox::app {

MissionFlight::MissionFlight(const sim::Mission& mission, RtChannels& channels, hal::Clock& clock,
                             std::int64_t t0_ns)
    : mission_(mission), clock_(clock), t0_ns_(t0_ns), pilot_(channels, clock), script_(mission) {
  timeline_.emplace_back(0.0, control::flight_state_name(last_state_));
  std::fprintf(stderr, "navbox-rt: mission %s: %s\n", mission.name.c_str(), mission.description.c_str());
}

void MissionFlight::step() {
  if (done_) return;
  const double t_s = double(clock_.now_ns() - t0_ns_) * 1e-9;
  if (t_s < 0.0) return;  // the threads' time starts at t0
  script_.step(pilot_, t_s);
  const ControlStatus status = pilot_.status();
  if (status.state != last_state_) {
    std::fprintf(stderr, "navbox-rt: flight: %.2f s %s -> %s\n", t_s, control::flight_state_name(last_state_),
                 control::flight_state_name(status.state));
    if (last_state_ == control::FlightState::kEmergencyLanding) emergency_end_s_ = t_s;
    last_state_ = status.state;
    timeline_.emplace_back(t_s, control::flight_state_name(status.state));
  }
  if (status.has_failure && failure_.empty()) {
    failure_ = control::fusion_failure_name(status.failure);
    std::fprintf(stderr, "navbox-rt: flight: fusion failure %s -> emergency landing\n", failure_.c_str());
  }
  if (status.state == control::FlightState::kFlying) {
    sum_track2_ += status.tracking_error_m * status.tracking_error_m;
    max_track_ = std::max(max_track_, status.tracking_error_m);
    ++n_track_;
  }
  const bool script_done = script_.finished() && status.state == control::FlightState::kPoweredOff;
  const bool emergency_done = emergency_end_s_ >= 0.0 && t_s > emergency_end_s_ + 1.0;
  if (script_done || emergency_done || t_s >= mission_.timeout_s) {
    done_ = true;
    end_s_ = t_s;
  }
}

void MissionFlight::print_summary(double touchdown_speed_mps) const {
  const double rms = n_track_ ? std::sqrt(sum_track2_ / double(n_track_)) : 0.0;
  std::printf("mission %s: %s after %.1f s; tracking (reference - estimate) RMS %.3f m, max %.3f m; "
              "touchdown %.2f m/s%s%s\n",
              mission_.name.c_str(), script_.finished() ? "complete" : "NOT complete", end_s_, rms, max_track_,
              touchdown_speed_mps, failure_.empty() ? "" : "; fusion failure: ", failure_.c_str());
  std::printf("  states:");
  for (const auto& [t, s] : timeline_) std::printf(" %.1f %s;", t, s.c_str());
  std::printf("\n");
  for (const auto& r : script_.refusals()) std::printf("  refused: %s\n", r.c_str());
}

nlohmann::json MissionFlight::json(double touchdown_speed_mps) const {
  const double rms = n_track_ ? std::sqrt(sum_track2_ / double(n_track_)) : 0.0;
  nlohmann::json states = nlohmann::json::array();
  for (const auto& [t, state] : timeline_) states.push_back(state);
  return {{"mission", mission_.name},
          {"complete", script_.finished()},
          {"tracking_rms_m", rms},
          {"tracking_max_m", max_track_},
          {"touchdown_speed_mps", touchdown_speed_mps},
          {"failure", failure_},
          {"refusals", script_.refusals().size()},
          {"states", states}};
}

}  // namespace navbox::app
