// Reading the YAML of calibration files with errors that name the file and
// the key: the file loaded (a leading %YAML:1.0 directive of OpenCV's
// FileStorage dialect, as in EuRoC's sensor.yaml, which yaml-cpp refuses, is
// dropped), required keys, and numeric lists of a fixed length.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace navbox::stereo {

/// The document of `path`. CalibrationError kMissingFile, kMalformedYaml.
YAML::Node load_yaml_file(const std::string& path);

/// node[key]; CalibrationError kMissingKey naming `where`.key and the file.
YAML::Node require_key(const YAML::Node& node, const std::string& key, const std::string& where,
                       const std::string& file);

/// A list of exactly `count` numbers (count 0: any length), each finite.
/// kMissingKey for a wrong shape, kBadValue for a non-number, NaN or inf.
std::vector<double> read_numbers(const YAML::Node& node, std::size_t count, const std::string& key_path,
                                 const std::string& file);

/// A scalar string, kMissingKey if it is not one.
std::string read_string(const YAML::Node& node, const std::string& key_path, const std::string& file);

}  // namespace navbox::stereo
