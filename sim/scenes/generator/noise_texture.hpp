// Seamless (tileable) grey textures from noise, for the shipped scenes:
// multi-octave value noise (smooth random lattices of halving period and
// decreasing amplitude) plus soft blobs, scaled to a mean and a contrast. No
// regular pattern, so no mip level aliases into stripes.
#pragma once

#include <cstdint>

#include <opencv2/core/mat.hpp>

namespace navbox::sim {

struct NoiseTextureRecipe {
  int size_px = 512;          ///< square, a multiple of base_period_px
  int base_period_px = 128;   ///< lattice period of the coarsest octave
  int octaves = 6;            ///< each one half the period of the one before
  double persistence = 0.6;   ///< amplitude ratio of an octave to the one before
  int blobs = 40;             ///< soft discs of random size and sign (0: none)
  double blob_radius_px = 24.0;
  double mean_dn = 128.0;
  double contrast_dn = 40.0;  ///< standard deviation of the result
  std::uint64_t seed = 1;
};

/// CV_8UC1, size_px × size_px, tileable in both directions.
[[nodiscard]] cv::Mat make_noise_texture(const NoiseTextureRecipe& recipe);

}  // namespace navbox::sim
