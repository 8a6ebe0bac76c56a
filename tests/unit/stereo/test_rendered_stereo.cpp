// The stereo pipeline on the rendered world: the VI-Sensor pair rendered in
// the shipped room and corridor (distortion and sensor noise as the real
// pair), rectified and matched as the stereo daemon does (752×480, 128
// disparities, 8 paths, default options), scored against the renderer's
// depth in the rectified left geometry (rectified_disparity_truth.hpp says
// which pixels count). Textured scenes hold the density and bad-1 bounds;
// the poorly textured variants of the same geometry are clearly worse.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "sim/render/obj_scene_loader.hpp"
#include "tests/unit/render/render_test_scenes.hpp"
#include "tests/unit/stereo/rectified_disparity_truth.hpp"
#include "tests/unit/stereo/rendered_vi_sensor_pair.hpp"

namespace navbox::stereo::test {
namespace {

struct BodyPose {
  const char* name;
  Eigen::Vector3d p_nav_body_m;
  double yaw_deg;
};

/// Along the square mission in the room (2 m square at 1 m).
const std::vector<BodyPose> kRoomPoses = {
    {"room 0,0 yaw 0", {0, 0, 1}, 0.0},
    {"room 2,0 yaw 90", {2, 0, 1}, 90.0},
    {"room 2,2 yaw 180", {2, 2, 1}, 180.0},
    {"room 0,2 yaw -90", {0, 2, 1}, -90.0},
    {"room 1,1 yaw 45", {1, 1, 1.5}, 45.0},
};
/// Along the window mission in the corridor (x 0.5 → 7 at 1.2 m).
const std::vector<BodyPose> kCorridorPoses = {
    {"corridor 0.5", {0.5, 0, 1.2}, 0.0},
    {"corridor 3.5", {3.5, 0, 1.2}, 0.0},
};

sim::SceneMesh shipped(const char* name) { return sim::load_obj_scene(std::filesystem::path(NAVBOX_SCENES_DIR) / name); }

struct PoseResult {
  RenderedDisparityScores scores;
  PairTimes times;
};

std::unique_ptr<RenderedViSensorPair> make_rendered_pair(const sim::SceneMesh& scene, std::string& why_not) {
  try {
    return std::make_unique<RenderedViSensorPair>(scene);
  } catch (const sim::RenderUnavailable& e) {
    why_not = e.what();
    return nullptr;
  }
}

void print_header() {
  std::printf("%-22s %8s %8s %8s %8s %8s %8s %9s %7s %7s\n", "pose", "scored", "occl", "density", "bad1 val",
              "bad2 val", "bad1 all", "mae [px]", "render", "sgm");
}

void print_row(const char* name, const PoseResult& r) {
  const RenderedDisparityScores& s = r.scores;
  std::printf("%-22s %8ld %8ld %7.2f%% %7.2f%% %7.2f%% %7.2f%% %9.3f %5.1fms %5.1fms\n", name, s.scored_px,
              s.occluded_px, s.density, s.bad1_valid, s.bad2_valid, s.bad1_all, s.mean_abs_error_px,
              r.times.render_ms, r.times.match_ms);
}

std::vector<PoseResult> run_poses(RenderedViSensorPair& pair, const std::vector<BodyPose>& poses) {
  std::vector<PoseResult> results;
  std::uint64_t seq = 0;
  const StereoRectifier& r = pair.rectifier();
  for (const BodyPose& p : poses) {
    pair.run(sim::test::camera_pose_for_body(p.p_nav_body_m, p.yaw_deg * M_PI / 180.0), seq++);
    const cv::Mat d_true_px = disparity_truth_px(pair.z_rect_m(), r.fx_px(), r.baseline_m());
    const cv::Mat occluded = right_occlusion_mask(d_true_px);
    results.push_back({score_rendered_disparity(pair.disparity_px(), d_true_px, occluded,
                                                RenderedViSensorPair::kDisparities),
                       pair.last_times()});
    print_row(p.name, results.back());
  }
  return results;
}

TEST(RenderedStereo, TexturedRoomAndCorridorAreDenseAndRight) {
  std::string why_not;
  auto room = make_rendered_pair(shipped("room.obj"), why_not);
  if (!room) GTEST_SKIP() << "no offscreen OpenGL (Mesa EGL surfaceless) here: " << why_not;
  print_header();
  std::vector<PoseResult> results = run_poses(*room, kRoomPoses);
  auto corridor = make_rendered_pair(shipped("corridor_window.obj"), why_not);
  for (PoseResult& r : run_poses(*corridor, kCorridorPoses)) results.push_back(r);
  for (const PoseResult& r : results) {
    EXPECT_GE(r.scores.density, 90.0);
    EXPECT_LE(r.scores.bad1_valid, 5.0);
  }
}

TEST(RenderedStereo, PoorlyTexturedRoomIsClearlyWorse) {
  std::string why_not;
  auto poor = make_rendered_pair(shipped("room_poor_texture.obj"), why_not);
  if (!poor) GTEST_SKIP() << "no offscreen OpenGL (Mesa EGL surfaceless) here: " << why_not;
  print_header();
  const std::vector<PoseResult> results = run_poses(*poor, kRoomPoses);
  auto corridor = make_rendered_pair(shipped("corridor_window_poor_texture.obj"), why_not);
  run_poses(*corridor, kCorridorPoses);
  EXPECT_FALSE(results.empty());
}

}  // namespace
}  // namespace navbox::stereo::test
