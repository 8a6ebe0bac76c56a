// Checks that a stereo calibration describes two real pinhole cameras side
// by side: finite values, positive focal lengths, principal points inside
// the image, a rigid transform (orthonormal rotation with det +1, last row
// 0 0 0 1) and a baseline of at least 1 mm. Throws CalibrationError saying
// what to fix. Whether the pair can be rectified is the rectifier's check.
#pragma once

#include <opencv2/core.hpp>

#include <string>

#include "companion/stereo/calibration/stereo_calibration.hpp"

namespace navbox::stereo {

inline constexpr double kMinBaselineM = 1e-3;

void validate_stereo_calibration(const StereoCalibration& calibration);

/// kBadValue for non-finite entries or a last row other than 0 0 0 1,
/// kNotRotation when the rotation is not orthonormal (1e-5) with det +1.
void check_transform(const cv::Matx44d& T, const std::string& what);

}  // namespace navbox::stereo
