// The rendered geometry: where a known point lands (pinhole, distortion, the
// right camera's shift f·b/z), depth along the optical axis, rows top-down,
// the pose convention of rt/navbox/sim_camera_pose.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/render/render_test_scenes.hpp"

namespace navbox::sim::test {
namespace {

StereoRendererOptions without_noise() {
  StereoRendererOptions o;
  o.sensor.noise = false;
  return o;
}

const Eigen::Isometry3d kPose = camera_pose_for_body({1.0, 2.0, 1.5}, 0.5);

/// Spots (10 cm textured quads) at 2 m over the image, centres in the left camera's frame.
std::vector<Eigen::Vector3d> square_centres_cam() {
  return {{0.0, 0.0, 2.0}, {-1.2, -0.8, 2.0}, {1.1, 0.7, 2.0}, {1.3, -0.9, 2.0}, {-1.3, 0.85, 2.0}, {0.4, 0.2, 1.5}};
}

TEST(RenderGeometry, PointsLandWhereTheDistortedPinholePredicts) {
  const StereoCameraRig rig = parallel_rig(true);
  SceneMesh mesh = spot_mesh();
  for (const auto& p : square_centres_cam()) add_square_facing(mesh, kPose, p, 0.1);
  NAVBOX_RENDERER_OR_SKIP(renderer, rig, mesh, without_noise());
  StereoFrame f = renderer->make_frame();
  renderer->render(kPose, full_scale_exposure(), 7, f);
  EXPECT_EQ(f.seq, 7u);
  for (const auto& p : square_centres_cam()) {
    const Eigen::Vector2d predicted = rig.left.project(p);
    ASSERT_GT(predicted.x(), 10.0);
    ASSERT_LT(predicted.x(), rig.left.width_px - 10.0);
    const auto seen = centroid(f.left, predicted, 14, 2);  // measured: within 0.03 px
    ASSERT_TRUE(seen) << "nothing rendered near " << predicted.transpose();
    EXPECT_NEAR(seen->x(), predicted.x(), 0.2) << "point " << p.transpose();
    EXPECT_NEAR(seen->y(), predicted.y(), 0.2) << "point " << p.transpose();
  }
}

TEST(RenderGeometry, RightCameraSeesThePointShiftedByFocalTimesBaselineOverDepth) {
  const StereoCameraRig rig = parallel_rig(false, 0.11);
  SceneMesh mesh = spot_mesh();
  const std::vector<Eigen::Vector3d> points = {{0.1, 0.05, 1.5}, {-0.5, 0.3, 3.0}, {0.6, -0.4, 2.2}};
  for (const auto& p : points) add_square_facing(mesh, kPose, p, 0.05 * p.z());
  NAVBOX_RENDERER_OR_SKIP(renderer, rig, mesh, without_noise());
  StereoFrame f = renderer->make_frame();
  renderer->render(kPose, full_scale_exposure(), 1, f);
  for (const auto& p : points) {
    const auto left = centroid(f.left, rig.left.project(p), 14, 2);
    const Eigen::Vector2d expected_right = rig.left.project(p) - Eigen::Vector2d(rig.left.intrinsics.fu_px * 0.11 / p.z(), 0.0);
    const auto right = centroid(f.right, expected_right, 14, 2);
    ASSERT_TRUE(left && right);
    EXPECT_NEAR(left->x() - right->x(), rig.left.intrinsics.fu_px * 0.11 / p.z(), 0.5) << "z = " << p.z();
    EXPECT_NEAR(left->y(), right->y(), 0.5);
  }
}

TEST(RenderGeometry, DepthIsZAlongTheOpticalAxisNotRange) {
  const StereoCameraRig rig = parallel_rig(true);
  SceneMesh mesh = white_mesh();
  add_square_facing(mesh, kPose, {0.0, 0.0, 3.0}, 40.0);  // a wall 3 m ahead filling the view
  NAVBOX_RENDERER_OR_SKIP(renderer, rig, mesh, without_noise());
  StereoFrame f = renderer->make_frame();
  renderer->render(kPose, full_scale_exposure(), 2, f);
  const DepthImage& d = f.depth_left_m;
  double worst = 0.0;
  for (float z : d.z_m) worst = std::max(worst, std::abs(static_cast<double>(z) - 3.0));
  EXPECT_LT(worst, 1e-3 * 3.0);
  // At the corner the range is ~25 % longer than z: depth is not range.
  const Eigen::Vector2d n = renderer->depth_view().view.normalized({0.0, 0.0});
  EXPECT_GT(3.0 * std::sqrt(1.0 + n.squaredNorm()), 3.0 * 1.2);
}

TEST(RenderGeometry, DepthOnASlantedFloorAndInfinityAboveTheHorizon) {
  const StereoCameraRig rig = parallel_rig(true);
  SceneMesh mesh = white_mesh();
  // A floor 1.2 m below a level camera (N z up), 40 m each way.
  const Eigen::Isometry3d pose = camera_pose_for_body({0.0, 0.0, 1.2}, 0.0);
  const Eigen::Vector3d c = pose.translation();
  add_quad(mesh, {c.x() - 40, c.y() - 40, 0.0}, {c.x() + 40, c.y() - 40, 0.0}, {c.x() + 40, c.y() + 40, 0.0},
           {c.x() - 40, c.y() + 40, 0.0});
  NAVBOX_RENDERER_OR_SKIP(renderer, rig, mesh, without_noise());
  StereoFrame f = renderer->make_frame();
  renderer->render(pose, full_scale_exposure(), 3, f);
  const DepthImage& d = f.depth_left_m;
  const PinholeView& view = renderer->depth_view().view;
  int checked = 0;
  for (int v = 0; v < d.height_px; v += 7) {
    for (int u = 0; u < d.width_px; u += 7) {
      const Eigen::Vector2d n = view.normalized({u, v});  // ray (x, y, 1), y down
      const float z = d.at(u, v);
      if (n.y() < -0.01) {
        EXPECT_TRUE(std::isinf(z) && z > 0) << "sky at " << u << "," << v << " has depth " << z;
      } else if (n.y() > 0.05 && 1.2 / n.y() < 30.0) {
        EXPECT_NEAR(z, 1.2 / n.y(), 1e-3 * 1.2 / n.y()) << "floor at " << u << "," << v;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(RenderGeometry, RowsAreTopDownAndImageRightIsBodyRight) {
  const StereoCameraRig rig = parallel_rig(true);
  SceneMesh mesh = white_mesh();
  // Body at the origin looking along N x (yaw 0): a square above-left in N
  // (N z up, body y left) must appear in the upper-left quarter of the image.
  const Eigen::Isometry3d pose = camera_pose_for_body({0.0, 0.0, 1.0}, 0.0);
  const Eigen::Vector3d p_nav(3.0, 0.8, 1.6);  // ahead, left, above
  const Eigen::Vector3d p_cam = pose.inverse() * p_nav;
  add_square_facing(mesh, pose, p_cam, 0.2);
  NAVBOX_RENDERER_OR_SKIP(renderer, rig, mesh, without_noise());
  StereoFrame f = renderer->make_frame();
  renderer->render(pose, full_scale_exposure(), 4, f);
  const auto seen = centroid(f.left, {rig.left.width_px / 2.0, rig.left.height_px / 2.0}, 400);
  ASSERT_TRUE(seen);
  EXPECT_LT(seen->x(), rig.left.intrinsics.cu_px - 50.0);
  EXPECT_LT(seen->y(), rig.left.intrinsics.cv_px - 50.0);
  EXPECT_NEAR(seen->x(), rig.left.project(p_cam).x(), 1.0);
  EXPECT_NEAR(seen->y(), rig.left.project(p_cam).y(), 1.0);
}

TEST(RenderGeometry, WrongFrameBuffersAreRefused) {
  SceneMesh mesh = white_mesh();
  add_square_facing(mesh, kPose, {0, 0, 2}, 0.1);
  NAVBOX_RENDERER_OR_SKIP(renderer, parallel_rig(false), mesh, without_noise());
  StereoFrame f;
  EXPECT_THROW(renderer->render(kPose, full_scale_exposure(), 0, f), std::invalid_argument);
}

}  // namespace
}  // namespace navbox::sim::test
