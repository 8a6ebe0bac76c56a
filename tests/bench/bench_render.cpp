// Cost of one rendered stereo exposure (752×480 grey pair of the VI-Sensor
// rig, left depth) of the shipped room from poses along the square mission,
// and of its parts: the GL draw of both undistorted renders with read-back,
// the two distortion maps, the sensor noise of both images, the depth
// conversion; and an exposure with motion blur (8 sub-renders).
//
// The figure for one core is with LP_NUM_THREADS=0: llvmpipe rasterizes on
// the calling thread, so the CPU column is the exposure's whole cost even on
// a loaded machine (with LP_NUM_THREADS=1 one rasterizer thread does the
// drawing while the caller waits: also one core, but the CPU column misses
// it). This program sets 0 unless the environment names a count (run with
// LP_NUM_THREADS=$(nproc) for llvmpipe's default), and LIBGL_ALWAYS_SOFTWARE=1.
// Table by default, JSON with --benchmark_format=json.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <numbers>
#include <vector>

#include "sim/render/obj_scene_loader.hpp"
#include "sim/render/stereo_renderer.hpp"

namespace {

using namespace navbox::sim;

Eigen::Isometry3d camera_at(double x, double y, double z, double yaw_rad) {
  Eigen::Matrix3d c_body_cam;  // camera z = body x, camera x = -body y, camera y = -body z
  c_body_cam << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * c_body_cam;
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

/// Poses along the square mission's 2 m square at 1 m, yaw 0.
std::vector<Eigen::Isometry3d> square_poses() {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 16; ++k) {
    const double s = 8.0 * k / 16.0;  // perimeter position [m]
    const double x = s < 2 ? s : (s < 4 ? 2.0 : (s < 6 ? 6.0 - s : 0.0));
    const double y = s < 2 ? 0.0 : (s < 4 ? s - 2.0 : (s < 6 ? 2.0 : 8.0 - s));
    poses.push_back(camera_at(x + 0.1, y, 1.0, 0.0));
  }
  return poses;
}

struct Fixture {
  StereoRenderer renderer;
  StereoFrame frame;
  std::vector<Eigen::Isometry3d> poses = square_poses();
  Fixture()
      : renderer(read_stereo_rig(NAVBOX_CAMERA_RIG_FILE), load_obj_scene(NAVBOX_SCENES_DIR "/room.obj"),
                 StereoRendererOptions{.max_anisotropy = 1.0F}),
        frame(renderer.make_frame()) {}
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_StereoExposure(benchmark::State& state) {
  Fixture& f = fixture();
  std::uint64_t seq = 0;
  for (auto _ : state) {
    f.renderer.render(f.poses[seq % f.poses.size()], ExposureSettings{}, seq, f.frame);
    benchmark::DoNotOptimize(f.frame.left.pixels.data());
    ++seq;
  }
  state.SetLabel(f.renderer.renderer_description());
}
BENCHMARK(BM_StereoExposure)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_StereoExposureNoNoise(benchmark::State& state) {
  static StereoRenderer renderer(read_stereo_rig(NAVBOX_CAMERA_RIG_FILE), load_obj_scene(NAVBOX_SCENES_DIR "/room.obj"),
                                 StereoRendererOptions{.max_anisotropy = 1.0F, .sensor = {.noise = false}});
  static StereoFrame frame = renderer.make_frame();
  Fixture& f = fixture();
  std::uint64_t seq = 0;
  for (auto _ : state) {
    renderer.render(f.poses[seq % f.poses.size()], ExposureSettings{}, seq, frame);
    ++seq;
  }
  f.renderer.make_current();
}
BENCHMARK(BM_StereoExposureNoNoise)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_StereoExposureMotionBlur8(benchmark::State& state) {
  Fixture& f = fixture();
  f.renderer.make_current();
  std::uint64_t seq = 0;
  for (auto _ : state) {
    const Eigen::Isometry3d& start = f.poses[seq % f.poses.size()];
    Eigen::Isometry3d end = start;
    end.translation() += Eigen::Vector3d(0.02, 0.0, 0.0);  // 4 m/s over 5 ms
    f.renderer.render(CameraMotion{start, end, 8}, ExposureSettings{}, seq, f.frame);
    ++seq;
  }
}
BENCHMARK(BM_StereoExposureMotionBlur8)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_SensorNoiseOneImage(benchmark::State& state) {
  Fixture& f = fixture();
  SensorNoise noise(SensorNoiseModel{}, 1);
  f.renderer.make_current();
  f.renderer.render(f.poses[0], ExposureSettings{}, 0, f.frame);  // a real image as the radiance
  std::vector<std::uint8_t> radiance(f.frame.left.pixels), out(radiance.size());
  std::uint64_t seq = 0;
  for (auto _ : state) {
    noise.expose(radiance.data(), out.data(), out.size(), ExposureSettings{}, seq++, 0);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_SensorNoiseOneImage)->Unit(benchmark::kMillisecond);

void BM_DistortionRemapOneImage(benchmark::State& state) {
  Fixture& f = fixture();
  const StereoRenderLayout& layout = f.renderer.layout();
  const DistortionRemap remap(f.renderer.rig().left, layout.left_render, layout.framebuffer_width_px, 0);
  std::vector<std::uint8_t> render(static_cast<std::size_t>(layout.framebuffer_width_px * layout.framebuffer_height_px), 100);
  std::vector<std::uint8_t> out(f.frame.left.pixels.size());
  for (auto _ : state) {
    remap.apply(render.data(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_DistortionRemapOneImage)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  setenv("LP_NUM_THREADS", "0", 0);
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
