// The calibration of the stereo pair, as the rectifier needs it: each
// camera's pinhole intrinsics with radial-tangential distortion, and the
// pose of the left camera (cam0) in the right camera's frame (cam1).
#pragma once

#include <opencv2/core.hpp>

#include <string>

namespace navbox::stereo {

struct StereoCalibration {
  cv::Matx33d K0 = cv::Matx33d::eye();  ///< cam0 (left) camera matrix [px]
  cv::Vec4d D0{};                       ///< cam0 radial-tangential k1, k2, p1, p2
  cv::Matx33d K1 = cv::Matx33d::eye();  ///< cam1 (right) camera matrix [px]
  cv::Vec4d D1{};                       ///< cam1 radial-tangential k1, k2, p1, p2
  /// Maps a point from cam0's frame to cam1's: p_cam1 = T_cam1_cam0 * p_cam0 [m].
  cv::Matx44d T_cam1_cam0 = cv::Matx44d::eye();
  cv::Size image_size{};                ///< of both cameras [px]
  std::string source;                   ///< the file(s) it was read from

  [[nodiscard]] cv::Matx33d R_cam1_cam0() const { return T_cam1_cam0.get_minor<3, 3>(0, 0); }
  [[nodiscard]] cv::Vec3d t_cam1_cam0_m() const {
    return {T_cam1_cam0(0, 3), T_cam1_cam0(1, 3), T_cam1_cam0(2, 3)};
  }
  [[nodiscard]] double baseline_m() const { return cv::norm(t_cam1_cam0_m()); }
};

}  // namespace navbox::stereo
