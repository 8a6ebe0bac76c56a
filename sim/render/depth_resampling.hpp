// Ground-truth depth of the depth view (stereo_render_layout.hpp) from the
// left render's depth buffer: each depth-view pixel takes the nearest render
// pixel (depth is not interpolated across edges) and converts its window
// depth to z along the depth view's optical axis [m]; +inf where nothing was
// hit. With the default depth view (the undistorted left camera) and render
// scale 1 the pixels coincide and the depth is exact.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/render/pinhole_view.hpp"
#include "sim/render/stereo_render_layout.hpp"

namespace navbox::sim {

class DepthResampling {
 public:
  /// The left render's window depth lies in a buffer of rows of source_stride_px floats.
  DepthResampling(const DepthView& depth, const PinholeView& left_render, int source_stride_px, float near_m);

  /// out: depth.view.width_px × height_px floats, rows top-down, packed.
  void apply(const float* window_depth, float* out_z_m) const;

 private:
  struct Sample {
    std::int32_t offset;  ///< render pixel in the source
    float factor;         ///< z_depth_view = factor · z_left_render
  };
  std::vector<Sample> samples_;
  float near_m_;
};

}  // namespace navbox::sim
