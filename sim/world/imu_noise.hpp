// Noise parameters of the simulated IMU, as continuous-time densities
// (the model of drivers/imu_noise.hpp): a real part's data-sheet figures, or
// the noise of a paper's simulation.
#pragma once

#include "drivers/imu_noise.hpp"

namespace navbox::sim {

struct ImuNoise : drivers::ImuNoise {
  /// ADIS16407 (the thesis' IMU family; Paper 3 §5.1 "noise parameters
  /// available from the datasheet of our real IMU"). drivers/adis164xx/adis16407_noise.cpp.
  static ImuNoise adis16407();
  /// ADIS16470 (the rpi-cm4 board's IMU). drivers/adis16470/adis16470_noise.cpp.
  static ImuNoise adis16470();

  /// Paper 4 Table 1 (24 h simulation): per-sample std at 180 Hz converted to
  /// densities, with a small bias random walk. See imu_noise.cpp.
  static ImuNoise paper4_table1();

  /// No noise and no bias: the IMU reports the truth.
  static ImuNoise none() { return {}; }
};

}  // namespace navbox::sim
