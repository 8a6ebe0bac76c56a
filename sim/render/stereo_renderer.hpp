// Rendered stereo cameras: a scene drawn by OpenGL (Mesa, EGL surfaceless)
// as the two cameras of a rig see it from a pose of the left camera —
// undistorted pinhole renders, distorted by each camera's map, exposed by
// the sensor model — and the left camera's ground-truth depth.
//
// Pose convention: T_nav_cam is the left camera's pose in the navigation
// frame N (z up), camera frame x right, y down, z forward — the pose
// navbox-rt-sim publishes on rt/navbox/sim_camera_pose (p_nav_cam_m,
// q_nav_cam). The right camera is at T_nav_cam · rig.T_left_right.
//
// Everything GL is created by the constructor; render() allocates nothing.
// The GL context is current on the constructing thread; call
// make_current() before rendering on another one.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "sim/render/camera_motion.hpp"
#include "sim/render/depth_resampling.hpp"
#include "sim/render/distortion_remap.hpp"
#include "sim/render/egl_offscreen_context.hpp"
#include "sim/render/gl_framebuffer.hpp"
#include "sim/render/gl_scene_mesh.hpp"
#include "sim/render/scene_shader.hpp"
#include "sim/render/sensor_noise.hpp"
#include "sim/render/stereo_camera_rig.hpp"
#include "sim/render/stereo_frame.hpp"
#include "sim/render/stereo_render_layout.hpp"

namespace navbox::sim {

struct StereoRendererOptions {
  /// Undistorted render focal / camera focal. 0.75 draws the VI-Sensor pair in
  /// about half the pixels of 1.0 (its barrel distortion needs a render ~1.4×
  /// wider than the image at scale 1): a stereo exposure within 20 ms on one
  /// core, at 3/4 of the camera's resolution in the image centre (where the
  /// lens is sharpest; towards the edges the distortion compresses the image
  /// and the render out-samples it). 1.0: full sharpness, ~2× the draw time.
  double render_scale = 0.75;
  float max_anisotropy = 1.0F;   ///< > 1: anisotropic texture filtering (llvmpipe: ~3× the draw time); ≤ 1: trilinear
  double near_m = 0.05;          ///< nearest distance drawn
  SensorNoiseModel sensor;
  std::uint64_t noise_seed = 1;
  std::optional<DepthView> depth_view;  ///< empty: undistorted_left_depth_view(rig.left)
};

class StereoRenderer {
 public:
  /// Throws RenderUnavailable without EGL surfaceless / OpenGL 3.3 core,
  /// std::runtime_error on a GL failure, std::invalid_argument on a rig the
  /// renderer cannot cover.
  StereoRenderer(const StereoCameraRig& rig, const SceneMesh& scene, const StereoRendererOptions& options = {});

  /// Buffers of the right sizes for render().
  [[nodiscard]] StereoFrame make_frame() const;

  /// Renders the exposure of trigger seq into out (from make_frame()).
  void render(const CameraMotion& motion, const ExposureSettings& exposure, std::uint64_t seq, StereoFrame& out);
  void render(const Eigen::Isometry3d& T_nav_cam, const ExposureSettings& exposure, std::uint64_t seq,
              StereoFrame& out) {
    render(CameraMotion::still(T_nav_cam), exposure, seq, out);
  }

  void make_current() const { context_.make_current(); }
  [[nodiscard]] const StereoCameraRig& rig() const { return rig_; }
  [[nodiscard]] const StereoRenderLayout& layout() const { return layout_; }
  [[nodiscard]] const DepthView& depth_view() const { return depth_view_; }
  [[nodiscard]] const SensorNoise& sensor() const { return sensor_; }
  /// The GL renderer and version, and the texture anisotropy in use.
  [[nodiscard]] std::string renderer_description() const;

 private:
  void draw(const Eigen::Isometry3d& T_nav_cam_left) const;

  StereoCameraRig rig_;
  StereoRendererOptions options_;
  DepthView depth_view_;
  StereoRenderLayout layout_;
  EglOffscreenContext context_;
  GlFramebuffer framebuffer_;
  SceneShader shader_;
  GlSceneMesh mesh_;
  Eigen::Matrix4d clip_from_left_, clip_from_right_;
  DistortionRemap left_remap_, right_remap_;
  DepthResampling depth_resampling_;
  SensorNoise sensor_;
  std::vector<std::uint8_t> render_grey_;
  std::vector<std::uint16_t> render_sum_;
  std::vector<float> window_depth_;
};

}  // namespace navbox::sim
