#include "sim/vehicle/wind_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/world/seed_streams.hpp"

namespace navbox::sim {
namespace {

constexpr std::uint64_t kGustStream = 1;
constexpr std::uint64_t kTurbulenceStream = 2;

bool finite_nonneg(double x) { return std::isfinite(x) && x >= 0.0; }
bool finite_pos(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

bool WindOptions::valid() const {
  const GustOptions& g = gusts;
  const TurbulenceOptions& t = turbulence;
  return mean_nav_mps.allFinite() && finite_nonneg(g.mean_interval_s) &&
         finite_nonneg(g.min_amplitude_mps) && finite_nonneg(g.max_amplitude_mps) &&
         g.min_amplitude_mps <= g.max_amplitude_mps && finite_pos(g.min_duration_s) &&
         finite_pos(g.max_duration_s) && g.min_duration_s <= g.max_duration_s &&
         finite_nonneg(g.max_elevation_rad) && g.max_elevation_rad <= 0.5 * std::numbers::pi &&
         finite_nonneg(t.sigma_horizontal_mps) && finite_nonneg(t.sigma_vertical_mps) &&
         finite_pos(t.length_scale_horizontal_m) && finite_pos(t.length_scale_vertical_m) &&
         finite_pos(t.min_airspeed_mps);
}

WindModel::WindModel(const WindOptions& options, std::int64_t dt_ns, std::uint64_t seed)
    : options_(options.valid() ? options : WindOptions::calm()),
      options_valid_(options.valid()),
      dt_s_(static_cast<double>(dt_ns) * 1e-9),
      gust_rng_(derive_seed(seed, kGustStream)),
      turbulence_rng_(derive_seed(seed, kTurbulenceStream)) {
  const TurbulenceOptions& t = options_.turbulence;
  const double airspeed = std::max(options_.mean_nav_mps.norm(), t.min_airspeed_mps);
  const Eigen::Vector3d sigma(t.sigma_horizontal_mps, t.sigma_horizontal_mps, t.sigma_vertical_mps);
  const Eigen::Vector3d length(t.length_scale_horizontal_m, t.length_scale_horizontal_m,
                               t.length_scale_vertical_m);
  for (int i = 0; i < 3; ++i) {
    phi_[i] = std::exp(-dt_s_ * airspeed / length[i]);
    drive_[i] = sigma[i] * std::sqrt(1.0 - phi_[i] * phi_[i]);
    // Start in the stationary distribution.
    turbulence_nav_mps_[i] = sigma[i] == 0.0 ? 0.0 : sigma[i] * normal_(turbulence_rng_);
  }
  if (options_.gusts.mean_interval_s > 0.0) schedule_gust(0.0);
}

double WindModel::uniform(std::mt19937_64& rng) const {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
}

void WindModel::schedule_gust(double after_s) {
  const GustOptions& g = options_.gusts;
  gust_start_s_ = after_s - std::log(1.0 - uniform(gust_rng_)) * g.mean_interval_s;
  gust_amplitude_mps_ =
      g.min_amplitude_mps + uniform(gust_rng_) * (g.max_amplitude_mps - g.min_amplitude_mps);
  gust_duration_s_ = g.min_duration_s + uniform(gust_rng_) * (g.max_duration_s - g.min_duration_s);
  const double azimuth = 2.0 * std::numbers::pi * uniform(gust_rng_);
  const double elevation = (2.0 * uniform(gust_rng_) - 1.0) * g.max_elevation_rad;
  gust_direction_ = Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                    std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
}

void WindModel::update_gust(double t_s) {
  if (options_.gusts.mean_interval_s <= 0.0) return;
  // Past the current gust: schedule the next from its end (bounded: a quiet
  // time shorter than a tick only moves on to the following gust).
  bool rescheduled = false;
  for (int guard = 0; guard < 8 && t_s > gust_start_s_ + gust_duration_s_; ++guard) {
    schedule_gust(gust_start_s_ + gust_duration_s_);
    rescheduled = true;
  }
  const double tau = t_s - gust_start_s_;
  const bool active = tau >= 0.0 && tau <= gust_duration_s_;
  if (active && (!gust_active_ || rescheduled)) ++gusts_started_;
  gust_active_ = active;
  if (active) {
    const double shape = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * tau / gust_duration_s_));
    gust_nav_mps_ = (gust_amplitude_mps_ * shape) * gust_direction_;
  } else {
    gust_nav_mps_.setZero();
  }
}

void WindModel::advance() {
  ++ticks_;
  for (int i = 0; i < 3; ++i) {
    if (drive_[i] == 0.0) continue;
    turbulence_nav_mps_[i] =
        phi_[i] * turbulence_nav_mps_[i] + drive_[i] * normal_(turbulence_rng_);
  }
  update_gust(time_s());
}

}  // namespace navbox::sim
