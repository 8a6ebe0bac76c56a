// ADIS16470 driver: probe, self test, configuration and the burst read.
#include "drivers/adis16470/adis16470.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <numbers>

namespace navbox::drivers {

namespace reg = adis16470;

namespace {

constexpr std::int32_t kRailLow = -32768;
constexpr std::int32_t kRailHigh = 32767;

constexpr double kGyroRadpsPerLsb = reg::kGyroDpsPerLsb * std::numbers::pi / 180.0;
constexpr double kAccelMps2PerLsb = reg::kAccelGPerLsb * reg::kStandardGravity_mps2;

}  // namespace

const char* describe(Adis16470ReadResult r) {
  switch (r) {
    case Adis16470ReadResult::kOk:
      return "ok";
    case Adis16470ReadResult::kNotConfigured:
      return "not configured";
    case Adis16470ReadResult::kTransferFailed:
      return "SPI transfer failed";
    case Adis16470ReadResult::kNoResponse:
      return "no response (all 0x0000/0xFFFF)";
    case Adis16470ReadResult::kChecksum:
      return "checksum mismatch (garbage)";
    case Adis16470ReadResult::kDiagnostic:
      return "DIAG_STAT error";
    case Adis16470ReadResult::kStale:
      return "stale (DATA_CNTR unchanged)";
    case Adis16470ReadResult::kSaturated:
      return "saturated";
    case Adis16470ReadResult::kOutOfRange:
      return "beyond rated range";
    case Adis16470ReadResult::kStuck:
      return "stuck (identical samples)";
  }
  return "unknown";
}

void describe_adis16470_diag_stat(std::uint16_t diag_stat, std::span<char> text) {
  static constexpr const char* kNames[16] = {
      "bit 0 (reserved)", "data path overrun", "flash memory update failure", "SPI communication error",
      "standby mode", "sensor failure", "memory failure", "clock error",
      "bit 8 (reserved)", "bit 9 (reserved)", "bit 10 (reserved)", "bit 11 (reserved)",
      "bit 12 (reserved)", "bit 13 (reserved)", "bit 14 (reserved)", "bit 15 (reserved)"};
  if (text.empty()) return;
  std::size_t used = 0;
  text[0] = '\0';
  for (int b = 0; b < 16; ++b) {
    if (!(diag_stat & (1u << b))) continue;
    const int n = std::snprintf(text.data() + used, text.size() - used, "%s%s", used ? ", " : "", kNames[b]);
    if (n < 0 || used + static_cast<std::size_t>(n) >= text.size()) return;
    used += static_cast<std::size_t>(n);
  }
  if (used == 0) std::snprintf(text.data(), text.size(), "no flags");
}

Adis16470::Adis16470(hal::SpiDevice& spi, hal::Clock& clock, const char* device_name)
    : spi_(spi), clock_(clock), device_name_(device_name) {}

hal::Status Adis16470::fail(hal::Status status, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(last_error_.data(), last_error_.size(), fmt, args);
  va_end(args);
  return status;
}

// --- register access (drivers/adis_spi) ------------------------------------------

hal::Status Adis16470::read_register(std::uint8_t address, std::uint16_t& value) {
  return regs_.read(address, value);
}
hal::Status Adis16470::write_register(std::uint8_t address, std::uint16_t value) { return regs_.write(address, value); }
hal::Status Adis16470::write_register_byte(std::uint8_t address, std::uint8_t value) {
  return regs_.write_byte(address, value);
}

// --- start-up -------------------------------------------------------------------

hal::Status Adis16470::probe() {
  last_error_[0] = '\0';
  probed_ = false;
  configured_ = false;
  hal::Status s = spi_.configure(hal::SpiConfig{.mode = 3, .speed_hz = reg::kSclkHz, .bits_per_word = 8});
  if (!s) {
    return fail(s,
                "ADIS16470: cannot configure %s as SPI mode 3 at %u Hz (%s): check the board file's SPI "
                "device and its permissions",
                device_name_, reg::kSclkHz, hal::describe(s.code));
  }
  std::uint16_t id = 0;
  s = read_register(reg::kProdId, id);
  if (!s) {
    return fail(s, "ADIS16470: reading PROD_ID on %s failed (%s: %s)", device_name_, hal::describe(s.code), s.what);
  }
  if (id == 0xFFFF || id == 0x0000) {
    return fail(hal::Status::failure(hal::Errc::kNotFound, "ADIS16470 probe: no IMU answered"),
                "ADIS16470: PROD_ID 0x%04X, no IMU on %s? Check the wiring, chip select, SPI mode 3 and the "
                "3.0-3.6 V supply",
                id, device_name_);
  }
  if (id != reg::kProductId) {
    return fail(hal::Status::failure(hal::Errc::kUnsupported, "ADIS16470 probe: PROD_ID of another part"),
                "ADIS16470: PROD_ID 0x%04X on %s is not an ADIS16470 (0x4056); the ADIS1647x/1650x parts read "
                "their number in decimal (%u): wrong part or wrong chip select in the board file",
                id, device_name_, id);
  }
  s = read_register(reg::kSerialNum, serial_number_);
  if (s) s = read_register(reg::kFirmRev, firmware_revision_);
  if (!s) return fail(s, "ADIS16470: reading SERIAL_NUM / FIRM_REV on %s failed", device_name_);
  probed_ = true;
  return hal::Status::success();
}

hal::Status Adis16470::self_test() {
  last_error_[0] = '\0';
  if (!probed_) {
    return fail(hal::Status::failure(hal::Errc::kClosed, "ADIS16470 self_test: probe() first"),
                "ADIS16470: self_test() before a successful probe()");
  }
  std::uint16_t diag = 0;
  hal::Status s = read_register(reg::kDiagStat, diag);  // clears flags latched before
  if (s) s = write_register_byte(reg::kGlobCmd, reg::kGlobSelfTest);
  if (!s) return fail(s, "ADIS16470: starting the self test on %s failed", device_name_);
  s = clock_.sleep_until_ns(clock_.now_ns() + std::int64_t(reg::kSelfTestMs) * 1'000'000);
  if (!s) return fail(s, "ADIS16470: sleeping during the self test failed");
  // GLOB_CMD cannot be read back: DIAG_STAT holds the result once the test
  // has run (Linux adis_self_test() does the same).
  s = read_register(reg::kDiagStat, diag);
  if (!s) return fail(s, "ADIS16470: reading DIAG_STAT after the self test failed");
  if (diag != 0) {
    std::array<char, 160> text{};
    describe_adis16470_diag_stat(diag, text);
    return fail(hal::Status::failure(hal::Errc::kIo, "ADIS16470 self_test: failed"),
                "ADIS16470 on %s: self test failed, DIAG_STAT 0x%04X (%s): replace the IMU", device_name_, diag,
                text.data());
  }
  return hal::Status::success();
}

hal::Status Adis16470::configure(const Adis16470Config& config) {
  last_error_[0] = '\0';
  configured_ = false;
  if (!probed_) {
    return fail(hal::Status::failure(hal::Errc::kClosed, "ADIS16470 configure: probe() first"),
                "ADIS16470: configure() before a successful probe()");
  }
  const hal::Status bad = hal::Status::failure(hal::Errc::kInvalidArgument, "ADIS16470 configure");
  const double r = config.sample_rate_hz;
  const double r_min = reg::kInternalRateHz / (reg::kMaxDecRate + 1);
  if (!(r > 0.0) || !std::isfinite(r) || r > reg::kInternalRateHz * (1.0 + 1e-9) || r < r_min * (1.0 - 1e-9)) {
    return fail(bad, "ADIS16470: sample_rate_hz %.3f outside %.1f..%.0f Hz", r, r_min, reg::kInternalRateHz);
  }
  if (config.filter_taps_log2 > 6) {
    return fail(bad, "ADIS16470: filter_taps_log2 %u: use 0..6 (1..64 taps per stage)", config.filter_taps_log2);
  }
  if (config.stuck_identical_samples < 2) return fail(bad, "ADIS16470: stuck_identical_samples must be >= 2");
  // The lowest rate >= the requested one.
  const int dec = std::max(0, static_cast<int>(std::floor(reg::kInternalRateHz / r + 1e-9)) - 1);

  std::uint16_t msc = 0;
  hal::Status s = read_register(reg::kMscCtrl, msc);
  if (!s) return fail(s, "ADIS16470: reading MSC_CTRL on %s failed", device_name_);
  msc = static_cast<std::uint16_t>(msc & ~(reg::kMscSyncModeMask | reg::kMscDataReadyActiveHigh));
  if (config.data_ready_active_high) msc |= reg::kMscDataReadyActiveHigh;
  s = write_register(reg::kDecRate, static_cast<std::uint16_t>(dec));
  if (s) s = write_register(reg::kFiltCtrl, config.filter_taps_log2);
  if (s) s = write_register_byte(reg::kMscCtrl, static_cast<std::uint8_t>(msc & 0xFF));
  if (!s) return fail(s, "ADIS16470: writing the configuration on %s failed", device_name_);

  std::uint16_t dec_back = 0, filt_back = 0, msc_back = 0;
  s = read_register(reg::kDecRate, dec_back);
  if (s) s = read_register(reg::kFiltCtrl, filt_back);
  if (s) s = read_register(reg::kMscCtrl, msc_back);
  if (!s) return fail(s, "ADIS16470: reading the configuration back from %s failed", device_name_);
  if (dec_back != dec || (filt_back & 0x7) != config.filter_taps_log2 || (msc_back & 0xFF) != (msc & 0xFF)) {
    return fail(hal::Status::failure(hal::Errc::kIo, "ADIS16470 configure: read-back mismatch"),
                "ADIS16470: configuration did not stick on %s (DEC_RATE 0x%04X/0x%04X, FILT_CTRL 0x%04X/0x%04X, "
                "MSC_CTRL 0x%04X/0x%04X): check the SPI wiring",
                device_name_, dec_back, unsigned(dec), filt_back, unsigned(config.filter_taps_log2), msc_back,
                unsigned(msc));
  }
  sample_rate_hz_ = reg::kInternalRateHz / (dec + 1);
  burst_tx_.fill(0);
  have_data_cntr_ = false;
  identical_run_ = 0;
  config_ = config;
  configured_ = true;
  return hal::Status::success();
}

// --- the RT path -------------------------------------------------------------------

Adis16470ReadResult Adis16470::reject(Adis16470ReadResult result, Adis16470SampleInfo& info) {
  info.result = result;
  switch (result) {
    case Adis16470ReadResult::kOk:
      break;
    case Adis16470ReadResult::kNotConfigured:
      ++counters_.not_configured;
      break;
    case Adis16470ReadResult::kTransferFailed:
      ++counters_.transfer_failed;
      break;
    case Adis16470ReadResult::kNoResponse:
      ++counters_.no_response;
      break;
    case Adis16470ReadResult::kChecksum:
      ++counters_.checksum;
      break;
    case Adis16470ReadResult::kDiagnostic:
      ++counters_.diagnostic;
      for (int b = 0; b < 16; ++b) {
        if (info.diag_stat & (1u << b)) ++counters_.diag_bits[static_cast<std::size_t>(b)];
      }
      break;
    case Adis16470ReadResult::kStale:
      ++counters_.stale;
      break;
    case Adis16470ReadResult::kSaturated:
      ++counters_.saturated;
      break;
    case Adis16470ReadResult::kOutOfRange:
      ++counters_.out_of_range;
      break;
    case Adis16470ReadResult::kStuck:
      ++counters_.stuck;
      break;
  }
  return result;
}

Adis16470ReadResult Adis16470::unpack_burst(Adis16470SampleInfo& info) {
  std::array<std::uint16_t, reg::kBurstWords>& w = info.raw;
  int zeros = 0, ones = 0;
  std::uint16_t sum = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    w[k] = static_cast<std::uint16_t>((burst_rx_[2 * k] << 8) | burst_rx_[2 * k + 1]);
    zeros += w[k] == 0x0000;
    ones += w[k] == 0xFFFF;
    if (k < reg::kBurstChecksum) sum = static_cast<std::uint16_t>(sum + burst_rx_[2 * k] + burst_rx_[2 * k + 1]);
  }
  if (zeros == reg::kBurstWords || ones == reg::kBurstWords)
    return Adis16470ReadResult::kNoResponse;
  if (sum != w[reg::kBurstChecksum]) return Adis16470ReadResult::kChecksum;
  return Adis16470ReadResult::kOk;
}

