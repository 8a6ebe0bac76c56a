#include "companion/stereo/sgm/disparity_conversion.hpp"

#include <limits>

namespace navbox::stereo {

void disparity_x16_to_float(const DisparityX16View& disparity, float* out, std::ptrdiff_t out_stride_px) {
  for (int y = 0; y < disparity.height_px; ++y) {
    const std::int16_t* in = disparity.row(y);
    float* o = out + y * out_stride_px;
    for (int x = 0; x < disparity.width_px; ++x) {
      o[x] = in[x] == kInvalidDisparityX16 ? std::numeric_limits<float>::infinity()
                                           : static_cast<float>(in[x]) / kDisparityScale;
    }
  }
}

}  // namespace navbox::stereo
