#include "rt_core/control/emergency_descent.hpp"

#include <algorithm>
#include <cmath>

namespace navbox::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Integration step bound: a late cycle must not jump the hover trim or the
/// touchdown dwell.
constexpr double kMaxIntegrationStep_s = 0.05;
/// Hover thrust fractions accepted from the caller.
constexpr double kMinHover = 0.05;
constexpr double kMaxHover = 0.95;
/// The slope window is usable once it spans this much of still_window_s
/// with at least kMinWindowSamples samples.
constexpr double kMinWindowSpan = 0.9;
constexpr std::size_t kMinWindowSamples = 10;

double positive_or(double v, double fallback) {
  return (std::isfinite(v) && v > 0.0) ? v : fallback;
}

EmergencyDescentOptions sanitized(EmergencyDescentOptions o) {
  const EmergencyDescentOptions d{};
  if (!o.gains.valid()) o.gains = d.gains;
  o.descent_speed_mps = positive_or(o.descent_speed_mps, d.descent_speed_mps);
  o.near_ground_speed_mps = positive_or(o.near_ground_speed_mps, d.near_ground_speed_mps);
  o.slow_below_m = positive_or(o.slow_below_m, d.slow_below_m);
  if (std::isinf(o.ground_altitude_m)) o.ground_altitude_m = kNaN;  // unknown
  o.ramp_s = (std::isfinite(o.ramp_s) && o.ramp_s >= 0.0) ? o.ramp_s : d.ramp_s;
  o.k_fraction_per_mps = positive_or(o.k_fraction_per_mps, d.k_fraction_per_mps);
  o.ki_fraction_per_m = (std::isfinite(o.ki_fraction_per_m) && o.ki_fraction_per_m >= 0.0)
                            ? o.ki_fraction_per_m
                            : d.ki_fraction_per_m;
  o.max_trim_fraction = positive_or(o.max_trim_fraction, d.max_trim_fraction);
  if (!(o.min_thrust_ratio >= 0.0 && o.min_thrust_ratio < 1.0))
    o.min_thrust_ratio = d.min_thrust_ratio;
  if (!(o.max_thrust_ratio > 1.0 && std::isfinite(o.max_thrust_ratio))) {
    o.max_thrust_ratio = d.max_thrust_ratio;
  }
  o.still_window_s = positive_or(o.still_window_s, d.still_window_s);
  o.still_speed_mps = positive_or(o.still_speed_mps, d.still_speed_mps);
  if (!(o.hover_tolerance >= 0.0 && o.hover_tolerance < 0.5)) o.hover_tolerance = d.hover_tolerance;
  if (!(o.thrust_low_margin >= 0.0 && o.thrust_low_margin < 0.5)) {
    o.thrust_low_margin = d.thrust_low_margin;
  }
  o.touchdown_dwell_s = positive_or(o.touchdown_dwell_s, d.touchdown_dwell_s);
  o.altitude_timeout_s = positive_or(o.altitude_timeout_s, d.altitude_timeout_s);
  if (!(o.nominal_hover_fraction > kMinHover && o.nominal_hover_fraction < kMaxHover)) {
    o.nominal_hover_fraction = d.nominal_hover_fraction;
  }
  return o;
}

}  // namespace

const char* emergency_descent_phase_name(EmergencyDescentPhase p) {
  switch (p) {
    case EmergencyDescentPhase::kInactive:
      return "inactive";
    case EmergencyDescentPhase::kDescending:
      return "descending";
    case EmergencyDescentPhase::kAltitudeLost:
      return "altitude_lost";
    case EmergencyDescentPhase::kTouchedDown:
      return "touched_down";
  }
  return "unknown";
}

EmergencyDescent::EmergencyDescent(const EmergencyDescentOptions& options)
    : options_(sanitized(options)), filter_(options_.gains) {}

void EmergencyDescent::start(double t_s, double hover_thrust_fraction, double altitude_estimate_m,
                             double vertical_velocity_estimate_mps) {
  if (!(std::isfinite(hover_thrust_fraction) && hover_thrust_fraction > kMinHover &&
        hover_thrust_fraction < kMaxHover)) {
    ++counters_.invalid_hover_inputs;
    hover_thrust_fraction = options_.nominal_hover_fraction;
  }
  hover_fraction_ = hover_thrust_fraction;
  filter_ = AlphaBetaFilter(options_.gains);
  filter_.initialize(altitude_estimate_m, vertical_velocity_estimate_mps);  // NaN altitude: reset
  start_t_s_ = last_t_s_ = std::isfinite(t_s) ? t_s : 0.0;
  last_sample_t_s_ = start_t_s_;
  trim_fraction_ = 0.0;
  v_ref_mps_ = 0.0;
  slope_mps_ = kNaN;
  dwell_s_ = 0.0;
  touchdown_t_s_ = kNaN;
  window_head_ = window_count_ = 0;
  phase_ = filter_.initialized() ? EmergencyDescentPhase::kDescending
                                 : EmergencyDescentPhase::kAltitudeLost;
  command_ = level(hover_fraction_);
}

AttitudeThrustCommand EmergencyDescent::level(double thrust_fraction) {
  command_ = AttitudeThrustCommand{};
  command_.thrust_fraction = thrust_fraction;
  return command_;
}

double EmergencyDescent::clamp_thrust(double u) const {
  const double lo = options_.min_thrust_ratio * hover_fraction_;
  const double hi = std::min(1.0, options_.max_thrust_ratio * hover_fraction_);
  return std::clamp(u, lo, hi);
}