Adis16470ReadResult Adis16470::check_status_words(Adis16470SampleInfo& info) {
  const std::array<std::uint16_t, reg::kBurstWords>& w = info.raw;
  info.diag_stat = w[reg::kBurstDiag];
  info.data_cntr = w[reg::kBurstDataCntr];
  info.temperature_c = static_cast<std::int16_t>(w[reg::kBurstTemp]) * reg::kTempCPerLsb;
  if (info.diag_stat != 0) return Adis16470ReadResult::kDiagnostic;
  if (have_data_cntr_) {
    const auto step = static_cast<std::uint16_t>(info.data_cntr - last_data_cntr_);
    if (step == 0) return Adis16470ReadResult::kStale;
    info.missed_samples = step - 1u;
    counters_.missed_samples += info.missed_samples;
  }
  have_data_cntr_ = true;
  last_data_cntr_ = info.data_cntr;
  return Adis16470ReadResult::kOk;
}

Adis16470ReadResult Adis16470::check_inertial(const Adis16470SampleInfo& info,
                                              std::array<std::int32_t, 6>& v) {
  const std::array<std::uint16_t, reg::kBurstWords>& w = info.raw;
  bool saturated = false, beyond = false, identical = identical_run_ > 0;
  for (int a = 0; a < 3; ++a) {
    const auto g = static_cast<std::size_t>(a);
    const auto x = static_cast<std::size_t>(a + 3);
    v[g] = static_cast<std::int16_t>(w[static_cast<std::size_t>(reg::kBurstGyroX + a)]);
    v[x] = static_cast<std::int16_t>(w[static_cast<std::size_t>(reg::kBurstAccelX + a)]);
    saturated = saturated || v[g] == kRailLow || v[g] == kRailHigh || v[x] == kRailLow || v[x] == kRailHigh;
    beyond = beyond || std::abs(v[g]) > reg::kGyroRatedLsb || std::abs(v[x]) > reg::kAccelRatedLsb;
  }
  if (saturated) return Adis16470ReadResult::kSaturated;
  if (beyond) return Adis16470ReadResult::kOutOfRange;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto word = static_cast<std::uint16_t>(v[i]);
    identical = identical && word == last_inertial_[i];
    last_inertial_[i] = word;
  }
  identical_run_ = identical ? identical_run_ + 1 : 1;
  if (identical_run_ >= config_.stuck_identical_samples) return Adis16470ReadResult::kStuck;
  return Adis16470ReadResult::kOk;
}

