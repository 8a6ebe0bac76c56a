// The image sensor between the rendered radiance and the 8-bit grey image:
// a pixel collects electrons in proportion to the scene radiance and the
// exposure time (photon shot noise: Poisson, drawn in its Gaussian form
// N(λ, λ)), adds read noise N(0, σ_read²), clips at its full well, and is
// digitized with the gain [DN per electron], rounded and clipped to 0…255.
// The mean grey value is radiance · flux · exposure · gain; its variance
// gain² · (λ + σ_read²) (+ 1/12 of rounding). Noise is deterministic: each
// frame's draws are seeded from (seed, trigger seq, camera); the variates
// come from gaussian_quantiles.hpp.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "sim/render/gaussian_quantiles.hpp"

namespace navbox::sim {

struct SensorNoiseModel {
  double electrons_per_s_at_white = 2.0e6;  ///< radiance 1 (albedo 1); 10 000 e⁻ in 5 ms
  double read_noise_e = 5.0;
  double full_well_e = 10000.0;
  bool noise = true;  ///< false: the mean image (no shot, no read noise)
};

struct ExposureSettings {
  double exposure_s = 5.0e-3;
  double gain_dn_per_e = 255.0 / 10000.0;  ///< full well → 255
};

class SensorNoise {
 public:
  SensorNoise(const SensorNoiseModel& model, std::uint64_t seed) : model_(model), seed_(seed) {
    static_cast<void>(GaussianQuantiles::table());  // built here, not in the first exposure
  }

  /// radiance: rendered values (255 = radiance 1); out may be radiance.
  /// camera: 0 left, 1 right (an independent stream each).
  void expose(const std::uint8_t* radiance, std::uint8_t* out, std::size_t n, const ExposureSettings& exposure,
              std::uint64_t seq, std::uint64_t camera);

  /// The mean and standard deviation [DN] of a pixel of rendered radiance r
  /// (0…255) before rounding and clipping: the model's own prediction.
  [[nodiscard]] double mean_dn(double radiance_255, const ExposureSettings& e) const;
  [[nodiscard]] double sigma_dn(double radiance_255, const ExposureSettings& e) const;

  [[nodiscard]] const SensorNoiseModel& model() const { return model_; }

 private:
  SensorNoiseModel model_;
  std::uint64_t seed_;
  GaussianQuantiles normal_;
  std::array<float, 256> mean_dn_{}, sigma_dn_{};
};

}  // namespace navbox::sim
