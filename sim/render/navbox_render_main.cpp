// navbox-render: renders one stereo exposure of a scene as the simulated
// navigation box sees it, and writes left.png, right.png (8-bit grey) and
// depth.png (16-bit, z along the optical axis of the undistorted left
// camera in millimetres, 0 where nothing is hit).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/render/obj_scene_loader.hpp"
#include "sim/render/stereo_renderer.hpp"
#include "sim/world/camera_geometry.hpp"

namespace {

using navbox::sim::CameraMotion;

/// "x,y,z,yaw_deg" of the vehicle body in N → the left camera's pose (the
/// default extrinsics of the simulated box: 0.1 m ahead of the body, looking along body x).
Eigen::Isometry3d camera_pose_of(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    v.push_back(std::stod(item, &used));
    if (used != item.size()) throw CLI::ValidationError("--pose", "'" + item + "' is not a number");
  }
  if (v.size() != 4) throw CLI::ValidationError("--pose", "needs x,y,z,yaw_deg (4 numbers)");
  navbox::sim::TruthState body;
  body.p_nav_body_m = Eigen::Vector3d(v[0], v[1], v[2]);
  body.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(v[3] * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
  const navbox::sim::CameraPose c = navbox::sim::camera_pose(body, navbox::sim::default_camera_extrinsics());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = c.q_nav_cam.toRotationMatrix();
  t.translation() = c.p_nav_cam_m;
  return t;
}

void write_grey(const std::filesystem::path& file, const navbox::sim::GreyImage& image) {
  const cv::Mat m(image.height_px, image.width_px, CV_8UC1, const_cast<std::uint8_t*>(image.pixels.data()));
  if (!cv::imwrite(file.string(), m)) throw std::runtime_error("cannot write " + file.string());
}

void write_depth_mm(const std::filesystem::path& file, const navbox::sim::DepthImage& depth) {
  cv::Mat mm(depth.height_px, depth.width_px, CV_16UC1);
  for (int v = 0; v < depth.height_px; ++v) {
    for (int u = 0; u < depth.width_px; ++u) {
      const float z = depth.at(u, v);
      mm.at<std::uint16_t>(v, u) = std::isfinite(z) ? static_cast<std::uint16_t>(std::min(65535.0F, std::round(z * 1000.0F))) : 0;
    }
  }
  if (!cv::imwrite(file.string(), mm)) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"navbox-render: one stereo exposure of an OBJ scene, rendered offscreen (OpenGL, Mesa EGL "
               "surfaceless) as the navigation box's cameras see it; writes left.png, right.png and depth.png "
               "(16-bit millimetres, z along the undistorted left camera's optical axis, 0: nothing hit)"};
  std::string scene, rig_file = NAVBOX_DEFAULT_CAMERA_RIG, pose = "0,0,1,0", blur_to, out_dir = ".";
  std::vector<std::string> euroc;
  double exposure_ms = 5.0, gain = 255.0 / 10000.0, render_scale = navbox::sim::StereoRendererOptions{}.render_scale;
  int sub_exposures = 8;
  std::uint64_t seed = 1, seq = 0;
  bool no_noise = false;
  app.add_option("--scene", scene, "Wavefront OBJ scene (with its MTL and textures), positions in N (z up) [m]")
      ->required()->check(CLI::ExistingFile);
  app.add_option("--rig", rig_file, "camera-rig file (YAML, EuRoC sensor.yaml keys under left: and right:)")
      ->check(CLI::ExistingFile)->capture_default_str();
  app.add_option("--euroc", euroc, "two EuRoC sensor.yaml files, left then right (instead of --rig)")
      ->expected(2)->check(CLI::ExistingFile);
  app.add_option("--pose", pose, "vehicle body in N: x,y,z [m],yaw [deg]; the camera looks along body x")
      ->capture_default_str();
  app.add_option("--blur-to", blur_to, "body pose at the end of the exposure (x,y,z,yaw_deg): motion blur");
  app.add_option("--sub-exposures", sub_exposures, "renders averaged over the exposure with --blur-to")
      ->check(CLI::Range(2, 255))->capture_default_str();
  app.add_option("--exposure-ms", exposure_ms, "exposure time [ms]")->check(CLI::Range(0.001, 1000.0))->capture_default_str();
  app.add_option("--gain", gain, "sensor gain [DN per electron]")->check(CLI::Range(1e-5, 10.0))->capture_default_str();
  app.add_option("--seed", seed, "noise seed")->capture_default_str();
  app.add_option("--seq", seq, "trigger sequence number (seeds the frame's noise)")->capture_default_str();
  app.add_flag("--no-noise", no_noise, "the mean image, without shot and read noise");
  app.add_option("--render-scale", render_scale, "undistorted render focal / camera focal")
      ->check(CLI::Range(0.25, 4.0))->capture_default_str();
  app.add_option("--png", out_dir, "folder for left.png, right.png, depth.png")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    const navbox::sim::StereoCameraRig rig = euroc.size() == 2 ? navbox::sim::read_euroc_stereo_rig(euroc[0], euroc[1])
                                                               : navbox::sim::read_stereo_rig(rig_file);
    const navbox::sim::SceneMesh mesh = navbox::sim::load_obj_scene(scene);
    navbox::sim::StereoRendererOptions options;
    options.render_scale = render_scale;
    options.noise_seed = seed;
    options.sensor.noise = !no_noise;
    navbox::sim::StereoRenderer renderer(rig, mesh, options);
    CameraMotion motion = CameraMotion::still(camera_pose_of(pose));
    if (!blur_to.empty()) {
      motion.T_nav_cam_end = camera_pose_of(blur_to);
      motion.sub_exposures = sub_exposures;
    }
    navbox::sim::StereoFrame frame = renderer.make_frame();
    const auto t0 = std::chrono::steady_clock::now();
    renderer.render(motion, {.exposure_s = exposure_ms * 1e-3, .gain_dn_per_e = gain}, seq, frame);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::filesystem::create_directories(out_dir);
    write_grey(std::filesystem::path(out_dir) / "left.png", frame.left);
    write_grey(std::filesystem::path(out_dir) / "right.png", frame.right);
    write_depth_mm(std::filesystem::path(out_dir) / "depth.png", frame.depth_left_m);
    std::printf("%s: %zu triangles, %d x %d stereo pair in %.1f ms (%s), written to %s\n", scene.c_str(),
                mesh.triangle_count(), rig.left.width_px, rig.left.height_px, ms,
                renderer.renderer_description().c_str(), out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "navbox-render: %s\n", e.what());
    return 1;
  }
  return 0;
}
