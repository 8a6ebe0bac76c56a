// One IMU sample as a driver delivers it: the measured angular rate and
// specific force in the sensor (body) frame, noise and biases included, in SI
// units, stamped with the shared monotonic time base.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace navbox::hal {

struct ImuSample {
  std::int64_t t_ns = 0;
  Eigen::Vector3d omega_body_radps = Eigen::Vector3d::Zero();  ///< angular rate of B w.r.t. E, in B
  Eigen::Vector3d f_body_mps2 = Eigen::Vector3d::Zero();       ///< specific force, in B
};

}  // namespace navbox::hal
