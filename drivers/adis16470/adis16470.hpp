// Driver of the ADIS16470 IMU, written only against hal::SpiDevice (and
// hal::Clock for the self-test wait). Start-up: probe() → self_test() →
// configure(); then read_sample() once per data-ready edge in the imu
// thread: ONE burst transfer into member buffers (DIAG_STAT, rates,
// accelerations, temperature, DATA_CNTR, checksum), scaling to SI and
// validation, no allocation, no exception, no lock. See README.md for the
// register subset, scale table, validation rules and timing.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "drivers/adis16470/adis16470_registers.hpp"
#include "drivers/adis_spi/adis_register_io.hpp"
#include "drivers/imu_driver.hpp"
#include "hal/interfaces/clock.hpp"
#include "hal/interfaces/spi_device.hpp"
#include "hal/interfaces/status.hpp"

namespace navbox::drivers {

struct Adis16470Config {
  /// Requested output rate [Hz]: the chip runs at the lowest rate >= this
  /// that DEC_RATE makes (2000 / (DEC_RATE + 1)), at most 2000 Hz.
  double sample_rate_hz = 1000.0;
  std::uint8_t filter_taps_log2 = 0;  ///< FILT_CTRL[2:0]: Bartlett FIR, 2^N taps per stage, 0..6
  bool data_ready_active_high = true;
  /// This many consecutive new samples with identical gyro and accelerometer
  /// words (all six) are rejected as stuck (>= 2).
  int stuck_identical_samples = 3;
};

enum class Adis16470ReadResult : std::uint8_t {
  kOk,
  kNotConfigured,   ///< read_sample() before a successful configure()
  kTransferFailed,  ///< the SPI transfer itself failed
  kNoResponse,      ///< every word 0x0000 or 0xFFFF: no chip answering
  kChecksum,        ///< the burst's checksum does not match its bytes: garbage on the bus
  kDiagnostic,      ///< DIAG_STAT nonzero (bits in Adis16470SampleInfo::diag_stat)
  kStale,           ///< DATA_CNTR unchanged: no new sample since the last read
  kSaturated,       ///< a gyro or accelerometer word at the 16-bit rail
  kOutOfRange,      ///< beyond the rated range (±2000 °/s, ±40 g)
  kStuck,           ///< identical to the previous samples: frozen output
};
[[nodiscard]] const char* describe(Adis16470ReadResult r);

/// Everything read_sample() learnt about one read, good or bad.
struct Adis16470SampleInfo {
  Adis16470ReadResult result = Adis16470ReadResult::kNotConfigured;
  std::uint16_t diag_stat = 0;
  std::uint16_t data_cntr = 0;
  std::uint32_t missed_samples = 0;  ///< DATA_CNTR steps skipped since the last new sample
  double temperature_c = 0.0;
  std::array<std::uint16_t, adis16470::kBurstWords> raw{};
};

struct Adis16470Counters {
  std::uint64_t reads = 0;
  std::uint64_t ok = 0;
  std::uint64_t not_configured = 0;
  std::uint64_t transfer_failed = 0;
  std::uint64_t no_response = 0;
  std::uint64_t checksum = 0;
  std::uint64_t diagnostic = 0;
  std::uint64_t stale = 0;
  std::uint64_t saturated = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t stuck = 0;
  std::uint64_t missed_samples = 0;  ///< samples the chip made that no read saw (DATA_CNTR gaps)
  std::array<std::uint64_t, 16> diag_bits{};  ///< per DIAG_STAT bit, over kDiagnostic reads

  [[nodiscard]] std::uint64_t rejected() const { return reads - ok; }
};

/// DIAG_STAT's set bits in words ("sensor failure, clock error"), into text.
void describe_adis16470_diag_stat(std::uint16_t diag_stat, std::span<char> text);

class Adis16470 final : public ImuDriver {
 public:
  /// device_name: for messages only (e.g. "/dev/spidev4.0").
  Adis16470(hal::SpiDevice& spi, hal::Clock& clock, const char* device_name = "the SPI device");

