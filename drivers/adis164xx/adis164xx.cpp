// ADIS164xx driver: probe, self test, configuration and the burst read.
#include "drivers/adis164xx/adis164xx.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <numbers>

#include "drivers/adis164xx/adis164xx_diag.hpp"

namespace navbox::drivers {

namespace {

std::int32_t sign_extend(std::uint16_t value, int bits) {
  const std::uint32_t mask = (1u << bits) - 1u;
  const std::uint32_t sign = 1u << (bits - 1);
  return static_cast<std::int32_t>((value & mask) ^ sign) - static_cast<std::int32_t>(sign);
}

constexpr std::int32_t kRail14Low = -8192;
constexpr std::int32_t kRail14High = 8191;
constexpr int kSelfTestPolls = 20;

/// SMPL_PRD for the lowest rate >= r (r within the checked range): time base
/// 0 while its divider fits, else time base 1.
std::uint8_t smpl_prd_for_rate(double r) {
  const double f0 = 1.0 / kAdisTimeBase0_s, f1 = 1.0 / kAdisTimeBase1_s;
  int n = static_cast<int>(std::floor(f0 / r + 1e-9)) - 1;
  if (n <= 127) return static_cast<std::uint8_t>(n < 0 ? 0 : n);
  n = static_cast<int>(std::floor(f1 / r + 1e-9)) - 1;
  return static_cast<std::uint8_t>(kAdisSmplPrdTimeBase | (n < 0 ? 0 : (n > 127 ? 127 : n)));
}

/// SENS_AVG[10:8] for a gyro range in deg/s; 0 for a range the parts lack.
std::uint16_t sens_avg_range_code(int gyro_range_dps) {
  switch (gyro_range_dps) {
    case 75:
      return 1;
    case 150:
      return 2;
    case 300:
      return 4;
    default:
      return 0;
  }
}
constexpr std::int64_t kSelfTestPollNs = 5'000'000;

}  // namespace

const char* describe(AdisReadResult r) {
  switch (r) {
    case AdisReadResult::kOk:
      return "ok";
    case AdisReadResult::kNotConfigured:
      return "not configured";
    case AdisReadResult::kTransferFailed:
      return "SPI transfer failed";
    case AdisReadResult::kNoResponse:
      return "no response (all 0x0000/0xFFFF)";
    case AdisReadResult::kInconsistentFlags:
      return "inconsistent ND/EA flags (garbage)";
    case AdisReadResult::kDiagnostic:
      return "DIAG_STAT error";
    case AdisReadResult::kStale:
      return "stale (ND = 0)";
    case AdisReadResult::kSupplyOutOfRange:
      return "supply out of range";
    case AdisReadResult::kSaturated:
      return "saturated";
    case AdisReadResult::kOutOfRange:
      return "beyond rated range";
    case AdisReadResult::kStuck:
      return "stuck (identical samples)";
  }
  return "unknown";
}

Adis164xx::Adis164xx(hal::SpiDevice& spi, hal::Clock& clock, const char* device_name)
    : spi_(spi), clock_(clock), device_name_(device_name) {}

hal::Status Adis164xx::fail(hal::Status status, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(last_error_.data(), last_error_.size(), fmt, args);
  va_end(args);
  return status;
}

hal::Status Adis164xx::set_spi(std::uint32_t sclk_hz, std::uint16_t stall_us) {
  const hal::Status s =
      spi_.configure(hal::SpiConfig{.mode = 3, .speed_hz = sclk_hz, .bits_per_word = 8});
  if (!s) return s;
  sclk_hz_ = sclk_hz;
  regs_.set_stall_us(stall_us);
  return s;
}

// --- register access (drivers/adis_spi) ------------------------------------------

hal::Status Adis164xx::read_register(std::uint8_t address, std::uint16_t& value) {
  return regs_.read(address, value);
}
hal::Status Adis164xx::write_register(std::uint8_t address, std::uint16_t value) { return regs_.write(address, value); }
hal::Status Adis164xx::write_register_byte(std::uint8_t address, std::uint8_t value) {
  return regs_.write_byte(address, value);
}

// --- start-up -------------------------------------------------------------------

hal::Status Adis164xx::probe() {
  last_error_[0] = '\0';
  part_ = nullptr;
  configured_ = false;
  // SMPL_PRD is non-volatile: the chip may be in low-power mode, so start slow.
  hal::Status s = set_spi(kAdisSclkLowPowerHz, kAdisStallLowPowerUs);
  if (!s) {
    return fail(s,
                "ADIS164xx: cannot configure %s as SPI mode 3 at %u Hz (%s): check the board "
                "file's SPI device and its permissions",
                device_name_, kAdisSclkLowPowerHz, hal::describe(s.code));
  }
  std::uint16_t id = 0;
  s = read_register(kAdisProdIdAddress, id);
  if (!s) {
    return fail(s, "ADIS164xx: reading PRODUCT_ID on %s failed (%s: %s)", device_name_,
                hal::describe(s.code), s.what);
  }
  if (id == 0xFFFF || id == 0x0000) {
    return fail(hal::Status::failure(hal::Errc::kNotFound, "ADIS164xx probe: no IMU answered"),
                "ADIS164xx: PRODUCT_ID 0x%04X, no IMU on %s? Check the wiring, chip select, "
                "SPI mode 3 and the 4.75-5.25 V supply",
                id, device_name_);
  }
  const AdisPartInfo* part = find_adis_part(id);
  if (part == nullptr) {
    return fail(hal::Status::failure(hal::Errc::kUnsupported,
                                     "ADIS164xx probe: PRODUCT_ID of an unsupported part"),
                "ADIS164xx: PRODUCT_ID 0x%04X (%u) on %s is not an ADIS16400 (0x4010), ADIS16405 "
                "(0x4015) or ADIS16407 (0x4017): wrong part or wrong chip select in the board file",
                id, id, device_name_);
  }
  part_ = part;
  std::uint16_t smpl = 0;
  s = read_register(part_->smpl_prd, smpl);
  if (!s) return fail(s, "ADIS164xx: reading SMPL_PRD on %s failed", device_name_);
  const bool low_power = (smpl & kAdisSmplPrdTimeBase) != 0 || (smpl & 0x7F) >= 0x0A;
  if (!low_power) {
    s = set_spi(kAdisSclkBurstHz, kAdisStallFastUs);
    if (!s) return fail(s, "ADIS164xx: cannot set %s to %u Hz", device_name_, kAdisSclkBurstHz);
  }
  return hal::Status::success();
}

hal::Status Adis164xx::self_test() {
  last_error_[0] = '\0';
  if (part_ == nullptr) {
    return fail(hal::Status::failure(hal::Errc::kClosed, "ADIS164xx self_test: probe() first"),
                "ADIS164xx: self_test() before a successful probe()");
  }
  std::uint16_t msc = 0;
  hal::Status s = read_register(part_->msc_ctrl, msc);
  if (!s) return fail(s, "ADIS164xx: reading MSC_CTRL on %s failed", device_name_);
  s = write_register_byte(static_cast<std::uint8_t>(part_->msc_ctrl + 1),
                          static_cast<std::uint8_t>((msc | kAdisMscInternalSelfTest) >> 8));
  if (!s) return fail(s, "ADIS164xx: starting the self test on %s failed", device_name_);
  s = clock_.sleep_until_ns(clock_.now_ns() +
                            static_cast<std::int64_t>(part_->self_test_ms) * 1'000'000);
  if (!s) return fail(s, "ADIS164xx: sleeping during the self test failed");
  bool done = false;
  for (int i = 0; i < kSelfTestPolls && !done; ++i) {
    s = read_register(part_->msc_ctrl, msc);
    if (!s) return fail(s, "ADIS164xx: reading MSC_CTRL during the self test failed");
    done = (msc & kAdisMscInternalSelfTest) == 0;
    if (!done) (void)clock_.sleep_until_ns(clock_.now_ns() + kSelfTestPollNs);
  }
  if (!done) {
    return fail(
        hal::Status::failure(hal::Errc::kTimeout, "ADIS164xx self_test: did not finish"),
        "ADIS164xx: the self test on %s did not finish (MSC_CTRL 0x%04X): power-cycle the IMU",
        device_name_, msc);
  }
  std::uint16_t diag = 0;
  s = read_register(part_->diag_stat, diag);
  if (!s) return fail(s, "ADIS164xx: reading DIAG_STAT after the self test failed");
  if (diag & kAdisDiagSelfTestMask) {
    std::array<char, 160> text{};
    describe_adis_diag_stat(part_->part, diag, text);
    return fail(hal::Status::failure(hal::Errc::kIo, "ADIS164xx self_test: failed"),
                "%s on %s: self test failed, DIAG_STAT 0x%04X (%s): replace the IMU", part_->name,
                device_name_, diag, text.data());
  }
  return hal::Status::success();
}

hal::Status Adis164xx::check_config(const Adis164xxConfig& config, std::uint8_t& smpl,
                                    std::uint16_t& sens) {
  const hal::Status bad = hal::Status::failure(hal::Errc::kInvalidArgument, "ADIS164xx configure");
  const double r = config.sample_rate_hz;
  const double f0 = 1.0 / kAdisTimeBase0_s, f1 = 1.0 / kAdisTimeBase1_s;
  if (!(r > 0.0) || !std::isfinite(r) || r > f0 * (1.0 + 1e-9) || r < f1 / 128.0) {
    return fail(bad, "ADIS164xx: sample_rate_hz %.3f outside %.4f..%.1f Hz", r, f1 / 128.0, f0);
  }
  smpl = smpl_prd_for_rate(r);
  const std::uint16_t range_code = sens_avg_range_code(config.gyro_range_dps);
  if (range_code == 0) {
    return fail(bad, "ADIS164xx: gyro_range_dps %d: use 75, 150 or 300", config.gyro_range_dps);
  }
  if (config.filter_taps_log2 > 6) {
    return fail(bad, "ADIS164xx: filter_taps_log2 %u: use 0..6 (1..64 taps)",
                config.filter_taps_log2);
  }
  if (config.data_ready_dio > 2) {
    return fail(bad, "ADIS164xx: data_ready_dio %u: use 1, 2 or 0 (off)", config.data_ready_dio);
  }
  if (config.stuck_identical_samples < 2 || !(config.supply_min_v < config.supply_max_v)) {
    return fail(bad,
                "ADIS164xx: stuck_identical_samples must be >= 2 and supply_min_v < supply_max_v");
  }
  sens = static_cast<std::uint16_t>((range_code << 8) | config.filter_taps_log2);
  return hal::Status::success();
}

hal::Status Adis164xx::write_config(const Adis164xxConfig& config, std::uint8_t smpl,
                                    std::uint16_t sens, std::uint16_t& msc) {
  hal::Status s = read_register(part_->msc_ctrl, msc);
  if (!s) return fail(s, "ADIS164xx: reading MSC_CTRL on %s failed", device_name_);
  msc = static_cast<std::uint16_t>(msc & ~0x0007u);
  if (config.data_ready_dio != 0) {
    msc |= kAdisMscDataReadyEnable;
    if (config.data_ready_active_high) msc |= kAdisMscDataReadyActiveHigh;
    if (config.data_ready_dio == 2) msc |= kAdisMscDataReadyDio2;
  }
  s = write_register(part_->sens_avg, sens);
  if (s) s = write_register_byte(part_->msc_ctrl, static_cast<std::uint8_t>(msc & 0xFF));
  if (s) s = write_register_byte(part_->smpl_prd, smpl);
  if (!s) return fail(s, "ADIS164xx: writing the configuration on %s failed", device_name_);

  const bool low_power = (smpl & kAdisSmplPrdTimeBase) != 0 || (smpl & 0x7F) >= 0x0A;
  s = low_power ? set_spi(kAdisSclkLowPowerHz, kAdisStallLowPowerUs)
                : set_spi(kAdisSclkBurstHz, kAdisStallFastUs);
  if (!s) return fail(s, "ADIS164xx: cannot set the SPI speed of %s", device_name_);
  return s;
}

hal::Status Adis164xx::verify_config(std::uint8_t smpl, std::uint16_t sens, std::uint16_t msc) {
  std::uint16_t smpl_back = 0, sens_back = 0, msc_back = 0;
  hal::Status s = read_register(part_->smpl_prd, smpl_back);
  if (s) s = read_register(part_->sens_avg, sens_back);
  if (s) s = read_register(part_->msc_ctrl, msc_back);
  if (!s) return fail(s, "ADIS164xx: reading the configuration back from %s failed", device_name_);
  if ((smpl_back & 0xFF) != smpl || (sens_back & 0x0707) != sens ||
      (msc_back & 0x7) != (msc & 0x7)) {
    return fail(hal::Status::failure(hal::Errc::kIo, "ADIS164xx configure: read-back mismatch"),
                "ADIS164xx: configuration did not stick on %s (SMPL_PRD 0x%04X/0x%02X, SENS_AVG "
                "0x%04X/0x%04X, MSC_CTRL 0x%04X): check the SPI wiring",
                device_name_, smpl_back, smpl, sens_back, sens, msc_back);
  }
  return s;
}

void Adis164xx::adopt_config(const Adis164xxConfig& config, std::uint8_t smpl) {
  const double tb = (smpl & kAdisSmplPrdTimeBase) ? kAdisTimeBase1_s : kAdisTimeBase0_s;
  sample_rate_hz_ = 1.0 / (tb * static_cast<double>((smpl & 0x7F) + 1));
  const double gyro_dps_per_lsb = kAdisGyroDpsPerLsbAt300 * config.gyro_range_dps / 300.0;
  gyro_radps_per_lsb_ = gyro_dps_per_lsb * std::numbers::pi / 180.0;
  gyro_rated_lsb_ = 6000;  // rated range / LSB is 6000 at every range setting
  accel_rated_lsb_ = static_cast<std::int32_t>(kAdisAccelRatedG / kAdisAccelGPerLsb);
  burst_command_ = {part_->glob_cmd, 0x00};
  burst_tx_.fill(0);
  identical_run_ = 0;
  config_ = config;
  configured_ = true;
}

hal::Status Adis164xx::configure(const Adis164xxConfig& config) {
  last_error_[0] = '\0';
  configured_ = false;
  if (part_ == nullptr) {
    return fail(hal::Status::failure(hal::Errc::kClosed, "ADIS164xx configure: probe() first"),
                "ADIS164xx: configure() before a successful probe()");
  }
  std::uint8_t smpl = 0;
  std::uint16_t sens = 0, msc = 0;
  hal::Status s = check_config(config, smpl, sens);
  if (s) s = write_config(config, smpl, sens, msc);
  if (s) s = verify_config(smpl, sens, msc);
  if (!s) return s;
  adopt_config(config, smpl);
  return hal::Status::success();
}

// --- the RT path -------------------------------------------------------------------

AdisReadResult Adis164xx::reject(AdisReadResult result, AdisSampleInfo& info) {
  info.result = result;
  switch (result) {
    case AdisReadResult::kOk:
      break;
    case AdisReadResult::kNotConfigured:
      ++counters_.not_configured;
      break;
    case AdisReadResult::kTransferFailed:
      ++counters_.transfer_failed;
      break;
    case AdisReadResult::kNoResponse:
      ++counters_.no_response;
      break;
    case AdisReadResult::kInconsistentFlags:
      ++counters_.inconsistent_flags;
      break;
    case AdisReadResult::kDiagnostic:
      ++counters_.diagnostic;
      for (int b = 0; b < 16; ++b) {
        if (info.diag_stat & (1u << b)) ++counters_.diag_bits[static_cast<std::size_t>(b)];
      }
      break;
    case AdisReadResult::kStale:
      ++counters_.stale;
      break;
    case AdisReadResult::kSupplyOutOfRange:
      ++counters_.supply_out_of_range;
      break;
    case AdisReadResult::kSaturated:
      ++counters_.saturated;
      break;
    case AdisReadResult::kOutOfRange:
      ++counters_.out_of_range;
      break;
    case AdisReadResult::kStuck:
      ++counters_.stuck;
      break;
  }
  return result;
}

bool Adis164xx::transfer_burst(int words) {
  const auto bytes = static_cast<std::size_t>(2 * words);
  const std::array<hal::SpiSegment, 2> segments{{
      {.tx = burst_command_, .rx = {}, .delay_after_us = regs_.stall_us()},
      {.tx = std::span<const std::uint8_t>(burst_tx_.data(), bytes),
       .rx = std::span<std::uint8_t>(burst_rx_.data(), bytes),
       .delay_after_us = 0},
  }};
  return static_cast<bool>(spi_.transfer(segments));
}

AdisReadResult Adis164xx::check_burst_flags(AdisSampleInfo& info) {
  const AdisBurstLayout& L = part_->burst;
  std::array<std::uint16_t, kAdisMaxBurstWords>& w = info.raw;
  info.raw_words = L.words;
  int zeros = 0, ones = 0, ea = 0;
  for (int i = 0; i < L.words; ++i) {
    const auto k = static_cast<std::size_t>(i);
    w[k] = static_cast<std::uint16_t>((burst_rx_[2 * k] << 8) | burst_rx_[2 * k + 1]);
    zeros += w[k] == 0x0000;
    ones += w[k] == 0xFFFF;
    ea += (w[k] & kAdisErrorAlarm) != 0;
  }
  if (zeros == L.words || ones == L.words) return AdisReadResult::kNoResponse;

  // ND of SUPPLY_OUT, gyros and accelerometers: updated together every sample.
  int nd = 0;
  for (int i = 0; i < 7; ++i) nd += (w[static_cast<std::size_t>(i)] & kAdisNewData) != 0;
  if ((ea != 0 && ea != L.words) || (nd != 0 && nd != 7)) return AdisReadResult::kInconsistentFlags;
  info.new_data = nd == 7;
  if (ea != 0) {
    std::uint16_t diag = 0;
    if (!read_register(part_->diag_stat, diag)) return AdisReadResult::kTransferFailed;
    info.diag_stat = diag;
    return diag == 0 ? AdisReadResult::kInconsistentFlags : AdisReadResult::kDiagnostic;
  }
  if (!info.new_data) return AdisReadResult::kStale;
  return AdisReadResult::kOk;
}

void Adis164xx::decode_auxiliary(AdisSampleInfo& info) const {
  const AdisBurstLayout& L = part_->burst;
  const std::array<std::uint16_t, kAdisMaxBurstWords>& w = info.raw;
  info.supply_v = (w[static_cast<std::size_t>(L.supply)] & 0x0FFF) * kAdisSupplyVPerLsb;
  info.temperature_c =
      25.0 + sign_extend(w[static_cast<std::size_t>(L.temp)], 12) * part_->temp_c_per_lsb;
  for (int a = 0; a < 3; ++a) {
    info.b_body_gauss[a] =
        sign_extend(w[static_cast<std::size_t>(L.magn_x + a)], 14) * kAdisMagnGaussPerLsb;
  }
  if (L.baro >= 0) {
    const auto hi = static_cast<std::uint32_t>(w[static_cast<std::size_t>(L.baro)] & 0x3FFF);
    const auto lo = static_cast<std::uint32_t>(w[static_cast<std::size_t>(L.baro + 1)] & 0x00FF);
    info.pressure_mbar = static_cast<double>((hi << 8) | lo) * (kAdisBaroMbarPerLsb / 256.0);
  }
}

AdisReadResult Adis164xx::check_inertial(const AdisSampleInfo& info,
                                         std::array<std::int32_t, 6>& v) {
  const AdisBurstLayout& L = part_->burst;
  const std::array<std::uint16_t, kAdisMaxBurstWords>& w = info.raw;
  bool saturated = false, beyond = false, identical = identical_run_ > 0;
  for (int a = 0; a < 3; ++a) {
    const auto g = static_cast<std::size_t>(a);
    const auto x = static_cast<std::size_t>(a + 3);
    v[g] = sign_extend(w[static_cast<std::size_t>(L.gyro_x + a)], 14);
    v[x] = sign_extend(w[static_cast<std::size_t>(L.accel_x + a)], 14);
    saturated = saturated || v[g] == kRail14Low || v[g] == kRail14High || v[x] == kRail14Low ||
                v[x] == kRail14High;
    beyond = beyond || std::abs(v[g]) > gyro_rated_lsb_ || std::abs(v[x]) > accel_rated_lsb_;
  }
  if (saturated) return AdisReadResult::kSaturated;
  if (beyond) return AdisReadResult::kOutOfRange;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto word = static_cast<std::uint16_t>(v[i] & 0x3FFF);
    identical = identical && word == last_inertial_[i];
    last_inertial_[i] = word;
  }
  identical_run_ = identical ? identical_run_ + 1 : 1;
  if (identical_run_ >= config_.stuck_identical_samples) return AdisReadResult::kStuck;
  return AdisReadResult::kOk;
}

