// The filter's IMU noise (error_model.hpp) from an IMU part's noise figures
// (drivers/imu_noise.hpp): the filter models the part it is fed by.
#pragma once

#include "drivers/imu_noise.hpp"
#include "rt_core/estimation/error_model.hpp"

namespace navbox::estimation {

inline ImuNoiseDensities imu_noise_densities(const drivers::ImuNoise& n) {
  ImuNoiseDensities d;
  d.accel_mps2_per_rthz = n.accel_noise_density_mps2_per_rthz;
  d.gyro_radps_per_rthz = n.gyro_noise_density_radps_per_rthz;
  d.accel_bias_mps3_per_rthz = n.accel_bias_rw_mps2_per_rts;
  d.gyro_bias_radps2_per_rthz = n.gyro_bias_rw_radps_per_rts;
  return d;
}

}  // namespace navbox::estimation