  /// Configures the SPI port (mode 3, 1 MHz) and checks PROD_ID.
  /// kNotFound: no chip (0x0000/0xFFFF); kUnsupported: another part.
  hal::Status probe();
  /// Sensor self test (GLOB_CMD[2]), waits for it, checks DIAG_STAT.
  hal::Status self_test();
  /// Writes DEC_RATE, FILT_CTRL and MSC_CTRL (internal clock, data-ready
  /// polarity) and reads them back.
  hal::Status configure(const Adis16470Config& config);

  /// One burst read, scaled to SI and validated. out is written only when
  /// the result is kOk (out.t_ns = t_ns). info is always written. RT-safe.
  Adis16470ReadResult read_sample(std::int64_t t_ns, hal::ImuSample& out, Adis16470SampleInfo& info);
  bool read_imu(std::int64_t t_ns, hal::ImuSample& out, double& pressure_mbar) override;
  [[nodiscard]] const char* part_name() const override { return probed_ ? "ADIS16470" : "IMU"; }
  std::size_t rejection_counts(std::span<ImuRejectionCount> out) const override;

  [[nodiscard]] const Adis16470Counters& counters() const { return counters_; }
  [[nodiscard]] double sample_rate_hz() const { return sample_rate_hz_; }
  [[nodiscard]] std::uint16_t serial_number() const { return serial_number_; }
  [[nodiscard]] std::uint16_t firmware_revision() const { return firmware_revision_; }
  /// The last start-up failure in words, with what to check. Empty if none.
  [[nodiscard]] const char* last_error() const { return last_error_.data(); }

  /// Register access for start-up and tools (not RT: the caller's thread).
  hal::Status read_register(std::uint8_t address, std::uint16_t& value);
  hal::Status write_register(std::uint8_t address, std::uint16_t value);
  hal::Status write_register_byte(std::uint8_t address, std::uint8_t value);

 private:
  [[gnu::format(printf, 3, 4)]] hal::Status fail(hal::Status status, const char* fmt, ...);
  Adis16470ReadResult reject(Adis16470ReadResult result, Adis16470SampleInfo& info);

  // The steps of read_sample() after the burst transfer, in its order
  // (RT-safe); each returns kOk or the result to reject with.
  /// The burst's words into info.raw: no response (all 0x0000/0xFFFF) or a
  /// wrong checksum.
  Adis16470ReadResult unpack_burst(Adis16470SampleInfo& info);
  /// DIAG_STAT, DATA_CNTR (stale or missed samples) and the temperature.
  Adis16470ReadResult check_status_words(Adis16470SampleInfo& info);
  /// Gyro and accelerometer words (v: gyro x, y, z, accel x, y, z in LSB):
  /// saturated, beyond the rated range, or stuck.
  Adis16470ReadResult check_inertial(const Adis16470SampleInfo& info,
                                     std::array<std::int32_t, 6>& v);

  hal::SpiDevice& spi_;
  hal::Clock& clock_;
  const char* device_name_;
  AdisRegisterIo regs_{spi_, adis16470::kStallUs};
  bool probed_ = false;
  bool configured_ = false;
  Adis16470Config config_{};
  double sample_rate_hz_ = 0.0;
  std::uint16_t serial_number_ = 0;
  std::uint16_t firmware_revision_ = 0;

  // Fixed transfer buffers (no allocation on the RT path).
  std::array<std::uint8_t, 2> burst_command_{adis16470::kGlobCmd, 0x00};
  std::array<std::uint8_t, 2 * adis16470::kBurstWords> burst_tx_{};
  std::array<std::uint8_t, 2 * adis16470::kBurstWords> burst_rx_{};

  bool have_data_cntr_ = false;
  std::uint16_t last_data_cntr_ = 0;
  std::array<std::uint16_t, 6> last_inertial_{};
  int identical_run_ = 0;

  Adis16470Counters counters_{};
  std::array<char, 256> last_error_{};
};

}  // namespace navbox::drivers
