// An undistorted pinhole view as OpenGL draws it: intrinsics and size, and
// the clip-from-camera matrix that puts pixel (u, v) of the view (u right,
// v down, (0, 0) the centre of the top-left pixel) on framebuffer pixel
// (u, v) counted from the framebuffer's first row, so a read-back (which
// starts at GL's bottom row) holds the image top row first. Depth is
// reversed and the far plane at infinity: window depth d = near_m / z, with
// z along the optical axis, so d = 0 (the clear value) is "nothing hit".
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace navbox::sim {

struct PinholeView {
  double fx_px = 0.0, fy_px = 0.0, cx_px = 0.0, cy_px = 0.0;
  int width_px = 0, height_px = 0;

  [[nodiscard]] Eigen::Vector2d pixel(const Eigen::Vector2d& normalized) const {
    return {fx_px * normalized.x() + cx_px, fy_px * normalized.y() + cy_px};
  }
  [[nodiscard]] Eigen::Vector2d normalized(const Eigen::Vector2d& pixel) const {
    return {(pixel.x() - cx_px) / fx_px, (pixel.y() - cy_px) / fy_px};
  }
};

/// Clip coordinates of a point in the camera frame C (x right, y down, z
/// forward). Window depth is near/z in both depth conventions:
/// zero_to_one_depth (glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)) keeps
/// float precision at every distance, the classic [-1, 1] range loses some
/// far away (z_ndc = 2 near/z - 1, then (z_ndc + 1) / 2).
inline Eigen::Matrix4d clip_from_camera(const PinholeView& v, double near_m, bool zero_to_one_depth) {
  const double w = v.width_px, h = v.height_px;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2.0 * v.fx_px / w;
  m(0, 2) = (2.0 * v.cx_px + 1.0) / w - 1.0;
  m(1, 1) = 2.0 * v.fy_px / h;
  m(1, 2) = (2.0 * v.cy_px + 1.0) / h - 1.0;
  m(2, 3) = zero_to_one_depth ? near_m : 2.0 * near_m;
  m(2, 2) = zero_to_one_depth ? 0.0 : -1.0;
  m(3, 2) = 1.0;
  return m;
}

/// z along the optical axis [m] of a window depth value; +inf where nothing was drawn.
inline float depth_z_m(float window_depth, float near_m) {
  if (window_depth <= 0.0F) return std::numeric_limits<float>::infinity();
  return near_m / window_depth;
}

}  // namespace navbox::sim
