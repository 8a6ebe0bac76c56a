// Rectification of the stereo pair by precomputed lookup tables: OpenCV's
// stereoRectify with CALIB_ZERO_DISPARITY (both rectified cameras share the
// principal point, so disparity 0 is a point at infinity), then one
// fixed-point map per camera (initUndistortRectifyMap, CV_16SC2 with its
// CV_16UC1 interpolation table), applied per frame by remap_fixed_point
// into the caller's preallocated images: no allocation per frame. It runs
// on the calling thread; rectify the left and the right frame in two
// threads to use two cores.
//
// alpha (RectificationOptions) is stereoRectify's free scaling: 0 (the
// default) zooms in until every rectified pixel sees the scene, so the
// matcher never meets the black border; 1 keeps every raw pixel and leaves
// black borders. Values in between trade one for the other.
//
// The constructor refuses (CalibrationError kCannotRectify) a pair it cannot
// rectify for horizontal disparity: cam1 not to the right of cam0, a
// baseline far from the image rows, optical axes more than 30 degrees apart,
// or maps in which fewer than half of the rectified pixels see the raw
// image.
#pragma once

#include <opencv2/core.hpp>

#include "companion/stereo/calibration/stereo_calibration.hpp"

namespace navbox::stereo {

struct RectificationOptions {
  double alpha = 0.0;  ///< stereoRectify free scaling, 0..1 (see above)
};

class StereoRectifier {
 public:
  /// Validates the calibration (validate_stereo_calibration), computes the
  /// rectification and the maps. Throws CalibrationError.
  explicit StereoRectifier(const StereoCalibration& calibration, const RectificationOptions& options = {});

  /// Rectifies one raw 8-bit grey frame of cam0 (left) or cam1 (right) into
  /// `rectified`, which is allocated only when it is not already an image of
  /// image_size() and CV_8UC1. kResolutionMismatch for a raw frame of
  /// another size or type.
  void rectify_left(const cv::Mat& raw, cv::Mat& rectified) const;
  void rectify_right(const cv::Mat& raw, cv::Mat& rectified) const;

  /// The rectified projections: P1 of cam0, P2 of cam1 (P2(0,3) = -fx * b),
  /// and Q, which maps (u, v, disparity, 1) to homogeneous cam0-rectified
  /// coordinates.
  [[nodiscard]] const cv::Matx34d& P1() const { return P1_; }
  [[nodiscard]] const cv::Matx34d& P2() const { return P2_; }
  [[nodiscard]] const cv::Matx44d& Q() const { return Q_; }
  /// Rotations from each raw camera frame to its rectified frame.
  [[nodiscard]] const cv::Matx33d& R_rect0_cam0() const { return R1_; }
  [[nodiscard]] const cv::Matx33d& R_rect1_cam1() const { return R2_; }

  /// Focal length of both rectified cameras [px] and the baseline [m]:
  /// depth_m = fx_px() * baseline_m() / disparity_px.
  [[nodiscard]] double fx_px() const { return P1_(0, 0); }
  [[nodiscard]] double baseline_m() const { return -P2_(0, 3) / P2_(0, 0); }
  [[nodiscard]] cv::Size image_size() const { return size_; }

  /// A raw pixel of cam0 / cam1 in the rectified image (for features and
  /// tests; allocates).
  [[nodiscard]] cv::Point2d rectify_point_left(const cv::Point2d& raw) const;
  [[nodiscard]] cv::Point2d rectify_point_right(const cv::Point2d& raw) const;

  /// Fraction of each camera's rectified pixels whose map lands inside the
  /// raw image (1 for alpha 0).
  [[nodiscard]] double valid_fraction_left() const { return valid_left_; }
  [[nodiscard]] double valid_fraction_right() const { return valid_right_; }

 private:
  void remap_into(const cv::Mat& raw, const cv::Mat& map_xy, const cv::Mat& map_interp, cv::Mat& out) const;

  StereoCalibration calibration_;
  cv::Size size_;
  cv::Matx33d R1_, R2_;
  cv::Matx34d P1_, P2_;
  cv::Matx44d Q_;
  cv::Mat map0_xy_, map0_interp_, map1_xy_, map1_interp_;
  double valid_left_ = 0.0;
  double valid_right_ = 0.0;
};

}  // namespace navbox::stereo
