// Scenes, rigs and poses built in code for the renderer's tests: white
// squares facing the camera, planes, the VI-Sensor rig with and without its
// distortion, and the simulated box's camera pose.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "sim/render/stereo_renderer.hpp"
#include "sim/world/camera_geometry.hpp"

namespace navbox::sim::test {

/// The left camera's pose for a body at p_nav with a yaw, through the
/// simulated box's default extrinsics (sim/world/camera_geometry.hpp).
inline Eigen::Isometry3d camera_pose_for_body(const Eigen::Vector3d& p_nav_body_m, double yaw_rad) {
  TruthState body;
  body.p_nav_body_m = p_nav_body_m;
  body.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  const CameraPose c = camera_pose(body, default_camera_extrinsics());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = c.q_nav_cam.toRotationMatrix();
  t.translation() = c.p_nav_cam_m;
  return t;
}

/// A rig of two VI-Sensor cameras (EuRoC cam0 intrinsics), parallel, the
/// right one baseline_m along the left's x; distorted or not.
inline StereoCameraRig parallel_rig(bool distorted, double baseline_m = 0.11) {
  CameraModel c{.width_px = 752, .height_px = 480,
                .intrinsics = {.fu_px = 458.654, .fv_px = 457.296, .cu_px = 367.215, .cv_px = 248.375},
                .distortion = {}};
  if (distorted) c.distortion = {.k1 = -0.28340811, .k2 = 0.07395907, .p1 = 0.00019359, .p2 = 1.76187114e-05};
  StereoCameraRig rig{.left = c, .right = c, .T_left_right = Eigen::Isometry3d::Identity()};
  rig.T_left_right.translation() = Eigen::Vector3d(baseline_m, 0.0, 0.0);
  return rig;
}

/// A white material (radiance 1) and an empty mesh using it.
inline SceneMesh white_mesh() {
  SceneMesh m;
  m.materials.push_back({.name = "white", .texture_path = {}, .albedo = cv::Mat(1, 1, CV_8UC1, cv::Scalar(255)),
                         .albedo_scale = 1.0F});
  return m;
}

/// A material whose texture is a soft white spot (Gaussian, σ = 1/8 of the
/// texture) on black: a textured quad with it has a smooth image whose
/// centroid is the projection of the quad's centre (no edge aliasing).
inline SceneMesh spot_mesh() {
  cv::Mat spot(64, 64, CV_8UC1);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const double r2 = ((x - 31.5) * (x - 31.5) + (y - 31.5) * (y - 31.5)) / (8.0 * 8.0);
      spot.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(std::lround(255.0 * std::exp(-0.5 * r2)));
    }
  }
  SceneMesh m;
  m.materials.push_back({.name = "spot", .texture_path = "spot", .albedo = spot, .albedo_scale = 1.0F});
  return m;
}

/// Appends the quad a b c d (two triangles, texture corners (0,0) (1,0) (1,1) (0,1)) to a one-material mesh.
inline void add_quad(SceneMesh& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& d) {
  const Eigen::Vector3d* corners[] = {&a, &b, &c, &a, &c, &d};
  const float uv[][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 6; ++i) {
    SceneVertex v{};
    for (int k = 0; k < 3; ++k) v.p_nav_m[k] = static_cast<float>((*corners[i])[k]);
    v.uv[0] = uv[i][0];
    v.uv[1] = uv[i][1];
    m.vertices.push_back(v);
  }
  m.ranges = {{.material = 0, .first_vertex = 0, .vertex_count = m.vertices.size()}};
}

/// A square of side s facing the camera, centred at p_cam (camera frame), in N.
inline void add_square_facing(SceneMesh& m, const Eigen::Isometry3d& T_nav_cam, const Eigen::Vector3d& p_cam, double s) {
  const double h = s / 2.0;
  const auto at = [&](double dx, double dy) { return Eigen::Vector3d(T_nav_cam * (p_cam + Eigen::Vector3d(dx, dy, 0.0))); };
  add_quad(m, at(-h, -h), at(h, -h), at(h, h), at(-h, h));
}

/// The renderer, or nullopt with the reason when this machine has no EGL surfaceless.
inline std::unique_ptr<StereoRenderer> make_renderer(const StereoCameraRig& rig, const SceneMesh& mesh,
                                                     const StereoRendererOptions& options, std::string& why_not) {
  try {
    return std::make_unique<StereoRenderer>(rig, mesh, options);
  } catch (const RenderUnavailable& e) {
    why_not = e.what();
    return nullptr;
  }
}

#define NAVBOX_RENDERER_OR_SKIP(var, rig, mesh, options)                                          \
  std::string var##_why_not;                                                                      \
  auto var = ::navbox::sim::test::make_renderer((rig), (mesh), (options), var##_why_not);        \
  if (!var) GTEST_SKIP() << "no offscreen OpenGL (Mesa EGL surfaceless) here: " << var##_why_not

/// The exposure that maps radiance 1 to 255 DN with the default sensor.
inline ExposureSettings full_scale_exposure() { return {.exposure_s = 5.0e-3, .gain_dn_per_e = 255.0 / 10000.0}; }

/// Intensity-weighted centroid of image values above `floor` in a window.
inline std::optional<Eigen::Vector2d> centroid(const GreyImage& img, const Eigen::Vector2d& around, int half, int floor = 8) {
  double sw = 0.0, su = 0.0, sv = 0.0;
  for (int v = static_cast<int>(around.y()) - half; v <= static_cast<int>(around.y()) + half; ++v) {
    for (int u = static_cast<int>(around.x()) - half; u <= static_cast<int>(around.x()) + half; ++u) {
      if (u < 0 || v < 0 || u >= img.width_px || v >= img.height_px) continue;
      const int w = img.at(u, v) - floor;
      if (w <= 0) continue;
      sw += w;
      su += w * u;
      sv += w * v;
    }
  }
  if (sw <= 0.0) return std::nullopt;
  return Eigen::Vector2d(su / sw, sv / sw);
}

}  // namespace navbox::sim::test
