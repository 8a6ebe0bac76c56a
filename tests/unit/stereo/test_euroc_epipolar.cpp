// Rectification of real images: on the EuRoC V1_01 excerpt, rectified from
// its own sensor.yaml files, ORB features matched left to right (cross
// checked, Hamming distance, positive disparity, corners refined to
// sub-pixel, RANSAC on the fundamental
// matrix with a 3 px threshold, which does not assume rectified geometry)
// lie on the same row: |y_left - y_right| median <= 0.5 px, while the same
// matching on the raw images shows several pixels.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "companion/stereo/calibration/euroc_sensor_yaml.hpp"
#include "companion/stereo/calibration/stereo_rectifier.hpp"
#include "companion/stereo/source/euroc_stereo_dataset.hpp"
#include "tests/unit/stereo/fixture_files.hpp"

namespace navbox::stereo {
namespace {

/// |y_left - y_right| of the filtered matches of one image pair, appended.
void row_errors(const cv::Mat& left, const cv::Mat& right, std::vector<double>& dy) {
  static const cv::Ptr<cv::ORB> orb = cv::ORB::create(1500);
  std::vector<cv::KeyPoint> kl, kr;
  cv::Mat dl, dr;
  orb->detectAndCompute(left, cv::noArray(), kl, dl);
  orb->detectAndCompute(right, cv::noArray(), kr, dr);
  if (dl.empty() || dr.empty()) return;
  std::vector<cv::DMatch> matches;
  cv::BFMatcher(cv::NORM_HAMMING, /*crossCheck=*/true).match(dl, dr, matches);
  std::vector<cv::Point2f> pl, pr;
  for (const cv::DMatch& m : matches) {
    const cv::Point2f a = kl[static_cast<std::size_t>(m.queryIdx)].pt;
    const cv::Point2f b = kr[static_cast<std::size_t>(m.trainIdx)].pt;
    const float disparity = a.x - b.x;
    if (m.distance <= 40.0f && disparity > 0.0f && disparity < 200.0f) {
      pl.push_back(a);
      pr.push_back(b);
    }
  }
  if (pl.size() < 15) return;
  // ORB places full-resolution corners on whole pixels: refine both ends of
  // every match to sub-pixel before measuring rows.
  const cv::TermCriteria refine(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
  cv::cornerSubPix(left, pl, cv::Size(4, 4), cv::Size(-1, -1), refine);
  cv::cornerSubPix(right, pr, cv::Size(4, 4), cv::Size(-1, -1), refine);
  std::vector<unsigned char> inlier;
  cv::findFundamentalMat(pl, pr, cv::FM_RANSAC, 3.0, 0.999, inlier);
  for (std::size_t i = 0; i < inlier.size(); ++i) {
    if (inlier[i] != 0) dy.push_back(std::abs(static_cast<double>(pl[i].y - pr[i].y)));
  }
}

double quantile(std::vector<double> v, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

TEST(EurocEpipolar, RectifiedMatchesLieOnOneRow) {
  const auto mav0 = testing::euroc_mav0();
  if (mav0.empty()) {
    GTEST_SKIP() << "no EuRoC excerpt at " << NAVBOX_SHARED_DATA_DIR << "/euroc/V1_01_micro";
  }
  const StereoRectifier rectifier(read_euroc_calibration(mav0.string()));
  const EurocStereoDataset dataset(mav0.string());
  ASSERT_GE(dataset.pairs().size(), 90u);

  std::vector<double> raw_dy, rect_dy;
  cv::Mat left, right, rect_left, rect_right;
  std::string why;
  int frames = 0;
  for (std::size_t i = 0; i < dataset.pairs().size(); i += 3) {
    ASSERT_TRUE(dataset.load(i, left, right, why)) << why;
    rectifier.rectify_left(left, rect_left);
    rectifier.rectify_right(right, rect_right);
    row_errors(left, right, raw_dy);
    row_errors(rect_left, rect_right, rect_dy);
    ++frames;
  }
  ASSERT_GT(rect_dy.size(), 1000u);
  ASSERT_GT(raw_dy.size(), 1000u);
  const double rect_median = quantile(rect_dy, 0.5), rect_p95 = quantile(rect_dy, 0.95);
  const double raw_median = quantile(raw_dy, 0.5), raw_p95 = quantile(raw_dy, 0.95);
  std::printf("EuRoC V1_01: %d pairs, rectified fx %.3f px, baseline %.6f m\n", frames, rectifier.fx_px(),
              rectifier.baseline_m());
  std::printf("|y_left - y_right| raw: %zu matches, median %.3f px, p95 %.3f px\n", raw_dy.size(), raw_median,
              raw_p95);
  std::printf("|y_left - y_right| rectified: %zu matches, median %.3f px, p95 %.3f px\n", rect_dy.size(),
              rect_median, rect_p95);
  RecordProperty("rectified_median_px", std::to_string(rect_median));
  RecordProperty("rectified_p95_px", std::to_string(rect_p95));
  RecordProperty("raw_median_px", std::to_string(raw_median));
  EXPECT_LE(rect_median, 0.5);
  EXPECT_GT(raw_median, 4.0 * rect_median);  // the raw pair is visibly off rows
  EXPECT_GT(raw_median, 1.0);
  EXPECT_NEAR(rectifier.baseline_m(), 0.110078, 1e-5);
}

}  // namespace
}  // namespace navbox::stereo
