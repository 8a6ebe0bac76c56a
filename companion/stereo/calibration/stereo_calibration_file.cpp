#include "companion/stereo/calibration/stereo_calibration_file.hpp"

#include <filesystem>

#include "companion/stereo/calibration/euroc_sensor_yaml.hpp"
#include "companion/stereo/calibration/kalibr_camchain.hpp"

namespace navbox::stereo {

StereoCalibration read_stereo_calibration(const std::string& path) {
  if (std::filesystem::is_directory(path)) return read_euroc_calibration(path);
  return read_kalibr_camchain(path);
}

}  // namespace navbox::stereo
