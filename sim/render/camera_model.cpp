#include "sim/render/camera_model.hpp"

#include <Eigen/LU>

namespace navbox::sim {

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& u) const {
  const auto& d = distortion;
  const double x = u.x(), y = u.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + d.k1 * r2 + d.k2 * r2 * r2;
  return {x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x),
          y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y};
}

Eigen::Vector2d CameraModel::undistort(const Eigen::Vector2d& distorted) const {
  const auto& d = distortion;
  Eigen::Vector2d u = distorted;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Vector2d residual = distort(u) - distorted;
    if (residual.squaredNorm() < 1e-26) break;
    const double x = u.x(), y = u.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + d.k1 * r2 + d.k2 * r2 * r2;
    const double dradial = d.k1 + 2.0 * d.k2 * r2;  // d radial / d r2
    Eigen::Matrix2d j;
    j(0, 0) = radial + 2.0 * x * x * dradial + 2.0 * d.p1 * y + 6.0 * d.p2 * x;
    j(0, 1) = 2.0 * x * y * dradial + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    j(1, 0) = 2.0 * x * y * dradial + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    j(1, 1) = radial + 2.0 * y * y * dradial + 6.0 * d.p1 * y + 2.0 * d.p2 * x;
    u -= j.inverse() * residual;
  }
  return u;
}

Eigen::Vector2d CameraModel::project(const Eigen::Vector3d& p_cam_m) const {
  const Eigen::Vector2d distorted = distort(p_cam_m.head<2>() / p_cam_m.z());
  return {intrinsics.fu_px * distorted.x() + intrinsics.cu_px, intrinsics.fv_px * distorted.y() + intrinsics.cv_px};
}

Eigen::Vector2d CameraModel::unproject(const Eigen::Vector2d& pixel) const {
  return undistort({(pixel.x() - intrinsics.cu_px) / intrinsics.fu_px, (pixel.y() - intrinsics.cv_px) / intrinsics.fv_px});
}

}  // namespace navbox::sim
