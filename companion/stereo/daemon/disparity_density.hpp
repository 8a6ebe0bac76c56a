// The density of a disparity image: the share of its pixels with a valid
// disparity, the figure the daemon reports per frame.
#pragma once

#include <cstddef>
#include <cstdint>

#include "companion/stereo/sgm/image_view.hpp"

namespace navbox::stereo {

/// Pixels other than kInvalidDisparityX16, in percent of all (0 for an empty image).
[[nodiscard]] inline double valid_disparity_percent(const DisparityX16View& d) {
  if (d.width_px <= 0 || d.height_px <= 0) return 0.0;
  std::size_t valid = 0;
  for (int y = 0; y < d.height_px; ++y) {
    const std::int16_t* row = d.row(y);
    for (int x = 0; x < d.width_px; ++x) valid += row[x] != kInvalidDisparityX16 ? 1u : 0u;
  }
  return 100.0 * double(valid) / double(std::size_t(d.width_px) * std::size_t(d.height_px));
}

}  // namespace navbox::stereo
