// EuRoC sensor.yaml reader: see euroc_sensor_yaml.hpp.
#include "companion/stereo/calibration/euroc_sensor_yaml.hpp"

#include <filesystem>

#include "companion/stereo/calibration/calibration_error.hpp"
#include "companion/stereo/calibration/calibration_validation.hpp"
#include "companion/stereo/calibration/camera_file_fields.hpp"
#include "companion/stereo/calibration/yaml_file.hpp"

namespace navbox::stereo {
namespace {

struct EurocCamera {
  CameraFileFields fields;
  cv::Matx44d T_body_cam;
};

EurocCamera read_camera(const std::string& file) {
  const YAML::Node doc = load_yaml_file(file);
  const YAML::Node t = require_key(doc, "T_BS", "", file);
  const YAML::Node n_rows = require_key(t, "rows", "T_BS", file);
  const YAML::Node n_cols = require_key(t, "cols", "T_BS", file);
  if (!n_rows.IsScalar() || !n_cols.IsScalar() || n_rows.as<std::string>() != "4" || n_cols.as<std::string>() != "4") {
    throw CalibrationError(CalibrationErrorKind::kMissingKey, file + ": 'T_BS' must be 4 rows by 4 cols");
  }
  EurocCamera cam;
  cam.T_body_cam = transform_from_rows(read_numbers(require_key(t, "data", "T_BS", file), 16, "T_BS.data", file));
  cam.fields = camera_fields(read_string(require_key(doc, "camera_model", "", file), "camera_model", file),
                             read_string(require_key(doc, "distortion_model", "", file), "distortion_model", file),
                             read_numbers(require_key(doc, "intrinsics", "", file), 4, "intrinsics", file),
                             read_numbers(require_key(doc, "distortion_coefficients", "", file), 4,
                                          "distortion_coefficients", file),
                             read_numbers(require_key(doc, "resolution", "", file), 2, "resolution", file), "camera",
                             file);
  check_transform(cam.T_body_cam, file + ": T_BS");
  return cam;
}

}  // namespace

StereoCalibration read_euroc_sensor_yaml(const std::string& cam0_path, const std::string& cam1_path) {
  const EurocCamera cam0 = read_camera(cam0_path);
  const EurocCamera cam1 = read_camera(cam1_path);
  if (cam0.fields.resolution != cam1.fields.resolution) {
    throw CalibrationError(CalibrationErrorKind::kResolutionMismatch,
                           cam0_path + " and " + cam1_path + ": the cameras' resolutions differ");
  }
  StereoCalibration c;
  c.K0 = cam0.fields.K;
  c.D0 = cam0.fields.D;
  c.K1 = cam1.fields.K;
  c.D1 = cam1.fields.D;
  c.T_cam1_cam0 = cam1.T_body_cam.inv(cv::DECOMP_LU) * cam0.T_body_cam;
  c.image_size = cam0.fields.resolution;
  c.source = cam0_path + " + " + cam1_path;
  validate_stereo_calibration(c);
  return c;
}

StereoCalibration read_euroc_calibration(const std::string& dataset_dir) {
  namespace fs = std::filesystem;
  fs::path mav0 = dataset_dir;
  if (!fs::exists(mav0 / "cam0") && fs::exists(mav0 / "mav0")) mav0 /= "mav0";
  return read_euroc_sensor_yaml((mav0 / "cam0" / "sensor.yaml").string(), (mav0 / "cam1" / "sensor.yaml").string());
}

}  // namespace navbox::stereo
