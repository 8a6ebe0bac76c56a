#include "rt_core/app/imu_setup.hpp"

#include <array>

#include "drivers/adis164xx/adis164xx.hpp"
#include "drivers/adis16470/adis16470.hpp"

namespace navbox::app {
namespace {

/// probe → self test → configure; the first failing step in words.
template <class Driver, class Config>
ImuStart start(std::unique_ptr<Driver> d, const Config& config, const char* wiring_hint) {
  ImuStart r;
  const char* step = "probe";
  hal::Status s = d->probe();
  if (s) {
    step = "self test";
    s = d->self_test();
  }
  if (s) {
    step = "configuration";
    s = d->configure(config);
  }
  if (!s) {
    r.error = std::string("IMU ") + step + ": " + d->last_error();
    if (s.code == hal::Errc::kNotFound) r.error += std::string("\n  ") + wiring_hint;
    return r;
  }
  r.driver = std::move(d);
  return r;
}

}  // namespace

ImuStart start_imu(const board::ImuConfig& imu, hal::SpiDevice& spi, hal::Clock& clock) {
  const char* name = imu.spi_device.c_str();
  if (imu.model == board::ImuModel::kAdis16470) {
    drivers::Adis16470Config c;
    c.sample_rate_hz = imu.sample_rate_hz;
    c.data_ready_active_high = true;
    return start(std::make_unique<drivers::Adis16470>(spi, clock, name), c,
                 "is the ADIS16470 wired and powered (3.3 V), is its chip select the board file's spi_device, and is "
                 "[imu] model the part on the board?");
  }
  drivers::Adis164xxConfig c;
  c.sample_rate_hz = imu.sample_rate_hz;
  c.data_ready_dio = imu.data_ready ? 1 : 0;
  return start(std::make_unique<drivers::Adis164xx>(spi, clock, name), c,
               "is the ADIS164xx wired and powered (5 V), is its chip select the board file's spi_device, and is [imu] "
               "model the part on the board? (an ADIS16470 reads 0x0000 here: its PROD_ID is at 0x72)");
}

std::string rejection_summary(const drivers::ImuDriver& imu) {
  std::array<drivers::ImuRejectionCount, drivers::kMaxImuRejectionReasons> counts{};
  const std::size_t n = imu.rejection_counts(counts);
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    if (counts[i].count == 0) continue;
    out += (out.empty() ? "" : ", ") + std::string(counts[i].reason) + " " + std::to_string(counts[i].count);
  }
  return out.empty() ? "none" : out;
}

}  // namespace navbox::app
