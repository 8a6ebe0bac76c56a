#include "sim/render/sensor_noise.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world/seed_streams.hpp"

namespace navbox::sim {

namespace {

/// Rounded and clipped to [0, ceiling] in integers (compiles to conditional
/// moves: dark pixels clip half the time, and a branch there costs 7×).
inline std::uint8_t to_dn(float dn, int ceiling) {
  int q = static_cast<int>(dn + 0.5F);  // truncation: rounds every dn > -0.5 correctly, the rest clips to 0
  q = q < 0 ? 0 : q;
  q = q > ceiling ? ceiling : q;
  return static_cast<std::uint8_t>(q);
}

}  // namespace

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
  const double ceiling_dn = std::min(255.0, model_.full_well_e * exposure.gain_dn_per_e);
  const int ceiling = static_cast<int>(ceiling_dn + 0.5);
  for (std::size_t r = 0; r < 256; ++r) {
    const double electrons = static_cast<double>(r) / 255.0 * model_.electrons_per_s_at_white * exposure.exposure_s;
    mean_dn_[r] = static_cast<float>(electrons * exposure.gain_dn_per_e);
    sigma_dn_[r] = static_cast<float>(sigma_dn(static_cast<double>(r), exposure));
  }
  if (!model_.noise) {
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = to_dn(mean_dn_[radiance[i]], ceiling);
    }
    return;
  }
  normal_.seed_with(derive_seed(derive_seed(seed_, seq), camera));
  float z[GaussianQuantiles::kPerDraw];
  std::size_t i = 0;
  for (; i + GaussianQuantiles::kPerDraw <= n; i += GaussianQuantiles::kPerDraw) {
    normal_.next5(z);
    for (std::size_t k = 0; k < GaussianQuantiles::kPerDraw; ++k) {
      const std::uint8_t r = radiance[i + k];
      const float dn = mean_dn_[r] + sigma_dn_[r] * z[k];
      out[i + k] = to_dn(dn, ceiling);
    }
  }
  normal_.next5(z);
  for (std::size_t k = 0; i < n; ++i, ++k) {
    const float dn = mean_dn_[radiance[i]] + sigma_dn_[radiance[i]] * z[k];
    out[i] = to_dn(dn, ceiling);
  }
}

}  // namespace navbox::sim
