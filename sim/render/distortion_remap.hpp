// The distortion of a camera as a precomputed map: every pixel of the
// distorted camera image is a bilinear sample (8-bit fixed-point weights) of
// the undistorted pinhole render at the pixel's undistorted ray. Built once;
// apply() allocates nothing.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/render/camera_model.hpp"
#include "sim/render/pinhole_view.hpp"

namespace navbox::sim {

class DistortionRemap {
 public:
  /// The render lies in a buffer of rows of source_stride_px bytes, starting
  /// at column source_x_px (a view of a wider framebuffer).
  DistortionRemap(const CameraModel& camera, const PinholeView& render, int source_stride_px, int source_x_px);

  /// out: camera.width_px × camera.height_px bytes, rows top-down, packed.
  void apply(const std::uint8_t* source, std::uint8_t* out) const;

 private:
  struct Sample {
    std::int32_t offset;         ///< of the top-left neighbour in the source
    std::uint16_t weight[4];     ///< top-left, top-right, bottom-left, bottom-right; sum 256
  };
  std::vector<Sample> samples_;
  int source_stride_px_;
};

}  // namespace navbox::sim
