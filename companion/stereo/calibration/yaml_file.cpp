// Calibration YAML reading: see yaml_file.hpp.
#include "companion/stereo/calibration/yaml_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "companion/stereo/calibration/calibration_error.hpp"

namespace navbox::stereo {

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw CalibrationError(CalibrationErrorKind::kMissingFile,
                           "cannot open " + path + ": check the path and that the file is readable");
  }
  std::stringstream text;
  text << in.rdbuf();
  std::string content = text.str();
  // OpenCV's FileStorage writes "%YAML:1.0" (no space), which is no YAML
  // 1.2 directive; it is the first line if present.
  if (content.rfind("%YAML:", 0) == 0) content.erase(0, content.find('\n'));
  try {
    YAML::Node doc = YAML::Load(content);
    if (!doc.IsMap()) {
      throw CalibrationError(CalibrationErrorKind::kMalformedYaml,
                             path + ": the document is not a map of keys");
    }
    return doc;
  } catch (const YAML::Exception& e) {
    throw CalibrationError(CalibrationErrorKind::kMalformedYaml,
                           path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                               ": " + e.msg);
  }
}

YAML::Node require_key(const YAML::Node& node, const std::string& key, const std::string& where,
                       const std::string& file) {
  const std::string key_path = where.empty() ? key : where + "." + key;
  if (!node.IsMap() || !node[key]) {
    throw CalibrationError(CalibrationErrorKind::kMissingKey, file + ": no key '" + key_path + "'");
  }
  return node[key];
}

std::vector<double> read_numbers(const YAML::Node& node, std::size_t count, const std::string& key_path,
                                 const std::string& file) {
  if (!node.IsSequence() || (count != 0 && node.size() != count)) {
    throw CalibrationError(CalibrationErrorKind::kMissingKey,
                           file + ": '" + key_path + "' must be a list of " +
                               (count != 0 ? std::to_string(count) + " numbers" : std::string("numbers")));
  }
  std::vector<double> values;
  values.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    double v = 0.0;
    try {
      v = node[i].as<double>();
    } catch (const YAML::Exception&) {
      throw CalibrationError(CalibrationErrorKind::kBadValue, file + ": '" + key_path + "'[" + std::to_string(i) +
                                                                  "] is not a number");
    }
    if (!std::isfinite(v)) {
      throw CalibrationError(CalibrationErrorKind::kBadValue, file + ": '" + key_path + "'[" + std::to_string(i) +
                                                                  "] is NaN or infinite");
    }
    values.push_back(v);
  }
  return values;
}

std::string read_string(const YAML::Node& node, const std::string& key_path, const std::string& file) {
  if (!node.IsScalar()) {
    throw CalibrationError(CalibrationErrorKind::kMissingKey, file + ": '" + key_path + "' must be a word");
  }
  return node.as<std::string>();
}

}  // namespace navbox::stereo
