// Kalibr camchain and EuRoC sensor.yaml reading, and every way a file can be
// unusable: each gives its CalibrationErrorKind and a message naming what to
// fix.
#include <gtest/gtest.h>

#include <string>

#include "companion/stereo/calibration/calibration_error.hpp"
#include "companion/stereo/calibration/euroc_sensor_yaml.hpp"
#include "companion/stereo/calibration/kalibr_camchain.hpp"
#include "companion/stereo/calibration/stereo_calibration_file.hpp"
#include "tests/unit/stereo/fixture_files.hpp"

namespace navbox::stereo {
namespace {

using testing::fixture;
using testing::read_text;
using testing::replaced;
using testing::TempDir;

/// Runs `read` and returns the error it throws (fails the test if none).
template <typename Read>
CalibrationError error_of(Read read) {
  try {
    read();
  } catch (const CalibrationError& e) {
    return e;
  }
  ADD_FAILURE() << "no CalibrationError thrown";
  return CalibrationError(CalibrationErrorKind::kBadValue, "none");
}

void expect_error(const std::string& kalibr_text, CalibrationErrorKind kind, const std::string& says) {
  TempDir dir;
  const std::string path = dir.write("camchain.yaml", kalibr_text);
  const CalibrationError e = error_of([&] { (void)read_kalibr_camchain(path); });
  EXPECT_EQ(e.kind(), kind) << e.what();
  EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
}

const std::string& kalibr() {
  static const std::string text = read_text(fixture("kalibr_camchain.yaml"));
  return text;
}

TEST(StereoCalibrationFiles, EurocSensorYamlPair) {
  const StereoCalibration c = read_euroc_sensor_yaml(fixture("euroc_cam0_sensor.yaml").string(),
                                                     fixture("euroc_cam1_sensor.yaml").string());
  EXPECT_EQ(c.image_size, cv::Size(752, 480));
  EXPECT_DOUBLE_EQ(c.K0(0, 0), 458.654);
  EXPECT_DOUBLE_EQ(c.K0(1, 2), 248.375);
  EXPECT_DOUBLE_EQ(c.K1(0, 2), 379.999);
  EXPECT_DOUBLE_EQ(c.D1[1], 0.07451284);
  EXPECT_NEAR(c.t_cam1_cam0_m()[0], -0.110073808127, 1e-9);
  EXPECT_NEAR(c.t_cam1_cam0_m()[1], 0.000399121547014, 1e-9);
  EXPECT_NEAR(c.baseline_m(), 0.110077842, 1e-8);
}

TEST(StereoCalibrationFiles, KalibrCamchainAgreesWithEuroc) {
  const StereoCalibration k = read_kalibr_camchain(fixture("kalibr_camchain.yaml").string());
  const StereoCalibration e = read_euroc_sensor_yaml(fixture("euroc_cam0_sensor.yaml").string(),
                                                     fixture("euroc_cam1_sensor.yaml").string());
  EXPECT_LT(cv::norm(k.K0 - e.K0), 1e-12);
  EXPECT_LT(cv::norm(k.K1 - e.K1), 1e-12);
  EXPECT_LT(cv::norm(k.D0 - e.D0), 1e-12);
  EXPECT_LT(cv::norm(k.T_cam1_cam0 - e.T_cam1_cam0), 1e-9);
}

TEST(StereoCalibrationFiles, FolderIsReadAsEurocAndFileAsKalibr) {
  TempDir dir;
  dir.write("mav0/cam0/sensor.yaml", read_text(fixture("euroc_cam0_sensor.yaml")));
  dir.write("mav0/cam1/sensor.yaml", read_text(fixture("euroc_cam1_sensor.yaml")));
  EXPECT_NEAR(read_stereo_calibration(dir.path().string()).baseline_m(), 0.110078, 1e-6);
  EXPECT_NEAR(read_stereo_calibration((dir.path() / "mav0").string()).baseline_m(), 0.110078, 1e-6);
  EXPECT_NEAR(read_stereo_calibration(fixture("kalibr_camchain.yaml").string()).baseline_m(), 0.110078, 1e-6);
}

TEST(StereoCalibrationFiles, MissingFile) {
  const CalibrationError e = error_of([] { (void)read_kalibr_camchain("/nonexistent/camchain.yaml"); });
  EXPECT_EQ(e.kind(), CalibrationErrorKind::kMissingFile);
  EXPECT_NE(std::string(e.what()).find("/nonexistent/camchain.yaml"), std::string::npos);
  TempDir dir;
  dir.write("mav0/cam0/sensor.yaml", read_text(fixture("euroc_cam0_sensor.yaml")));
  const CalibrationError f = error_of([&] { (void)read_euroc_calibration(dir.path().string()); });
  EXPECT_EQ(f.kind(), CalibrationErrorKind::kMissingFile);
  EXPECT_NE(std::string(f.what()).find("cam1/sensor.yaml"), std::string::npos);
}

TEST(StereoCalibrationFiles, MalformedYamlNamesTheLine) {
  expect_error("cam0:\n  intrinsics: [1, 2\ncam1: {}\n", CalibrationErrorKind::kMalformedYaml, "camchain.yaml:");
  expect_error("just a sentence\n", CalibrationErrorKind::kMalformedYaml, "not a map");
}

TEST(StereoCalibrationFiles, MissingKeySaysWhich) {
  expect_error(replaced(kalibr(), "  intrinsics: [457.587", "  intrinsix: [457.587"),
               CalibrationErrorKind::kMissingKey, "'cam1.intrinsics'");
  expect_error(replaced(kalibr(), "  T_cn_cnm1:", "  T_cn_cnm2:"), CalibrationErrorKind::kMissingKey,
               "'cam1.T_cn_cnm1'");
  expect_error(replaced(kalibr(), "[458.654, 457.296, 367.215, 248.375]", "[458.654, 457.296, 367.215]"),
               CalibrationErrorKind::kMissingKey, "'cam0.intrinsics' must be a list of 4 numbers");
  expect_error(replaced(kalibr(), "    - [0, 0, 0, 1]\n", ""), CalibrationErrorKind::kMissingKey, "4 rows");
}

TEST(StereoCalibrationFiles, UnsupportedModels) {
  expect_error(replaced(kalibr(), "distortion_model: radtan", "distortion_model: equidistant"),
               CalibrationErrorKind::kUnsupportedModel, "equidistant");
  expect_error(replaced(kalibr(), "camera_model: pinhole", "camera_model: omni"),
               CalibrationErrorKind::kUnsupportedModel, "only 'pinhole'");
}

TEST(StereoCalibrationFiles, NanInfAndNonNumbers) {
  expect_error(replaced(kalibr(), "458.654", ".nan"), CalibrationErrorKind::kBadValue, "'cam0.intrinsics'[0] is NaN");
  expect_error(replaced(kalibr(), "-0.110073808127", ".inf"), CalibrationErrorKind::kBadValue, "NaN or infinite");
  expect_error(replaced(kalibr(), "0.07395907", "seven"), CalibrationErrorKind::kBadValue, "not a number");
  expect_error(replaced(kalibr(), "367.215", "900.0"), CalibrationErrorKind::kBadValue, "principal point");
  expect_error(replaced(kalibr(), "[458.654, 457.296", "[-458.654, 457.296"), CalibrationErrorKind::kBadValue,
               "focal lengths must be positive");
}

TEST(StereoCalibrationFiles, NonRotationMatrix) {
  expect_error(replaced(kalibr(), "[0.999997256478, 0.00231206719242", "[0.9, 0.00231206719242"),
               CalibrationErrorKind::kNotRotation, "not a rotation");
  expect_error(replaced(kalibr(), "    - [0, 0, 0, 1]", "    - [0, 0, 1, 1]"), CalibrationErrorKind::kBadValue,
               "last row");
  TempDir dir;
  const std::string mirrored = replaced(read_text(fixture("euroc_cam1_sensor.yaml")), "data: [0.0125552670891",
                                        "data: [-0.0125552670891");
  const std::string cam1 = dir.write("cam1.yaml", replaced(mirrored, "-0.999755099723", "0.999755099723"));
  const CalibrationError e =
      error_of([&] { (void)read_euroc_sensor_yaml(fixture("euroc_cam0_sensor.yaml").string(), cam1); });
  EXPECT_EQ(e.kind(), CalibrationErrorKind::kNotRotation) << e.what();
  EXPECT_NE(std::string(e.what()).find("T_BS"), std::string::npos) << e.what();
}

TEST(StereoCalibrationFiles, ZeroBaseline) {
  std::string t = replaced(kalibr(), "-0.110073808127", "0.0");
  t = replaced(t, "0.000399121547014", "0.0");
  expect_error(replaced(t, "-0.000853702503358", "0.0"), CalibrationErrorKind::kZeroBaseline, "baseline");
}

TEST(StereoCalibrationFiles, ResolutionMismatch) {
  expect_error(replaced(kalibr(), "  resolution: [752, 480]\n  rostopic: /cam1", "  resolution: [640, 480]\n  rostopic: /cam1"),
               CalibrationErrorKind::kResolutionMismatch, "cam0.resolution and cam1.resolution differ");
  TempDir dir;
  const std::string cam1 = dir.write(
      "cam1.yaml", replaced(read_text(fixture("euroc_cam1_sensor.yaml")), "[752, 480]", "[640, 480]"));
  const CalibrationError e =
      error_of([&] { (void)read_euroc_sensor_yaml(fixture("euroc_cam0_sensor.yaml").string(), cam1); });
  EXPECT_EQ(e.kind(), CalibrationErrorKind::kResolutionMismatch) << e.what();
}

TEST(StereoCalibrationFiles, EurocTransformShape) {
  TempDir dir;
  const std::string cam0 =
      dir.write("cam0.yaml", replaced(read_text(fixture("euroc_cam0_sensor.yaml")), "rows: 4", "rows: 3"));
  const CalibrationError e =
      error_of([&] { (void)read_euroc_sensor_yaml(cam0, fixture("euroc_cam1_sensor.yaml").string()); });
  EXPECT_EQ(e.kind(), CalibrationErrorKind::kMissingKey) << e.what();
  EXPECT_NE(std::string(e.what()).find("'T_BS' must be 4 rows by 4 cols"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace navbox::stereo
