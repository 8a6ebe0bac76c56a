// Left–right consistency check (Hirschmüller 2008 §4.1): a left pixel x with
// disparity d keeps it only if the right view's disparity at x - d, found by
// the diagonal of the same aggregated costs, is within max_diff_px of d.
// Occlusions and mismatches fail it.
#pragma once

#include <cstdint>

namespace navbox::stereo {

void check_left_right_row(std::int16_t* disparity_x16, int width_px,
                          const std::int16_t* right_disparity, int max_diff_px);

}  // namespace navbox::stereo