AdisReadResult Adis164xx::read_sample(std::int64_t t_ns, hal::ImuSample& out,
                                      AdisSampleInfo& info) {
  ++counters_.reads;
  info.diag_stat = 0;
  info.new_data = false;
  info.supply_v = 0.0;
  info.temperature_c = 0.0;
  info.b_body_gauss.setZero();
  info.pressure_mbar = 0.0;
  if (!configured_) {
    info.raw_words = 0;
    return reject(AdisReadResult::kNotConfigured, info);
  }
  if (!transfer_burst(part_->burst.words)) return reject(AdisReadResult::kTransferFailed, info);
  AdisReadResult result = check_burst_flags(info);
  if (result != AdisReadResult::kOk) return reject(result, info);
  decode_auxiliary(info);
  if (!(info.supply_v >= config_.supply_min_v && info.supply_v <= config_.supply_max_v)) {
    return reject(AdisReadResult::kSupplyOutOfRange, info);
  }
  std::array<std::int32_t, 6> v{};
  result = check_inertial(info, v);
  if (result != AdisReadResult::kOk) return reject(result, info);

  out.t_ns = t_ns;
  for (int a = 0; a < 3; ++a) {
    out.omega_body_radps[a] = v[static_cast<std::size_t>(a)] * gyro_radps_per_lsb_;
    out.f_body_mps2[a] = v[static_cast<std::size_t>(a + 3)] * accel_mps2_per_lsb_;
  }
  ++counters_.ok;
  info.result = AdisReadResult::kOk;
  return AdisReadResult::kOk;
}

std::size_t Adis164xx::rejection_counts(std::span<ImuRejectionCount> out) const {
  const AdisCounters& c = counters_;
  const ImuRejectionCount all[] = {
      {"not_configured", c.not_configured}, {"transfer_failed", c.transfer_failed}, {"no_response", c.no_response},
      {"inconsistent_flags", c.inconsistent_flags}, {"diagnostic", c.diagnostic}, {"stale", c.stale},
      {"supply_out_of_range", c.supply_out_of_range}, {"saturated", c.saturated}, {"out_of_range", c.out_of_range},
      {"stuck", c.stuck}};
  const std::size_t n = std::min(out.size(), std::size(all));
  std::copy_n(all, n, out.begin());
  return n;
}

bool Adis164xx::read_imu(std::int64_t t_ns, hal::ImuSample& out, double& pressure_mbar) {
  AdisSampleInfo info;
  if (read_sample(t_ns, out, info) != AdisReadResult::kOk) return false;
  pressure_mbar = info.pressure_mbar;
  return true;
}

}  // namespace navbox::drivers
