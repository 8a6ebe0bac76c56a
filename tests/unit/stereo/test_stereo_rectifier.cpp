// Rectification maps: synthetic points seen by both raw cameras land on one
// row, their disparity gives their depth with the rectified baseline |t|;
// remap into preallocated images does not allocate; pairs that cannot be
// rectified are refused.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include <vector>

#include <opencv2/imgproc.hpp>

#include "companion/stereo/calibration/calibration_error.hpp"
#include "companion/stereo/calibration/fixed_point_remap.hpp"
#include "companion/stereo/calibration/kalibr_camchain.hpp"
#include "companion/stereo/calibration/stereo_rectifier.hpp"
#include "rt_core/executive/allocation_counter.hpp"
#include "tests/unit/stereo/fixture_files.hpp"

namespace navbox::stereo {
namespace {

StereoCalibration euroc() { return read_kalibr_camchain(testing::fixture("kalibr_camchain.yaml").string()); }

cv::Point2d project(const cv::Vec3d& p_cam, const cv::Matx33d& K, const cv::Vec4d& D) {
  std::vector<cv::Point3d> in{cv::Point3d(p_cam[0], p_cam[1], p_cam[2])};
  std::vector<cv::Point2d> out;
  cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, out);
  return out.front();
}

TEST(StereoRectifier, SyntheticPointsShareARowAndGiveTheirDepth) {
  const StereoCalibration c = euroc();
  const StereoRectifier r(c);
  EXPECT_NEAR(r.baseline_m(), cv::norm(c.t_cam1_cam0_m()), 1e-9);
  EXPECT_DOUBLE_EQ(r.P1()(0, 2), r.P2()(0, 2));  // CALIB_ZERO_DISPARITY
  EXPECT_NEAR(r.P2()(1, 3), 0.0, 1e-9);          // horizontal pair
  int checked = 0;
  for (double z : {1.0, 3.0, 10.0}) {
    for (double x : {-0.6, 0.0, 0.5}) {
      for (double y : {-0.4, 0.1, 0.35}) {
        const cv::Vec3d p_cam0(x * z, y * z, z);
        const cv::Vec3d p_cam1 = c.R_cam1_cam0() * p_cam0 + c.t_cam1_cam0_m();
        const cv::Point2d left = r.rectify_point_left(project(p_cam0, c.K0, c.D0));
        const cv::Point2d right = r.rectify_point_right(project(p_cam1, c.K1, c.D1));
        EXPECT_NEAR(left.y, right.y, 1e-3) << "point " << p_cam0;
        const double z_rect = (r.R_rect0_cam0() * p_cam0)[2];
        EXPECT_NEAR(left.x - right.x, r.fx_px() * r.baseline_m() / z_rect, 1e-3 * (left.x - right.x));
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 27);
}

TEST(StereoRectifier, AlphaZeroSeesTheSceneEverywhereAlphaOneKeepsBorders) {
  const StereoRectifier crop(euroc(), {0.0});
  const StereoRectifier full(euroc(), {1.0});
  EXPECT_GT(crop.valid_fraction_left(), 0.999);
  EXPECT_GT(crop.valid_fraction_right(), 0.999);
  EXPECT_LT(full.valid_fraction_left(), 0.99);
  EXPECT_GT(crop.fx_px(), full.fx_px());  // alpha 0 zooms in
}

TEST(StereoRectifier, RemapIntoPreallocatedImagesDoesNotAllocate) {
  const StereoRectifier r(euroc());
  cv::Mat raw_left(480, 752, CV_8UC1), raw_right(480, 752, CV_8UC1);
  cv::randu(raw_left, 0, 255);
  cv::randu(raw_right, 0, 255);
  cv::Mat left, right;
  r.rectify_left(raw_left, left);  // first call allocates the outputs
  r.rectify_right(raw_right, right);
  const std::uint8_t* left_data = left.data;
  std::size_t allocations = 0;
  for (int i = 0; i < 5; ++i) {
    executive::AllocationScope scope;
    r.rectify_left(raw_left, left);
    r.rectify_right(raw_right, right);
    allocations += scope.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(left.data, left_data);
  EXPECT_GT(cv::countNonZero(left), 752 * 480 / 2);
}

TEST(StereoRectifier, FixedPointRemapAgreesWithOpenCv) {
  const StereoCalibration c = euroc();
  cv::Mat map_xy, map_fraction;
  cv::initUndistortRectifyMap(cv::Mat(c.K0), cv::Mat(c.D0), cv::Mat::eye(3, 3, CV_64F), cv::Mat(c.K0),
                              c.image_size, CV_16SC2, map_xy, map_fraction);
  cv::Mat raw(c.image_size, CV_8UC1);
  cv::randu(raw, 0, 256);
  cv::GaussianBlur(raw, raw, cv::Size(5, 5), 1.5);
  cv::Mat ours(c.image_size, CV_8UC1), theirs;
  remap_fixed_point(raw, map_xy, map_fraction, ours);
  cv::remap(raw, theirs, map_xy, map_fraction, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat diff;
  cv::absdiff(ours, theirs, diff);
  double max_diff = 0.0;
  cv::minMaxLoc(diff, nullptr, &max_diff);
  EXPECT_LE(max_diff, 1.0);
  EXPECT_LT(cv::mean(diff)[0], 0.1);
}

TEST(StereoRectifier, RawFrameOfAnotherSizeIsRefused) {
  const StereoRectifier r(euroc());
  cv::Mat out;
  try {
    r.rectify_left(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), out);
    FAIL() << "no error";
  } catch (const CalibrationError& e) {
    EXPECT_EQ(e.kind(), CalibrationErrorKind::kResolutionMismatch);
  }
}

CalibrationErrorKind refusal(const StereoCalibration& c) {
  try {
    const StereoRectifier r(c);
  } catch (const CalibrationError& e) {
    return e.kind();
  }
  return CalibrationErrorKind::kBadValue;
}

TEST(StereoRectifier, RefusesPairsThatCannotBeRectified) {
  StereoCalibration swapped = euroc();
  swapped.T_cam1_cam0(0, 3) = +0.11;  // cam1 left of cam0
  EXPECT_EQ(refusal(swapped), CalibrationErrorKind::kCannotRectify);

  StereoCalibration forward = euroc();
  forward.T_cam1_cam0(0, 3) = -0.01;
  forward.T_cam1_cam0(2, 3) = 0.2;  // one camera in front of the other
  EXPECT_EQ(refusal(forward), CalibrationErrorKind::kCannotRectify);

  StereoCalibration turned = euroc();  // cam1 yawed 60 degrees
  cv::Matx33d R;
  cv::Rodrigues(cv::Vec3d(0, 60.0 * CV_PI / 180.0, 0), R);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) turned.T_cam1_cam0(i, j) = R(i, j);
  EXPECT_EQ(refusal(turned), CalibrationErrorKind::kCannotRectify);

  StereoCalibration zero = euroc();
  zero.T_cam1_cam0(0, 3) = zero.T_cam1_cam0(1, 3) = zero.T_cam1_cam0(2, 3) = 0.0;
  EXPECT_EQ(refusal(zero), CalibrationErrorKind::kZeroBaseline);
}

}  // namespace
}  // namespace navbox::stereo
