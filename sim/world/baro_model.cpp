#include "sim/world/baro_model.hpp"

#include <cmath>

namespace navbox::sim {

BaroModel::BaroModel(const BaroOptions& options, std::uint64_t seed)
    : options_(options), rng_(seed), next_due_ns_(options.first_sample_ns) {}

std::optional<estimation::BaroSample> BaroModel::update(const TruthState& truth) {
  if (truth.t_ns < next_due_ns_) return std::nullopt;
  // Next nominal time from the index (no accumulated rounding); skip any missed.
  const double period_ns = 1e9 / options_.rate_hz;
  while (next_due_ns_ <= truth.t_ns) {
    ++next_index_;
    next_due_ns_ =
        options_.first_sample_ns + std::llround(static_cast<double>(next_index_) * period_ns);
  }
  estimation::BaroSample s;
  s.t_ns = truth.t_ns;
  s.height_m = truth.p_nav_body_m.z() + options_.sigma_m * normal_(rng_);
  s.sigma_m = options_.sigma_m;
  return s;
}

}  // namespace navbox::sim
