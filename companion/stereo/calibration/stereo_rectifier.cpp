// StereoRectifier: see stereo_rectifier.hpp.
#include "companion/stereo/calibration/stereo_rectifier.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "companion/stereo/calibration/calibration_error.hpp"
#include "companion/stereo/calibration/calibration_validation.hpp"
#include "companion/stereo/calibration/fixed_point_remap.hpp"

namespace navbox::stereo {
namespace {

constexpr double kMaxAxisAngleDeg = 30.0;
constexpr double kMinRowAlignment = 0.7071;  // |t_x| / |t|: baseline within 45 degrees of the rows
constexpr double kMinValidFraction = 0.5;
// Undistorting a point is iterative; OpenCV's default 5 iterations leave
// hundredths of a pixel in the corners of a wide-angle lens.
const cv::TermCriteria kPointIterations(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12);

[[noreturn]] void cannot_rectify(const StereoCalibration& c, const std::string& why) {
  throw CalibrationError(CalibrationErrorKind::kCannotRectify, c.source + ": " + why);
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

double fraction_inside(const cv::Mat& map_xy, cv::Size raw) {
  std::size_t inside = 0;
  for (int y = 0; y < map_xy.rows; ++y) {
    const cv::Vec2s* row = map_xy.ptr<cv::Vec2s>(y);
    for (int x = 0; x < map_xy.cols; ++x) {
      inside += (row[x][0] >= 0 && row[x][0] < raw.width && row[x][1] >= 0 && row[x][1] < raw.height) ? 1u : 0u;
    }
  }
  return static_cast<double>(inside) / static_cast<double>(map_xy.total());
}

bool finite(const cv::Mat& m) { return cv::checkRange(m); }

}  // namespace

StereoRectifier::StereoRectifier(const StereoCalibration& calibration, const RectificationOptions& options)
    : calibration_(calibration), size_(calibration.image_size) {
  const StereoCalibration& c = calibration_;
  validate_stereo_calibration(c);
  if (!(options.alpha >= 0.0 && options.alpha <= 1.0)) {
    throw CalibrationError(CalibrationErrorKind::kBadValue, "rectification alpha must be in [0, 1]");
  }
  const cv::Vec3d t = c.t_cam1_cam0_m();
  if (t[0] >= 0.0) {
    cannot_rectify(c, "cam1 is not to the right of cam0 (t_cam1_cam0.x = " + number(t[0]) +
                          " m must be negative); swap cam0 and cam1");
  }
  if (std::abs(t[0]) / cv::norm(t) < kMinRowAlignment) {
    cannot_rectify(c, "the baseline (" + number(t[0]) + ", " + number(t[1]) + ", " + number(t[2]) +
                          ") m is not along the image rows; horizontal disparity needs side-by-side cameras");
  }
  cv::Vec3d axis_angle;
  cv::Rodrigues(c.R_cam1_cam0(), axis_angle);
  const double angle_deg = cv::norm(axis_angle) * 180.0 / CV_PI;
  if (angle_deg > kMaxAxisAngleDeg) {
    cannot_rectify(c, "the cameras are rotated " + number(angle_deg) + " degrees against each other (at most " +
                          number(kMaxAxisAngleDeg) + ")");
  }

  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(cv::Mat(c.K0), cv::Mat(c.D0), cv::Mat(c.K1), cv::Mat(c.D1), size_, cv::Mat(c.R_cam1_cam0()),
                    cv::Mat(t), R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, options.alpha, size_);
  if (!finite(R1) || !finite(R2) || !finite(P1) || !finite(P2) || !finite(Q) || P1.at<double>(0, 0) <= 0.0) {
    cannot_rectify(c, "stereoRectify gave no finite rectification");
  }
  R1_ = cv::Matx33d(R1);
  R2_ = cv::Matx33d(R2);
  P1_ = cv::Matx34d(P1);
  P2_ = cv::Matx34d(P2);
  Q_ = cv::Matx44d(Q);

  cv::initUndistortRectifyMap(cv::Mat(c.K0), cv::Mat(c.D0), R1, P1, size_, CV_16SC2, map0_xy_, map0_interp_);
  cv::initUndistortRectifyMap(cv::Mat(c.K1), cv::Mat(c.D1), R2, P2, size_, CV_16SC2, map1_xy_, map1_interp_);
  valid_left_ = fraction_inside(map0_xy_, size_);
  valid_right_ = fraction_inside(map1_xy_, size_);
  if (valid_left_ < kMinValidFraction || valid_right_ < kMinValidFraction) {
    cannot_rectify(c, "only " + number(100.0 * std::min(valid_left_, valid_right_)) +
                          "% of a rectified image sees its raw image; the cameras barely overlap");
  }
}

void StereoRectifier::remap_into(const cv::Mat& raw, const cv::Mat& map_xy, const cv::Mat& map_interp,
                                 cv::Mat& out) const {
  if (raw.size() != size_ || raw.type() != CV_8UC1) {
    throw CalibrationError(CalibrationErrorKind::kResolutionMismatch,
                           "raw frame of " + std::to_string(raw.cols) + "x" + std::to_string(raw.rows) +
                               " (type " + std::to_string(raw.type()) + "), the calibration is for 8-bit grey " +
                               std::to_string(size_.width) + "x" + std::to_string(size_.height));
  }
  out.create(size_, CV_8UC1);  // no-op on a preallocated image
  remap_fixed_point(raw, map_xy, map_interp, out);
}

void StereoRectifier::rectify_left(const cv::Mat& raw, cv::Mat& rectified) const {
  remap_into(raw, map0_xy_, map0_interp_, rectified);
}

void StereoRectifier::rectify_right(const cv::Mat& raw, cv::Mat& rectified) const {
  remap_into(raw, map1_xy_, map1_interp_, rectified);
}

cv::Point2d StereoRectifier::rectify_point_left(const cv::Point2d& raw) const {
  std::vector<cv::Point2d> in{raw}, out;
  cv::undistortPoints(in, out, cv::Mat(calibration_.K0), cv::Mat(calibration_.D0), cv::Mat(R1_), cv::Mat(P1_),
                      kPointIterations);
  return out.front();
}

cv::Point2d StereoRectifier::rectify_point_right(const cv::Point2d& raw) const {
  std::vector<cv::Point2d> in{raw}, out;
  cv::undistortPoints(in, out, cv::Mat(calibration_.K1), cv::Mat(calibration_.D1), cv::Mat(R2_), cv::Mat(P2_),
                      kPointIterations);
  return out.front();
}

}  // namespace navbox::stereo
