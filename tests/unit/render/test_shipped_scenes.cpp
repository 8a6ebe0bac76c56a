// The shipped scenes rendered along the missions' paths: textured surfaces
// everywhere the cameras look, depth everywhere in the room, a poorly
// textured variant that is poor, motion blur, and no allocation per frame.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "rt_core/executive/allocation_counter.hpp"
#include "sim/render/obj_scene_loader.hpp"
#include "tests/unit/render/render_test_scenes.hpp"

namespace navbox::sim::test {
namespace {

/// Mean absolute horizontal + vertical difference of neighbours [DN/px].
double mean_gradient(const GreyImage& img) {
  double sum = 0.0;
  for (int v = 0; v + 1 < img.height_px; ++v) {
    for (int u = 0; u + 1 < img.width_px; ++u) {
      sum += std::abs(img.at(u + 1, v) - img.at(u, v)) + std::abs(img.at(u, v + 1) - img.at(u, v));
    }
  }
  return sum / ((img.width_px - 1.0) * (img.height_px - 1.0));
}

double finite_fraction(const DepthImage& d) {
  std::size_t n = 0;
  for (float z : d.z_m) n += std::isfinite(z) ? 1 : 0;
  return static_cast<double>(n) / static_cast<double>(d.z_m.size());
}

SceneMesh shipped(const char* name) { return load_obj_scene(std::filesystem::path(NAVBOX_SCENES_DIR) / name); }

StereoRendererOptions noiseless() {
  StereoRendererOptions o;
  o.sensor.noise = false;
  return o;
}

/// Body positions along the square mission (2 m square at 1 m, yaw 0).
const std::vector<Eigen::Vector3d> kSquarePath = {{0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {2, 1, 1}, {2, 2, 1}, {1, 2, 1},
                                                  {0, 2, 1}, {0, 1, 1.5}};
/// Body positions along the window mission (x 0.5 → 7 at 1.2 m, yaw 0).
const std::vector<Eigen::Vector3d> kWindowPath = {{0.5, 0, 1.2}, {2.0, 0, 1.2}, {3.5, 0, 1.2}, {4.5, 0, 1.2},
                                                  {5.5, 0, 1.2}, {7.0, 0, 1.2}};

TEST(ShippedScenesRendered, RoomIsTexturedAndEnclosedAlongTheSquare) {
  NAVBOX_RENDERER_OR_SKIP(renderer, read_stereo_rig(NAVBOX_CAMERA_RIG_FILE), shipped("room.obj"), noiseless());
  StereoFrame f = renderer->make_frame();
  std::uint64_t seq = 0;
  for (const auto& p : kSquarePath) {
    renderer->render(camera_pose_for_body(p, 0.0), ExposureSettings{}, seq, f);
    EXPECT_EQ(f.seq, seq++);
    EXPECT_GT(mean_gradient(f.left), 3.0) << "at " << p.transpose();
    EXPECT_GT(mean_gradient(f.right), 3.0) << "at " << p.transpose();
    EXPECT_GE(finite_fraction(f.depth_left_m), 0.95) << "at " << p.transpose();
  }
}

TEST(ShippedScenesRendered, CorridorIsTexturedThroughTheWindow) {
  NAVBOX_RENDERER_OR_SKIP(renderer, read_stereo_rig(NAVBOX_CAMERA_RIG_FILE), shipped("corridor_window.obj"), noiseless());
  StereoFrame f = renderer->make_frame();
  for (const auto& p : kWindowPath) {
    renderer->render(camera_pose_for_body(p, 0.0), ExposureSettings{}, 0, f);
    EXPECT_GT(mean_gradient(f.left), 3.0) << "at " << p.transpose();
    EXPECT_GE(finite_fraction(f.depth_left_m), 0.95) << "at " << p.transpose();
  }
}

TEST(ShippedScenesRendered, PoorTextureVariantIsPoor) {
  const StereoCameraRig rig = read_stereo_rig(NAVBOX_CAMERA_RIG_FILE);
  NAVBOX_RENDERER_OR_SKIP(textured, rig, shipped("room.obj"), noiseless());
  StereoFrame a = textured->make_frame();
  textured->render(camera_pose_for_body({1, 1, 1}, 0.0), ExposureSettings{}, 0, a);
  auto poor = std::make_unique<StereoRenderer>(rig, shipped("room_poor_texture.obj"), noiseless());
  StereoFrame b = poor->make_frame();
  poor->render(camera_pose_for_body({1, 1, 1}, 0.0), ExposureSettings{}, 0, b);
  EXPECT_LT(mean_gradient(b.left), 0.25 * mean_gradient(a.left));
}

TEST(ShippedScenesRendered, MotionBlurSmoothsTheImageAndSameSeedRepeats) {
  NAVBOX_RENDERER_OR_SKIP(renderer, read_stereo_rig(NAVBOX_CAMERA_RIG_FILE), shipped("room.obj"), StereoRendererOptions{});
  StereoFrame still = renderer->make_frame(), blurred = renderer->make_frame(), again = renderer->make_frame();
  const Eigen::Isometry3d start = camera_pose_for_body({1, 0, 1}, 0.0);
  const Eigen::Isometry3d end = camera_pose_for_body({1, 0, 1}, 0.06);  // 3.4° of yaw in one exposure
  renderer->render(start, ExposureSettings{}, 5, still);
  renderer->render(CameraMotion{start, end, 8}, ExposureSettings{}, 5, blurred);
  renderer->render(CameraMotion{start, end, 8}, ExposureSettings{}, 5, again);
  EXPECT_EQ(blurred.left.pixels, again.left.pixels);
  EXPECT_LT(mean_gradient(blurred.left), 0.8 * mean_gradient(still.left));
  EXPECT_EQ(blurred.depth_left_m.z_m, still.depth_left_m.z_m);  // depth belongs to the exposure start
}

TEST(ShippedScenesRendered, RenderingAFrameAllocatesNothing) {
  NAVBOX_RENDERER_OR_SKIP(renderer, read_stereo_rig(NAVBOX_CAMERA_RIG_FILE), shipped("room.obj"), StereoRendererOptions{});
  StereoFrame f = renderer->make_frame();
  const Eigen::Isometry3d a = camera_pose_for_body({0.5, 0.5, 1}, 0.0), b = camera_pose_for_body({0.6, 0.5, 1}, 0.1);
  renderer->render(a, ExposureSettings{}, 0, f);  // the driver's first use of this state
  renderer->render(CameraMotion{a, b, 4}, ExposureSettings{}, 1, f);
  std::size_t allocations = 0;
  {
    executive::AllocationScope scope;
    for (std::uint64_t seq = 2; seq < 6; ++seq) renderer->render(seq % 2 ? a : b, ExposureSettings{}, seq, f);
    renderer->render(CameraMotion{a, b, 4}, ExposureSettings{}, 6, f);
    allocations = scope.allocations();
  }
  // Counts every operator new of this thread: navbox's code and any C++ inside Mesa (its LLVM JIT).
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace navbox::sim::test
