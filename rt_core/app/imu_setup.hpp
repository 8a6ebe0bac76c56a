// navbox-rt's IMU at start-up: the driver of the board's [imu] model
// (drivers/adis164xx for the ADIS16407, drivers/adis16470), probed,
// self-tested and configured for the board's sample rate and data-ready line.
#pragma once

#include <memory>
#include <string>

#include "drivers/imu_driver.hpp"
#include "hal/board/board_config.hpp"
#include "hal/interfaces/clock.hpp"
#include "hal/interfaces/spi_device.hpp"

namespace navbox::app {

struct ImuStart {
  std::unique_ptr<drivers::ImuDriver> driver;  ///< nullptr when a step failed
  std::string error;                          ///< the failed step and the driver's words; empty on success
};

[[nodiscard]] ImuStart start_imu(const board::ImuConfig& imu, hal::SpiDevice& spi, hal::Clock& clock);

/// The driver's rejections that happened, in words: "stale 49, diagnostic 3",
/// or "none". Not RT (after the imu thread has stopped).
[[nodiscard]] std::string rejection_summary(const drivers::ImuDriver& imu);

}  // namespace navbox::app
