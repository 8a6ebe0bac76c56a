// The matcher's fixed-point disparities (16 × px) as float pixels, invalid as
// +infinity (the Middlebury convention).
#pragma once

#include "companion/stereo/sgm/image_view.hpp"

namespace navbox::stereo {

/// out: width × height floats, row stride out_stride_px.
void disparity_x16_to_float(const DisparityX16View& disparity, float* out, std::ptrdiff_t out_stride_px);

}  // namespace navbox::stereo