void EmergencyDescent::window_push(double t_s, double z_m) {
  // Thin faster sensors so that the capacity always spans the window.
  const double min_spacing_s = options_.still_window_s / static_cast<double>(kWindowCapacity);
  if (window_count_ > 0) {
    const RawSample& newest = window_[(window_head_ + window_count_ - 1) % kWindowCapacity];
    if (t_s - newest.t_s < min_spacing_s) return;
  }
  if (window_count_ == kWindowCapacity) {
    window_head_ = (window_head_ + 1) % kWindowCapacity;
    --window_count_;
  }
  window_[(window_head_ + window_count_) % kWindowCapacity] = RawSample{t_s, z_m};
  ++window_count_;
  // Drop what fell out of the window.
  while (window_count_ > 0 && window_[window_head_].t_s < t_s - options_.still_window_s) {
    window_head_ = (window_head_ + 1) % kWindowCapacity;
    --window_count_;
  }
}

double EmergencyDescent::window_slope(double t_s) const {
  if (window_count_ < kMinWindowSamples) return kNaN;
  const RawSample& oldest = window_[window_head_];
  if (t_s - oldest.t_s < kMinWindowSpan * options_.still_window_s) return kNaN;
  // Least squares about the means (times relative to the oldest sample).
  double mt = 0.0, mz = 0.0;
  for (std::size_t i = 0; i < window_count_; ++i) {
    const RawSample& s = window_[(window_head_ + i) % kWindowCapacity];
    mt += s.t_s - oldest.t_s;
    mz += s.z_m;
  }
  const double n = static_cast<double>(window_count_);
  mt /= n;
  mz /= n;
  double stt = 0.0, stz = 0.0;
  for (std::size_t i = 0; i < window_count_; ++i) {
    const RawSample& s = window_[(window_head_ + i) % kWindowCapacity];
    const double dt = s.t_s - oldest.t_s - mt;
    stt += dt * dt;
    stz += dt * (s.z_m - mz);
  }
  return stt > 0.0 ? stz / stt : kNaN;
}

AttitudeThrustCommand EmergencyDescent::update(double t_s,
                                               std::optional<double> altitude_sample_m) {
  ++counters_.updates;
  if (phase_ == EmergencyDescentPhase::kInactive) {
    ++counters_.updates_inactive;
    return level(0.0);
  }
  if (phase_ == EmergencyDescentPhase::kTouchedDown) return level(0.0);
  if (!std::isfinite(t_s) || t_s <= last_t_s_) {
    ++counters_.bad_times;
    return command_;
  }
  const double dt = t_s - last_t_s_;
  last_t_s_ = t_s;
  (void)filter_.predict(dt);

  bool new_sample = false;
  if (altitude_sample_m) {
    if (filter_.correct(*altitude_sample_m)) {
      ++counters_.samples_used;
      new_sample = true;
      last_sample_t_s_ = t_s;
      window_push(t_s, *altitude_sample_m);
    } else {
      ++counters_.samples_rejected;
    }
  }

  // Altitude known: a sample within the timeout, or the seed of start() not
  // yet older than the timeout.
  const bool altitude_known =
      filter_.initialized() && t_s - last_sample_t_s_ <= options_.altitude_timeout_s;
  if (!altitude_known) {
    ++counters_.altitude_lost_cycles;
    phase_ = EmergencyDescentPhase::kAltitudeLost;
    dwell_s_ = 0.0;
    return level(clamp_thrust(hover_fraction_ + trim_fraction_));
  }
  phase_ = EmergencyDescentPhase::kDescending;

  // Reference vertical velocity.
  const double h = filter_.altitude_m();
  const bool near_ground = std::isfinite(options_.ground_altitude_m) &&
                           h - options_.ground_altitude_m < options_.slow_below_m;
  const double speed = near_ground ? options_.near_ground_speed_mps : options_.descent_speed_mps;
  const double ramp =
      options_.ramp_s > 0.0 ? std::min(1.0, (t_s - start_t_s_) / options_.ramp_s) : 1.0;
  v_ref_mps_ = -speed * ramp;

  // PI on the vertical velocity around the hover thrust.
  const double e = v_ref_mps_ - filter_.vertical_velocity_mps();
  const double u_raw = hover_fraction_ + options_.k_fraction_per_mps * e + trim_fraction_;
  const double u = clamp_thrust(u_raw);
  const bool saturated = u != u_raw;
  if (saturated) ++counters_.saturated_cycles;
  // Conditional integration: no wind-up in the direction that saturates.
  if (!saturated || (u_raw > u && e < 0.0) || (u_raw < u && e > 0.0)) {
    trim_fraction_ += options_.ki_fraction_per_m * e * std::min(dt, kMaxIntegrationStep_s);
    trim_fraction_ =
        std::clamp(trim_fraction_, -options_.max_trim_fraction, options_.max_trim_fraction);
  }

  // Touchdown: thrust commanded down with no descent.
  if (new_sample) slope_mps_ = window_slope(t_s);
  const bool still = std::isfinite(slope_mps_) && std::abs(slope_mps_) < options_.still_speed_mps;
  const bool thrust_low =
      u <= hover_fraction_ * (1.0 - options_.hover_tolerance) - options_.thrust_low_margin;
  // A late cycle counts no more than the integration step.
  dwell_s_ = (still && thrust_low) ? dwell_s_ + std::min(dt, kMaxIntegrationStep_s) : 0.0;
  if (dwell_s_ >= options_.touchdown_dwell_s) {
    phase_ = EmergencyDescentPhase::kTouchedDown;
    touchdown_t_s_ = t_s;
    return level(0.0);
  }
  return level(u);
}

}  // namespace navbox::control
