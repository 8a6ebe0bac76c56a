// A 6-D landmark of the Paper 4 world: a potential reference frame (PRF)
// with a true pose in N. Level (roll = pitch = 0) with a random yaw; its
// x axis is its "front" (the side a vehicle hovers on to look at it).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace navbox::sim {

struct Landmark {
  std::uint32_t id = 0;
  Eigen::Vector3d p_nav_prf_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_nav_prf = Eigen::Quaterniond::Identity();  ///< rotates PRF vectors into N
};

}  // namespace navbox::sim
