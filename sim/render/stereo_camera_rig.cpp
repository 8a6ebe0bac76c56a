#include "sim/render/stereo_camera_rig.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace navbox::sim {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& reason) {
  throw CameraFileError("camera file " + file.string() + ": " + reason);
}

/// The YAML text, with OpenCV's "%YAML:1.0" directive (which YAML parsers refuse) dropped.
YAML::Node parse(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) fail(file, "cannot be opened");
  std::stringstream text;
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (!(first && line.rfind("%YAML", 0) == 0)) text << line << '\n';
    first = false;
  }
  try {
    return YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    fail(file, std::string("not valid YAML: ") + e.what());
  }
}

std::vector<double> numbers(const YAML::Node& node, const char* key, std::size_t count,
                            const std::filesystem::path& file) {
  const YAML::Node n = node[key];
  if (!n || !n.IsSequence() || n.size() != count) {
    fail(file, std::string("'") + key + "' must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  try {
    for (const auto& v : n) out.push_back(v.as<double>());
  } catch (const YAML::Exception&) {
    fail(file, std::string("'") + key + "' holds something that is not a number");
  }
  for (const double v : out) {
    if (!std::isfinite(v)) fail(file, std::string("'") + key + "' holds a non-finite number");
  }
  return out;
}

SensorCamera camera_of(const YAML::Node& node, const std::filesystem::path& file) {
  if (!node || !node.IsMap()) fail(file, "a camera must be a map of sensor.yaml keys");
  if (node["camera_model"] && node["camera_model"].as<std::string>() != "pinhole") {
    fail(file, "camera_model must be 'pinhole'");
  }
  if (!node["distortion_model"] || node["distortion_model"].as<std::string>() != "radial-tangential") {
    fail(file, "distortion_model must be 'radial-tangential'");
  }
  SensorCamera c;
  const auto resolution = numbers(node, "resolution", 2, file);
  c.model.width_px = static_cast<int>(resolution[0]);
  c.model.height_px = static_cast<int>(resolution[1]);
  if (c.model.width_px < 16 || c.model.height_px < 16 || c.model.width_px > 8192 || c.model.height_px > 8192) {
    fail(file, "resolution must be between 16 and 8192 pixels per side");
  }
  const auto k = numbers(node, "intrinsics", 4, file);
  if (k[0] <= 0.0 || k[1] <= 0.0) fail(file, "intrinsics: fu and fv must be positive");
  c.model.intrinsics = {.fu_px = k[0], .fv_px = k[1], .cu_px = k[2], .cv_px = k[3]};
  const auto d = numbers(node, "distortion_coefficients", 4, file);
  c.model.distortion = {.k1 = d[0], .k2 = d[1], .p1 = d[2], .p2 = d[3]};
  const YAML::Node t = node["T_BS"];
  if (!t || !t.IsMap()) fail(file, "'T_BS' must be a map with rows, cols and data");
  const auto data = numbers(t, "data", 16, file);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    for (int col = 0; col < 4; ++col) m(r, col) = data[static_cast<std::size_t>(4 * r + col)];
  }
  const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
  if ((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() > 1e-4 || rotation.determinant() < 0.0) {
    fail(file, "T_BS: the rotation part is not a rotation");
  }
  c.T_body_camera.linear() = Eigen::Quaterniond(rotation).normalized().toRotationMatrix();
  c.T_body_camera.translation() = m.topRightCorner<3, 1>();
  return c;
}

StereoCameraRig rig_of(const SensorCamera& left, const SensorCamera& right) {
  StereoCameraRig rig;
  rig.left = left.model;
  rig.right = right.model;
  rig.T_left_right = left.T_body_camera.inverse() * right.T_body_camera;
  return rig;
}

}  // namespace

SensorCamera read_euroc_camera(const std::filesystem::path& sensor_yaml) {
  try {
    return camera_of(parse(sensor_yaml), sensor_yaml);
  } catch (const YAML::Exception& e) {
    fail(sensor_yaml, std::string("a key has the wrong type: ") + e.what());
  }
}

StereoCameraRig read_stereo_rig(const std::filesystem::path& rig_yaml) {
  const YAML::Node root = parse(rig_yaml);
  if (!root["left"] || !root["right"]) fail(rig_yaml, "needs a 'left' and a 'right' camera");
  try {
    const SensorCamera left = camera_of(root["left"], rig_yaml);  // left first: its errors first
    return rig_of(left, camera_of(root["right"], rig_yaml));
  } catch (const YAML::Exception& e) {
    fail(rig_yaml, std::string("a key has the wrong type: ") + e.what());
  }
}

StereoCameraRig read_euroc_stereo_rig(const std::filesystem::path& left_sensor_yaml,
                                      const std::filesystem::path& right_sensor_yaml) {
  const SensorCamera left = read_euroc_camera(left_sensor_yaml);
  return rig_of(left, read_euroc_camera(right_sensor_yaml));
}

}  // namespace navbox::sim
