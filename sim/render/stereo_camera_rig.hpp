// The stereo pair: two cameras and the pose of the right one in the left
// one's optical frame, read from a camera-rig file or from two EuRoC
// `sensor.yaml` files (T_BS, resolution, intrinsics [fu fv cu cv],
// radial-tangential distortion [k1 k2 p1 p2]).
//
// Rig file (YAML), every camera key as in EuRoC's sensor.yaml:
//   left:  {resolution: [752, 480], intrinsics: [...], distortion_model: radial-tangential,
//           distortion_coefficients: [...], T_BS: {rows: 4, cols: 4, data: [16 numbers]}}
//   right: {...}
// T_BS is the camera (sensor S) in the rig's body frame B; only the pose of
// one camera relative to the other matters here.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <stdexcept>

#include "sim/render/camera_model.hpp"

namespace navbox::sim {

struct StereoCameraRig {
  CameraModel left, right;
  Eigen::Isometry3d T_left_right = Eigen::Isometry3d::Identity();  ///< right camera's pose in the left's frame

  [[nodiscard]] double baseline_m() const { return T_left_right.translation().norm(); }
};

/// A camera file that cannot be used: the message names the file and the key.
class CameraFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One EuRoC camera sensor.yaml (OpenCV's "%YAML:1.0" first line accepted):
/// the model and T_BS.
struct SensorCamera {
  CameraModel model;
  Eigen::Isometry3d T_body_camera = Eigen::Isometry3d::Identity();
};
[[nodiscard]] SensorCamera read_euroc_camera(const std::filesystem::path& sensor_yaml);

/// The rig of a rig file (see the top of this header).
[[nodiscard]] StereoCameraRig read_stereo_rig(const std::filesystem::path& rig_yaml);
/// The rig of two EuRoC sensor.yaml files (cam0 left, cam1 right).
[[nodiscard]] StereoCameraRig read_euroc_stereo_rig(const std::filesystem::path& left_sensor_yaml,
                                                    const std::filesystem::path& right_sensor_yaml);

}  // namespace navbox::sim
