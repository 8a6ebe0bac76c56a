// Plain image views of the matcher's surface: a pointer, a size and a row
// stride, no ownership and no image library. Grey images are 8 bit; the
// disparity image is fixed point, 16 times the disparity in pixels (4
// fractional bits), with kInvalidDisparityX16 where no disparity was found.
#pragma once

#include <cstddef>
#include <cstdint>

namespace navbox::stereo {

/// Disparity value of a pixel without a valid match (occluded, ambiguous,
/// inconsistent or in a small segment).
inline constexpr std::int16_t kInvalidDisparityX16 = -1;
/// Disparities are stored as 16 × pixels.
inline constexpr int kDisparityScale = 16;

/// A read-only 8-bit grey image. stride_px: elements from one row to the next.
struct GreyImageView {
  const std::uint8_t* data = nullptr;
  int width_px = 0;
  int height_px = 0;
  std::ptrdiff_t stride_px = 0;

  [[nodiscard]] const std::uint8_t* row(int y) const { return data + y * stride_px; }
};

/// A writable disparity image, 16 × disparity in pixels of the left view.
struct DisparityX16View {
  std::int16_t* data = nullptr;
  int width_px = 0;
  int height_px = 0;
  std::ptrdiff_t stride_px = 0;

  [[nodiscard]] std::int16_t* row(int y) const { return data + y * stride_px; }
};

}  // namespace navbox::stereo
