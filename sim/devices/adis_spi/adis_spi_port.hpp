// The SPI pins both simulated ADIS IMUs share (ADIS16407, ADIS16470): 16-bit
// frames as MSB-first byte pairs, the chip's answer fixed when a frame
// starts, tSTALL between frames outside a burst (a frame that comes sooner
// finds the chip busy: it shifts out its previous output again and loses the
// command), a one-bit shift when sampled on the wrong edge (SPI mode != 3 or
// SCLK above the chip's limit), a framing error when chip select rises inside
// a word, and what MISO shows without a chip or with a broken wire. The
// register map and its timing rules stay with each chip (AdisFrameChip).
#pragma once

#include <cstdint>
#include <span>

#include "hal/interfaces/spi_device.hpp"

namespace navbox::sim {

/// What the pins saw; the chips' counters extend it.
struct AdisSpiCounters {
  std::uint64_t transfers = 0;
  std::uint64_t frames = 0;                ///< complete 16-bit words clocked
  std::uint64_t stall_violations = 0;      ///< a word came sooner than tSTALL after the previous one
  std::uint64_t sclk_violations = 0;       ///< SCLK above the limit of the mode in use
  std::uint64_t mode_violations = 0;       ///< transfers with SPI mode != 3
  std::uint64_t framing_errors = 0;        ///< chip select released in the middle of a word
  std::uint64_t rejected_transfers = 0;    ///< malformed segment lists (not clocked at all)
  std::uint64_t frames_during_reset = 0;   ///< words clocked while the chip restarts
};

/// What drives MISO during a transfer.
enum class MisoDrive : std::uint8_t { kChip, kAllOnes, kAllZeros, kGarbage };

/// The chip behind the pins, frame by frame.
class AdisFrameChip {
 public:
  /// Chip select falls (the transfer starts): timed operations catch up, a burst ends.
  virtual void select() = 0;
  /// Chip select rises: a burst ends.
  virtual void deselect() = 0;
  [[nodiscard]] virtual bool in_burst() const = 0;
  /// The word the next frame shifts out.
  [[nodiscard]] virtual std::uint16_t response() const = 0;
  /// A complete frame with this DIN word.
  virtual void process_word(std::uint16_t din) = 0;
  [[nodiscard]] virtual std::uint32_t stall_us() const = 0;
  /// SCLK limit for a frame starting now (a burst may have its own).
  [[nodiscard]] virtual std::uint32_t sclk_limit_hz() const = 0;
  /// Restarting after a reset: frames are clocked, MISO stays low, nothing is processed.
  [[nodiscard]] virtual bool restarting() const = 0;
  [[nodiscard]] virtual MisoDrive miso_drive() const = 0;
  /// Chip select rose inside a word (the chip's SPI error flag).
  virtual void framing_error() = 0;

 protected:
  ~AdisFrameChip() = default;
};

class AdisSpiPort {
 public:
  /// garbage_seed: of MisoDrive::kGarbage; counters: the chip's, kept up to date.
  AdisSpiPort(std::uint64_t garbage_seed, AdisSpiCounters& counters)
      : prng_state_(garbage_seed | 1u), counters_(counters) {}

  /// Mode 0..3, speed > 0 and 8 bits per word (MSB-first bytes).
  hal::Status configure(const hal::SpiConfig& config);
  /// Clocks the segments through the chip. Does not allocate.
  hal::Status transfer(std::span<const hal::SpiSegment> segments, AdisFrameChip& chip);

 private:
  std::uint8_t miso_byte(std::uint8_t chip_byte, MisoDrive drive);

  hal::SpiConfig spi_{};
  bool configured_ = false;
  std::uint16_t last_dout_ = 0;           // the chip's output in the last frame
  std::uint16_t previous_wire_word_ = 0;  // for the one-bit shift of a wrong mode/SCLK
  std::uint64_t prng_state_;
  AdisSpiCounters& counters_;
};

}  // namespace navbox::sim
