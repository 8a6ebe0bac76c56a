// Register access of the ADIS IMUs (ADIS16400/16405/16407 and ADIS16470 share
// it): 16-bit frames, a read's answer in the next frame, writes one byte per
// frame (0x80 | address, data; the upper byte at address + 1), and tSTALL
// after every frame. Member buffers: no allocation (the ADIS164xx driver
// reads DIAG_STAT through it on the RT path).
#pragma once

#include <array>
#include <cstdint>

#include "hal/interfaces/spi_device.hpp"

namespace navbox::drivers {

class AdisRegisterIo {
 public:
  AdisRegisterIo(hal::SpiDevice& spi, std::uint16_t stall_us) : spi_(spi), stall_us_(stall_us) {}

  void set_stall_us(std::uint16_t stall_us) { stall_us_ = stall_us; }
  [[nodiscard]] std::uint16_t stall_us() const { return stall_us_; }

  hal::Status read(std::uint8_t address, std::uint16_t& value);
  hal::Status write(std::uint8_t address, std::uint16_t value);  ///< two byte writes, low byte first
  hal::Status write_byte(std::uint8_t address, std::uint8_t value);

 private:
  hal::SpiDevice& spi_;
  std::uint16_t stall_us_;
  std::array<std::uint8_t, 4> tx_{};
  std::array<std::uint8_t, 2> rx_{};
};

}  // namespace navbox::drivers
