// Driver of the ADIS16400/16405/16407 IMUs, written only against
// hal::SpiDevice (and hal::Clock for the self-test wait). Start-up:
// probe() → self_test() → configure(); then read_sample() once per sample in
// the imu thread: ONE burst transfer into member buffers, scaling to SI and
// validation, no allocation, no exception, no lock. See README.md for the
// register subset, scale table, validation rules and timing.
#pragma once

#include <array>
#include <cstdint>

#include "drivers/adis164xx/adis164xx_part.hpp"
#include "drivers/adis_spi/adis_register_io.hpp"
#include "drivers/imu_driver.hpp"
#include "hal/interfaces/clock.hpp"
#include "hal/interfaces/spi_device.hpp"
#include "hal/interfaces/status.hpp"
#include "hal/interfaces/imu_sample.hpp"

namespace navbox::drivers {

struct Adis164xxConfig {
  /// Requested internal sample rate [Hz]; the chip runs at the lowest rate
  /// >= this that SMPL_PRD can make (1638.4/(N+1) or 52.85/(N+1) Hz), at
  /// most 1638.4 Hz. 819.2 is the factory default.
  double sample_rate_hz = 819.2;
  int gyro_range_dps = 300;           ///< 75, 150 or 300 (SENS_AVG[10:8])
  std::uint8_t filter_taps_log2 = 2;  ///< SENS_AVG[2:0]: Bartlett FIR of 2^N taps, 0..6
  std::uint8_t data_ready_dio = 1;    ///< 1 (DIO1) or 2 (DIO2); 0 turns data ready off
  bool data_ready_active_high = true;
  /// This many consecutive samples with identical gyro and accelerometer
  /// words (all six) are rejected as stuck (>= 2).
  int stuck_identical_samples = 3;
  double supply_min_v = 4.75;  ///< datasheet supply range
  double supply_max_v = 5.25;
};

enum class AdisReadResult : std::uint8_t {
  kOk,
  kNotConfigured,      ///< read_sample() before a successful configure()
  kTransferFailed,     ///< the SPI transfer itself failed
  kNoResponse,         ///< every word 0x0000 or 0xFFFF: no chip answering
  kInconsistentFlags,  ///< ND/EA differ between words, or EA set with DIAG_STAT clear: garbage
  kDiagnostic,         ///< EA set and DIAG_STAT nonzero (bits in AdisSampleInfo::diag_stat)
  kStale,              ///< ND = 0: no new sample since the last read
  kSupplyOutOfRange,   ///< SUPPLY_OUT outside the datasheet range
  kSaturated,          ///< a gyro or accelerometer word at the 14-bit rail
  kOutOfRange,         ///< beyond the rated range (±75/150/300 °/s, ±18 g)
  kStuck,              ///< identical to the previous samples: frozen output
};
[[nodiscard]] const char* describe(AdisReadResult r);

/// Everything read_sample() learnt about one read, good or bad.
struct AdisSampleInfo {
  AdisReadResult result = AdisReadResult::kNotConfigured;
  std::uint16_t diag_stat = 0;  ///< read only when EA was set
  bool new_data = false;
  double supply_v = 0.0;
  double temperature_c = 0.0;
  Eigen::Vector3d b_body_gauss = Eigen::Vector3d::Zero();
  double pressure_mbar = 0.0;  ///< ADIS16407 only (BARO_OUT, BARO_OUTL), else 0
  std::array<std::uint16_t, kAdisMaxBurstWords> raw{};
  int raw_words = 0;
};

struct AdisCounters {
  std::uint64_t reads = 0;
  std::uint64_t ok = 0;
  std::uint64_t not_configured = 0;
  std::uint64_t transfer_failed = 0;
  std::uint64_t no_response = 0;
  std::uint64_t inconsistent_flags = 0;
  std::uint64_t diagnostic = 0;
  std::uint64_t stale = 0;
  std::uint64_t supply_out_of_range = 0;
  std::uint64_t saturated = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t stuck = 0;
  std::array<std::uint64_t, 16> diag_bits{};  ///< per DIAG_STAT bit, over kDiagnostic reads

  [[nodiscard]] std::uint64_t rejected() const { return reads - ok; }
};

class Adis164xx final : public ImuDriver {
 public:
  /// device_name: for messages only (e.g. "/dev/spidev1.0").
  Adis164xx(hal::SpiDevice& spi, hal::Clock& clock, const char* device_name = "the SPI device");

  /// Configures the SPI port (mode 3), reads PRODUCT_ID and selects the part.
  /// kNotFound: no chip (0x0000/0xFFFF); kUnsupported: another part.
  hal::Status probe();
  /// Internal self test (MSC_CTRL[10]), waits for it, checks DIAG_STAT.
  hal::Status self_test();
  /// Writes SMPL_PRD, SENS_AVG and MSC_CTRL, reads them back, and sets the
  /// SPI speed and stall time for the resulting mode.
  hal::Status configure(const Adis164xxConfig& config);

