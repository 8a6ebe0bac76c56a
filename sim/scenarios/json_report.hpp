// The JSON document type of the navbox-sim reports (keys in the order they
// are written) and saving one to a file.
#pragma once

#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace navbox::sim {

using JsonReport = nlohmann::ordered_json;

/// Writes `report` to `path`, two-space indented; non-finite numbers are
/// written as null. Throws std::runtime_error when the file cannot be written.
inline void save_json_report(const JsonReport& report, const std::string& path) {
  std::ofstream file(path);
  file << report.dump(2) << '\n';
  if (!file) throw std::runtime_error("cannot write " + path + " (does its folder exist?)");
}

}  // namespace navbox::sim
