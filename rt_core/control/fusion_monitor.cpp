#include "rt_core/control/fusion_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace navbox::control {
namespace {

/// A positive finite option, or its default.
double positive_or(double v, double fallback) {
  return (std::isfinite(v) && v > 0.0) ? v : fallback;
}

}  // namespace

FusionMonitor::FusionMonitor(const FusionMonitorOptions& options) : options_(options) {
  const FusionMonitorOptions d{};
  options_.max_sigma_p_m = positive_or(options_.max_sigma_p_m, d.max_sigma_p_m);
  options_.max_sigma_v_mps = positive_or(options_.max_sigma_v_mps, d.max_sigma_v_mps);
  options_.max_filter_silence_s =
      positive_or(options_.max_filter_silence_s, d.max_filter_silence_s);
  options_.max_imu_silence_s = positive_or(options_.max_imu_silence_s, d.max_imu_silence_s);
  options_.odometry_timeout_s = positive_or(options_.odometry_timeout_s, d.odometry_timeout_s);
  options_.max_quaternion_norm_error =
      positive_or(options_.max_quaternion_norm_error, d.max_quaternion_norm_error);
  if (!(options_.max_rejected_fraction > 0.0 && options_.max_rejected_fraction <= 1.0)) {
    options_.max_rejected_fraction = d.max_rejected_fraction;
  }
  options_.innovation_window =
      std::clamp<std::size_t>(options_.innovation_window, 1, kMaxInnovationWindow);
}

void FusionMonitor::reset() {
  window_head_ = window_count_ = window_rejected_ = 0;
  have_counters_ = false;
  was_airborne_ = false;
  odometry_since_s_ = have_time_ ? last_t_s_ : 0.0;
  first_failure_.reset();
  first_failure_t_s_ = 0.0;
}

double FusionMonitor::rejected_fraction() const {
  if (window_count_ < options_.innovation_window) return 0.0;
  return static_cast<double>(window_rejected_) / static_cast<double>(window_count_);
}

void FusionMonitor::push_outcome(bool rejected) {
  const std::size_t n = options_.innovation_window;
  if (window_count_ == n) {  // evict the oldest
    if (window_[window_head_]) --window_rejected_;
    window_head_ = (window_head_ + 1) % n;
    --window_count_;
  }
  window_[(window_head_ + window_count_) % n] = rejected;
  ++window_count_;
  if (rejected) ++window_rejected_;
}

void FusionMonitor::update_window(const FusionHealthSample& s, double t_s) {
  if (s.airborne && !was_airborne_) odometry_since_s_ = std::max(odometry_since_s_, t_s);
  was_airborne_ = s.airborne;
  if (!have_counters_ || s.odometry_accepted < last_accepted_ ||
      s.odometry_rejected < last_rejected_) {
    if (have_counters_) ++counters_.counter_resets;
    have_counters_ = true;
    last_accepted_ = s.odometry_accepted;
    last_rejected_ = s.odometry_rejected;
    return;
  }
  const std::uint64_t accepted = s.odometry_accepted - last_accepted_;
  const std::uint64_t rejected = s.odometry_rejected - last_rejected_;
  last_accepted_ = s.odometry_accepted;
  last_rejected_ = s.odometry_rejected;
  if (accepted > 0) odometry_since_s_ = std::max(odometry_since_s_, t_s);
  // Only the last `window` outcomes can matter: bound the work.
  const std::uint64_t window = options_.innovation_window;
  const std::uint64_t rej_in = std::min(rejected, window);
  const std::uint64_t acc_in = std::min(accepted, window - rej_in);
  for (std::uint64_t i = 0; i < acc_in; ++i) push_outcome(false);
  for (std::uint64_t i = 0; i < rej_in; ++i) push_outcome(true);
}

std::optional<FusionFailure> FusionMonitor::evaluate(const FusionHealthSample& s,
                                                     double t_s) const {
  const EstimateSample& e = s.estimate;
  const bool finite = e.p_nav_m.allFinite() && e.v_nav_mps.allFinite() &&
                      e.a_nav_mps2.allFinite() && e.q_nav_body.coeffs().allFinite() &&
                      std::isfinite(s.sigma_p_m) && std::isfinite(s.sigma_v_mps);
  if (!finite || std::abs(e.q_nav_body.norm() - 1.0) > options_.max_quaternion_norm_error) {
    return FusionFailure::kNotFinite;
  }
  if (!s.filter_healthy) return FusionFailure::kFilterUnhealthy;
  if (s.sigma_p_m < 0.0 || s.sigma_v_mps < 0.0 || s.sigma_p_m > options_.max_sigma_p_m ||
      s.sigma_v_mps > options_.max_sigma_v_mps) {
    return FusionFailure::kCovarianceBlowUp;
  }
  // A non-finite last time cannot prove the source alive: silent.
  if (!std::isfinite(s.last_imu_t_s) || t_s - s.last_imu_t_s > options_.max_imu_silence_s) {
    return FusionFailure::kImuSilent;
  }
  if (!std::isfinite(s.last_filter_cycle_t_s) ||
      t_s - s.last_filter_cycle_t_s > options_.max_filter_silence_s) {
    return FusionFailure::kFusionSilent;
  }
  if (window_count_ >= options_.innovation_window &&
      static_cast<double>(window_rejected_) >=
          options_.max_rejected_fraction * static_cast<double>(window_count_) - 1e-9) {
    return FusionFailure::kInnovationMonitor;
  }
  if (s.airborne && (!s.odometry_alive || t_s - odometry_since_s_ > options_.odometry_timeout_s)) {
    return FusionFailure::kOdometryLost;
  }
  if (s.autopilot_link_lost) return FusionFailure::kAutopilotLost;
  return std::nullopt;
}

std::optional<FusionFailure> FusionMonitor::check(const FusionHealthSample& sample) {
  ++counters_.samples;
  double t_s = sample.t_s;
  if (!std::isfinite(t_s) || (have_time_ && t_s < last_t_s_)) {
    ++counters_.bad_times;
    t_s = have_time_ ? last_t_s_ : 0.0;
  } else {
    if (!have_time_) odometry_since_s_ = t_s;
    have_time_ = true;
    last_t_s_ = t_s;
  }
  update_window(sample, t_s);
  const std::optional<FusionFailure> failure = evaluate(sample, t_s);
  if (failure) {
    ++counters_.failed_samples;
    ++counters_.failures[static_cast<std::size_t>(*failure)];
    if (!first_failure_) {
      first_failure_ = failure;
      first_failure_t_s_ = t_s;
    }
  }
  return failure;
}

}  // namespace navbox::control