  /// One burst read, scaled to SI and validated. out is written only when
  /// the result is kOk (out.t_ns = t_ns: the data-ready edge or the imu
  /// thread's wake time). info is always written. RT-safe.
  AdisReadResult read_sample(std::int64_t t_ns, hal::ImuSample& out, AdisSampleInfo& info);
  bool read_imu(std::int64_t t_ns, hal::ImuSample& out, double& pressure_mbar) override;
  [[nodiscard]] const char* part_name() const override { return part_ ? part_->name : "IMU"; }
  std::size_t rejection_counts(std::span<ImuRejectionCount> out) const override;

  [[nodiscard]] const AdisCounters& counters() const { return counters_; }
  [[nodiscard]] const AdisPartInfo* part() const { return part_; }
  [[nodiscard]] double sample_rate_hz() const { return sample_rate_hz_; }
  [[nodiscard]] std::uint16_t stall_us() const { return regs_.stall_us(); }
  [[nodiscard]] std::uint32_t sclk_hz() const { return sclk_hz_; }
  /// The last start-up failure in words, with what to check. Empty if none.
  [[nodiscard]] const char* last_error() const { return last_error_.data(); }

  /// Register access for start-up and tools (not RT: the caller's thread).
  hal::Status read_register(std::uint8_t address, std::uint16_t& value);
  hal::Status write_register(std::uint8_t address, std::uint16_t value);
  hal::Status write_register_byte(std::uint8_t address, std::uint8_t value);

 private:
  hal::Status set_spi(std::uint32_t sclk_hz, std::uint16_t stall_us);
  [[gnu::format(printf, 3, 4)]] hal::Status fail(hal::Status status, const char* fmt, ...);
  AdisReadResult reject(AdisReadResult result, AdisSampleInfo& info);

  // The steps of configure(), in its order.
  /// Checks the configuration; its SMPL_PRD and SENS_AVG words.
  hal::Status check_config(const Adis164xxConfig& config, std::uint8_t& smpl, std::uint16_t& sens);
  /// Writes SENS_AVG, MSC_CTRL (data-ready line; `msc`: the word written)
  /// and SMPL_PRD, then the SPI speed and stall time of the resulting mode.
  hal::Status write_config(const Adis164xxConfig& config, std::uint8_t smpl, std::uint16_t sens,
                           std::uint16_t& msc);
  /// Reads the three registers back: kIo if they differ from what was written.
  hal::Status verify_config(std::uint8_t smpl, std::uint16_t sens, std::uint16_t msc);
  /// The sample rate and scale factors of the configuration; ready to read.
  void adopt_config(const Adis164xxConfig& config, std::uint8_t smpl);

  // The steps of read_sample(), in its order (RT-safe).
  /// The burst read: the command, then `words` words in one transfer.
  bool transfer_burst(int words);
  /// Unpacks the burst into info.raw and checks its ND/EA flags (DIAG_STAT
  /// read on an error alarm): kOk or the result to reject with.
  AdisReadResult check_burst_flags(AdisSampleInfo& info);
  /// Supply, temperature, magnetometer and pressure of the burst into info.
  void decode_auxiliary(AdisSampleInfo& info) const;
  /// Gyro and accelerometer words (v: gyro x, y, z, accel x, y, z in LSB):
  /// saturated, beyond the rated range, or stuck; else kOk.
  AdisReadResult check_inertial(const AdisSampleInfo& info, std::array<std::int32_t, 6>& v);

  hal::SpiDevice& spi_;
  hal::Clock& clock_;
  const char* device_name_;
  AdisRegisterIo regs_{spi_, kAdisStallLowPowerUs};
  const AdisPartInfo* part_ = nullptr;
  Adis164xxConfig config_{};
  bool configured_ = false;
  double sample_rate_hz_ = 0.0;
  std::uint32_t sclk_hz_ = kAdisSclkLowPowerHz;
  double gyro_radps_per_lsb_ = 0.0;
  double accel_mps2_per_lsb_ = kAdisAccelGPerLsb * kStandardGravity_mps2;
  std::int32_t gyro_rated_lsb_ = 6000;
  std::int32_t accel_rated_lsb_ = 5400;

  // Fixed transfer buffers (no allocation on the RT path).
  std::array<std::uint8_t, 2> burst_command_{};
  std::array<std::uint8_t, 2 * kAdisMaxBurstWords> burst_tx_{};
  std::array<std::uint8_t, 2 * kAdisMaxBurstWords> burst_rx_{};

  std::array<std::uint16_t, 6> last_inertial_{};
  int identical_run_ = 0;

  AdisCounters counters_{};
  std::array<char, 256> last_error_{};
};

}  // namespace navbox::drivers
