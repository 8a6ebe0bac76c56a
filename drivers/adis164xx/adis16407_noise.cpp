#include "drivers/adis164xx/adis16407_noise.hpp"

#include <cmath>

namespace navbox::drivers {

using namespace datasheet_units;

ImuNoise adis16407_noise() {
  // ADIS16407 data sheet (Analog Devices, Rev. A, 2011), typical values:
  //   gyro  angle random walk        2.0 °/√h
  //   gyro  in-run bias stability    0.007 °/s (1σ, Allan minimum)
  //   accel velocity random walk     0.2 m/s/√h
  //   accel in-run bias stability    0.2 mg (1σ)
  // The same sheet lists rate/accel "noise density" (~0.044-0.05 °/s/√Hz,
  // ~0.5 mg/√Hz) measured on the raw 330 Hz output; the white-noise level a
  // filter sees is the random-walk figure (Allan deviation at 1 s), used here.
  //
  // Conversions:
  //   ARW 2.0 °/√h   → 2.0 · (π/180) / 60      = 5.818e-4 rad/s/√Hz
  //   VRW 0.2 m/s/√h → 0.2 / 60                = 3.333e-3 m/s²/√Hz
  //   bias random-walk density = in-run bias stability / √(100 s)
  //   (modelling assumption: the bias wanders by about its stability figure
  //    over ~100 s, the correlation time scale of the Allan minimum)
  //     gyro  0.007 °/s = 1.2217e-4 rad/s → 1.2217e-5 rad/s/√s
  //     accel 0.2 mg    = 1.9613e-3 m/s²  → 1.9613e-4 m/s²/√s
  //   initial bias (modelling assumption, not a datasheet figure: residual
  //   after the start-up bias calibration at standstill; the raw initial bias
  //   error of the sheet is ±3 °/s, ±50 mg):
  //     gyro  0.01 °/s = 1.745e-4 rad/s: what 10 s of standstill averaging
  //           leaves with the ARW above (5.818e-4 / sqrt(10 s) = 1.84e-4)
  //     accel 2 mg = 1.961e-2 m/s²
  ImuNoise n;
  n.gyro_noise_density_radps_per_rthz = 2.0 * kDegToRad / kSqrtSecondsPerHour;
  n.accel_noise_density_mps2_per_rthz = 0.2 / kSqrtSecondsPerHour;
  n.gyro_bias_rw_radps_per_rts = 0.007 * kDegToRad / std::sqrt(100.0);
  n.accel_bias_rw_mps2_per_rts = 0.2e-3 * kStandardGravity_mps2 / std::sqrt(100.0);
  n.gyro_bias_init_sigma_radps = 0.01 * kDegToRad;
  n.accel_bias_init_sigma_mps2 = 2e-3 * kStandardGravity_mps2;
  return n;
}

}  // namespace navbox::drivers
