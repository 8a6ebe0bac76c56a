// navbox-rt's IMU start-up (rt_core/app/imu_setup): the board's [imu] model
// picks the driver; an absent, wrong or failing chip ends the start-up with
// the failed step and what to check, before any RT thread exists.
#include <gtest/gtest.h>

#include <string>

#include "sim/devices/adis16407/adis16407_model.hpp"
#include "sim/devices/adis16470/adis16470_model.hpp"
#include "hal/mock/clock/virtual_clock.hpp"
#include "hal/mock/spi/mock_spi_device.hpp"
#include "rt_core/app/imu_setup.hpp"

namespace {

using namespace navbox;

board::ImuConfig imu_config(board::ImuModel model) {
  board::ImuConfig c;
  c.model = model;
  c.spi_device = "/dev/spidev4.0";
  c.sample_rate_hz = 1000.0;
  c.data_ready = board::GpioLineRef{"gpiochip0", 16};
  return c;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ImuSetup, TheBoardsModelPicksItsDriverWhichReadsTheChip) {
  mock::VirtualClock clock(1'000'000'000);
  sim::Adis16470Model adis16470(sim::Adis16470Model::Options{.clock = &clock});
  mock::MockSpiDevice adis16470_spi(adis16470);
  const app::ImuStart a = app::start_imu(imu_config(board::ImuModel::kAdis16470), adis16470_spi, clock);
  ASSERT_NE(a.driver, nullptr) << a.error;
  EXPECT_STREQ(a.driver->part_name(), "ADIS16470");
  EXPECT_EQ(adis16470.sample_period_ns(), 1'000'000);  // DEC_RATE 1
  (void)clock.advance_ns(1'000'000);
  adis16470.set_measurement(clock.now_ns(), Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0, 0, -9.81), 25.0);
  hal::ImuSample s;
  double pressure_mbar = -1.0;
  ASSERT_TRUE(a.driver->read_imu(clock.now_ns(), s, pressure_mbar));
  EXPECT_NEAR(s.omega_body_radps.x(), 0.1, 1e-3);
  EXPECT_EQ(pressure_mbar, 0.0);
  EXPECT_EQ(app::rejection_summary(*a.driver), "none");
  EXPECT_FALSE(a.driver->read_imu(clock.now_ns(), s, pressure_mbar));  // no new sample
  adis16470.inject(sim::Adis16470Fault::kClockError);
  (void)clock.advance_ns(1'000'000);
  adis16470.set_measurement(clock.now_ns(), Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -9.81), 25.0);
  EXPECT_FALSE(a.driver->read_imu(clock.now_ns(), s, pressure_mbar));
  EXPECT_EQ(app::rejection_summary(*a.driver), "diagnostic 1, stale 1");

  sim::Adis16407Model adis16407(sim::Adis16407Model::Options{.clock = &clock});
  mock::MockSpiDevice adis16407_spi(adis16407);
  const app::ImuStart b = app::start_imu(imu_config(board::ImuModel::kAdis16407), adis16407_spi, clock);
  ASSERT_NE(b.driver, nullptr) << b.error;
  EXPECT_STREQ(b.driver->part_name(), "ADIS16407");
}

TEST(ImuSetup, AnAbsentChipStopsTheStartUpWithTheWiringToCheck) {
  mock::VirtualClock clock(1'000'000'000);
  sim::Adis16470Model chip(sim::Adis16470Model::Options{.clock = &clock});
  chip.inject(sim::Adis16470Fault::kAbsentAllOnes);
  mock::MockSpiDevice chip_spi(chip);
  const app::ImuStart r = app::start_imu(imu_config(board::ImuModel::kAdis16470), chip_spi, clock);
  EXPECT_EQ(r.driver, nullptr);
  EXPECT_TRUE(contains(r.error, "IMU probe: ADIS16470: PROD_ID 0xFFFF, no IMU on /dev/spidev4.0")) << r.error;
  EXPECT_TRUE(contains(r.error, "is [imu] model the part on the board?")) << r.error;
}

TEST(ImuSetup, NoChipOnTheSpiDeviceReadsAllOnesAndStopsTheStartUp) {
  mock::VirtualClock clock(1'000'000'000);
  mock::MockSpiDevice nothing_attached;
  const app::ImuStart r = app::start_imu(imu_config(board::ImuModel::kAdis16470), nothing_attached, clock);
  EXPECT_EQ(r.driver, nullptr);
  EXPECT_TRUE(contains(r.error, "IMU probe: ADIS16470: PROD_ID 0xFFFF, no IMU on /dev/spidev4.0")) << r.error;
}

TEST(ImuSetup, TheWrongModelInTheBoardFileIsCaughtAtTheProbe) {
  mock::VirtualClock clock(1'000'000'000);
  sim::Adis16470Model adis16470(sim::Adis16470Model::Options{.clock = &clock});
  mock::MockSpiDevice adis16470_spi(adis16470);
  const app::ImuStart r = app::start_imu(imu_config(board::ImuModel::kAdis16407), adis16470_spi, clock);
  EXPECT_EQ(r.driver, nullptr);
  EXPECT_TRUE(contains(r.error, "IMU probe: ADIS164xx: PRODUCT_ID 0x0000")) << r.error;
  EXPECT_TRUE(contains(r.error, "its PROD_ID is at 0x72")) << r.error;

  sim::Adis16407Model adis16407(sim::Adis16407Model::Options{.clock = &clock});
  mock::MockSpiDevice adis16407_spi(adis16407);
  const app::ImuStart w = app::start_imu(imu_config(board::ImuModel::kAdis16470), adis16407_spi, clock);
  EXPECT_EQ(w.driver, nullptr);
  EXPECT_TRUE(contains(w.error, "IMU probe: ADIS16470:")) << w.error;
}

TEST(ImuSetup, AFailedSelfTestNamesTheStepAndTheFlags) {
  mock::VirtualClock clock(1'000'000'000);
  sim::Adis16470Model chip(sim::Adis16470Model::Options{.clock = &clock});
  chip.inject(sim::Adis16470Fault::kSensorFailure);
  mock::MockSpiDevice chip_spi(chip);
  const app::ImuStart r = app::start_imu(imu_config(board::ImuModel::kAdis16470), chip_spi, clock);
  EXPECT_EQ(r.driver, nullptr);
  EXPECT_TRUE(contains(r.error, "IMU self test: ADIS16470 on /dev/spidev4.0: self test failed, DIAG_STAT 0x0020 "
                                "(sensor failure): replace the IMU")) << r.error;
}

TEST(ImuSetup, ABoardRateTheChipCannotMakeIsAConfigurationError) {
  mock::VirtualClock clock(1'000'000'000);
  sim::Adis16470Model chip(sim::Adis16470Model::Options{.clock = &clock});
  board::ImuConfig c = imu_config(board::ImuModel::kAdis16470);
  c.sample_rate_hz = 4000.0;
  mock::MockSpiDevice chip_spi(chip);
  const app::ImuStart r = app::start_imu(c, chip_spi, clock);
  EXPECT_EQ(r.driver, nullptr);
  EXPECT_TRUE(contains(r.error, "IMU configuration: ADIS16470: sample_rate_hz 4000.000 outside")) << r.error;
}

}  // namespace
