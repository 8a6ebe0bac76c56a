// The renderer's depth in a rectified geometry (sim/render DepthView with a
// rotation): a tilted plane in front of the distorted VI-Sensor pair, whose
// depth at every rectified pixel is known in closed form, and points of it
// put on their rectified pixel by the StereoRectifier (OpenCV) itself.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "tests/unit/render/render_test_scenes.hpp"
#include "tests/unit/stereo/rendered_vi_sensor_pair.hpp"

namespace navbox::stereo::test {
namespace {

/// The plane n_cam · p_cam = offset_m in the left camera's frame: 2 m ahead
/// on the axis, receding to the right and downwards.
const Eigen::Vector3d kPlaneNormalCam = Eigen::Vector3d(-0.35, -0.2, 1.0);
constexpr double kPlaneOffsetM = 2.0;

/// z along the depth view's axis of the plane point seen at depth-view pixel (u, v).
double plane_z_depth_m(const sim::DepthView& d, double u, double v) {
  const Eigen::Vector2d n = d.view.normalized({u, v});
  const Eigen::Vector3d ray_depth(n.x(), n.y(), 1.0);  // z = 1 in the depth view
  const Eigen::Vector3d ray_left = d.R_depth_left.transpose() * ray_depth;
  return kPlaneOffsetM / kPlaneNormalCam.dot(ray_left);
}

/// A quad of the plane large enough to fill every view, in N.
sim::SceneMesh plane_scene(const Eigen::Isometry3d& T_nav_cam) {
  sim::SceneMesh m = sim::test::white_mesh();
  const auto on_plane = [&](double x, double y) {
    const double z =
        (kPlaneOffsetM - kPlaneNormalCam.x() * x - kPlaneNormalCam.y() * y) / kPlaneNormalCam.z();
    return Eigen::Vector3d(T_nav_cam * Eigen::Vector3d(x, y, z));
  };
  sim::test::add_quad(m, on_plane(-5, -3.5), on_plane(5, -3.5), on_plane(5, 3.5),
                      on_plane(-5, 3.5));
  return m;
}

sim::StereoRendererOptions depth_view_options(const sim::DepthView& view) {
  sim::StereoRendererOptions o;
  o.sensor.noise = false;
  o.depth_view = view;
  return o;
}

/// Checks the rendered depth at a grid of pixels against the closed form; returns the pixels
/// checked.
int expect_plane_depth(const sim::DepthView& view, const sim::DepthImage& depth) {
  int checked = 0;
  for (int v = 20; v < view.view.height_px; v += 40) {
    for (int u = 20; u < view.view.width_px; u += 40) {
      const double expected_m = plane_z_depth_m(view, u, v);
      EXPECT_NEAR(depth.at(u, v), expected_m, 1e-4 * expected_m) << "pixel " << u << ", " << v;
      ++checked;
    }
  }
  return checked;
}

const Eigen::Isometry3d kTNavCam = sim::test::camera_pose_for_body({0, 0, 1}, 0.0);

TEST(RectifiedDepthView, TiltedPlaneHasItsClosedFormDepthAtEveryRectifiedPixel) {
  const StereoRectifier rectifier(read_euroc_sensor_yaml(kCam0SensorYaml, kCam1SensorYaml));
  const sim::DepthView view = rectified_left_depth_view(rectifier);
  ASSERT_GT(Eigen::AngleAxisd(view.R_depth_left).angle(),
            1e-3);  // a real rotation, not the identity
  const sim::StereoCameraRig rig = sim::read_euroc_stereo_rig(kCam0SensorYaml, kCam1SensorYaml);
  NAVBOX_RENDERER_OR_SKIP(renderer, rig, plane_scene(kTNavCam), depth_view_options(view));
  sim::StereoFrame f = renderer->make_frame();
  ASSERT_EQ(f.depth_left_m.width_px, rectifier.image_size().width);
  ASSERT_EQ(f.depth_left_m.height_px, rectifier.image_size().height);
  renderer->render(kTNavCam, sim::ExposureSettings{}, 0, f);
  EXPECT_EQ(expect_plane_depth(view, f.depth_left_m), 19 * 12);
}

TEST(RectifiedDepthView, LargeRotationAndOtherIntrinsicsFollowTheView) {
  // 6° about y and 4° about x, another focal length and principal point: a
  // transposed rotation or a swapped axis moves the expected depth by
  // several centimetres on this plane.
  sim::DepthView view;
  view.view = {.fx_px = 400.0,
               .fy_px = 410.0,
               .cx_px = 360.0,
               .cy_px = 230.0,
               .width_px = 700,
               .height_px = 440};
  view.R_depth_left = (Eigen::AngleAxisd(6.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(4.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  sim::DepthView transposed = view;
  transposed.R_depth_left.transposeInPlace();
  ASSERT_GT(std::abs(plane_z_depth_m(view, 40, 40) - plane_z_depth_m(transposed, 40, 40)), 0.05);
  const sim::StereoCameraRig rig = sim::read_euroc_stereo_rig(kCam0SensorYaml, kCam1SensorYaml);
  NAVBOX_RENDERER_OR_SKIP(renderer, rig, plane_scene(kTNavCam), depth_view_options(view));
  sim::StereoFrame f = renderer->make_frame();
  renderer->render(kTNavCam, sim::ExposureSettings{}, 0, f);
  EXPECT_EQ(expect_plane_depth(view, f.depth_left_m), 17 * 11);
}

/// Bilinear interpolation of a depth image at a sub-pixel position.
double depth_at(const sim::DepthImage& d, const cv::Point2d& p) {
  const int u0 = static_cast<int>(std::floor(p.x)), v0 = static_cast<int>(std::floor(p.y));
  const double a = p.x - u0, b = p.y - v0;
  return (1 - b) * ((1 - a) * d.at(u0, v0) + a * d.at(u0 + 1, v0)) +
         b * ((1 - a) * d.at(u0, v0 + 1) + a * d.at(u0 + 1, v0 + 1));
}

TEST(RectifiedDepthView, PointsOnTheirRectifiedPixelHaveTheirRectifiedDepth) {
  // A plane point, projected through the distorted cam0 and rectified by
  // OpenCV (the stereo daemon's maps), lands on the depth view's pixel whose
  // depth is the point's z in the rectified frame.
  const StereoRectifier rectifier(read_euroc_sensor_yaml(kCam0SensorYaml, kCam1SensorYaml));
  const sim::DepthView view = rectified_left_depth_view(rectifier);
  const sim::StereoCameraRig rig = sim::read_euroc_stereo_rig(kCam0SensorYaml, kCam1SensorYaml);
  NAVBOX_RENDERER_OR_SKIP(renderer, rig, plane_scene(kTNavCam), depth_view_options(view));
  sim::StereoFrame f = renderer->make_frame();
  renderer->render(kTNavCam, sim::ExposureSettings{}, 0, f);
  int checked = 0;
  for (double x : {-0.5, 0.0, 0.6}) {
    for (double y : {-0.35, 0.0, 0.3}) {
      const double z = kPlaneOffsetM / kPlaneNormalCam.dot(Eigen::Vector3d(x, y, 1.0));
      const Eigen::Vector3d p_cam0_m = z * Eigen::Vector3d(x, y, 1.0);
      const Eigen::Vector2d raw = rig.left.project(p_cam0_m);
      const cv::Point2d rect = rectifier.rectify_point_left({raw.x(), raw.y()});
      const cv::Vec3d p_rect0 =
          rectifier.R_rect0_cam0() * cv::Vec3d(p_cam0_m.x(), p_cam0_m.y(), p_cam0_m.z());
      ASSERT_GT(rect.x, 0.0);
      ASSERT_LT(rect.x, f.depth_left_m.width_px - 1.0);
      ASSERT_GT(rect.y, 0.0);
      ASSERT_LT(rect.y, f.depth_left_m.height_px - 1.0);
      EXPECT_NEAR(depth_at(f.depth_left_m, rect), p_rect0[2], 1e-4 * p_rect0[2])
          << "point " << p_cam0_m.transpose();
      ++checked;
    }
  }
  EXPECT_EQ(checked, 9);
}

}  // namespace
}  // namespace navbox::stereo::test
