#include "companion/stereo/sgm/consistency_check.hpp"

#include <cstdlib>

#include "companion/stereo/sgm/image_view.hpp"

namespace navbox::stereo {

void check_left_right_row(std::int16_t* disparity_x16, int width_px,
                          const std::int16_t* right_disparity, int max_diff_px) {
  for (int x = 0; x < width_px; ++x) {
    const int d16 = disparity_x16[x];
    if (d16 == kInvalidDisparityX16) continue;
    const int d = (d16 + kDisparityScale / 2) / kDisparityScale;
    const int xr = x - d;
    const int d_right = xr >= 0 ? right_disparity[xr] : -1;
    if (d_right < 0 || std::abs(d_right - d) > max_diff_px) disparity_x16[x] = kInvalidDisparityX16;
  }
}

}  // namespace navbox::stereo
