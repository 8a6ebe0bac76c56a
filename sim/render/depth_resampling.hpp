// Ground-truth depth of the depth view (stereo_render_layout.hpp) from the
// left render's depth buffer, as z along the depth view's optical axis [m],
// +inf where nothing was hit. Window depth (near/z) is affine across the
// screen on a plane, so a depth-view ray between four render pixels of one
// plane (d00 + d11 = d01 + d10) takes their bilinear interpolation — exact
// on planes; across an edge or a crease it takes the nearest render pixel
// (depth is never blended between surfaces). With the default depth view
// (the undistorted left camera) and render scale 1 the pixels coincide.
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
    std::int32_t offset;  ///< top-left of the four render pixels around the ray
    float ax, ay;         ///< position between them
    std::int32_t nearest; ///< offset of the nearest of the four
    float factor;         ///< z_depth_view = factor · z_left_render, along the ray
  };
  std::vector<Sample> samples_;
  int stride_;
  float near_m_;
};

}  // namespace navbox::sim
