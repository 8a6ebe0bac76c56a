// spidev: the spi_ioc_transfer array (lengths, buffers, delays, chip select
// semantics of the kernel), validation, and the device's error paths on
// nodes that are not spidev (this machine has no SPI controller).
#include <fcntl.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "hal/linux/spidev_device.hpp"
#include "hal/linux/spidev_transfer.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::hal::linux_port {
namespace {

TEST(HalLinuxSpidev, TransfersMapSegmentsOneToOne) {
  std::array<std::uint8_t, 2> cmd{0x56, 0x00};
  std::array<std::uint8_t, 2> rx0{};
  std::array<std::uint8_t, 4> rx1{};
  std::array<std::uint8_t, 3> tx2{1, 2, 3};
  const std::array<SpiSegment, 3> segs{SpiSegment{cmd, rx0, 9, true}, SpiSegment{{}, rx1, 0, false},
                                       SpiSegment{tx2, {}, 5, true}};
  SpiConfig cfg{.mode = 3, .speed_hz = 2'000'000, .bits_per_word = 8};
  std::array<spi_ioc_transfer, SpiDevice::kMaxSegments> out{};
  std::size_t n = 0;
  ASSERT_TRUE(build_spi_transfers(segs, cfg, out, n).ok());
  ASSERT_EQ(n, 3u);
  EXPECT_EQ(out[0].tx_buf, reinterpret_cast<std::uintptr_t>(cmd.data()));
  EXPECT_EQ(out[0].rx_buf, reinterpret_cast<std::uintptr_t>(rx0.data()));
  EXPECT_EQ(out[0].len, 2u);
  EXPECT_EQ(out[0].delay_usecs, 9);
  EXPECT_EQ(out[0].cs_change, 1) << "release between segments maps to cs_change";
  EXPECT_EQ(out[0].speed_hz, 2'000'000u);
  EXPECT_EQ(out[0].bits_per_word, 8);
  EXPECT_EQ(out[1].tx_buf, 0u) << "no tx: the kernel clocks out zeros";
  EXPECT_EQ(out[1].len, 4u);
  EXPECT_EQ(out[1].cs_change, 0);
  EXPECT_EQ(out[2].rx_buf, 0u);
  EXPECT_EQ(out[2].len, 3u);
  EXPECT_EQ(out[2].delay_usecs, 5);
  EXPECT_EQ(out[2].cs_change, 0)
      << "cs_change on the last transfer would keep CS asserted after the message";
}

TEST(HalLinuxSpidev, RejectsBadSegments) {
  std::array<spi_ioc_transfer, SpiDevice::kMaxSegments> out{};
  std::size_t n = 7;
  std::array<std::uint8_t, 2> a{};
  std::array<std::uint8_t, 3> b{};
  const SpiConfig cfg{};
  EXPECT_EQ(build_spi_transfers({}, cfg, out, n).code, Errc::kInvalidArgument);
  EXPECT_EQ(n, 0u);
  const std::array<SpiSegment, 1> mismatch{SpiSegment{a, b}};
  EXPECT_EQ(build_spi_transfers(mismatch, cfg, out, n).code, Errc::kInvalidArgument);
  const std::array<SpiSegment, 1> empty{SpiSegment{}};
  EXPECT_EQ(build_spi_transfers(empty, cfg, out, n).code, Errc::kInvalidArgument);
  std::array<SpiSegment, SpiDevice::kMaxSegments + 1> many{};
  for (auto& s : many) s.tx = a;
  EXPECT_EQ(build_spi_transfers(many, cfg, out, n).code, Errc::kInvalidArgument);
  EXPECT_TRUE(
      build_spi_transfers(std::span(many).first(SpiDevice::kMaxSegments), cfg, out, n).ok());
  EXPECT_EQ(n, SpiDevice::kMaxSegments);
}

TEST(HalLinuxSpidev, ValidatesConfig) {
  EXPECT_TRUE(validate_spi_config(SpiConfig{}).ok());
  EXPECT_EQ(validate_spi_config(SpiConfig{.mode = 4}).code, Errc::kInvalidArgument);
  EXPECT_EQ(validate_spi_config(SpiConfig{.speed_hz = 0}).code, Errc::kInvalidArgument);
  EXPECT_EQ(validate_spi_config(SpiConfig{.bits_per_word = 0}).code, Errc::kInvalidArgument);
  EXPECT_EQ(validate_spi_config(SpiConfig{.bits_per_word = 33}).code, Errc::kInvalidArgument);
}

TEST(HalLinuxSpidev, MissingNodeIsNotFoundWithAHint) {
  SpidevDevice dev;
  const Status s = dev.open("/dev/spidev9.9-navbox-missing");
  EXPECT_EQ(s.code, Errc::kNotFound);
  EXPECT_NE(std::string_view(s.what).find("board file"), std::string_view::npos);
  EXPECT_FALSE(dev.is_open());
}

TEST(HalLinuxSpidev, ClosedDeviceRefusesEverything) {
  SpidevDevice dev;
  std::array<std::uint8_t, 2> a{};
  const std::array<SpiSegment, 1> seg{SpiSegment{a, {}}};
  EXPECT_EQ(dev.configure(SpiConfig{}).code, Errc::kClosed);
  EXPECT_EQ(dev.transfer(seg).code, Errc::kClosed);
}

TEST(HalLinuxSpidev, NonSpidevNodeIsUnsupportedAndTransferDoesNotAllocate) {
  SpidevDevice dev;
  ASSERT_TRUE(dev.open("/dev/null").ok());
  const Status c = dev.configure(SpiConfig{});
  EXPECT_EQ(c.code, Errc::kUnsupported);
  EXPECT_EQ(c.sys_errno, ENOTTY);
  std::array<std::uint8_t, 2> tx{1, 2};
  std::array<std::uint8_t, 2> rx{};
  const std::array<SpiSegment, 2> seg{SpiSegment{tx, rx, 3, true}, SpiSegment{tx, rx}};
  EXPECT_EQ(dev.transfer(seg).code, Errc::kClosed) << "not configured: no transfer";
  // A descriptor configured by its opener: the SPI_IOC_MESSAGE ioctl is issued
  // (and refused by /dev/null).
  dev.adopt_configured_fd(::open("/dev/null", O_RDWR | O_CLOEXEC), SpiConfig{});
  executive::AllocationScope scope;
  const Status t = dev.transfer(seg);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(t.code, Errc::kUnsupported);
  EXPECT_EQ(t.sys_errno, ENOTTY);
  EXPECT_EQ(dev.failed_transfers(), 1u);
}

}  // namespace
}  // namespace navbox::hal::linux_port