Adis16470ReadResult Adis16470::read_sample(std::int64_t t_ns, hal::ImuSample& out,
                                           Adis16470SampleInfo& info) {
  ++counters_.reads;
  info.diag_stat = 0;
  info.data_cntr = 0;
  info.missed_samples = 0;
  info.temperature_c = 0.0;
  if (!configured_) return reject(Adis16470ReadResult::kNotConfigured, info);
  const std::array<hal::SpiSegment, 2> segments{{
      {.tx = burst_command_, .rx = {}, .delay_after_us = 0},  // no stall inside a burst
      {.tx = burst_tx_, .rx = burst_rx_, .delay_after_us = 0},
  }};
  if (!spi_.transfer(segments)) return reject(Adis16470ReadResult::kTransferFailed, info);
  Adis16470ReadResult result = unpack_burst(info);
  if (result == Adis16470ReadResult::kOk) result = check_status_words(info);
  std::array<std::int32_t, 6> v{};
  if (result == Adis16470ReadResult::kOk) result = check_inertial(info, v);
  if (result != Adis16470ReadResult::kOk) return reject(result, info);

  // Each OUT word is the upper half of a 32-bit two's complement value: the
  // value floored to whole LSB. Half an LSB centres it (else a bias of
  // -0.05 °/s and -0.6 mg).
  out.t_ns = t_ns;
  for (int a = 0; a < 3; ++a) {
    out.omega_body_radps[a] = (v[static_cast<std::size_t>(a)] + 0.5) * kGyroRadpsPerLsb;
    out.f_body_mps2[a] = (v[static_cast<std::size_t>(a + 3)] + 0.5) * kAccelMps2PerLsb;
  }
  ++counters_.ok;
  info.result = Adis16470ReadResult::kOk;
  return Adis16470ReadResult::kOk;
}

std::size_t Adis16470::rejection_counts(std::span<ImuRejectionCount> out) const {
  const Adis16470Counters& c = counters_;
  const ImuRejectionCount all[] = {
      {"not_configured", c.not_configured}, {"transfer_failed", c.transfer_failed}, {"no_response", c.no_response},
      {"checksum", c.checksum}, {"diagnostic", c.diagnostic}, {"stale", c.stale}, {"saturated", c.saturated},
      {"out_of_range", c.out_of_range}, {"stuck", c.stuck}, {"missed_samples", c.missed_samples}};
  const std::size_t n = std::min(out.size(), std::size(all));
  std::copy_n(all, n, out.begin());
  return n;
}

bool Adis16470::read_imu(std::int64_t t_ns, hal::ImuSample& out, double& pressure_mbar) {
  Adis16470SampleInfo info;
  pressure_mbar = 0.0;  // no barometer on the ADIS16470
  return read_sample(t_ns, out, info) == Adis16470ReadResult::kOk;
}

}  // namespace navbox::drivers
