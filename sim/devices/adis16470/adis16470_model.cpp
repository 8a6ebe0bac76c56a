// Simulated ADIS16470: register map, SPI protocol, sampling and faults.
#include "sim/devices/adis16470/adis16470_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/devices/adis16470/adis16470_register_map.hpp"

namespace navbox::sim {

namespace reg = adis16470;

namespace {

constexpr double kGravity_mps2 = 9.80665;
constexpr int kBurstDiag = 0, kBurstGyro = 1, kBurstAccel = 4, kBurstTemp = 7, kBurstCntr = 8,
              kBurstChecksum = 9;

/// value / per_lsb as a 32-bit OUT:LOW pair (OUT in units of per_lsb),
/// saturated at the 16-bit OUT range.
std::int32_t quantize32(double value, double per_lsb) {
  constexpr double lo = -2147483648.0, hi = 2147483647.0;
  if (!std::isfinite(value)) return value > 0 ? INT32_MAX : INT32_MIN;
  const double q = std::round(value / per_lsb * 65536.0);
  if (q <= lo) return INT32_MIN;
  if (q >= hi) return INT32_MAX;
  return static_cast<std::int32_t>(q);
}

constexpr std::uint16_t bit(int b) { return static_cast<std::uint16_t>(1u << b); }
std::uint16_t high_word(std::int32_t v) { return static_cast<std::uint16_t>(static_cast<std::uint32_t>(v) >> 16); }
std::uint16_t low_word(std::int32_t v) { return static_cast<std::uint16_t>(static_cast<std::uint32_t>(v) & 0xFFFF); }

}  // namespace

Adis16470Model::Adis16470Model() : Adis16470Model(Options{}) {}

Adis16470Model::Adis16470Model(const Options& options)
    : options_(options) {
  regs_[reg::kFirmRev / 2] = 0x0104;  // firmware 1.04 (BCD)
  regs_[reg::kFirmDm / 2] = 0x0915;
  regs_[reg::kFirmY / 2] = 0x2017;
  regs_[reg::kRangMdl / 2] = 0x000F;  // ±2000 °/s
  regs_[reg::kSerialNum / 2] = options.serial_number;
  software_reset();
  reset_end_ns_ = 0;  // powered up and ready
  temp_out_ = 250;    // 25 °C
}

// --- faults, data ready, rates ---------------------------------------------

void Adis16470Model::set_data_ready_callback(DataReadyCallback callback, void* context) {
  data_ready_callback_ = callback;
  data_ready_context_ = context;
}

double Adis16470Model::sample_rate_hz() const {
  return reg::kInternalRateHz / static_cast<double>(regs_[reg::kDecRate / 2] + 1);
}

std::int64_t Adis16470Model::sample_period_ns() const {
  return static_cast<std::int64_t>(std::llround(1e9 / sample_rate_hz()));
}

bool Adis16470Model::resetting() const {
  return reset_end_ns_ != 0 && (options_.clock == nullptr || options_.clock->now_ns() < reset_end_ns_);
}

std::int64_t Adis16470Model::bias32(std::uint8_t low_address) const {
  const auto lo = static_cast<std::uint32_t>(regs_[low_address / 2]);
  const auto hi = static_cast<std::uint32_t>(regs_[(low_address + 2) / 2]);
  return static_cast<std::int32_t>((hi << 16) | lo);
}

// --- sampling ---------------------------------------------------------------

void Adis16470Model::set_measurement(std::int64_t t_ns, const Eigen::Vector3d& omega_body_radps,
                                     const Eigen::Vector3d& f_body_mps2, double temperature_c) {
  finish_timed_operations();
  if (active(Adis16470Fault::kStaleData) || resetting()) return;  // not sampling
  ++counters_.samples;
  ++data_cntr_;
  if (!active(Adis16470Fault::kStuckAtValue)) {
    // OUT:LOW spans exactly the 32-bit range: saturating there saturates OUT
    // at its 16-bit rails (the model measures up to them, beyond the rated range).
    const auto clamp32 = [](std::int64_t v) {
      return static_cast<std::int32_t>(std::clamp<std::int64_t>(v, INT32_MIN, INT32_MAX));
    };
    for (int axis = 0; axis < 3; ++axis) {
      const double dps = omega_body_radps[axis] * 180.0 / std::numbers::pi;
      const double g = f_body_mps2[axis] / kGravity_mps2;
      const auto a = static_cast<std::size_t>(axis);
      inertial32_[a] = clamp32(std::int64_t(quantize32(dps, reg::kGyroDpsPerLsb)) +
                               bias32(static_cast<std::uint8_t>(reg::kXgBiasLow + 4 * axis)));
      inertial32_[a + 3] = clamp32(std::int64_t(quantize32(g, reg::kAccelGPerLsb)) +
                                   bias32(static_cast<std::uint8_t>(reg::kXaBiasLow + 4 * axis)));
    }
    const double t = std::round(temperature_c / reg::kTempCPerLsb);
    temp_out_ = static_cast<std::int16_t>(std::clamp(t, -32768.0, 32767.0));
  }
  ++data_ready_count_;
  if (data_ready_callback_ != nullptr) {
    data_ready_callback_(data_ready_context_, t_ns,
                         (regs_[reg::kMscCtrl / 2] & reg::kMscDataReadyActiveHigh) != 0);
  }
}

// --- registers --------------------------------------------------------------

std::uint16_t Adis16470Model::diag_stat() const {
  std::uint16_t d = diag_latched_;
  if (active(Adis16470Fault::kSensorFailure)) d |= bit(reg::kDiagSensorFailure);
  if (active(Adis16470Fault::kDataPathOverrun)) d |= bit(reg::kDiagDataPathOverrun);
  if (active(Adis16470Fault::kClockError)) d |= bit(reg::kDiagClockError);
  if (active(Adis16470Fault::kSpiErrorFlag)) d |= bit(reg::kDiagSpiError);
  return d;
}

std::uint16_t Adis16470Model::peek(std::uint8_t address) const {
  address &= 0x7E;
  if (address == reg::kDiagStat) return diag_stat();
  if (address >= reg::kXGyroLow && address <= reg::kZAcclOut) {
    const std::int32_t v = inertial32_[static_cast<std::size_t>((address - reg::kXGyroLow) / 4)];
    return (address & 2) ? high_word(v) : low_word(v);
  }
  if (address == reg::kTempOut) return static_cast<std::uint16_t>(temp_out_);
  if (address == reg::kDataCntr) return data_cntr_;
  if (address == reg::kProdId) {
    return active(Adis16470Fault::kWrongProductId) ? options_.other_product_id : reg::kProductId16470;
  }
  if (address == reg::kGlobCmd || address == reg::kTimeStamp ||
      (address >= reg::kXDeltangLow && address <= reg::kZDeltvelOut)) {
    return 0;
  }
  return regs_[address / 2];
}

std::uint16_t Adis16470Model::read_register(std::uint8_t address) {
  ++counters_.register_reads;
  const std::uint16_t value = peek(address);
  if ((address & 0x7E) == reg::kDiagStat) diag_latched_ = 0;  // persistent conditions re-assert
  return value;
}

void Adis16470Model::write_byte(std::uint8_t address, std::uint8_t value) {
  ++counters_.register_writes;
  const std::uint8_t even = address & 0x7E;
  const bool high = (address & 1) != 0;
  if (even == reg::kGlobCmd) {
    if (!high) on_glob_cmd(value);
    return;
  }
  const bool calibration = even >= reg::kXgBiasLow && even <= reg::kZaBiasHigh;
  const bool control = even == reg::kFiltCtrl || even == reg::kMscCtrl || even == reg::kUpScale ||
                       even == reg::kDecRate || even == reg::kNullCnfg;
  const bool scratch = even >= reg::kUserScr1 && even <= reg::kUserScr3;
  if (!calibration && !control && !scratch) return;  // read-only registers ignore writes
  std::uint16_t& r = regs_[even / 2];
  r = high ? static_cast<std::uint16_t>((r & 0x00FF) | (value << 8))
           : static_cast<std::uint16_t>((r & 0xFF00) | value);
  if (even == reg::kFiltCtrl) r &= 0x0007;
  if (even == reg::kMscCtrl) r &= reg::kMscWritableMask;
  if (even == reg::kDecRate) r = std::min<std::uint16_t>(r, 1999);
}

void Adis16470Model::on_glob_cmd(std::uint8_t command) {
  if (command & reg::kGlobSoftwareReset) {
    software_reset();
    return;
  }
  if (command & reg::kGlobFactoryRestore) {
    for (std::uint8_t a = reg::kXgBiasLow; a <= reg::kZaBiasHigh; a += 2) regs_[a / 2] = 0;
  }
  if (command & reg::kGlobFlashUpdate) {
    if (++regs_[reg::kFlshCntLow / 2] == 0) ++regs_[reg::kFlshCntHigh / 2];
  }
  if (command & reg::kGlobSelfTest) {
    self_test_running_ = true;
    self_test_end_ns_ = options_.clock ? options_.clock->now_ns() + reg::kSelfTestNs : 0;
    finish_timed_operations();
  }
  if (command & reg::kGlobFlashTest) ++counters_.unmodelled_commands;
}

void Adis16470Model::finish_timed_operations() {
  const std::int64_t now = options_.clock ? options_.clock->now_ns() : INT64_MAX;
  if (self_test_running_ && now >= self_test_end_ns_) {
    self_test_running_ = false;
    if (active(Adis16470Fault::kSensorFailure)) diag_latched_ |= bit(reg::kDiagSensorFailure);
  }
  if (reset_end_ns_ != 0 && now >= reset_end_ns_) reset_end_ns_ = 0;
}

void Adis16470Model::software_reset() {
  regs_[reg::kMscCtrl / 2] = reg::kMscCtrlDefault;
  regs_[reg::kDecRate / 2] = reg::kDecRateDefault;
  regs_[reg::kFiltCtrl / 2] = reg::kFiltCtrlDefault;
  regs_[reg::kUpScale / 2] = reg::kUpScaleDefault;
  regs_[reg::kNullCnfg / 2] = reg::kNullCnfgDefault;
  diag_latched_ = 0;
  data_cntr_ = 0;
  self_test_running_ = false;
  in_burst_ = false;
  pending_response_ = 0;
  reset_end_ns_ = options_.clock ? options_.clock->now_ns() + reg::kSoftwareResetNs : 1;
  finish_timed_operations();
}

// --- SPI ------------------------------------------------------------------

hal::Status Adis16470Model::configure(const hal::SpiConfig& config) { return port_.configure(config); }

hal::Status Adis16470Model::transfer(std::span<const hal::SpiSegment> segments) {
  return port_.transfer(segments, *this);
}

void Adis16470Model::select() {
  finish_timed_operations();
  in_burst_ = false;  // chip select falls: a new sequence
}

std::uint32_t Adis16470Model::stall_us() const { return reg::kStallUs; }

std::uint32_t Adis16470Model::sclk_limit_hz() const { return in_burst_ ? reg::kSclkMaxBurstHz : reg::kSclkMaxHz; }

MisoDrive Adis16470Model::miso_drive() const {
  if (active(Adis16470Fault::kAbsentAllOnes)) return MisoDrive::kAllOnes;
  if (active(Adis16470Fault::kAbsentAllZeros)) return MisoDrive::kAllZeros;
  if (active(Adis16470Fault::kMisoGarbage)) return MisoDrive::kGarbage;
  return MisoDrive::kChip;
}

void Adis16470Model::framing_error() { diag_latched_ |= bit(reg::kDiagSpiError); }

void Adis16470Model::start_burst() {
  ++counters_.bursts;
  burst_[kBurstDiag] = diag_stat();
  diag_latched_ = 0;  // a burst reads DIAG_STAT: it clears as a register read does
  for (int i = 0; i < 3; ++i) {
    burst_[static_cast<std::size_t>(kBurstGyro + i)] = high_word(inertial32_[static_cast<std::size_t>(i)]);
    burst_[static_cast<std::size_t>(kBurstAccel + i)] = high_word(inertial32_[static_cast<std::size_t>(i + 3)]);
  }
  burst_[kBurstTemp] = static_cast<std::uint16_t>(temp_out_);
  burst_[kBurstCntr] = data_cntr_;
  std::uint16_t sum = 0;
  for (int i = 0; i < kBurstChecksum; ++i) {
    const std::uint16_t w = burst_[static_cast<std::size_t>(i)];
    sum = static_cast<std::uint16_t>(sum + (w >> 8) + (w & 0xFF));
  }
  burst_[kBurstChecksum] = sum;
  if (active(Adis16470Fault::kBitFlip)) burst_[kBurstAccel] ^= 0x0010;  // after the checksum: on the wire
  in_burst_ = true;
  burst_index_ = 0;
}

void Adis16470Model::process_word(std::uint16_t din) {
  if (in_burst_) {  // DIN is ignored until chip select rises
    pending_response_ = burst_index_ < reg::kBurstWords ? burst_[static_cast<std::size_t>(burst_index_)] : 0;
    ++burst_index_;
    return;
  }
  const auto address = static_cast<std::uint8_t>((din >> 8) & 0x7F);
  if (din & 0x8000) {
    write_byte(address, static_cast<std::uint8_t>(din & 0xFF));
    pending_response_ = 0;  // undefined after a write; the model answers zero
    return;
  }
  if ((address & 0x7E) == reg::kGlobCmd) {
    start_burst();
    pending_response_ = burst_[0];
    burst_index_ = 1;
    return;
  }
  pending_response_ = read_register(address);
}

}  // namespace navbox::sim
