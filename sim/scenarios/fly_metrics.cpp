#include "sim/scenarios/fly_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace navbox::sim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

FlyMetrics::FlyMetrics(FlyResult& result, bool record) : r_(result), record_(record) {
  r_.states.emplace_back(control::flight_state_name(last_state_));
  r_.timeline.emplace_back(0.0, control::flight_state_name(last_state_));
  r_.min_clearance_m = std::numeric_limits<double>::infinity();
}

void FlyMetrics::on_state(double t_s, control::FlightState state, double failure_t_s) {
  if (state == last_state_) return;
  r_.states.emplace_back(control::flight_state_name(state));
  r_.timeline.emplace_back(t_s, control::flight_state_name(state));
  if (state == control::FlightState::kEmergencyLanding && failure_t_s >= 0.0 && r_.emergency_latency_s < 0.0) {
    r_.emergency_latency_s = t_s - failure_t_s;
  }
  if (last_state_ == control::FlightState::kEmergencyLanding) emergency_end_s_ = t_s;
  last_state_ = state;
}

void FlyMetrics::on_disturbance(const Eigen::Vector3d& hover_point_m) {
  disturbed_ = true;
  hover_point_m_ = hover_point_m;
}

void FlyMetrics::add(const FlyPeriod& p) {
  const bool flying = p.state == control::FlightState::kFlying;
  const double tracking_m = (p.p_ref_m - p.p_est_m).norm();
  if (flying) {
    sum_track2_ += tracking_m * tracking_m;
    ++n_track_;
    r_.tracking_max_m = std::max(r_.tracking_max_m, tracking_m);
    r_.max_truth_deviation_m = std::max(r_.max_truth_deviation_m, (p.p_ref_m - p.p_true_m).norm());
  }
  if (p.fusion_valid) {
    sum_est2_ += (p.p_est_m - p.p_true_m).squaredNorm();
    ++n_est_;
  }
  if (disturbed_ && flying) {
    r_.disturbance_max_deviation_m = std::max(r_.disturbance_max_deviation_m, (p.p_true_m - hover_point_m_).norm());
    disturbance_tail_.emplace_back(p.t_s, tracking_m);  // the steady state is the controller's
  }
  r_.truth_track.push_back({p.p_true_m.x(), p.p_true_m.y(), p.p_true_m.z()});
  if (!record_) return;
  FlySeries& s = r_.series;
  s.t_s.push_back(p.t_s);
  s.state.push_back(double(int(p.state)));
  s.tracking_error_m.push_back(flying ? tracking_m : kNaN);
  s.estimate_error_m.push_back(p.fusion_running ? (p.p_est_m - p.p_true_m).norm() : kNaN);
  s.thrust.push_back(p.thrust_fraction);
  s.clearance_m.push_back(p.clearance_m);
  for (std::size_t i = 0; i < 3; ++i) {
    s.p_true[i].push_back(p.p_true_m(int(i)));
    s.p_est[i].push_back(p.p_est_m(int(i)));
    s.p_ref[i].push_back(p.p_ref_m(int(i)));
  }
  s.truth_poses.push_back({p.t_s, p.p_true_m, p.q_true});
  s.reference_poses.push_back({p.t_s, p.p_ref_m, p.q_ref});
  if (p.fusion_running) s.estimate_poses.push_back({p.t_s, p.p_est_m, p.q_est});
}

void FlyMetrics::finish() {
  r_.tracking_rms_m = n_track_ ? std::sqrt(sum_track2_ / double(n_track_)) : 0.0;
  r_.estimate_rms_m = n_est_ ? std::sqrt(sum_est2_ / double(n_est_)) : 0.0;
  if (disturbance_tail_.empty()) return;
  const double t_end = disturbance_tail_.back().first;
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& [t, d] : disturbance_tail_) {
    if (t >= t_end - 2.0) {
      sum += d;
      ++n;
    }
  }
  r_.disturbance_final_error_m = sum / double(n);
}

}  // namespace navbox::sim
