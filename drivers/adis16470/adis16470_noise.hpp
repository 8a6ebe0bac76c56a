// The ADIS16470's noise from its data sheet (Analog Devices, Rev. C), as densities
// (drivers/imu_noise.hpp). The filter of a board with this part models it;
// the simulated ADIS16470 of pc-sim produces it.
#pragma once

#include "drivers/imu_noise.hpp"

namespace navbox::drivers {

[[nodiscard]] ImuNoise adis16470_noise();

}  // namespace navbox::drivers
