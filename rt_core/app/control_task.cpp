#include "rt_core/app/control_task.hpp"

#include <algorithm>
#include <array>

#include "rt_core/app/periodic_loop.hpp"
#include "rt_core/control/autopilot_setpoint.hpp"

namespace navbox::app {

namespace {

double seconds(std::int64_t t_ns) { return double(t_ns) * 1e-9; }

}  // namespace

ControlTask::ControlTask(hal::Clock& clock, RtChannels& channels, std::int64_t period_ns,
                         drivers::AutopilotLink& autopilot, const control::FlightControlOptions& flight,
                         const executive::Seqlock<LinkStatus>* link_status)
    : clock_(clock),
      channels_(channels),
      period_ns_(period_ns),
      autopilot_(autopilot),
      flight_(flight),
      link_status_(link_status),
      stats_("control", period_ns, period_ns / 5) {}

void ControlTask::run() {
  run_periodic(stats_, clock_, channels_, period_ns_, [this](const executive::Release& r) {
    step(r.wake_ns);
    return true;
  });
}

void ControlTask::serve_requests(double t_s) {
  while (channels_.flight_requests.try_pop(request_)) {
    FlightReply reply;
    reply.id = request_.id;
    if (request_.is_path) {
      const std::size_t n = std::min<std::size_t>(request_.waypoint_count, request_.waypoints.size());
      reply.result = flight_.fly_path(std::span(request_.waypoints.data(), n), t_s);
    } else {
      reply.result.refusal = flight_.command(request_.command, t_s);
    }
    (void)channels_.flight_replies.try_push(reply);  // 4 deep, one request in flight at a time
  }
}

control::FusionHealthSample ControlTask::health(double t_s) {
  if (!channels_.fast_state.try_read(fast_)) {
    read_failures_.store(read_failures_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }
  (void)channels_.filter_status.try_read(filter_);  // a failed read keeps the last one (counted as stale by age)
  if (link_status_) (void)link_status_->try_read(link_);
  control::FusionHealthSample h;
  h.t_s = t_s;
  h.estimate.t_s = seconds(fast_.t_ns);
  h.estimate.p_nav_m = fast_.x.p_nav_body_m;
  h.estimate.v_nav_mps = fast_.x.v_nav_body_mps;
  h.estimate.q_nav_body = fast_.x.q_nav_body;
  h.estimate.a_nav_mps2 = fast_.a_nav_mps2;
  h.sigma_p_m = filter_.sigma_p_m.maxCoeff();
  h.sigma_v_mps = filter_.sigma_v_mps.maxCoeff();
  h.last_filter_cycle_t_s = seconds(filter_.t_ns);
  h.last_imu_t_s = seconds(fast_.t_ns);
  h.odometry_accepted = filter_.counters.delta_pose_updates;
  h.odometry_rejected = filter_.rejections[estimation::Rejection::kGateOutlier];
  h.filter_healthy = filter_.healthy;
  // Without a companion link there is no odometry to lose.
  h.odometry_alive = link_status_ == nullptr || link_.companion.alive;
  h.autopilot_link_lost = autopilot_.link_state().state == drivers::LinkState::kLost;
  return h;
}

void ControlTask::step(std::int64_t now_ns) {
  const double t_s = seconds(now_ns);
  autopilot_.poll(now_ns);
  autopilot_state_.store(autopilot_.link_state().state, std::memory_order_relaxed);
  serve_requests(t_s);

  control::FlightControlInputs in;
  in.fusion = health(t_s);
  if (channels_.raw_altitude.try_read(altitude_) && altitude_.seq != altitude_seq_) {
    altitude_seq_ = altitude_.seq;
    in.altitude_fresh = true;
  }
  in.raw_altitude_m = altitude_.height_m;
  const control::AttitudeThrustCommand cmd = flight_.step(in, double(period_ns_) * 1e-9);
  (void)autopilot_.send_setpoint(control::to_setpoint(cmd));

  ControlStatus status;
  status.t_ns = now_ns;
  status.state = flight_.state();
  status.path_complete = flight_.path_complete();
  if (const auto f = flight_.last_failure()) {
    status.has_failure = true;
    status.failure = *f;
  }
  status.reference = flight_.reference();
  status.command = cmd;
  if (control::activation(status.state).control && status.state != control::FlightState::kEmergencyLanding) {
    status.tracking_error_m = (status.reference.p_nav_m - in.fusion.estimate.p_nav_m).norm();
  }
  channels_.control_status.write(status);

  std::array<executive::WatchdogEvent, 4> events;
  const std::size_t n = channels_.watchdog.check(now_ns, events);
  for (std::size_t i = 0; i < n; ++i) (void)channels_.watchdog_events.try_push(events[i]);
}

}  // namespace navbox::app
