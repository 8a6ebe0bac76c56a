// Camera-rig files and EuRoC sensor.yaml files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/render/stereo_camera_rig.hpp"

namespace navbox::sim {
namespace {

TEST(CameraRigFile, ShippedRigIsTheViSensorPair) {
  const StereoCameraRig rig = read_stereo_rig(NAVBOX_CAMERA_RIG_FILE);
  EXPECT_EQ(rig.left.width_px, 752);
  EXPECT_EQ(rig.left.height_px, 480);
  EXPECT_DOUBLE_EQ(rig.left.intrinsics.fu_px, 458.654);
  EXPECT_DOUBLE_EQ(rig.right.distortion.k1, -0.28368365);
  EXPECT_NEAR(rig.baseline_m(), 0.110, 0.001);
  EXPECT_GT(rig.T_left_right.translation().x(), 0.1);  // the right camera is to the right (camera x)
}

TEST(CameraRigFile, EurocSensorFilesGiveTheSameRig) {
  const std::filesystem::path dir = NAVBOX_EUROC_CAM_DIR;
  if (!std::filesystem::exists(dir / "cam0/sensor.yaml")) GTEST_SKIP() << "no EuRoC data at " << dir;
  const StereoCameraRig euroc = read_euroc_stereo_rig(dir / "cam0/sensor.yaml", dir / "cam1/sensor.yaml");
  const StereoCameraRig shipped = read_stereo_rig(NAVBOX_CAMERA_RIG_FILE);
  EXPECT_TRUE(euroc.T_left_right.isApprox(shipped.T_left_right, 1e-9));
  EXPECT_DOUBLE_EQ(euroc.right.intrinsics.cu_px, shipped.right.intrinsics.cu_px);
}

TEST(CameraRigFile, BadFilesAreRefusedWithTheKey) {
  const auto file = std::filesystem::temp_directory_path() / "navbox_bad_rig.yaml";
  std::ofstream(file) << "left: {resolution: [752, 480], intrinsics: [1, 2, 3], distortion_model: radial-tangential}\n"
                         "right: {resolution: [752, 480]}\n";
  try {
    (void)read_stereo_rig(file);
    ADD_FAILURE() << "accepted";
  } catch (const CameraFileError& e) {
    EXPECT_NE(std::string(e.what()).find("intrinsics"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_stereo_rig("/nonexistent/rig.yaml"), CameraFileError);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace navbox::sim
