// One camera of the stereo pair: a pinhole with radial–tangential distortion
// (the EuRoC / Kalibr "pinhole" + "radial-tangential" model, OpenCV's
// k1 k2 p1 p2), in the optical frame C: x right, y down, z forward (the
// optical axis). Pixel (0, 0) is the centre of the top-left pixel.
#pragma once

#include <Eigen/Core>

namespace navbox::sim {

struct PinholeIntrinsics {
  double fu_px = 0.0, fv_px = 0.0, cu_px = 0.0, cv_px = 0.0;
};

struct RadialTangentialDistortion {
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0;
};

struct CameraModel {
  int width_px = 0, height_px = 0;
  PinholeIntrinsics intrinsics;
  RadialTangentialDistortion distortion;

  /// Normalized undistorted image coordinates (x/z, y/z) → distorted ones.
  [[nodiscard]] Eigen::Vector2d distort(const Eigen::Vector2d& undistorted) const;
  /// The inverse of distort(), by Gauss–Newton (to 1e-12 inside the image).
  [[nodiscard]] Eigen::Vector2d undistort(const Eigen::Vector2d& distorted) const;
  /// The pixel of a point in C (z > 0), distortion included.
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& p_cam_m) const;
  /// The normalized undistorted coordinates of a pixel (the ray (x, y, 1) in C).
  [[nodiscard]] Eigen::Vector2d unproject(const Eigen::Vector2d& pixel) const;
};

}  // namespace navbox::sim
