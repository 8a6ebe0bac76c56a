#include "sim/world/random_fast_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace navbox::sim {
namespace {

struct Fade {
  double w, dw, ddw;
};

// Quintic smoothstep 0 → 1 over [0, T] with zero first and second derivative at both ends.
Fade fade_in(double tau_s, double T) {
  if (tau_s <= 0.0) return {0.0, 0.0, 0.0};
  if (tau_s >= T) return {1.0, 0.0, 0.0};
  const double u = tau_s / T, u2 = u * u, u3 = u2 * u;
  return {u3 * (10.0 - 15.0 * u + 6.0 * u2), 30.0 * u2 * (1.0 - u) * (1.0 - u) / T,
          60.0 * u * (1.0 - 3.0 * u + 2.0 * u2) / (T * T)};
}

template <typename Array>
void accumulate(const Array& sinusoids, double tau_s, double scale, double& s, double& ds,
                double& dds) {
  for (const auto& c : sinusoids) {
    const double arg = c.omega_radps * tau_s + c.phase_rad;
    const double a = scale * c.amplitude;
    const double sn = std::sin(arg), cs = std::cos(arg);
    s += a * sn;
    ds += a * c.omega_radps * cs;
    dds -= a * c.omega_radps * c.omega_radps * sn;
  }
}

}  // namespace

RandomFastReference::RandomFastReference(std::uint64_t seed, double t0_s,
                                         const Eigen::Vector3d& centre_nav_m, double yaw0_rad,
                                         const RandomFastOptions& options)
    : t0_s_(t0_s), centre_nav_m_(centre_nav_m), yaw0_rad_(yaw0_rad), options_(options) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  constexpr double two_pi = 2.0 * std::numbers::pi;
  static constexpr std::array<std::array<double, 2>, kSlow> kSlowBands{
      {{0.10, 0.20}, {0.20, 0.35}, {0.35, 0.50}}};
  static constexpr std::array<std::array<double, 2>, kFast> kFastBands{
      {{1.8, 2.2}, {2.2, 2.6}, {2.6, 3.0}}};
  for (auto* axis : {&slow_.x, &slow_.y}) {
    for (std::size_t i = 0; i < kSlow; ++i) {
      const double w = uniform(kSlowBands[i][0], kSlowBands[i][1]);
      (*axis)[i] = {uniform(0.5, 1.0) / w, w, uniform(0.0, two_pi)};  // unit-ish velocity
    }
  }
  for (auto* axis : {&fast_.x, &fast_.y}) {
    for (std::size_t i = 0; i < kFast; ++i) {
      const double w = uniform(kFastBands[i][0], kFastBands[i][1]);
      (*axis)[i] = {uniform(0.5, 1.0) / (w * w), w, uniform(0.0, two_pi)};  // unit-ish accel
    }
  }
  for (auto& c : z_) {
    c = {options_.vertical_amplitude_m * uniform(0.5, 1.0), uniform(0.2, 0.6),
         uniform(0.0, two_pi)};
  }
  yaw_ = {options_.yaw_amplitude_rad, uniform(0.1, 0.25), uniform(0.0, two_pi)};

  // Sample the windowed groups separately (v and a are linear in each group's
  // scale), every 20 ms (peak error < 1e-3 relative at 3 rad/s). Plain arrays:
  // this runs once per flight, also in unoptimized builds.
  struct Sample {
    double v_slow[3], v_fast[3], v_vert[3], a_slow[2], a_fast[2], a_vert[2];
  };
  const double step_s = 0.02;
  const auto n = static_cast<std::size_t>(options_.duration_s / step_s) + 1;
  std::vector<Sample> samples(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double tau = step_s * static_cast<double>(k);
    const Fade f = fade_in(tau, options_.fade_in_s);
    Sample& out = samples[k];
    Eigen::Vector3d s, ds, dds;
    auto windowed = [&](double* v, double* a, int nv) {
      for (int i = 0; i < nv; ++i) v[i] = f.dw * s(i) + f.w * ds(i);
      for (int i = 0; i < 2; ++i) a[i] = f.ddw * s(i) + 2.0 * f.dw * ds(i) + f.w * dds(i);
    };
    evaluate(tau, s, ds, dds, 1.0, 0.0);
    s.z() = ds.z() = dds.z() = 0.0;
    windowed(out.v_slow, out.a_slow, 3);
    evaluate(tau, s, ds, dds, 0.0, 1.0);
    s.z() = ds.z() = dds.z() = 0.0;
    windowed(out.v_fast, out.a_fast, 3);
    evaluate(tau, s, ds, dds, 0.0, 0.0);
    windowed(out.v_vert, out.a_vert, 3);
  }
  auto peaks = [&samples](double as, double af, double& vmax, double& amax) {
    double v2 = 0.0, a2 = 0.0;
    for (const Sample& x : samples) {
      double sv = 0.0, sa = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double v = as * x.v_slow[i] + af * x.v_fast[i] + x.v_vert[i];
        sv += v * v;
      }
      for (int i = 0; i < 2; ++i) {
        const double a = as * x.a_slow[i] + af * x.a_fast[i] + x.a_vert[i];
        sa += a * a;
      }
      v2 = std::max(v2, sv);
      a2 = std::max(a2, sa);
    }
    vmax = std::sqrt(v2);
    amax = std::sqrt(a2);
  };
  double vmax = 0.0, amax = 0.0;
  peaks(0.0, 1.0, vmax, amax);
  const double a_lim = options_.max_horizontal_accel_mps2, v_lim = options_.max_speed_mps;
  double af = options_.fast_group_accel_share * a_lim / amax;
  // Largest slow-group scale that keeps the peak speed at the limit (bisection).
  double lo = 0.0, hi = 1.0;
  for (peaks(hi, af, vmax, amax); vmax < v_lim && hi < 1e3; peaks(hi, af, vmax, amax)) hi *= 2.0;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    peaks(mid, af, vmax, amax);
    (vmax < v_lim ? lo : hi) = mid;
  }
  double as = lo;
  peaks(as, af, vmax, amax);
  const double gamma = std::min({1.0, v_lim / vmax, a_lim / amax});
  as *= gamma;
  af *= gamma;
  scale_slow_ = as;
  scale_fast_ = af;
  peaks(as, af, peak_speed_mps_, peak_accel_mps2_);
}

