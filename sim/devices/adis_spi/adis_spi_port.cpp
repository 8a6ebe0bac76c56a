// AdisSpiPort: the SPI framing of the simulated ADIS IMUs (see adis_spi_port.hpp).
#include "sim/devices/adis_spi/adis_spi_port.hpp"

#include <algorithm>

namespace navbox::sim {

hal::Status AdisSpiPort::configure(const hal::SpiConfig& config) {
  if (config.mode > 3 || config.speed_hz == 0) {
    return hal::Status::failure(hal::Errc::kInvalidArgument, "ADIS mock: SPI mode must be 0..3 and speed > 0");
  }
  if (config.bits_per_word != 8) {
    return hal::Status::failure(hal::Errc::kUnsupported, "ADIS mock: bits_per_word must be 8 (MSB-first bytes)");
  }
  spi_ = config;
  configured_ = true;
  return hal::Status::success();
}

std::uint8_t AdisSpiPort::miso_byte(std::uint8_t chip_byte, MisoDrive drive) {
  switch (drive) {
    case MisoDrive::kChip:
      return chip_byte;
    case MisoDrive::kAllOnes:
      return 0xFF;
    case MisoDrive::kAllZeros:
      return 0x00;
    case MisoDrive::kGarbage:
      prng_state_ ^= prng_state_ << 13;  // xorshift64
      prng_state_ ^= prng_state_ >> 7;
      prng_state_ ^= prng_state_ << 17;
      return static_cast<std::uint8_t>(prng_state_ >> 24);
  }
  return chip_byte;
}

hal::Status AdisSpiPort::transfer(std::span<const hal::SpiSegment> segments, AdisFrameChip& chip) {
  ++counters_.transfers;
  if (!configured_) {
    ++counters_.rejected_transfers;
    return hal::Status::failure(hal::Errc::kClosed, "ADIS mock: transfer() before configure()");
  }
  if (segments.size() > hal::SpiDevice::kMaxSegments) {
    ++counters_.rejected_transfers;
    return hal::Status::failure(hal::Errc::kInvalidArgument, "ADIS mock: too many segments");
  }
  for (const hal::SpiSegment& s : segments) {
    if (!s.tx.empty() && !s.rx.empty() && s.tx.size() != s.rx.size()) {
      ++counters_.rejected_transfers;
      return hal::Status::failure(hal::Errc::kInvalidArgument, "ADIS mock: segment tx and rx sizes differ");
    }
  }
  chip.select();
  const MisoDrive drive = chip.miso_drive();
  const bool absent = drive == MisoDrive::kAllOnes || drive == MisoDrive::kAllZeros;
  const bool restarting = chip.restarting();
  const bool mode_bad = spi_.mode != 3;
  if (mode_bad) ++counters_.mode_violations;
  bool sclk_bad_seen = false;

  std::uint16_t din = 0, dout = 0;
  int bytes_in_word = 0;
  bool first = true, word_ignored = false;
  std::uint32_t gap_us = 0;

  auto end_partial_word = [&]() {
    if (bytes_in_word != 0) {
      ++counters_.framing_errors;
      chip.framing_error();
      bytes_in_word = 0;
      din = 0;
    }
  };

  for (const hal::SpiSegment& s : segments) {
    const std::size_t n = std::max(s.tx.size(), s.rx.size());
    for (std::size_t j = 0; j < n; ++j) {
      if (bytes_in_word == 0) {  // a frame starts: the chip's answer is fixed now
        const bool stalled = !first && !chip.in_burst() && gap_us < chip.stall_us();
        word_ignored = restarting || stalled;
        if (restarting) {
          ++counters_.frames_during_reset;
        } else if (stalled) {
          ++counters_.stall_violations;
        }
        dout = restarting ? 0 : stalled ? last_dout_ : chip.response();
        last_dout_ = dout;
        const bool sclk_bad = spi_.speed_hz > chip.sclk_limit_hz();
        if (sclk_bad && !sclk_bad_seen) {
          ++counters_.sclk_violations;
          sclk_bad_seen = true;
        }
        if (mode_bad || sclk_bad) {  // sampled on the wrong edge: shifted by one bit
          dout = static_cast<std::uint16_t>((dout >> 1) | ((previous_wire_word_ & 1u) << 15));
        }
        previous_wire_word_ = last_dout_;
      }
      const auto chip_byte = static_cast<std::uint8_t>(bytes_in_word == 0 ? dout >> 8 : dout & 0xFF);
      if (!s.rx.empty()) s.rx[j] = miso_byte(chip_byte, drive);
      din = static_cast<std::uint16_t>((din << 8) | (s.tx.empty() ? 0 : s.tx[j]));
      if (++bytes_in_word == 2) {
        ++counters_.frames;
        if (!absent && !word_ignored) chip.process_word(din);
        first = false;
        gap_us = 0;
        bytes_in_word = 0;
        din = 0;
      }
    }
    gap_us += s.delay_after_us;
    if (s.release_cs_after) {
      end_partial_word();
      chip.deselect();
    }
  }
  end_partial_word();
  chip.deselect();
  return hal::Status::success();
}

}  // namespace navbox::sim
