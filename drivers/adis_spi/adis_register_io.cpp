#include "drivers/adis_spi/adis_register_io.hpp"

namespace navbox::drivers {

hal::Status AdisRegisterIo::read(std::uint8_t address, std::uint16_t& value) {
  tx_ = {static_cast<std::uint8_t>(address & 0x7E), 0x00, 0x00, 0x00};
  const std::array<hal::SpiSegment, 2> segments{{
      {.tx = std::span<const std::uint8_t>(tx_.data(), 2), .rx = {}, .delay_after_us = stall_us_},
      {.tx = std::span<const std::uint8_t>(tx_.data() + 2, 2), .rx = rx_, .delay_after_us = stall_us_},
  }};
  const hal::Status s = spi_.transfer(segments);
  if (!s) return s;
  value = static_cast<std::uint16_t>((rx_[0] << 8) | rx_[1]);
  return s;
}

hal::Status AdisRegisterIo::write_byte(std::uint8_t address, std::uint8_t value) {
  tx_[0] = static_cast<std::uint8_t>(0x80 | (address & 0x7F));
  tx_[1] = value;
  const std::array<hal::SpiSegment, 1> segments{{
      {.tx = std::span<const std::uint8_t>(tx_.data(), 2), .rx = {}, .delay_after_us = stall_us_},
  }};
  return spi_.transfer(segments);
}

hal::Status AdisRegisterIo::write(std::uint8_t address, std::uint16_t value) {
  const auto even = static_cast<std::uint8_t>(address & 0x7E);
  tx_ = {static_cast<std::uint8_t>(0x80 | even), static_cast<std::uint8_t>(value & 0xFF),
         static_cast<std::uint8_t>(0x80 | (even + 1)), static_cast<std::uint8_t>(value >> 8)};
  const std::array<hal::SpiSegment, 2> segments{{
      {.tx = std::span<const std::uint8_t>(tx_.data(), 2), .rx = {}, .delay_after_us = stall_us_},
      {.tx = std::span<const std::uint8_t>(tx_.data() + 2, 2), .rx = {}, .delay_after_us = stall_us_},
  }};
  return spi_.transfer(segments);
}

}  // namespace navbox::drivers
