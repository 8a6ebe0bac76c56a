// Stereo calibration checks: see calibration_validation.hpp.
#include "companion/stereo/calibration/calibration_validation.hpp"

#include <cmath>
#include <cstdio>

#include "companion/stereo/calibration/calibration_error.hpp"

namespace navbox::stereo {
namespace {

template <int R, int C>
bool all_finite(const cv::Matx<double, R, C>& m) {
  for (double v : m.val) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

void check_camera(const cv::Matx33d& K, const cv::Vec4d& D, const cv::Size& size, const std::string& where) {
  if (!all_finite(K) || !all_finite(cv::Matx<double, 4, 1>(D.val))) {
    throw CalibrationError(CalibrationErrorKind::kBadValue, where + ": intrinsics or distortion hold NaN or infinity");
  }
  if (K(0, 0) <= 0.0 || K(1, 1) <= 0.0) {
    throw CalibrationError(CalibrationErrorKind::kBadValue,
                           where + ": focal lengths must be positive (fu " + number(K(0, 0)) + ", fv " +
                               number(K(1, 1)) + ")");
  }
  if (K(0, 2) <= 0.0 || K(0, 2) >= size.width || K(1, 2) <= 0.0 || K(1, 2) >= size.height) {
    throw CalibrationError(CalibrationErrorKind::kBadValue,
                           where + ": principal point (" + number(K(0, 2)) + ", " + number(K(1, 2)) +
                               ") lies outside the " + std::to_string(size.width) + "x" +
                               std::to_string(size.height) + " image");
  }
}

}  // namespace

void check_transform(const cv::Matx44d& T, const std::string& what) {
  if (!all_finite(T)) throw CalibrationError(CalibrationErrorKind::kBadValue, what + " holds NaN or infinity");
  if (T(3, 0) != 0.0 || T(3, 1) != 0.0 || T(3, 2) != 0.0 || T(3, 3) != 1.0) {
    throw CalibrationError(CalibrationErrorKind::kBadValue, what + ": the last row must be 0 0 0 1");
  }
  const cv::Matx33d R = T.get_minor<3, 3>(0, 0);
  const double off = cv::norm(R.t() * R - cv::Matx33d::eye(), cv::NORM_INF);
  const double det = cv::determinant(R);
  if (off > 1e-5 || std::abs(det - 1.0) > 1e-5) {
    throw CalibrationError(CalibrationErrorKind::kNotRotation,
                           what + ": the upper-left 3x3 block is not a rotation (|R^T R - I| = " + number(off) +
                               ", det = " + number(det) + "); write the transform with full precision");
  }
}

void validate_stereo_calibration(const StereoCalibration& c) {
  if (c.image_size.width <= 0 || c.image_size.height <= 0) {
    throw CalibrationError(CalibrationErrorKind::kBadValue, c.source + ": image size must be positive");
  }
  check_camera(c.K0, c.D0, c.image_size, c.source + ": cam0");
  check_camera(c.K1, c.D1, c.image_size, c.source + ": cam1");
  check_transform(c.T_cam1_cam0, c.source + ": T_cam1_cam0");
  if (c.baseline_m() < kMinBaselineM) {
    throw CalibrationError(CalibrationErrorKind::kZeroBaseline,
                           c.source + ": the baseline |t_cam1_cam0| is " + number(c.baseline_m()) +
                               " m; a stereo pair needs the cameras apart (at least 1 mm)");
  }
}

}  // namespace navbox::stereo
