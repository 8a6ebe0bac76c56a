// The main thread's end of the control thread's command ring: what a
// ScriptRunner (sim/mission/script_runner.hpp) flies a mission through
// in navbox-rt. Each command or path is pushed to the control thread, which
// answers in its next period (10 ms); the main thread is not real-time and
// waits for the answer. The flight state comes from the control thread's
// published status.
#pragma once

#include <cstdio>
#include <span>

#include "hal/interfaces/clock.hpp"
#include "rt_core/app/rt_channels.hpp"

namespace navbox::app {

class MissionPilot {
 public:
  MissionPilot(RtChannels& channels, hal::Clock& clock) : channels_(channels), clock_(clock) {}

  control::Refusal command(control::FlightCommand c, double /*t_s: the control thread's*/) {
    FlightRequest& r = next();
    r.command = c;
    return send(r).refusal;
  }

  control::PathCommandResult fly_path(std::span<const control::Waypoint> path, double /*t_s*/) {
    FlightRequest& r = next();
    r.is_path = true;
    if (path.size() > r.waypoints.size()) return {.path = control::PathRefusal::kTooLong};
    r.waypoint_count = std::uint32_t(path.size());
    for (std::size_t i = 0; i < path.size(); ++i) r.waypoints[i] = path[i];
    return send(r);
  }

  [[nodiscard]] control::FlightState state() const { return status().state; }
  [[nodiscard]] bool path_complete() const { return status().path_complete; }
  /// The control thread's last published status (the last one read, when
  /// the thread was writing right now).
  [[nodiscard]] ControlStatus status() const {
    ControlStatus s;
    if (channels_.control_status.try_read(s)) last_status_ = s;
    return last_status_;
  }
  /// Requests the control thread did not answer within a second.
  [[nodiscard]] unsigned unanswered() const { return unanswered_; }

 private:
  FlightRequest& next() {
    request_ = FlightRequest{};
    request_.id = ++last_id_;
    return request_;
  }

  control::PathCommandResult send(const FlightRequest& r) {
    if (!channels_.flight_requests.try_push(r)) return unanswered_result();
    const std::int64_t deadline_ns = clock_.now_ns() + 1'000'000'000;
    FlightReply reply;
    while (clock_.now_ns() < deadline_ns) {
      while (channels_.flight_replies.try_pop(reply)) {
        if (reply.id == r.id) return reply.result;
      }
      (void)clock_.sleep_until_ns(clock_.now_ns() + 1'000'000);
    }
    return unanswered_result();
  }

  control::PathCommandResult unanswered_result() {
    ++unanswered_;
    std::fprintf(stderr, "navbox-rt: the control thread did not answer a flight command within 1 s\n");
    return {.refusal = control::Refusal::kUnknownCommand};
  }

  RtChannels& channels_;
  hal::Clock& clock_;
  FlightRequest request_{};
  mutable ControlStatus last_status_{};
  std::uint64_t last_id_ = 0;
  unsigned unanswered_ = 0;
};

}  // namespace navbox::app
