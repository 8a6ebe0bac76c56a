// Simulated ADIS16407 behind the SPI interface: the real driver talks to it
// through a mock SPI device exactly as to the chip (ArduPilot SITL
// style). It implements the register map of adis16407_register_map.hpp, the
// 16-bit full-duplex protocol (a read's answer comes in the next frame; a
// write carries one byte per frame; read command 0x4200 starts a burst of the
// 14 output registers), the ND/EA flags, DIAG_STAT latching (clear on read),
// self test, software reset, the stall-time rule between 16-bit words and
// the SCLK limits (2 MHz, 1 MHz in burst, 300 kHz in low-power mode); the
// framing itself is the pins both ADIS models share (adis_spi/adis_spi_port.hpp).
//
// The simulation side feeds it with set_measurement(): values are quantized
// and saturated to the 14-bit registers, ND is set, a data-ready edge is
// counted and handed to the callback. The ADIS16407 has no checksum on its
// burst (later parts such as the ADIS16470 do), so the driver cannot verify
// one and the model sends none.
//
// Not modelled (documented, not faked): the Bartlett FIR of SENS_AVG (the
// setting is stored and read back, samples are not filtered), alarms,
// auto-null, sleep, AUX_DAC, the timing between separate transfer() calls
// (only gaps inside one transaction are known to the model).
//
// Single-threaded: transfer() and the feeding calls come from one thread
// (the lock-step simulation), as in SITL. transfer() does not allocate.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>

#include "hal/interfaces/clock.hpp"
#include "hal/interfaces/spi_device.hpp"
#include "sim/devices/adis16407/adis16407_fault.hpp"
#include "sim/devices/adis_spi/adis_spi_port.hpp"
#include "sim/devices/adis_spi/fault_set.hpp"
#include "sim/devices/imu_chip/simulated_imu_chip.hpp"

namespace navbox::sim {

/// What the simulated chip saw on its pins (AdisSpiCounters) and in its
/// registers; tests read these.
struct Adis16407ModelCounters : AdisSpiCounters {
  std::uint64_t register_reads = 0;
  std::uint64_t register_writes = 0;  ///< byte writes
  std::uint64_t bursts = 0;
  std::uint64_t samples = 0;             ///< set_measurement calls that produced a sample
  std::uint64_t unmodelled_commands = 0;
};

class Adis16407Model final : public SimulatedImuChip, private AdisFrameChip {
 public:
  struct Options {
    std::uint16_t other_product_id = 0x4040;  ///< answered under kWrongProductId (ADIS16448)
    std::uint64_t garbage_seed = 0x16407;     ///< PRNG seed of kMisoGarbage
    /// Times the self test (12 ms). nullptr: the self test completes at once.
    const hal::Clock* clock = nullptr;
    double supply_v = 5.0;
  };

  /// Data-ready edge: the line (1 = DIO1, 2 = DIO2) and whether the active
  /// edge is rising. Plain function pointer and context: no allocation.
  using DataReadyCallback = void (*)(void* context, std::int64_t t_ns, std::uint8_t dio,
                                     bool rising);

  Adis16407Model();
  explicit Adis16407Model(const Options& options);

  // --- mock::SpiChip: the SPI pins -----------------------------------------
  hal::Status configure(const hal::SpiConfig& config) override;
  hal::Status transfer(std::span<const hal::SpiSegment> segments) override;

  // --- simulation side -------------------------------------------------------
  /// A new internal sample at t_ns: angular rate [rad/s] and specific force
  /// [m/s²] in the sensor (body) frame, temperature [°C]. Quantized and
  /// saturated as the chip does; ND set on every output register; overrange
  /// latched in DIAG_STAT when beyond the rated range (±75/150/300 °/s by
  /// SENS_AVG, ±18 g).
  void set_measurement(std::int64_t t_ns, const Eigen::Vector3d& omega_body_radps,
                       const Eigen::Vector3d& f_body_mps2, double temperature_c) override;
  void set_magnetic_field_gauss(const Eigen::Vector3d& b_body_gauss) {
    b_body_gauss_ = b_body_gauss;
  }
  void set_pressure_mbar(double p_mbar) override { pressure_mbar_ = p_mbar; }
  /// Supply voltage seen by the chip (SUPPLY_OUT and the DIAG_STAT supply bits).
  void set_supply_v(double v) { supply_v_ = v; }

