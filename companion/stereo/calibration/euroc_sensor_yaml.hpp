// EuRoC / ASL dataset camera files (mav0/camN/sensor.yaml), one per camera:
//   T_BS: {cols: 4, rows: 4, data: [16 numbers, row-major]}   # sensor to body
//   resolution: [w, h], camera_model: pinhole, intrinsics: [fu, fv, cu, cv],
//   distortion_model: radial-tangential, distortion_coefficients: [k1, k2, p1, p2]
// The pair's extrinsics follow from both bodies' poses:
// T_cam1_cam0 = T_BS(cam1)^-1 * T_BS(cam0). The result is validated.
#pragma once

#include <string>

#include "companion/stereo/calibration/stereo_calibration.hpp"

namespace navbox::stereo {

StereoCalibration read_euroc_sensor_yaml(const std::string& cam0_path, const std::string& cam1_path);

/// The pair of a dataset folder: `mav0` (or the folder holding it) with
/// cam0/sensor.yaml and cam1/sensor.yaml.
StereoCalibration read_euroc_calibration(const std::string& dataset_dir);

}  // namespace navbox::stereo
