// navbox-stereo run refuses to start, with exit status 2 and a message that
// says what to do, on a missing dataset, a missing, malformed or
// unrectifiable calibration, a backend or source this build lacks, and a
// matcher it cannot build.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <string>

#include "companion/stereo/run_command.hpp"
#include "tests/unit/stereo/fixture_files.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace navbox::stereo {
namespace {

/// A one-pair EuRoC folder of 752 x 480 grey images.
struct TinyEuroc {
  testing::TempDir dir;
  TinyEuroc() {
    const cv::Mat image = test::random_texture(752, 480, 3);
    for (const char* cam : {"cam0", "cam1"}) {
      std::filesystem::create_directories(dir.path() / "mav0" / cam / "data");
      cv::imwrite((dir.path() / "mav0" / cam / "data" / "100.png").string(), image);
      dir.write(std::string("mav0/") + cam + "/data.csv",
                "#timestamp [ns],filename\n100,100.png\n");
    }
  }
  [[nodiscard]] std::string path() const { return dir.path().string(); }
};

struct Outcome {
  int status = 0;
  std::string message;
};

Outcome run(RunCommandOptions o) {
  o.progress_period_s = 0.0;
  ::testing::internal::CaptureStderr();
  const int status = run_run_command(o);
  return {status, ::testing::internal::GetCapturedStderr()};
}

RunCommandOptions euroc_options(const std::string& dir, const std::string& calib) {
  RunCommandOptions o;
  o.source = {"euroc", dir};
  o.calibration_path = calib;
  o.as_fast_as_possible = true;
  return o;
}

void expect_refusal(const Outcome& r, const std::string& what, const std::string& advice) {
  EXPECT_EQ(r.status, 2) << r.message;
  EXPECT_NE(r.message.find(what), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(advice), std::string::npos) << r.message;
}

TEST(StereoRunStartUp, AMissingDatasetIsRefused) {
  expect_refusal(run(euroc_options("/nonexistent/euroc", "")), "/nonexistent/euroc",
                 "give --source euroc the folder");
}

TEST(StereoRunStartUp, AMissingCalibrationIsRefused) {
  const TinyEuroc euroc;  // has no sensor.yaml: the default calibration is absent too
  expect_refusal(run(euroc_options(euroc.path(), "/nonexistent/camchain.yaml")),
                 "missing calibration file", "give --calib");
  expect_refusal(run(euroc_options(euroc.path(), "")), "sensor.yaml", "give --calib");
}

TEST(StereoRunStartUp, AMalformedCalibrationIsRefused) {
  const TinyEuroc euroc;
  const std::string calib = euroc.dir.write("camchain.yaml", "cam0: [1, 2\ncam1: {");
  expect_refusal(run(euroc_options(euroc.path(), calib)), "malformed YAML", "give --calib");
}

TEST(StereoRunStartUp, ACalibrationThatCannotRectifyIsRefused) {
  const TinyEuroc euroc;
  const std::string swapped =
      testing::replaced(testing::read_text(testing::fixture("kalibr_camchain.yaml")),
                        "-0.110073808127", "0.110073808127");
  const std::string calib = euroc.dir.write("camchain.yaml", swapped);
  expect_refusal(run(euroc_options(euroc.path(), calib)), "cannot rectify", "swap cam0 and cam1");
}

TEST(StereoRunStartUp, TheOffloadBackendMatchesInTheAcceleratorProcess) {
  const TinyEuroc euroc;
  RunCommandOptions o =
      euroc_options(euroc.path(), testing::fixture("kalibr_camchain.yaml").string());
  o.backend = "offload";
  o.accelerator_path = NAVBOX_STEREO_ACCEL_PATH;
  o.json_path = (euroc.dir.path() / "report.json").string();
  const Outcome r = run(o);
  ASSERT_EQ(r.status, 0) << r.message;
  EXPECT_NE(r.message.find("backend offload"), std::string::npos) << r.message;
}

TEST(StereoRunStartUp, AMissingAcceleratorIsRefused) {
  const TinyEuroc euroc;
  RunCommandOptions o =
      euroc_options(euroc.path(), testing::fixture("kalibr_camchain.yaml").string());
  o.backend = "offload";
  o.accelerator_path = "/nonexistent/navbox-stereo-accel";
  const Outcome r = run(o);
  EXPECT_EQ(r.status, 2) << r.message;
  EXPECT_NE(r.message.find("--backend offload"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("/nonexistent/navbox-stereo-accel"), std::string::npos) << r.message;
}

TEST(StereoRunStartUp, TheSimSourceIsRefusedUntilItIsBuiltIn) {
  RunCommandOptions o;
  o.source = {"sim"};
  expect_refusal(run(o), "--source sim", "use --source euroc DIR");
}

TEST(StereoRunStartUp, AMatcherThatCannotBeBuiltIsRefused) {
  const TinyEuroc euroc;
  RunCommandOptions o =
      euroc_options(euroc.path(), testing::fixture("kalibr_camchain.yaml").string());
  o.disparities = 100;
  const Outcome r = run(o);
  EXPECT_EQ(r.status, 2) << r.message;
  EXPECT_NE(r.message.find("16"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace navbox::stereo
