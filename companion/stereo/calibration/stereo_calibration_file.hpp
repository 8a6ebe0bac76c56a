// A stereo calibration from what the user has: a Kalibr camchain YAML file
// (a file with keys cam0 and cam1), or an EuRoC / ASL dataset folder (mav0,
// or the folder holding it, with camN/sensor.yaml).
#pragma once

#include <string>

#include "companion/stereo/calibration/stereo_calibration.hpp"

namespace navbox::stereo {

StereoCalibration read_stereo_calibration(const std::string& path);

}  // namespace navbox::stereo
