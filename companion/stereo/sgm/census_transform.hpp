// Census transform over a 9×7 window (Zabih & Woodfill; thesis Paper 3 §4.2):
// bit k of a pixel's 63-bit vector is set when the k-th window pixel, in
// row-major order from the top-left with the centre skipped, is brighter than
// the centre: 62 comparisons of the 63 window pixels in a 64-bit vector
// (bits 62 and 63 are always 0). Rows and columns outside the image repeat
// the border pixel. Byte g of the vector holds bits 8g..8g+7.
#pragma once

#include <algorithm>
#include <cstdint>

#include "companion/stereo/sgm/image_view.hpp"

namespace navbox::stereo {

inline constexpr int kCensusHalfWidthPx = 4;   // 9 columns
inline constexpr int kCensusHalfHeightPx = 3;  // 7 rows

/// The 7 row pointers of the window around row y (clamped at the borders).
inline void census_window_rows(const GreyImageView& img, int y, const std::uint8_t* rows[7]) {
  for (int dy = -kCensusHalfHeightPx; dy <= kCensusHalfHeightPx; ++dy) {
    rows[dy + kCensusHalfHeightPx] = img.row(std::clamp(y + dy, 0, img.height_px - 1));
  }
}

/// Census vector of pixel x of the row whose window rows are given.
inline std::uint64_t census_pixel(const std::uint8_t* const rows[7], int x, int width_px) {
  const std::uint8_t centre = rows[kCensusHalfHeightPx][x];
  std::uint64_t bits = 0;
  int k = 0;
  for (int r = 0; r < 7; ++r) {
    for (int dx = -kCensusHalfWidthPx; dx <= kCensusHalfWidthPx; ++dx) {
      if (r == kCensusHalfHeightPx && dx == 0) continue;
      const int xx = std::clamp(x + dx, 0, width_px - 1);
      bits |= static_cast<std::uint64_t>(rows[r][xx] > centre) << k;
      ++k;
    }
  }
  return bits;
}

/// Census of rows [y0, y1) into census (row stride = image width).
void census_rows_scalar(const GreyImageView& img, int y0, int y1, std::uint64_t* census);
void census_rows_sse2(const GreyImageView& img, int y0, int y1, std::uint64_t* census);

}  // namespace navbox::stereo
