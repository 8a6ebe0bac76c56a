// What the simulated world needs of a simulated IMU chip (the ADIS16407 and
// the ADIS16470 models): the chip's SPI pins, attached to a mock SPI device
// for its driver, and its next internal sample.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "hal/mock/spi/mock_spi_device.hpp"

namespace navbox::sim {

class SimulatedImuChip : public mock::SpiChip {
 public:
  /// A new internal sample at t_ns: angular rate [rad/s] and specific force
  /// [m/s²] in the sensor (body) frame, temperature [°C], quantized and
  /// saturated as the part does.
  virtual void set_measurement(std::int64_t t_ns, const Eigen::Vector3d& omega_body_radps,
                               const Eigen::Vector3d& f_body_mps2, double temperature_c) = 0;
  /// The part's barometer; a part without one ignores it.
  virtual void set_pressure_mbar(double p_mbar) = 0;
  /// The output sample period the driver configured [ns].
  [[nodiscard]] virtual std::int64_t sample_period_ns() const = 0;
};

}  // namespace navbox::sim
