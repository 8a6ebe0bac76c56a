// Where the renderer draws: each camera's distorted image is resampled from
// an undistorted pinhole render of the same optical centre and orientation,
// a little wider than the camera (it covers every ray of the distorted image,
// and for the left camera every ray of the depth view). Both renders share
// one framebuffer side by side: the left at x = 0, the right at
// x = left.width_px.
#pragma once

#include <Eigen/Core>

#include "sim/render/camera_model.hpp"
#include "sim/render/pinhole_view.hpp"
#include "sim/render/stereo_camera_rig.hpp"

namespace navbox::sim {

/// The geometry of the ground-truth depth image: an undistorted pinhole
/// view with the left camera's optical centre, rotated by R_depth_left
/// (vectors of the left camera's frame into the depth view's frame). Depth is
/// z along the depth view's optical axis.
struct DepthView {
  PinholeView view;
  Eigen::Matrix3d R_depth_left = Eigen::Matrix3d::Identity();
};

/// The left camera without its distortion: its own intrinsics and
/// resolution, its orientation (what cv::undistort with the camera matrix as
/// the new one gives). The default depth view.
[[nodiscard]] DepthView undistorted_left_depth_view(const CameraModel& left);

struct StereoRenderLayout {
  PinholeView left_render, right_render;
  int framebuffer_width_px = 0, framebuffer_height_px = 0;
  [[nodiscard]] int right_x_px() const { return left_render.width_px; }
};

/// render_scale: the renders' focal lengths over the cameras' (1: the
/// camera's resolution at the image centre). The render's principal point is
/// offset from the camera's scaled one by whole pixels, so with scale 1 the
/// undistorted depth view's pixels are render pixels.
[[nodiscard]] StereoRenderLayout make_stereo_render_layout(const StereoCameraRig& rig, const DepthView& depth,
                                                           double render_scale);

}  // namespace navbox::sim
