#include "drivers/adis16470/adis16470_noise.hpp"

#include <cmath>

namespace navbox::drivers {

using namespace datasheet_units;

ImuNoise adis16470_noise() {
  // ADIS16470 data sheet (Analog Devices, Rev. C), typical values:
  //   gyro  angle random walk        0.34 °/√h
  //   gyro  in-run bias stability    8 °/h
  //   accel velocity random walk     0.037 m/s/√h
  //   accel in-run bias stability    13 µg
  // Converted as for the ADIS16407 (drivers/adis164xx/adis16407_noise.cpp: the random-walk figures as white
  // noise, the bias stability reached over ~100 s as the bias random walk):
  //   ARW 0.34 °/√h    → 0.34 · (π/180) / 60 = 9.890e-5 rad/s/√Hz
  //   VRW 0.037 m/s/√h → 0.037 / 60          = 6.167e-4 m/s²/√Hz
  //   gyro  8 °/h = 3.879e-5 rad/s  → 3.879e-6 rad/s/√s
  //   accel 13 µg = 1.275e-4 m/s²   → 1.275e-5 m/s²/√s
  //   initial bias (modelling assumption, as for the ADIS16407): gyro 0.002 °/s, what 10 s
  //   of standstill averaging leaves with this ARW (9.89e-5 / √10 = 3.1e-5
  //   rad/s = 0.0018 °/s); accel 2 mg, the levelling-limited residual.
  ImuNoise n;
  n.gyro_noise_density_radps_per_rthz = 0.34 * kDegToRad / kSqrtSecondsPerHour;
  n.accel_noise_density_mps2_per_rthz = 0.037 / kSqrtSecondsPerHour;
  n.gyro_bias_rw_radps_per_rts = 8.0 / 3600.0 * kDegToRad / std::sqrt(100.0);
  n.accel_bias_rw_mps2_per_rts = 13e-6 * kStandardGravity_mps2 / std::sqrt(100.0);
  n.gyro_bias_init_sigma_radps = 0.002 * kDegToRad;
  n.accel_bias_init_sigma_mps2 = 2e-3 * kStandardGravity_mps2;
  return n;
}

}  // namespace navbox::drivers
