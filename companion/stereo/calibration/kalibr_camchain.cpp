// Kalibr camchain reader: see kalibr_camchain.hpp.
#include "companion/stereo/calibration/kalibr_camchain.hpp"

#include "companion/stereo/calibration/calibration_error.hpp"
#include "companion/stereo/calibration/calibration_validation.hpp"
#include "companion/stereo/calibration/camera_file_fields.hpp"
#include "companion/stereo/calibration/yaml_file.hpp"

namespace navbox::stereo {
namespace {

CameraFileFields read_camera(const YAML::Node& doc, const std::string& cam, const std::string& file) {
  const YAML::Node node = require_key(doc, cam, "", file);
  return camera_fields(read_string(require_key(node, "camera_model", cam, file), cam + ".camera_model", file),
                       read_string(require_key(node, "distortion_model", cam, file), cam + ".distortion_model", file),
                       read_numbers(require_key(node, "intrinsics", cam, file), 4, cam + ".intrinsics", file),
                       read_numbers(require_key(node, "distortion_coeffs", cam, file), 4, cam + ".distortion_coeffs",
                                    file),
                       read_numbers(require_key(node, "resolution", cam, file), 2, cam + ".resolution", file), cam,
                       file);
}

}  // namespace

StereoCalibration read_kalibr_camchain(const std::string& path) {
  const YAML::Node doc = load_yaml_file(path);
  const CameraFileFields cam0 = read_camera(doc, "cam0", path);
  const CameraFileFields cam1 = read_camera(doc, "cam1", path);
  const YAML::Node rows = require_key(doc["cam1"], "T_cn_cnm1", "cam1", path);
  if (!rows.IsSequence() || rows.size() != 4) {
    throw CalibrationError(CalibrationErrorKind::kMissingKey, path + ": 'cam1.T_cn_cnm1' must be 4 rows of 4 numbers");
  }
  std::vector<double> flat;
  for (std::size_t r = 0; r < 4; ++r) {
    const std::vector<double> row =
        read_numbers(rows[r], 4, "cam1.T_cn_cnm1[" + std::to_string(r) + "]", path);
    flat.insert(flat.end(), row.begin(), row.end());
  }
  if (cam0.resolution != cam1.resolution) {
    throw CalibrationError(CalibrationErrorKind::kResolutionMismatch,
                           path + ": cam0.resolution and cam1.resolution differ; both cameras must stream one size");
  }
  StereoCalibration c;
  c.K0 = cam0.K;
  c.D0 = cam0.D;
  c.K1 = cam1.K;
  c.D1 = cam1.D;
  c.T_cam1_cam0 = transform_from_rows(flat);
  c.image_size = cam0.resolution;
  c.source = path;
  validate_stereo_calibration(c);
  return c;
}

}  // namespace navbox::stereo
