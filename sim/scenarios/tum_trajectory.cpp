#include "sim/scenarios/tum_trajectory.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace navbox::sim {

void write_tum(const std::filesystem::path& path, const TumTrajectory& poses) {
  std::ofstream file(path);
  file << "# timestamp tx ty tz qx qy qz qw\n";
  char line[256];
  for (const TumPose& pose : poses) {
    const Eigen::Quaterniond q = pose.q.normalized();
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", pose.t_s, pose.p_m.x(),
                  pose.p_m.y(), pose.p_m.z(), q.x(), q.y(), q.z(), q.w());
    file << line;
  }
  if (!file) throw std::runtime_error("cannot write " + path.string() + " (does its folder exist?)");
}

std::filesystem::path tum_path(const std::string& prefix, const std::string& name) {
  return prefix + "_" + name + ".tum";
}

}  // namespace navbox::sim
