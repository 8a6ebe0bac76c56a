#include "sim/world/vision_noise_factor.hpp"

#include <cmath>
#include <numbers>

#include "sim/world/seed_streams.hpp"

namespace navbox::sim {
namespace {

// Uniform [0, 1) from the k-th draw of a slot's counter-based stream.
double unit_uniform(std::uint64_t slot_seed, std::uint64_t k) {
  return static_cast<double>(derive_seed(slot_seed, k) >> 11) * 0x1.0p-53;
}

}  // namespace

VisionNoiseFactor::Bump VisionNoiseFactor::bump(std::int64_t slot) const {
  const VisionNoiseFactorOptions& o = options_;
  const std::uint64_t s = derive_seed(seed_, static_cast<std::uint64_t>(slot));
  Bump b{};
  b.present = slot >= 0 && unit_uniform(s, 0) < o.bump_probability;
  b.duration_s = o.min_duration_s + (o.max_duration_s - o.min_duration_s) * unit_uniform(s, 1);
  const double slack = o.slot_s - b.duration_s;
  b.start_s = o.start_s + static_cast<double>(slot) * o.slot_s +
              (slack > 0.0 ? slack * unit_uniform(s, 2) : 0.0);
  b.peak = o.min_peak * std::pow(o.max_peak / o.min_peak, unit_uniform(s, 3));
  return b;
}

double VisionNoiseFactor::at(double t_s) const {
  const double rel = t_s - options_.start_s;
  if (rel < 0.0) return 1.0;
  const Bump b = bump(static_cast<std::int64_t>(std::floor(rel / options_.slot_s)));
  if (!b.present) return 1.0;
  const double u = (t_s - b.start_s) / b.duration_s;
  if (u <= 0.0 || u >= 1.0) return 1.0;
  const double w = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * u));
  return std::exp(std::log(b.peak) * w);
}

}  // namespace navbox::sim