void RandomFastReference::evaluate(double tau_s, Eigen::Vector3d& s, Eigen::Vector3d& ds,
                                   Eigen::Vector3d& dds, double scale_slow,
                                   double scale_fast) const {
  s.setZero();
  ds.setZero();
  dds.setZero();
  if (scale_slow != 0.0) {
    accumulate(slow_.x, tau_s, scale_slow, s.x(), ds.x(), dds.x());
    accumulate(slow_.y, tau_s, scale_slow, s.y(), ds.y(), dds.y());
  }
  if (scale_fast != 0.0) {
    accumulate(fast_.x, tau_s, scale_fast, s.x(), ds.x(), dds.x());
    accumulate(fast_.y, tau_s, scale_fast, s.y(), ds.y(), dds.y());
  }
  accumulate(z_, tau_s, 1.0, s.z(), ds.z(), dds.z());
}

TrackingReference RandomFastReference::at(double t_s) const {
  const double tau = t_s - t0_s_;
  const Fade f = fade_in(tau, options_.fade_in_s);
  Eigen::Vector3d s, ds, dds;
  evaluate(tau, s, ds, dds, scale_slow_, scale_fast_);
  TrackingReference ref;
  ref.p_nav_m = centre_nav_m_ + f.w * s;
  ref.v_nav_mps = f.dw * s + f.w * ds;
  ref.a_nav_mps2 = f.ddw * s + 2.0 * f.dw * ds + f.w * dds;
  ref.yaw_rad =
      yaw0_rad_ + f.w * yaw_.amplitude * std::sin(yaw_.omega_radps * tau + yaw_.phase_rad);
  return ref;
}

}  // namespace navbox::sim
