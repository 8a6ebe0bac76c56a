// The stereo daemon's pipeline on the rendered world: the EuRoC VI-Sensor
// pair of tests/data/stereo rendered by sim/render (radial–tangential
// distortion, sensor noise), rectified by the StereoRectifier of the same
// calibration files, matched by the SGM matcher, with the renderer's depth
// in the rectified left geometry (a DepthView of R_rect0_cam0 and P1).
#pragma once

#include <chrono>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "companion/stereo/calibration/euroc_sensor_yaml.hpp"
#include "companion/stereo/calibration/stereo_rectifier.hpp"
#include "companion/stereo/grey_image_file.hpp"
#include "companion/stereo/sgm/disparity_conversion.hpp"
#include "companion/stereo/sgm/sgm_matcher.hpp"
#include "sim/render/stereo_renderer.hpp"
#include "tests/unit/stereo/fixture_files.hpp"

namespace navbox::stereo::test {

inline const std::string kCam0SensorYaml = testing::fixture("euroc_cam0_sensor.yaml").string();
inline const std::string kCam1SensorYaml = testing::fixture("euroc_cam1_sensor.yaml").string();

/// The rectified left camera as a depth view: the rectifier's rotation of
/// cam0 and the intrinsics of P1, at the rectified image size.
inline sim::DepthView rectified_left_depth_view(const StereoRectifier& rectifier) {
  const cv::Matx34d& p1 = rectifier.P1();
  sim::DepthView view;
  view.view = {.fx_px = p1(0, 0),
               .fy_px = p1(1, 1),
               .cx_px = p1(0, 2),
               .cy_px = p1(1, 2),
               .width_px = rectifier.image_size().width,
               .height_px = rectifier.image_size().height};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) view.R_depth_left(i, j) = rectifier.R_rect0_cam0()(i, j);
  }
  return view;
}

/// Milliseconds of the last pair's stages (wall clock of the calling thread).
struct PairTimes {
  double render_ms = 0.0, rectify_ms = 0.0, match_ms = 0.0;
};

class RenderedViSensorPair {
 public:
  static constexpr int kDisparities = 128;

  /// Throws sim::RenderUnavailable where there is no offscreen OpenGL.
  explicit RenderedViSensorPair(const sim::SceneMesh& scene,
                                const sim::StereoRendererOptions& render_options = {})
      : rectifier_(read_euroc_sensor_yaml(kCam0SensorYaml, kCam1SensorYaml)),
        renderer_(std::make_unique<sim::StereoRenderer>(
            sim::read_euroc_stereo_rig(kCam0SensorYaml, kCam1SensorYaml), scene,
            with_rectified_depth(render_options))),
        frame_(renderer_->make_frame()),
        matcher_(rectifier_.image_size().width, rectifier_.image_size().height, kDisparities,
                 SgmOptions{}),
        left_rect_(rectifier_.image_size(), CV_8UC1),
        right_rect_(rectifier_.image_size(), CV_8UC1),
        disparity_x16_(rectifier_.image_size(), CV_16S),
        disparity_px_(rectifier_.image_size(), CV_32F) {}

  /// Renders, rectifies and matches the exposure of trigger seq at T_nav_cam (the left camera).
  void run(const Eigen::Isometry3d& T_nav_cam, std::uint64_t seq) {
    using Clock = std::chrono::steady_clock;
    const auto ms = [](Clock::time_point a, Clock::time_point b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    const auto t0 = Clock::now();
    renderer_->render(T_nav_cam, sim::ExposureSettings{}, seq, frame_);
    const auto t1 = Clock::now();
    rectifier_.rectify_left(raw(frame_.left), left_rect_);
    rectifier_.rectify_right(raw(frame_.right), right_rect_);
    const auto t2 = Clock::now();
    const MatchStatus status = matcher_.match(grey_view(left_rect_), grey_view(right_rect_),
                                              disparity_view(disparity_x16_));
    const auto t3 = Clock::now();
    if (status != MatchStatus::kOk) throw std::runtime_error(describe(status));
    disparity_x16_to_float(disparity_view(disparity_x16_), disparity_px_.ptr<float>(0),
                           static_cast<std::ptrdiff_t>(disparity_px_.step1()));
    times_ = {.render_ms = ms(t0, t1), .rectify_ms = ms(t1, t2), .match_ms = ms(t2, t3)};
  }

  [[nodiscard]] const StereoRectifier& rectifier() const { return rectifier_; }
  [[nodiscard]] const sim::StereoRenderer& renderer() const { return *renderer_; }
  [[nodiscard]] const sim::StereoFrame& frame() const { return frame_; }
  /// The left camera's depth in the rectified left geometry [m].
  [[nodiscard]] const sim::DepthImage& z_rect_m() const { return frame_.depth_left_m; }
  [[nodiscard]] const cv::Mat& left_rectified() const { return left_rect_; }
  [[nodiscard]] const cv::Mat& right_rectified() const { return right_rect_; }
  /// CV_32F disparity of the left rectified view [px], +inf where invalid.
  [[nodiscard]] const cv::Mat& disparity_px() const { return disparity_px_; }
  [[nodiscard]] const PairTimes& last_times() const { return times_; }
  [[nodiscard]] SimdPath simd_path() const { return matcher_.simd_path(); }

 private:
  sim::StereoRendererOptions with_rectified_depth(sim::StereoRendererOptions o) const {
    o.depth_view = rectified_left_depth_view(rectifier_);
    return o;
  }
  static cv::Mat raw(sim::GreyImage& image) {
    return {image.height_px, image.width_px, CV_8UC1, image.pixels.data()};
  }

  StereoRectifier rectifier_;
  std::unique_ptr<sim::StereoRenderer> renderer_;
  sim::StereoFrame frame_;
  SgmMatcher matcher_;
  cv::Mat left_rect_, right_rect_, disparity_x16_, disparity_px_;
  PairTimes times_;
};

}  // namespace navbox::stereo::test
