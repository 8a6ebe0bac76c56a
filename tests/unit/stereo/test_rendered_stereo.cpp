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
#include <string_view>
#include <vector>

#include "sim/render/obj_scene_loader.hpp"
#include "tests/unit/render/render_test_scenes.hpp"
#include "tests/unit/stereo/rectified_disparity_truth.hpp"
#include "tests/unit/stereo/rendered_vi_sensor_pair.hpp"

namespace navbox::stereo::test {
namespace {

// Measured with the default renderer options (render scale 0.75,
// trilinear, sensor noise on, default exposure) at the poses below: density
// 92.25 … 97.00 %, mean 94.97 %; bad-1 of the valid estimates 1.78 … 4.35 %,
// mean 2.77 % (other noise seeds move a pose's bad-1 by some 0.4 %). The
// worst bad-1 is the room seen from 1.5 m high, where the ceiling (the
// smoothest texture, seen obliquely) takes most of the errors; the
// corridor's lowest densities face the window wall and its occlusions.
constexpr double kMinDensityPercent = 91.5;
constexpr double kMaxBad1ValidPercent = 5.0;
constexpr double kMinMeanDensityPercent = 94.5;
constexpr double kMaxMeanBad1ValidPercent = 3.3;
// The poorly textured variants at the same poses: density 0.06 … 1.8 %.
constexpr double kMaxPoorTextureDensityPercent = 10.0;

struct BodyPose {
  const char* name;
  Eigen::Vector3d p_nav_body_m;
  double yaw_deg;
};

/// Along the square mission in the room (2 m square at 1 m, last leg at 1.5 m).
const std::vector<BodyPose> kRoomPoses = {
    {"room 0,0,1 yaw 0", {0, 0, 1}, 0.0},     {"room 2,0,1 yaw 90", {2, 0, 1}, 90.0},
    {"room 2,2,1 yaw 180", {2, 2, 1}, 180.0}, {"room 0,2,1 yaw -90", {0, 2, 1}, -90.0},
    {"room 0,1,1.5 yaw 0", {0, 1, 1.5}, 0.0},
};
/// Along the window mission in the corridor (x 0.5 → 7 at 1.2 m).
const std::vector<BodyPose> kCorridorPoses = {
    {"corridor 0.5 yaw 0", {0.5, 0, 1.2}, 0.0},
    {"corridor 3.5 yaw 0", {3.5, 0, 1.2}, 0.0},
    {"corridor 5.5 yaw 180", {5.5, 0, 1.2}, 180.0},
};

sim::SceneMesh shipped(const char* name) {
  return sim::load_obj_scene(std::filesystem::path(NAVBOX_SCENES_DIR) / name);
}

struct PoseResult {
  const char* name;
  RenderedDisparityScores scores;
  PairTimes times;
};

std::unique_ptr<RenderedViSensorPair> make_rendered_pair(const sim::SceneMesh& scene,
                                                         std::string& why_not) {
  try {
    return std::make_unique<RenderedViSensorPair>(scene);
  } catch (const sim::RenderUnavailable& e) {
    why_not = e.what();
    return nullptr;
  }
}

void print_header() {
  std::printf("%-22s %7s %6s %8s %8s %8s %8s %8s %8s %8s\n", "pose", "scored", "occl", "density",
              "bad1 val", "bad2 val", "bad1 all", "mae px", "render", "sgm");
}

void print_row(const PoseResult& r) {
  const RenderedDisparityScores& s = r.scores;
  std::printf("%-22s %7ld %6ld %7.2f%% %7.2f%% %7.2f%% %7.2f%% %8.3f %6.1fms %6.1fms\n", r.name,
              s.scored_px, s.occluded_px, s.density, s.bad1_valid, s.bad2_valid, s.bad1_all,
              s.mean_abs_error_px, r.times.render_ms, r.times.match_ms);
}

void print_means(const std::vector<PoseResult>& results, std::string_view simd) {
  double render_ms = 0.0, rectify_ms = 0.0, match_ms = 0.0;
  for (const PoseResult& r : results) {
    render_ms += r.times.render_ms;
    rectify_ms += r.times.rectify_ms;
    match_ms += r.times.match_ms;
  }
  const auto n = static_cast<double>(results.size());
  std::printf(
      "per pair: render %.1f ms, rectify %.1f ms (both images), SGM %.1f ms (%.*s, 1 thread)\n",
      render_ms / n, rectify_ms / n, match_ms / n, static_cast<int>(simd.size()), simd.data());
}

/// Renders, matches and scores every pose of the scene into results (none
/// where there is no offscreen OpenGL: why_not says why); the matcher's SIMD path.
std::string_view run_scene(const char* scene, const std::vector<BodyPose>& poses,
                           std::vector<PoseResult>& results, std::string& why_not) {
  auto pair = make_rendered_pair(shipped(scene), why_not);
  if (!pair) return {};
  const StereoRectifier& r = pair->rectifier();
  std::uint64_t seq = 0;
  for (const BodyPose& p : poses) {
    pair->run(sim::test::camera_pose_for_body(p.p_nav_body_m, p.yaw_deg * M_PI / 180.0), seq++);
    const cv::Mat d_true_px = disparity_truth_px(pair->z_rect_m(), r.fx_px(), r.baseline_m());
    const cv::Mat occluded = right_occlusion_mask(d_true_px);
    results.push_back({p.name,
                       score_rendered_disparity(pair->disparity_px(), d_true_px, occluded,
                                                RenderedViSensorPair::kDisparities),
                       pair->last_times()});
    print_row(results.back());
  }
  return simd_path_name(pair->simd_path());
}

TEST(RenderedStereo, TexturedRoomAndCorridorAreDenseAndRight) {
  std::string why_not;
  std::vector<PoseResult> results;
  print_header();
  run_scene("room.obj", kRoomPoses, results, why_not);
  if (results.empty())
    GTEST_SKIP() << "no offscreen OpenGL (Mesa EGL surfaceless) here: " << why_not;
  const std::string_view simd = run_scene("corridor_window.obj", kCorridorPoses, results, why_not);
  ASSERT_EQ(results.size(), kRoomPoses.size() + kCorridorPoses.size());
  print_means(results, simd);
  double density_sum = 0.0, bad1_sum = 0.0;
  for (const PoseResult& r : results) {
    EXPECT_GT(r.scores.scored_px, 280000)
        << r.name;  // most of the 624×480 pixels right of the border
    EXPECT_GE(r.scores.density, kMinDensityPercent) << r.name;
    EXPECT_LE(r.scores.bad1_valid, kMaxBad1ValidPercent) << r.name;
    density_sum += r.scores.density;
    bad1_sum += r.scores.bad1_valid;
  }
  const auto n = static_cast<double>(results.size());
  EXPECT_GE(density_sum / n, kMinMeanDensityPercent);
  EXPECT_LE(bad1_sum / n, kMaxMeanBad1ValidPercent);
}

TEST(RenderedStereo, PoorlyTexturedVariantsAreClearlyWorse) {
  std::string why_not;
  std::vector<PoseResult> results;
  print_header();
  run_scene("room_poor_texture.obj", kRoomPoses, results, why_not);
  if (results.empty())
    GTEST_SKIP() << "no offscreen OpenGL (Mesa EGL surfaceless) here: " << why_not;
  run_scene("corridor_window_poor_texture.obj", kCorridorPoses, results, why_not);
  ASSERT_EQ(results.size(), kRoomPoses.size() + kCorridorPoses.size());
  for (const PoseResult& r : results)
    EXPECT_LE(r.scores.density, kMaxPoorTextureDensityPercent) << r.name;
}

}  // namespace
}  // namespace navbox::stereo::test
