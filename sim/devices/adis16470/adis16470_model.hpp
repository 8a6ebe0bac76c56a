// Simulated ADIS16470 behind the SPI interface: the real driver
// (drivers/adis16470) talks to it through a mock SPI device exactly
// as to the chip. It implements the register map of
// adis16470_register_map.hpp, the 16-bit full-duplex protocol (a read's
// answer comes in the next frame; a write carries one byte per frame; read
// command 0x6800 starts a burst), the burst of DIAG_STAT, the six inertial
// words, TEMP_OUT, DATA_CNTR and the checksum, DIAG_STAT latching (clear on
// read, also by a burst), DEC_RATE, the bias registers, self test, software
// reset (193 ms without an answer), the 16 µs stall rule between 16-bit words
// outside a burst and the SCLK limits (2 MHz, 1 MHz in a burst); the framing
// itself is the pins both ADIS models share (adis_spi/adis_spi_port.hpp).
//
// The simulation side feeds it with set_measurement() at the output rate
// (2000 / (DEC_RATE + 1) SPS): values are quantized to the 32-bit
// OUT:LOW pairs and saturated at the 16-bit OUT range, DATA_CNTR counts, and
// a data-ready edge is counted and handed to the callback.
//
// Not modelled (documented, not faked): the Bartlett FIR of FILT_CTRL (stored
// and read back, samples are not filtered), the internal 2000 SPS averaging
// behind DEC_RATE, delta angles and velocities (read 0), the sync modes of
// MSC_CTRL[4:2] (stored; the clock stays internal) and TIME_STAMP, linear-g
// compensation and point of percussion alignment, flash memory, the timing
// between separate transfer() calls.
//
// Single-threaded: transfer() and the feeding calls come from one thread.
// transfer() does not allocate.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>

#include "hal/interfaces/clock.hpp"
#include "sim/devices/adis16470/adis16470_fault.hpp"
#include "sim/devices/adis_spi/adis_spi_port.hpp"
#include "sim/devices/adis_spi/fault_set.hpp"
#include "sim/devices/imu_chip/simulated_imu_chip.hpp"

namespace navbox::sim {

/// What the simulated chip saw on its pins (AdisSpiCounters) and in its
/// registers; tests read these.
struct Adis16470ModelCounters : AdisSpiCounters {
  std::uint64_t register_reads = 0;
  std::uint64_t register_writes = 0;  ///< byte writes
  std::uint64_t bursts = 0;
  std::uint64_t samples = 0;             ///< set_measurement calls that produced a sample
  std::uint64_t unmodelled_commands = 0;
};

class Adis16470Model final : public SimulatedImuChip, private AdisFrameChip {
 public:
  struct Options {
    std::uint16_t other_product_id = 0x405B;  ///< answered under kWrongProductId (ADIS16475)
    std::uint64_t garbage_seed = 0x16470;     ///< PRNG seed of kMisoGarbage
    /// Times the self test (14 ms) and the software reset (193 ms).
    /// nullptr: both complete at once.
    const hal::Clock* clock = nullptr;
    std::uint16_t serial_number = 0x0123;
  };

  /// Data-ready edge (the DR pin) and whether its active edge is rising.
  /// Plain function pointer and context: no allocation.
  using DataReadyCallback = void (*)(void* context, std::int64_t t_ns, bool rising);

  Adis16470Model();
  explicit Adis16470Model(const Options& options);

  // --- mock::SpiChip: the SPI pins -----------------------------------------
  hal::Status configure(const hal::SpiConfig& config) override;
  hal::Status transfer(std::span<const hal::SpiSegment> segments) override;

  // --- simulation side -------------------------------------------------------
  void set_measurement(std::int64_t t_ns, const Eigen::Vector3d& omega_body_radps,
                       const Eigen::Vector3d& f_body_mps2, double temperature_c) override;
  void set_pressure_mbar(double) override {}  ///< the ADIS16470 has no barometer

  void inject(Adis16470Fault fault) { faults_.inject(fault); }
  void clear(Adis16470Fault fault) { faults_.clear(fault); }
  void clear_faults() { faults_.clear_all(); }
  [[nodiscard]] bool active(Adis16470Fault fault) const { return faults_.active(fault); }

  [[nodiscard]] std::uint64_t data_ready_count() const { return data_ready_count_; }
  void set_data_ready_callback(DataReadyCallback callback, void* context);

  /// Output rate set by DEC_RATE [Hz] and its period [ns].
  [[nodiscard]] double sample_rate_hz() const;
  [[nodiscard]] std::int64_t sample_period_ns() const override;
  [[nodiscard]] bool self_test_running() const { return self_test_running_; }
  [[nodiscard]] bool resetting() const;

  /// Register contents as the chip holds them, without read side effects.
  [[nodiscard]] std::uint16_t peek(std::uint8_t address) const;
  [[nodiscard]] const Adis16470ModelCounters& counters() const { return counters_; }

 private:
  [[nodiscard]] std::uint16_t diag_stat() const;
  std::uint16_t read_register(std::uint8_t address);
  void write_byte(std::uint8_t address, std::uint8_t value);
  void on_glob_cmd(std::uint8_t command);
  void finish_timed_operations();
  void software_reset();
  void start_burst();
  [[nodiscard]] std::int64_t bias32(std::uint8_t low_address) const;

  // --- AdisFrameChip: the register side of the SPI pins --------------------
  void select() override;
  void deselect() override { in_burst_ = false; }
  [[nodiscard]] bool in_burst() const override { return in_burst_; }
  [[nodiscard]] std::uint16_t response() const override { return pending_response_; }
  void process_word(std::uint16_t din) override;
  [[nodiscard]] std::uint32_t stall_us() const override;
  [[nodiscard]] std::uint32_t sclk_limit_hz() const override;
  [[nodiscard]] bool restarting() const override { return resetting(); }
  [[nodiscard]] MisoDrive miso_drive() const override;
  void framing_error() override;

  Options options_;

  std::array<std::uint16_t, 64> regs_{};  // by address / 2: control, calibration, ids
  std::array<std::int32_t, 6> inertial32_{};  // X/Y/Z gyro, X/Y/Z accel: OUT << 16 | LOW
  std::int16_t temp_out_ = 0;
  std::uint16_t data_cntr_ = 0;
  std::uint16_t diag_latched_ = 0;
  FaultSet<Adis16470Fault> faults_;

  // SPI pipeline state (survives chip select, as on the chip).
  std::uint16_t pending_response_ = 0;
  bool in_burst_ = false;
  int burst_index_ = 0;
  std::array<std::uint16_t, 10> burst_{};  // the burst's words, fixed when it starts

  bool self_test_running_ = false;
  std::int64_t self_test_end_ns_ = 0;
  std::int64_t reset_end_ns_ = 0;  // 0: not restarting

  std::uint64_t data_ready_count_ = 0;
  DataReadyCallback data_ready_callback_ = nullptr;
  void* data_ready_context_ = nullptr;

  Adis16470ModelCounters counters_{};
  AdisSpiPort port_{options_.garbage_seed, counters_};
};

}  // namespace navbox::sim
