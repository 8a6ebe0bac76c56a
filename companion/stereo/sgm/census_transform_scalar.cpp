#include "companion/stereo/sgm/census_transform.hpp"

namespace navbox::stereo {

void census_rows_scalar(const GreyImageView& img, int y0, int y1, std::uint64_t* census) {
  for (int y = y0; y < y1; ++y) {
    const std::uint8_t* rows[7];
    census_window_rows(img, y, rows);
    std::uint64_t* out = census + static_cast<std::ptrdiff_t>(y) * img.width_px;
    for (int x = 0; x < img.width_px; ++x) out[x] = census_pixel(rows, x, img.width_px);
  }
}

}  // namespace navbox::stereo
