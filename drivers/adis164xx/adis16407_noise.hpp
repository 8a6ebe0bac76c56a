// The ADIS16407's noise from its data sheet (Analog Devices, Rev. A, 2011), as densities
// (drivers/imu_noise.hpp). The filter of a board with this part models it;
// the simulated ADIS16407 of pc-sim produces it.
#pragma once

#include "drivers/imu_noise.hpp"

namespace navbox::drivers {

[[nodiscard]] ImuNoise adis16407_noise();

}  // namespace navbox::drivers
