// Poses over time written in the TUM RGB-D benchmark's trajectory format:
// "t x y z qx qy qz qw" per line, seconds and metres, unit quaternions of the
// body-to-world rotation, after a "# timestamp tx ty tz qx qy qz qw" header.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

namespace navbox::sim {

struct TumPose {
  double t_s = 0.0;
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

using TumTrajectory = std::vector<TumPose>;

/// Throws std::runtime_error naming the file when it cannot be written.
void write_tum(const std::filesystem::path& path, const TumTrajectory& poses);

/// PREFIX_<name>.tum (the --tum PREFIX of navbox-sim flight, lr24h and fly).
std::filesystem::path tum_path(const std::string& prefix, const std::string& name);

}  // namespace navbox::sim
