// The camera fields shared by Kalibr and EuRoC files: see camera_file_fields.hpp.
#include "companion/stereo/calibration/camera_file_fields.hpp"

#include "companion/stereo/calibration/calibration_error.hpp"

namespace navbox::stereo {

CameraFileFields camera_fields(const std::string& camera_model, const std::string& distortion_model,
                               const std::vector<double>& intrinsics, const std::vector<double>& distortion,
                               const std::vector<double>& resolution, const std::string& where,
                               const std::string& file) {
  if (camera_model != "pinhole") {
    throw CalibrationError(CalibrationErrorKind::kUnsupportedModel,
                           file + ": " + where + " camera_model '" + camera_model +
                               "': only 'pinhole' is supported (recalibrate with the pinhole model)");
  }
  if (distortion_model != "radtan" && distortion_model != "radial-tangential" && distortion_model != "plumb_bob") {
    throw CalibrationError(CalibrationErrorKind::kUnsupportedModel,
                           file + ": " + where + " distortion model '" + distortion_model +
                               "': only radial-tangential ('radtan') is supported");
  }
  CameraFileFields f;
  f.K = cv::Matx33d(intrinsics[0], 0.0, intrinsics[2], 0.0, intrinsics[1], intrinsics[3], 0.0, 0.0, 1.0);
  f.D = cv::Vec4d(distortion[0], distortion[1], distortion[2], distortion[3]);
  const double w = resolution[0];
  const double h = resolution[1];
  if (w < 1.0 || h < 1.0 || w != static_cast<int>(w) || h != static_cast<int>(h)) {
    throw CalibrationError(CalibrationErrorKind::kBadValue,
                           file + ": " + where + " resolution must be two positive whole numbers [width, height]");
  }
  f.resolution = cv::Size(static_cast<int>(w), static_cast<int>(h));
  return f;
}

cv::Matx44d transform_from_rows(const std::vector<double>& rows16) {
  cv::Matx44d T;
  for (int i = 0; i < 16; ++i) T.val[i] = rows16[static_cast<std::size_t>(i)];
  return T;
}

}  // namespace navbox::stereo
