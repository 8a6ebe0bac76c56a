// Start-up alignment on a real board: the vehicle stands still for one
// second; roll and pitch come from the mean specific force (it is -g in the
// body frame), the gyro bias from the mean angular rate, yaw is zero (the
// navigation frame of the LR-INS starts at the take-off pose: yaw is
// unobservable and local). Runs before the RT threads, reading the IMU with
// the real driver.
#pragma once

#include "drivers/imu_driver.hpp"
#include "hal/interfaces/clock.hpp"
#include "rt_core/estimation/lr_ins.hpp"

namespace navbox::app {

struct StaticAlignment {
  estimation::DirectState<double> x0{};
  estimation::InitialSigmas sigmas{};
  std::int64_t t_ns = 0;  ///< time of the last sample used
  int samples = 0;
};

/// Mean of the IMU at rest → initial state. kMalformed if the vehicle moved
/// (specific-force spread above 0.5 m/s² or its norm not within 1 m/s² of g)
/// or too few valid samples were read.
hal::Status align_at_rest(drivers::ImuDriver& imu, hal::Clock& clock, double sample_rate_hz, StaticAlignment& out,
                          double duration_s = 1.0);

/// The pure part: roll and pitch of a body whose specific force is f_body at rest.
estimation::DirectState<double> level_state(const Eigen::Vector3d& mean_f_body_mps2,
                                            const Eigen::Vector3d& mean_omega_body_radps);

}  // namespace navbox::app
