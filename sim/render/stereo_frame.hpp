// One rendered stereo exposure, in buffers the caller owns (made once by
// StereoRenderer::make_frame() and reused): the left and right 8-bit grey
// images (rows top-down, packed, distorted as the cameras are) and the left
// ground-truth depth in the renderer's depth view (by default the undistorted
// left camera: z along the optical axis [m], +inf where nothing is hit).
#pragma once

#include <cstdint>
#include <vector>

namespace navbox::sim {

struct GreyImage {
  int width_px = 0, height_px = 0;
  std::vector<std::uint8_t> pixels;  ///< width·height, row v at v·width
  [[nodiscard]] std::uint8_t at(int u, int v) const { return pixels[static_cast<std::size_t>(v * width_px + u)]; }
};

struct DepthImage {
  int width_px = 0, height_px = 0;
  std::vector<float> z_m;  ///< width·height, row v at v·width
  [[nodiscard]] float at(int u, int v) const { return z_m[static_cast<std::size_t>(v * width_px + u)]; }
};

struct StereoFrame {
  std::uint64_t seq = 0;  ///< the trigger sequence number the frame was rendered for
  GreyImage left, right;
  DepthImage depth_left_m;
};

}  // namespace navbox::sim
