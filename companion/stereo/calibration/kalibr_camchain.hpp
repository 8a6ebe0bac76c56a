// Kalibr's camchain YAML (kalibr_calibrate_cameras output):
//   cam0: {camera_model: pinhole, intrinsics: [fu, fv, cu, cv],
//          distortion_model: radtan, distortion_coeffs: [k1, k2, r1, r2],
//          resolution: [w, h], ...}
//   cam1: {... , T_cn_cnm1: 4x4 rows}   # T_cam1_cam0
// The result is validated (validate_stereo_calibration).
#pragma once

#include <string>

#include "companion/stereo/calibration/stereo_calibration.hpp"

namespace navbox::stereo {

StereoCalibration read_kalibr_camchain(const std::string& path);

}  // namespace navbox::stereo
