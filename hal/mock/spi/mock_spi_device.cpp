#include "hal/mock/spi/mock_spi_device.hpp"

#include <algorithm>

namespace navbox::mock {

hal::Status MockSpiDevice::configure(const hal::SpiConfig& config) {
  return chip_ ? chip_->configure(config) : hal::Status::success();
}

hal::Status MockSpiDevice::transfer(std::span<const hal::SpiSegment> segments) {
  if (segments.size() > kMaxSegments) return hal::Status::failure(hal::Errc::kInvalidArgument, "mock SPI transfer: too many segments");
  if (chip_) return chip_->transfer(segments);
  for (const hal::SpiSegment& s : segments) std::fill(s.rx.begin(), s.rx.end(), std::uint8_t{0xFF});
  return hal::Status::success();
}

}  // namespace navbox::mock