  void inject(Adis16407Fault fault) { faults_.inject(fault); }
  void clear(Adis16407Fault fault) { faults_.clear(fault); }
  void clear_faults() { faults_.clear_all(); }
  [[nodiscard]] bool active(Adis16407Fault fault) const { return faults_.active(fault); }

  [[nodiscard]] std::uint64_t data_ready_count() const { return data_ready_count_; }
  void set_data_ready_callback(DataReadyCallback callback, void* context);

  /// Internal sample rate set by SMPL_PRD [Hz] and its period [ns]: the
  /// simulation calls set_measurement at this rate.
  [[nodiscard]] double sample_rate_hz() const;
  [[nodiscard]] std::int64_t sample_period_ns() const override;
  /// Low-power mode (SMPL_PRD >= 0x0A or time base 1): 75 µs stall, 300 kHz SCLK.
  [[nodiscard]] bool low_power_mode() const;
  [[nodiscard]] std::uint32_t required_stall_us() const;
  [[nodiscard]] bool self_test_running() const { return self_test_running_; }

  /// Register contents as the chip holds them, without read side effects
  /// (ND/EA included for output registers). For tests.
  [[nodiscard]] std::uint16_t peek(std::uint8_t address) const;
  [[nodiscard]] const Adis16407ModelCounters& counters() const { return counters_; }

 private:
  [[nodiscard]] std::uint16_t diag_stat() const;
  [[nodiscard]] std::uint16_t output_word(int index) const;
  std::uint16_t read_register(std::uint8_t address);
  void write_byte(std::uint8_t address, std::uint8_t value);
  void on_glob_cmd(std::uint8_t command);
  void start_self_test();
  void finish_self_test_if_due();
  void finish_self_test();
  void software_reset();
  [[nodiscard]] double gyro_dps_per_lsb() const;

  // --- AdisFrameChip: the register side of the SPI pins --------------------
  void select() override;
  void deselect() override { in_burst_ = false; }
  [[nodiscard]] bool in_burst() const override { return in_burst_; }
  [[nodiscard]] std::uint16_t response() const override { return pending_response_; }
  void process_word(std::uint16_t din) override;
  [[nodiscard]] std::uint32_t stall_us() const override { return required_stall_us(); }
  [[nodiscard]] std::uint32_t sclk_limit_hz() const override;
  [[nodiscard]] bool restarting() const override { return false; }
  [[nodiscard]] MisoDrive miso_drive() const override;
  void framing_error() override;

  Options options_;

  std::array<std::uint16_t, 64> regs_{};    // by address / 2
  std::array<std::int32_t, 14> out_raw_{};  // output fields, no flags
  std::array<bool, 14> new_data_{};
  std::uint16_t diag_latched_ = 0;
  FaultSet<Adis16407Fault> faults_;

  // SPI pipeline state (survives chip select, as on the chip).
  std::uint16_t pending_response_ = 0;
  bool in_burst_ = false;
  int burst_index_ = 0;

  bool self_test_running_ = false;
  std::int64_t self_test_end_ns_ = 0;

  Eigen::Vector3d b_body_gauss_ = Eigen::Vector3d(0.2, 0.0, 0.4);
  double pressure_mbar_ = 1013.25;
  double supply_v_;

  std::uint64_t data_ready_count_ = 0;
  DataReadyCallback data_ready_callback_ = nullptr;
  void* data_ready_context_ = nullptr;

  Adis16407ModelCounters counters_{};
  AdisSpiPort port_{options_.garbage_seed, counters_};
};

}  // namespace navbox::sim
