// The mock SPI port (ArduPilot SITL style): one chip select of a simulated SPI
// bus, as the driver's hal::SpiDevice. Every configure and transfer goes to
// the simulated chip attached through mock::SpiChip (sim/devices: the ADIS
// register maps), so the real driver runs against it unchanged. With no chip
// attached nothing drives MISO and its pull-up reads 0xFF, as on a board whose
// chip is missing.
#pragma once

#include <span>

#include "hal/interfaces/spi_device.hpp"

namespace navbox::mock {

/// A simulated chip behind a mock SPI device: what its pins see.
class SpiChip {
 public:
  virtual ~SpiChip() = default;
  virtual hal::Status configure(const hal::SpiConfig& config) = 0;
  virtual hal::Status transfer(std::span<const hal::SpiSegment> segments) = 0;
};

class MockSpiDevice final : public hal::SpiDevice {
 public:
  MockSpiDevice() = default;
  explicit MockSpiDevice(SpiChip& chip) : chip_(&chip) {}

  /// The chip on this chip select (nullptr: none).
  void attach(SpiChip* chip) { chip_ = chip; }

  hal::Status configure(const hal::SpiConfig& config) override;
  hal::Status transfer(std::span<const hal::SpiSegment> segments) override;

 private:
  SpiChip* chip_ = nullptr;
};

}  // namespace navbox::mock
