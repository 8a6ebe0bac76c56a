#include "sim/render/sensor_noise.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world/seed_streams.hpp"

namespace navbox::sim {

double SensorNoise::mean_dn(double radiance_255, const ExposureSettings& e) const {
  const double electrons = radiance_255 / 255.0 * model_.electrons_per_s_at_white * e.exposure_s;
  return std::min(electrons, model_.full_well_e) * e.gain_dn_per_e;
}

double SensorNoise::sigma_dn(double radiance_255, const ExposureSettings& e) const {
  if (!model_.noise) return 0.0;
  const double electrons = radiance_255 / 255.0 * model_.electrons_per_s_at_white * e.exposure_s;
  return std::sqrt(electrons + model_.read_noise_e * model_.read_noise_e) * e.gain_dn_per_e;
}

void SensorNoise::expose(const std::uint8_t* radiance, std::uint8_t* out, std::size_t n,
                         const ExposureSettings& exposure, std::uint64_t seq, std::uint64_t camera) {
  const float ceiling_dn =
      static_cast<float>(std::min(255.0, model_.full_well_e * exposure.gain_dn_per_e));
  for (std::size_t r = 0; r < 256; ++r) {
    const double electrons = static_cast<double>(r) / 255.0 * model_.electrons_per_s_at_white * exposure.exposure_s;
    mean_dn_[r] = static_cast<float>(electrons * exposure.gain_dn_per_e);
    sigma_dn_[r] = static_cast<float>(sigma_dn(static_cast<double>(r), exposure));
  }
  if (!model_.noise) {
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = static_cast<std::uint8_t>(std::min(mean_dn_[radiance[i]], ceiling_dn) + 0.5F);
    }
    return;
  }
  engine_.seed(derive_seed(derive_seed(seed_, seq), camera));
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t r = radiance[i];
    const float dn = mean_dn_[r] + sigma_dn_[r] * static_cast<float>(unit_normal_(engine_));
    out[i] = static_cast<std::uint8_t>(std::clamp(dn, 0.0F, ceiling_dn) + 0.5F);
  }
}

}  // namespace navbox::sim
