// LR-INS options matching the simulated sensors: the filter uses the same
// noise parameters as the simulation (Paper 3 §5.1, Paper 4 §4.1).
#pragma once

#include "rt_core/estimation/imu_noise_densities.hpp"
#include "sim/world/imu_noise.hpp"

namespace navbox::sim {

inline estimation::ImuNoiseDensities filter_imu_noise(const ImuNoise& n) {
  return estimation::imu_noise_densities(n);
}

}  // namespace navbox::sim
