// Reference generator (Paper 3 §4.5, Fig. 11); see reference_generator.hpp.
#include "rt_core/control/reference_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rt_core/control/force_to_attitude.hpp"

namespace navbox::control {

ReferenceGenerator::ReferenceGenerator(const FlightModeTable& modes) : modes_(modes) {
  if (!modes_.valid()) {
    modes_refused_ = true;
    modes_ = FlightModeTable{};
  }
  reset_to(Eigen::Vector3d::Zero(), 0.0);  // also sets the careful mode's bandwidth
}

void ReferenceGenerator::use_mode(FlightModeId mode) {
  mode_ = mode;
  const double lambda = modes_[mode].bandwidth_radps;
  position_filter_.set_bandwidth(lambda);
  yaw_filter_.set_bandwidth(lambda);
}

void ReferenceGenerator::begin_target(const Eigen::Vector3d& p_nav_m, double yaw_rad,
                                      FlightModeId mode, double max_vertical_speed_mps) {
  use_mode(mode);
  target_nav_m_ = p_nav_m;
  interpolator_.start_segment(p_nav_m);
  yaw_target_rad_ = yaw_point_rad_ + wrap_pi(yaw_rad - yaw_point_rad_);
  vertical_speed_limit_mps_ = max_vertical_speed_mps;
  monitor_.reset();
}

PathRefusal ReferenceGenerator::set_path(std::span<const Waypoint> waypoints) {
  PathRefusal refusal = PathRefusal::kNone;
  if (waypoints.empty()) {
    refusal = PathRefusal::kEmpty;
  } else if (waypoints.size() > kMaxWaypoints) {
    refusal = PathRefusal::kTooLong;
  } else {
    for (const Waypoint& w : waypoints) {
      if (!w.p_nav_m.allFinite() || !std::isfinite(w.yaw_rad)) {
        refusal = PathRefusal::kNotFinite;
        break;
      }
      if (!known_flight_mode(w.mode)) {
        refusal = PathRefusal::kUnknownMode;
        break;
      }
    }
  }
  if (refusal != PathRefusal::kNone) {
    ++counters_.refused_paths;
    return refusal;
  }
  std::copy(waypoints.begin(), waypoints.end(), path_.begin());
  path_size_ = waypoints.size();
  current_ = 0;
  path_complete_ = false;
  activity_ = ReferenceActivity::kPath;
  const Waypoint& first = path_[0];
  begin_target(first.p_nav_m, first.yaw_rad, first.mode, modes_[first.mode].max_vertical_speed_mps);
  ++counters_.accepted_paths;
  return PathRefusal::kNone;
}

bool ReferenceGenerator::hold(const Eigen::Vector3d& p_nav_m, double yaw_rad, FlightModeId mode) {
  if (!p_nav_m.allFinite() || !std::isfinite(yaw_rad) || !known_flight_mode(mode)) {
    ++counters_.refused_commands;
    return false;
  }
  activity_ = ReferenceActivity::kHold;
  path_size_ = current_ = 0;
  path_complete_ = false;
  begin_target(p_nav_m, yaw_rad, mode, modes_[mode].max_vertical_speed_mps);
  return true;
}

bool ReferenceGenerator::land_at(const Eigen::Vector3d& p_ground_nav_m, double descent_speed_mps,
                                 FlightModeId mode) {
  if (!p_ground_nav_m.allFinite() || !std::isfinite(descent_speed_mps) ||
      !(descent_speed_mps > 0.0) || !known_flight_mode(mode)) {
    ++counters_.refused_commands;
    return false;
  }
  activity_ = ReferenceActivity::kLanding;
  path_size_ = current_ = 0;
  path_complete_ = false;
  const double yaw_keep = yaw_target_rad_;
  begin_target(p_ground_nav_m, yaw_keep, mode,
               std::min(descent_speed_mps, modes_[mode].max_vertical_speed_mps));
  yaw_target_rad_ = yaw_keep;  // exactly, not re-wrapped
  return true;
}

bool ReferenceGenerator::reset_to(const Eigen::Vector3d& p_nav_m, double yaw_rad) {
  if (!p_nav_m.allFinite() || !std::isfinite(yaw_rad)) {
    ++counters_.refused_commands;
    return false;
  }
  use_mode(FlightModeId::kCareful);
  activity_ = ReferenceActivity::kHold;
  path_size_ = current_ = 0;
  path_complete_ = false;
  target_nav_m_ = p_nav_m;
  vertical_speed_limit_mps_ = modes_[mode_].max_vertical_speed_mps;
  interpolator_.reset(p_nav_m);
  position_filter_.reset(p_nav_m);
  yaw_point_rad_ = yaw_target_rad_ = wrap_pi(yaw_rad);
  yaw_filter_.reset(Eigen::Matrix<double, 1, 1>(yaw_point_rad_));
  monitor_.reset();
  speed_mps_ = 0.0;
  refresh_output();
  return true;
}

void ReferenceGenerator::recentre_yaw() {
  if (std::abs(yaw_point_rad_) <= std::numbers::pi) return;
  const double shift =
      2.0 * std::numbers::pi * std::round(yaw_point_rad_ / (2.0 * std::numbers::pi));
  yaw_point_rad_ -= shift;
  yaw_target_rad_ -= shift;
  yaw_filter_.transform(Eigen::Matrix<double, 1, 1>::Identity(),
                        Eigen::Matrix<double, 1, 1>(-shift));
}

void ReferenceGenerator::refresh_output() {
  out_.p_nav_m = position_filter_.position_nav_m();
  out_.v_nav_mps = position_filter_.velocity_nav_mps();
  out_.a_nav_mps2 = position_filter_.acceleration_nav_mps2();
  out_.yaw_rad = wrap_pi(yaw_filter_.output()(0));
}

ReferenceSample ReferenceGenerator::update(const EstimateSample& estimate, double dt_s) {
  if (!estimate.p_nav_m.allFinite() || !std::isfinite(dt_s) || !(dt_s > 0.0)) {
    ++counters_.rejected_updates;
    return out_;
  }
  ++counters_.updates;

  // 1. Waypoint monitor on the estimate.
  {
    const FlightMode& mode = modes_[mode_];
    const bool reached = monitor_.update(estimate.p_nav_m, target_nav_m_, mode.waypoint_radius_m,
                                         mode.dwell_s, dt_s);
    if (reached && activity_ == ReferenceActivity::kPath && !path_complete_) {
      ++counters_.waypoints_reached;
      if (current_ + 1 < path_size_) {
        ++current_;
        const Waypoint& next = path_[current_];
        begin_target(next.p_nav_m, next.yaw_rad, next.mode,
                     modes_[next.mode].max_vertical_speed_mps);
      } else {
        path_complete_ = true;
      }
    }
  }

  // 2. Interpolation speed from the tracking error, then the point moves.
  const FlightMode& mode = modes_[mode_];
  const double error_m = (out_.p_nav_m - estimate.p_nav_m).norm();
  speed_mps_ = vertical_limited_speed_mps(
      control::interpolation_speed_mps(error_m, mode.tracking_radius_m, mode.max_speed_mps),
      interpolator_.direction(), vertical_speed_limit_mps_);
  interpolator_.advance(speed_mps_, dt_s);
  const double max_turn_rad = mode.max_yaw_rate_radps * dt_s;
  yaw_point_rad_ += std::clamp(yaw_target_rad_ - yaw_point_rad_, -max_turn_rad, max_turn_rad);

  // 3. Reference filters.
  position_filter_.step(interpolator_.point_nav_m(), dt_s);
  yaw_filter_.step(Eigen::Matrix<double, 1, 1>(yaw_point_rad_), dt_s);
  recentre_yaw();
  refresh_output();
  return out_;
}

bool ReferenceGenerator::change_frame(const Eigen::Matrix3d& r_apply,
                                      const Eigen::Vector3d& p_ref_nav_m) {
  if (!is_yaw_rotation(r_apply) || !p_ref_nav_m.allFinite()) {
    ++counters_.refused_commands;
    return false;
  }
  const Eigen::Matrix3d rt = r_apply.transpose();
  const double yaw_shift_rad = yaw_of_rotation(r_apply);
  for (std::size_t i = 0; i < path_size_; ++i) {
    path_[i].p_nav_m = rt * (path_[i].p_nav_m - p_ref_nav_m);
    path_[i].yaw_rad = wrap_pi(path_[i].yaw_rad - yaw_shift_rad);
  }
  target_nav_m_ = rt * (target_nav_m_ - p_ref_nav_m);
  interpolator_.change_frame(r_apply, p_ref_nav_m);
  position_filter_.change_frame(r_apply, p_ref_nav_m);
  yaw_point_rad_ -= yaw_shift_rad;
  yaw_target_rad_ -= yaw_shift_rad;
  yaw_filter_.transform(Eigen::Matrix<double, 1, 1>::Identity(),
                        Eigen::Matrix<double, 1, 1>(-yaw_shift_rad));
  recentre_yaw();
  refresh_output();
  return true;
}

}  // namespace navbox::control
