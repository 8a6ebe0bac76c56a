// Simulated ADIS16407: register map, SPI protocol, sampling and faults.
#include "sim/devices/adis16407/adis16407_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/devices/adis16407/adis16407_register_map.hpp"

namespace navbox::sim {

namespace reg = adis16407;

namespace {

constexpr double kGravity_mps2 = 9.80665;
constexpr double kAccelGPerLsb = 3.333e-3;
constexpr double kAccelRatedG = 18.0;
constexpr double kGyroOffDpsPerLsb = 0.0125;
constexpr double kMagnGaussPerLsb = 0.5e-3;
constexpr double kBaroFineMbarPerLsb = 0.08 / 256.0;
constexpr double kTempCPerLsb = 0.136;
constexpr double kSupplyVPerLsb = 2.418e-3;
constexpr double kSupplyMinV = 4.75;
constexpr double kSupplyMaxV = 5.25;
constexpr int kIndexSupply = 0, kIndexGyro = 1, kIndexAccel = 4, kIndexMagn = 7, kIndexBaro = 10,
              kIndexBaroLow = 11, kIndexTemp = 12, kIndexAux = 13;

std::int32_t quantize(double value, double per_lsb, std::int32_t lo, std::int32_t hi) {
  if (!std::isfinite(value)) return value > 0 ? hi : lo;
  const double q = std::round(value / per_lsb);
  if (q <= lo) return lo;
  if (q >= hi) return hi;
  return static_cast<std::int32_t>(q);
}

std::int32_t sign_extend(std::uint16_t value, int bits) {
  const std::uint32_t mask = (1u << bits) - 1u;
  const std::uint32_t v = value & mask;
  const std::uint32_t sign = 1u << (bits - 1);
  return static_cast<std::int32_t>(v ^ sign) - static_cast<std::int32_t>(sign);
}

constexpr std::uint16_t bit(int b) { return static_cast<std::uint16_t>(1u << b); }

}  // namespace

Adis16407Model::Adis16407Model() : Adis16407Model(Options{}) {}

Adis16407Model::Adis16407Model(const Options& options)
    : options_(options), supply_v_(options.supply_v) {
  regs_[reg::kXMagnHif / 2] = 0;
  for (std::uint8_t a = reg::kZMagnSif - 4; a <= reg::kZMagnSif; a += 2) regs_[a / 2] = 0x0800;
  software_reset();
  out_raw_[kIndexSupply] = quantize(supply_v_, kSupplyVPerLsb, 0, 4095);
}

// --- faults, data ready, rates ---------------------------------------------

void Adis16407Model::set_data_ready_callback(DataReadyCallback callback, void* context) {
  data_ready_callback_ = callback;
  data_ready_context_ = context;
}

double Adis16407Model::sample_rate_hz() const {
  const std::uint16_t smpl = regs_[reg::kSmplPrd / 2] & 0xFF;
  const double tb = (smpl & 0x80) ? reg::kTimeBase1_s : reg::kTimeBase0_s;
  return 1.0 / (tb * static_cast<double>((smpl & 0x7F) + 1));
}

std::int64_t Adis16407Model::sample_period_ns() const {
  return static_cast<std::int64_t>(std::llround(1e9 / sample_rate_hz()));
}

bool Adis16407Model::low_power_mode() const {
  const std::uint16_t smpl = regs_[reg::kSmplPrd / 2] & 0xFF;
  return (smpl & 0x80) != 0 || (smpl & 0x7F) >= 0x0A;
}

std::uint32_t Adis16407Model::required_stall_us() const {
  return low_power_mode() ? reg::kStallLowPowerUs : reg::kStallFastUs;
}

double Adis16407Model::gyro_dps_per_lsb() const {
  const std::uint16_t range = (regs_[reg::kSensAvg / 2] >> 8) & 0x7;
  if (range & 0x4) return 0.05;
  if (range & 0x2) return 0.025;
  if (range & 0x1) return 0.0125;
  return 0.05;
}

// --- sampling ---------------------------------------------------------------

void Adis16407Model::set_measurement(std::int64_t t_ns, const Eigen::Vector3d& omega_body_radps,
                                     const Eigen::Vector3d& f_body_mps2, double temperature_c) {
  if (active(Adis16407Fault::kStaleData)) return;  // the chip stopped sampling
  ++counters_.samples;
  if (!active(Adis16407Fault::kStuckAtValue)) {
    const double gyro_lsb = gyro_dps_per_lsb();
    const double gyro_rated_dps = gyro_lsb * 6000.0;  // ±300 °/s = 6000 LSB (datasheet Table 11)
    bool overrange = false;
    for (int axis = 0; axis < 3; ++axis) {
      const double off_dps =
          kGyroOffDpsPerLsb * sign_extend(regs_[(reg::kXGyroOff + 2 * axis) / 2], 12);
      const double dps = omega_body_radps[axis] * 180.0 / std::numbers::pi + off_dps;
      out_raw_[kIndexGyro + axis] = quantize(dps, gyro_lsb, -8192, 8191);
      overrange = overrange || !(std::abs(dps) <= gyro_rated_dps);

      const double off_g = kAccelGPerLsb * sign_extend(regs_[(reg::kXAcclOff + 2 * axis) / 2], 12);
      const double g = f_body_mps2[axis] / kGravity_mps2 + off_g;
      out_raw_[kIndexAccel + axis] = quantize(g, kAccelGPerLsb, -8192, 8191);
      overrange = overrange || !(std::abs(g) <= kAccelRatedG);

      out_raw_[kIndexMagn + axis] = quantize(b_body_gauss_[axis], kMagnGaussPerLsb, -8192, 8191);
    }
    if (overrange) diag_latched_ |= bit(reg::kDiagOverrange);
    const std::int32_t baro = quantize(pressure_mbar_, kBaroFineMbarPerLsb, 0, (1 << 22) - 1);
    out_raw_[kIndexBaro] = baro >> 8;
    out_raw_[kIndexBaroLow] = baro & 0xFF;
    out_raw_[kIndexTemp] = quantize(temperature_c - 25.0, kTempCPerLsb, -2048, 2047);
    out_raw_[kIndexSupply] = quantize(supply_v_, kSupplyVPerLsb, 0, 4095);
    out_raw_[kIndexAux] = 0;
  }
  new_data_.fill(true);

  const std::uint16_t msc = regs_[reg::kMscCtrl / 2];
  if (msc & reg::kMscDataReadyEnable) {
    ++data_ready_count_;
    if (data_ready_callback_ != nullptr) {
      const std::uint8_t dio = (msc & reg::kMscDataReadyDio2) ? 2 : 1;
      data_ready_callback_(data_ready_context_, t_ns, dio,
                           (msc & reg::kMscDataReadyActiveHigh) != 0);
    }
  }
}

// --- registers --------------------------------------------------------------

std::uint16_t Adis16407Model::diag_stat() const {
  std::uint16_t d = diag_latched_;
  if (supply_v_ < kSupplyMinV) d |= bit(reg::kDiagSupplyLow);
  if (supply_v_ > kSupplyMaxV) d |= bit(reg::kDiagSupplyHigh);
  if (active(Adis16407Fault::kSelfTestFailure)) {
    d |= bit(reg::kDiagSelfTest) | bit(reg::kDiagXGyroFail);
  }
  if (active(Adis16407Fault::kOverrange)) d |= bit(reg::kDiagOverrange);
  if (active(Adis16407Fault::kSpiErrorFlag)) d |= bit(reg::kDiagSpiFail);
  return d;
}

std::uint16_t Adis16407Model::output_word(int index) const {
  const std::int32_t raw = out_raw_[static_cast<std::size_t>(index)];
  std::uint16_t field = 0;
  switch (index) {
    case kIndexSupply:
    case kIndexTemp:
    case kIndexAux:
      field = static_cast<std::uint16_t>(raw) & 0x0FFF;
      break;
    case kIndexBaroLow:
      field = static_cast<std::uint16_t>(raw) & 0x00FF;
      break;
    default:
      field = static_cast<std::uint16_t>(raw) & 0x3FFF;
      break;
  }
  if (new_data_[static_cast<std::size_t>(index)]) field |= reg::kNewData;
  if (diag_stat() != 0) field |= reg::kErrorAlarm;
  return field;
}

std::uint16_t Adis16407Model::peek(std::uint8_t address) const {
  address &= 0x7E;
  if (address >= reg::kSupplyOut && address <= reg::kAuxAdc) return output_word(address / 2 - 1);
  if (address == reg::kDiagStat) return diag_stat();
  if (address == reg::kProdId) {
    return active(Adis16407Fault::kWrongProductId) ? options_.other_product_id
                                                  : reg::kProductId16407;
  }
  if (address == reg::kGlobCmd) return 0;
  return regs_[address / 2];
}

std::uint16_t Adis16407Model::read_register(std::uint8_t address) {
  ++counters_.register_reads;
  address &= 0x7E;
  const std::uint16_t value = peek(address);
  if (address >= reg::kSupplyOut && address <= reg::kAuxAdc) {
    new_data_[static_cast<std::size_t>(address / 2 - 1)] = false;
  } else if (address == reg::kDiagStat) {
    diag_latched_ = 0;  // flags clear on read; persistent conditions re-assert
  }
  return value;
}

void Adis16407Model::write_byte(std::uint8_t address, std::uint8_t value) {
  ++counters_.register_writes;
  const std::uint8_t even = address & 0x7E;
  const bool high = (address & 1) != 0;
  if (even == reg::kGlobCmd) {
    if (!high) on_glob_cmd(value);
    return;
  }
  const bool writable = even >= reg::kXGyroOff && even <= reg::kAuxDac && even != reg::kDiagStat;
  if (!writable) return;  // read-only registers ignore writes, as on the chip
  std::uint16_t& r = regs_[even / 2];
  r = high ? static_cast<std::uint16_t>((r & 0x00FF) | (value << 8))
           : static_cast<std::uint16_t>((r & 0xFF00) | value);
  if (even == reg::kMscCtrl && high) {
    if (r & reg::kMscMemoryTest) r &= static_cast<std::uint16_t>(~reg::kMscMemoryTest);
    if (r & reg::kMscInternalSelfTest) start_self_test();
  }
  if (even == reg::kSlpCnt && r != 0) {
    ++counters_.unmodelled_commands;  // sleep is not modelled
    r = 0;
  }
}

void Adis16407Model::on_glob_cmd(std::uint8_t command) {
  if (command & reg::kGlobSoftwareReset) {
    software_reset();
    return;
  }
  if (command & reg::kGlobFlashUpdate) ++regs_[reg::kFlashCnt / 2];
  if (command & reg::kGlobFactoryCalibration) {
    for (std::uint8_t a = reg::kXGyroOff; a < reg::kXMagnHif; a += 2) regs_[a / 2] = 0;
  }
  // auto-null (bit 0), DAC latch (bit 2), precision auto-null (bit 4)
  if (command & 0x15) ++counters_.unmodelled_commands;
}

void Adis16407Model::start_self_test() {
  self_test_running_ = true;
  regs_[reg::kMscCtrl / 2] |= reg::kMscInternalSelfTest;
  if (options_.clock == nullptr) {
    finish_self_test();
  } else {
    self_test_end_ns_ = options_.clock->now_ns() + reg::kSelfTestNs;
  }
}

void Adis16407Model::finish_self_test_if_due() {
  if (self_test_running_ && options_.clock != nullptr &&
      options_.clock->now_ns() >= self_test_end_ns_) {
    finish_self_test();
  }
}

void Adis16407Model::finish_self_test() {
  self_test_running_ = false;
  regs_[reg::kMscCtrl / 2] &= static_cast<std::uint16_t>(~reg::kMscInternalSelfTest);
  if (active(Adis16407Fault::kSelfTestFailure)) {
    diag_latched_ |= bit(reg::kDiagSelfTest) | bit(reg::kDiagXGyroFail);
  }
}

void Adis16407Model::software_reset() {
  regs_[reg::kMscCtrl / 2] = reg::kMscCtrlDefault;
  regs_[reg::kSmplPrd / 2] = reg::kSmplPrdDefault;
  regs_[reg::kSensAvg / 2] = reg::kSensAvgDefault;
  regs_[reg::kGpioCtrl / 2] = 0;
  regs_[reg::kSlpCnt / 2] = 0;
  diag_latched_ = 0;
  self_test_running_ = false;
  in_burst_ = false;
  new_data_.fill(false);
}

// --- SPI ------------------------------------------------------------------

hal::Status Adis16407Model::configure(const hal::SpiConfig& config) { return port_.configure(config); }

hal::Status Adis16407Model::transfer(std::span<const hal::SpiSegment> segments) {
  return port_.transfer(segments, *this);
}

void Adis16407Model::select() {
  finish_self_test_if_due();
  in_burst_ = false;  // chip select falls: a new sequence
}

std::uint32_t Adis16407Model::sclk_limit_hz() const {
  return in_burst_ ? reg::kSclkMaxBurstHz : low_power_mode() ? reg::kSclkMaxLowPowerHz : reg::kSclkMaxFastHz;
}

MisoDrive Adis16407Model::miso_drive() const {
  if (active(Adis16407Fault::kAbsentAllOnes)) return MisoDrive::kAllOnes;
  if (active(Adis16407Fault::kAbsentAllZeros)) return MisoDrive::kAllZeros;
  if (active(Adis16407Fault::kMisoGarbage)) return MisoDrive::kGarbage;
  return MisoDrive::kChip;
}

void Adis16407Model::framing_error() { diag_latched_ |= bit(reg::kDiagSpiFail); }

void Adis16407Model::process_word(std::uint16_t din) {
  if (in_burst_) {  // DIN is ignored until chip select rises
    if (burst_index_ < reg::kOutputRegisterCount) {
      pending_response_ = output_word(burst_index_);
      new_data_[static_cast<std::size_t>(burst_index_)] = false;
      ++burst_index_;
    } else {
      pending_response_ = 0;
    }
    return;
  }
  const auto address = static_cast<std::uint8_t>((din >> 8) & 0x7F);
  if (din & 0x8000) {
    write_byte(address, static_cast<std::uint8_t>(din & 0xFF));
    pending_response_ = 0;  // undefined after a write; the model answers zero
    return;
  }
  if ((address & 0x7E) == reg::kGlobCmd) {
    ++counters_.bursts;
    in_burst_ = true;
    pending_response_ = output_word(0);
    new_data_[0] = false;
    burst_index_ = 1;
    return;
  }
  pending_response_ = read_register(address);
}

}  // namespace navbox::sim
