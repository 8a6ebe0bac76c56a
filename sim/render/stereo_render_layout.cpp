#include "sim/render/stereo_render_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace navbox::sim {

namespace {

/// Bounds, in pixels of a pinhole of focal (fx, fy) and principal point 0, of a set of rays.
struct RayBounds {
  double u_min = 1e300, u_max = -1e300, v_min = 1e300, v_max = -1e300;
  void add(const Eigen::Vector2d& uv) {
    u_min = std::min(u_min, uv.x());
    u_max = std::max(u_max, uv.x());
    v_min = std::min(v_min, uv.y());
    v_max = std::max(v_max, uv.y());
  }
};

/// Calls f(u, v) on the pixel positions just outside an image's border (a ring
/// one pixel out, so bilinear neighbours are inside too).
template <typename F>
void for_border(int width, int height, F f) {
  for (int u = -1; u <= width; ++u) {
    f(u, -1.0);
    f(u, height);
  }
  for (int v = -1; v <= height; ++v) {
    f(-1.0, v);
    f(width, v);
  }
}

void add_camera(RayBounds& b, const CameraModel& c, double fx, double fy) {
  for_border(c.width_px, c.height_px, [&](double u, double v) {
    const Eigen::Vector2d n = c.unproject({u, v});
    b.add({fx * n.x(), fy * n.y()});
  });
}

void add_depth_view(RayBounds& b, const DepthView& d, double fx, double fy) {
  for_border(d.view.width_px, d.view.height_px, [&](double u, double v) {
    const Eigen::Vector2d n = d.view.normalized({u, v});
    const Eigen::Vector3d ray_left = d.R_depth_left.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0);
    if (ray_left.z() < 0.1) throw std::invalid_argument("depth view: looks more than 84 deg away from the left camera");
    b.add({fx * ray_left.x() / ray_left.z(), fy * ray_left.y() / ray_left.z()});
  });
}

PinholeView render_view(const CameraModel& c, const RayBounds& b, double fx, double fy) {
  constexpr int kMargin = 2;
  // Principal point: the camera's (scaled) one plus a whole number of pixels.
  const double cx0 = c.intrinsics.cu_px * fx / c.intrinsics.fu_px;
  const double cy0 = c.intrinsics.cv_px * fy / c.intrinsics.fv_px;
  const int ox = static_cast<int>(std::ceil(-(b.u_min + cx0))) + kMargin;
  const int oy = static_cast<int>(std::ceil(-(b.v_min + cy0))) + kMargin;
  PinholeView v{.fx_px = fx, .fy_px = fy, .cx_px = cx0 + ox, .cy_px = cy0 + oy, .width_px = 0, .height_px = 0};
  v.width_px = static_cast<int>(std::ceil(b.u_max + v.cx_px)) + kMargin + 1;
  v.height_px = static_cast<int>(std::ceil(b.v_max + v.cy_px)) + kMargin + 1;
  if (v.width_px > 8192 || v.height_px > 8192) {
    throw std::invalid_argument("camera distortion: the undistorted render would be larger than 8192 pixels");
  }
  return v;
}

}  // namespace

DepthView undistorted_left_depth_view(const CameraModel& left) {
  const auto& k = left.intrinsics;
  return {.view = {.fx_px = k.fu_px, .fy_px = k.fv_px, .cx_px = k.cu_px, .cy_px = k.cv_px,
                   .width_px = left.width_px, .height_px = left.height_px},
          .R_depth_left = Eigen::Matrix3d::Identity()};
}

StereoRenderLayout make_stereo_render_layout(const StereoCameraRig& rig, const DepthView& depth, double render_scale) {
  if (!(render_scale > 0.1 && render_scale <= 4.0)) throw std::invalid_argument("render_scale must be in (0.1, 4]");
  StereoRenderLayout layout;
  {
    const double fx = render_scale * rig.left.intrinsics.fu_px, fy = render_scale * rig.left.intrinsics.fv_px;
    RayBounds b;
    add_camera(b, rig.left, fx, fy);
    add_depth_view(b, depth, fx, fy);
    layout.left_render = render_view(rig.left, b, fx, fy);
  }
  {
    const double fx = render_scale * rig.right.intrinsics.fu_px, fy = render_scale * rig.right.intrinsics.fv_px;
    RayBounds b;
    add_camera(b, rig.right, fx, fy);
    layout.right_render = render_view(rig.right, b, fx, fy);
  }
  layout.framebuffer_width_px = layout.left_render.width_px + layout.right_render.width_px;
  layout.framebuffer_height_px = std::max(layout.left_render.height_px, layout.right_render.height_px);
  return layout;
}

}  // namespace navbox::sim
