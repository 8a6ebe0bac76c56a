// The ADIS16470 driver against the simulated ADIS16470: probe, self test,
// configuration, scaling, the checksum and every rejection rule, timing
// rules on the wire, and the RT path's allocation freedom.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>

#include "drivers/adis16470/adis16470.hpp"
#include "sim/devices/adis16470/adis16470_model.hpp"
#include "sim/devices/adis16470/adis16470_register_map.hpp"
#include "hal/mock/clock/virtual_clock.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::test {
namespace {

using drivers::Adis16470ReadResult;
using sim::Adis16470Fault;
namespace reg = sim::adis16470;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kGyroLsbRadps = 0.1 * kDegToRad;
constexpr double kAccelLsbMps2 = 1.25e-3 * 9.80665;
constexpr double kGravity = 9.80665;

class Adis16470Test : public ::testing::Test {
 protected:
  void start(const drivers::Adis16470Config& config = {}) {
    ASSERT_TRUE(imu.probe()) << imu.last_error();
    ASSERT_TRUE(imu.configure(config)) << imu.last_error();
  }
  /// One output sample of the chip: the given truth plus white noise of a few
  /// LSB (0.01 rad/s ≈ 6 LSB gyro, 0.05 m/s² ≈ 4 LSB accel).
  void feed(const Eigen::Vector3d& omega_radps = Eigen::Vector3d::Zero(),
            const Eigen::Vector3d& f_mps2 = Eigen::Vector3d(0.0, 0.0, -kGravity), double noise = 1.0) {
    (void)clock.advance_ns(chip.sample_period_ns());
    const Eigen::Vector3d n1(normal(rng), normal(rng), normal(rng));
    const Eigen::Vector3d n2(normal(rng), normal(rng), normal(rng));
    chip.set_measurement(clock.now_ns(), omega_radps + noise * 0.01 * n1, f_mps2 + noise * 0.05 * n2, 31.0);
  }
  Adis16470ReadResult read() { return imu.read_sample(clock.now_ns(), sample, info); }
  int feed_and_read(int n, Adis16470ReadResult result) {
    int hits = 0;
    for (int i = 0; i < n; ++i) {
      feed();
      hits += read() == result;
    }
    return hits;
  }
  /// A burst straight on the chip's pins.
  std::array<std::uint16_t, 10> raw_burst() {
    const std::array<std::uint8_t, 2> cmd{0x68, 0x00};
    std::array<std::uint8_t, 20> tx{}, rx{};
    const std::array<hal::SpiSegment, 2> burst{{{.tx = cmd, .rx = {}}, {.tx = tx, .rx = rx}}};
    EXPECT_TRUE(chip.transfer(burst));
    std::array<std::uint16_t, 10> w{};
    for (std::size_t k = 0; k < w.size(); ++k) w[k] = static_cast<std::uint16_t>((rx[2 * k] << 8) | rx[2 * k + 1]);
    return w;
  }

  mock::VirtualClock clock{1'000'000'000};
  sim::Adis16470Model chip{sim::Adis16470Model::Options{.clock = &clock}};
  mock::MockSpiDevice spi{chip};
  drivers::Adis16470 imu{spi, clock, "/dev/spidev4.0"};
  std::mt19937_64 rng{42};
  std::normal_distribution<double> normal{0.0, 1.0};
  hal::ImuSample sample;
  drivers::Adis16470SampleInfo info;
};

// --- probe and self test ----------------------------------------------------------

TEST_F(Adis16470Test, ProbeFindsTheChipAndReadsItsIdentity) {
  ASSERT_TRUE(imu.probe()) << imu.last_error();
  EXPECT_STREQ(imu.part_name(), "ADIS16470");
  EXPECT_EQ(imu.serial_number(), 0x0123);
  EXPECT_EQ(imu.firmware_revision(), 0x0104);
  EXPECT_EQ(chip.counters().stall_violations, 0u);
  EXPECT_EQ(chip.counters().sclk_violations, 0u);
  EXPECT_EQ(chip.counters().mode_violations, 0u);
}

TEST_F(Adis16470Test, ProbeSaysNoImuWhenMisoSitsAtARail) {
  for (const Adis16470Fault f : {Adis16470Fault::kAbsentAllOnes, Adis16470Fault::kAbsentAllZeros}) {
    chip.clear_faults();
    chip.inject(f);
    const hal::Status s = imu.probe();
    EXPECT_EQ(s.code, hal::Errc::kNotFound) << describe(f);
    EXPECT_NE(std::strstr(imu.last_error(), "no IMU on /dev/spidev4.0"), nullptr) << imu.last_error();
    EXPECT_STREQ(imu.part_name(), "IMU");
  }
}

TEST_F(Adis16470Test, ProbeNamesAnotherPartByItsDecimalNumber) {
  chip.inject(Adis16470Fault::kWrongProductId);  // an ADIS16475 answers 0x405B
  EXPECT_EQ(imu.probe().code, hal::Errc::kUnsupported);
  EXPECT_NE(std::strstr(imu.last_error(), "PROD_ID 0x405B"), nullptr) << imu.last_error();
  EXPECT_NE(std::strstr(imu.last_error(), "(16475)"), nullptr) << imu.last_error();
  EXPECT_EQ(imu.configure({}).code, hal::Errc::kClosed);
}

TEST_F(Adis16470Test, SelfTestPassesAfterTheChipsTestTime) {
  ASSERT_TRUE(imu.probe());
  const std::int64_t t0 = clock.now_ns();
  ASSERT_TRUE(imu.self_test()) << imu.last_error();
  EXPECT_GE(clock.now_ns() - t0, reg::kSelfTestNs);
  EXPECT_FALSE(chip.self_test_running());
}

TEST_F(Adis16470Test, SelfTestFailureNamesTheSensorFailure) {
  ASSERT_TRUE(imu.probe());
  chip.inject(Adis16470Fault::kSensorFailure);
  EXPECT_EQ(imu.self_test().code, hal::Errc::kIo);
  EXPECT_NE(std::strstr(imu.last_error(), "DIAG_STAT 0x0020 (sensor failure)"), nullptr) << imu.last_error();
  EXPECT_NE(std::strstr(imu.last_error(), "replace the IMU"), nullptr);
}

TEST(Adis16470Diag, DecodesBitNames) {
  std::array<char, 160> text{};
  drivers::describe_adis16470_diag_stat(0x0082, text);
  EXPECT_STREQ(text.data(), "data path overrun, clock error");
  drivers::describe_adis16470_diag_stat(0, text);
  EXPECT_STREQ(text.data(), "no flags");
}

// --- configuration ---------------------------------------------------------------------

TEST_F(Adis16470Test, ConfigureWritesDecRateFilterAndDataReadyPolarity) {
  start({.sample_rate_hz = 1000.0, .filter_taps_log2 = 3, .data_ready_active_high = false});
  EXPECT_EQ(chip.peek(reg::kDecRate), 1);  // 2000 / (1 + 1)
  EXPECT_DOUBLE_EQ(imu.sample_rate_hz(), 1000.0);
  EXPECT_EQ(chip.sample_period_ns(), 1'000'000);
  EXPECT_EQ(chip.peek(reg::kFiltCtrl), 3);
  EXPECT_EQ(chip.peek(reg::kMscCtrl) & reg::kMscDataReadyActiveHigh, 0);
  EXPECT_EQ(chip.peek(reg::kMscCtrl) & 0xC0, 0xC0);  // linear-g and percussion defaults kept
  start({.sample_rate_hz = 300.0});
  EXPECT_EQ(chip.peek(reg::kDecRate), 5);  // 333.3 SPS: the lowest rate >= 300
  EXPECT_NEAR(imu.sample_rate_hz(), 333.33, 0.01);
  EXPECT_EQ(chip.counters().stall_violations, 0u);
  EXPECT_EQ(chip.counters().sclk_violations, 0u);
}

TEST_F(Adis16470Test, ConfigureRejectsBadOptionsWithTheirRange) {
  ASSERT_TRUE(imu.probe());
  EXPECT_EQ(imu.configure({.sample_rate_hz = 2500.0}).code, hal::Errc::kInvalidArgument);
  EXPECT_NE(std::strstr(imu.last_error(), "outside 1.0..2000 Hz"), nullptr) << imu.last_error();
  EXPECT_EQ(imu.configure({.sample_rate_hz = std::nan("")}).code, hal::Errc::kInvalidArgument);
  EXPECT_EQ(imu.configure({.filter_taps_log2 = 7}).code, hal::Errc::kInvalidArgument);
  EXPECT_EQ(imu.configure({.stuck_identical_samples = 1}).code, hal::Errc::kInvalidArgument);
  feed();
  EXPECT_EQ(read(), Adis16470ReadResult::kNotConfigured);
  EXPECT_EQ(imu.counters().not_configured, 1u);
}

TEST_F(Adis16470Test, ConfigureNoticesAWriteThatDidNotStick) {
  ASSERT_TRUE(imu.probe());
  chip.inject(Adis16470Fault::kMisoGarbage);  // the read-back is garbage
  EXPECT_EQ(imu.configure({}).code, hal::Errc::kIo);
  EXPECT_NE(std::strstr(imu.last_error(), "did not stick"), nullptr) << imu.last_error();
}

TEST_F(Adis16470Test, ASoftwareResetSilencesTheChipFor193Ms) {
  start();
  ASSERT_TRUE(imu.write_register_byte(reg::kGlobCmd, 0x80));
  EXPECT_TRUE(chip.resetting());
  EXPECT_EQ(imu.probe().code, hal::Errc::kNotFound);  // MISO low while it restarts
  (void)clock.advance_ns(reg::kSoftwareResetNs);
  ASSERT_TRUE(imu.probe()) << imu.last_error();
  EXPECT_EQ(chip.peek(reg::kDecRate), reg::kDecRateDefault);  // back to the defaults
  EXPECT_GT(chip.counters().frames_during_reset, 0u);
}

// --- the burst -----------------------------------------------------------------------------

TEST_F(Adis16470Test, BurstCarriesDiagStatDataCntrAndAChecksumOfItsBytes) {
  ASSERT_TRUE(chip.configure({.mode = 3, .speed_hz = 1'000'000, .bits_per_word = 8}));
  feed(Eigen::Vector3d(0.5, -0.25, 1.0), Eigen::Vector3d(1.0, -2.0, -kGravity), 0.0);
  const std::array<std::uint16_t, 10> w = raw_burst();
  EXPECT_EQ(w[0], 0);  // DIAG_STAT
  EXPECT_EQ(w[1], chip.peek(reg::kXGyroOut));
  EXPECT_EQ(w[3], chip.peek(reg::kZGyroOut));
  EXPECT_EQ(w[4], chip.peek(reg::kXAcclOut));
  EXPECT_EQ(w[6], chip.peek(reg::kZAcclOut));
  EXPECT_EQ(w[7], 310);  // 31.0 °C at 0.1 °C/LSB
  EXPECT_EQ(w[8], 1);    // DATA_CNTR after one sample
  std::uint16_t sum = 0;
  for (int i = 0; i < 9; ++i) sum = static_cast<std::uint16_t>(sum + (w[static_cast<std::size_t>(i)] >> 8) + (w[static_cast<std::size_t>(i)] & 0xFF));
  EXPECT_EQ(w[9], sum);
  EXPECT_EQ(static_cast<std::int16_t>(w[1]), static_cast<std::int16_t>(std::lround(0.5 / kGyroLsbRadps)));
  EXPECT_EQ(static_cast<std::int16_t>(w[6]), -800);  // -1 g
  EXPECT_EQ(chip.counters().bursts, 1u);
  EXPECT_EQ(chip.counters().stall_violations, 0u);  // no stall inside a burst
}

TEST_F(Adis16470Test, RegisterReadsNeedTheStallTimeBurstsDoNot) {
  ASSERT_TRUE(chip.configure({.mode = 3, .speed_hz = 1'000'000, .bits_per_word = 8}));
  const std::array<std::uint8_t, 2> rd{0x72, 0x00}, zero{0x00, 0x00};
  for (const std::uint16_t delay_us : {std::uint16_t{16}, std::uint16_t{15}, std::uint16_t{0}}) {
    std::array<std::uint8_t, 2> ans{};
    // A well-timed read of another register first, so that stale output is not 0x4056.
    const std::array<std::uint8_t, 2> rd_dec{0x64, 0x00};
    const std::array<hal::SpiSegment, 2> other{
        {{.tx = rd_dec, .rx = {}, .delay_after_us = 16}, {.tx = zero, .rx = ans, .delay_after_us = 16}}};
    ASSERT_TRUE(chip.transfer(other));
    ASSERT_EQ((ans[0] << 8) | ans[1], reg::kDecRateDefault);
    const std::uint64_t violations = chip.counters().stall_violations;
    const std::array<hal::SpiSegment, 2> read_id{
        {{.tx = rd, .rx = {}, .delay_after_us = delay_us}, {.tx = zero, .rx = ans, .delay_after_us = 16}}};
    ASSERT_TRUE(chip.transfer(read_id));
    if (delay_us >= 16) {
      EXPECT_EQ((ans[0] << 8) | ans[1], 0x4056);
      EXPECT_EQ(chip.counters().stall_violations, violations);
    } else {
      EXPECT_NE((ans[0] << 8) | ans[1], 0x4056) << "delay " << delay_us;  // the command was lost
      EXPECT_EQ(chip.counters().stall_violations, violations + 1);
    }
  }
}

TEST_F(Adis16470Test, SclkAboveTheBurstLimitOrAWrongModeCorruptsAndIsCaughtByTheChecksum) {
  start();
  feed();
  ASSERT_EQ(read(), Adis16470ReadResult::kOk);
  ASSERT_TRUE(chip.configure({.mode = 3, .speed_hz = 2'000'000, .bits_per_word = 8}));  // fine for registers only
  feed();
  EXPECT_EQ(read(), Adis16470ReadResult::kChecksum);
  EXPECT_EQ(chip.counters().sclk_violations, 1u);
  ASSERT_TRUE(chip.configure({.mode = 0, .speed_hz = 1'000'000, .bits_per_word = 8}));
  feed();
  EXPECT_EQ(read(), Adis16470ReadResult::kChecksum);
  EXPECT_EQ(chip.counters().mode_violations, 1u);
}

// --- scaling -----------------------------------------------------------------------------

TEST_F(Adis16470Test, ScalingRoundTripWithinHalfAnLsbOverTheRatedRange) {
  start();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d w(u(rng) * 1990 * kDegToRad, u(rng) * 1990 * kDegToRad, u(rng) * 1990 * kDegToRad);
    const Eigen::Vector3d f(u(rng) * 39.9 * kGravity, u(rng) * 39.9 * kGravity, u(rng) * 39.9 * kGravity);
    (void)clock.advance_ns(chip.sample_period_ns());
    chip.set_measurement(clock.now_ns(), w, f, 25.0);
    ASSERT_EQ(read(), Adis16470ReadResult::kOk) << describe(info.result);
    for (int a = 0; a < 3; ++a) {
      // OUT is the 32-bit value floored; the driver centres it by half an LSB.
      ASSERT_NEAR(sample.omega_body_radps[a], w[a], 0.5 * kGyroLsbRadps + 1e-12);
      ASSERT_NEAR(sample.f_body_mps2[a], f[a], 0.5 * kAccelLsbMps2 + 1e-12);
    }
    ASSERT_EQ(sample.t_ns, clock.now_ns());
  }
  EXPECT_NEAR(info.temperature_c, 25.0, 1e-9);
  EXPECT_EQ(imu.counters().ok, 2000u);
}

TEST_F(Adis16470Test, GyroBiasRegisterShiftsTheOutput) {
  start();
  ASSERT_TRUE(imu.write_register(reg::kXgBiasHigh, 100));  // +10 °/s
  feed(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -kGravity), 0.0);
  ASSERT_EQ(read(), Adis16470ReadResult::kOk);
  EXPECT_NEAR(sample.omega_body_radps.x(), 10.0 * kDegToRad, kGyroLsbRadps);
  ASSERT_TRUE(imu.write_register_byte(reg::kGlobCmd, 0x02));  // factory calibration restore
  feed(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -kGravity), 0.0);
  ASSERT_EQ(read(), Adis16470ReadResult::kOk);
  EXPECT_NEAR(sample.omega_body_radps.x(), 0.0, kGyroLsbRadps);
}

// --- rejections ------------------------------------------------------------------------------

TEST_F(Adis16470Test, BeyondTheRatedRangeIsRejectedAndTheRailIsSaturation) {
  start();
  feed(Eigen::Vector3d(2100 * kDegToRad, 0, 0));
  EXPECT_EQ(read(), Adis16470ReadResult::kOutOfRange);
  feed(Eigen::Vector3d(4000 * kDegToRad, 0, 0));  // beyond the 16-bit word: the rail
  EXPECT_EQ(read(), Adis16470ReadResult::kSaturated);
  feed(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -40.5 * kGravity));  // the word ends at 40.96 g
  EXPECT_EQ(read(), Adis16470ReadResult::kOutOfRange);
  feed(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -60 * kGravity));
  EXPECT_EQ(read(), Adis16470ReadResult::kSaturated);
  feed();
  EXPECT_EQ(read(), Adis16470ReadResult::kOk);
  EXPECT_EQ(imu.counters().out_of_range, 2u);
  EXPECT_EQ(imu.counters().saturated, 2u);
}

TEST_F(Adis16470Test, AReadBeforeTheNextSampleIsStaleAndGapsAreCountedAsMissed) {
  start();
  feed();
  ASSERT_EQ(read(), Adis16470ReadResult::kOk);
  EXPECT_EQ(read(), Adis16470ReadResult::kStale);  // DATA_CNTR unchanged
  feed();
  feed();
  feed();
  ASSERT_EQ(read(), Adis16470ReadResult::kOk);
  EXPECT_EQ(info.missed_samples, 2u);
  EXPECT_EQ(imu.counters().missed_samples, 2u);
  chip.inject(Adis16470Fault::kStaleData);  // the chip stops sampling
  EXPECT_EQ(feed_and_read(20, Adis16470ReadResult::kStale), 20);
  chip.clear_faults();
  EXPECT_EQ(feed_and_read(5, Adis16470ReadResult::kOk), 5);
  EXPECT_EQ(imu.counters().stale, 21u);
}

TEST_F(Adis16470Test, FrozenValuesAreRejectedAfterTheConfiguredRun) {
  start({.stuck_identical_samples = 3});
  EXPECT_EQ(feed_and_read(5, Adis16470ReadResult::kOk), 5);
  chip.inject(Adis16470Fault::kStuckAtValue);  // DATA_CNTR counts, values freeze
  // The frozen values are the last good sample's: its first repeat could be real.
  EXPECT_EQ(feed_and_read(10, Adis16470ReadResult::kStuck), 9);
  chip.clear_faults();
  EXPECT_EQ(feed_and_read(5, Adis16470ReadResult::kOk), 5);
}

TEST_F(Adis16470Test, DiagStatFlagsInTheBurstAreRejectedAndCountedPerBit) {
  start();
  const std::pair<Adis16470Fault, int> flags[] = {{Adis16470Fault::kDataPathOverrun, 1},
                                                 {Adis16470Fault::kSpiErrorFlag, 3},
                                                 {Adis16470Fault::kSensorFailure, 5},
                                                 {Adis16470Fault::kClockError, 7}};
  for (const auto& [fault, bit] : flags) {
    chip.inject(fault);
    EXPECT_EQ(feed_and_read(3, Adis16470ReadResult::kDiagnostic), 3) << describe(fault);
    EXPECT_EQ(info.diag_stat, 1u << bit);
    EXPECT_EQ(imu.counters().diag_bits[static_cast<std::size_t>(bit)], 3u);
    chip.clear_faults();
    EXPECT_EQ(feed_and_read(2, Adis16470ReadResult::kOk), 2) << "a latched flag clears with the burst that read it";
  }
  EXPECT_EQ(imu.counters().diagnostic, 12u);
}

TEST_F(Adis16470Test, ABitFlipOnTheWireFailsTheChecksum) {
  start();
  chip.inject(Adis16470Fault::kBitFlip);
  EXPECT_EQ(feed_and_read(50, Adis16470ReadResult::kChecksum), 50);
  chip.clear_faults();
  EXPECT_EQ(feed_and_read(5, Adis16470ReadResult::kOk), 5);
  EXPECT_EQ(imu.counters().checksum, 50u);
}

TEST_F(Adis16470Test, AChipVanishingAfterStartIsNoResponseNotAZeroSample) {
  start();
  chip.inject(Adis16470Fault::kAbsentAllZeros);  // zeros would pass a checksum: caught before it
  EXPECT_EQ(feed_and_read(10, Adis16470ReadResult::kNoResponse), 10);
  chip.clear_faults();
  chip.inject(Adis16470Fault::kAbsentAllOnes);
  EXPECT_EQ(feed_and_read(10, Adis16470ReadResult::kNoResponse), 10);
  EXPECT_EQ(imu.counters().no_response, 20u);
}

TEST_F(Adis16470Test, MisoGarbageFuzzNeverGivesAnOkSampleOutOfRange) {
  start();
  chip.inject(Adis16470Fault::kMisoGarbage);
  int ok = 0;
  for (int i = 0; i < 20'000; ++i) {
    feed();
    if (read() != Adis16470ReadResult::kOk) continue;
    ++ok;
    for (int a = 0; a < 3; ++a) {
      ASSERT_LE(std::abs(sample.omega_body_radps[a]), 2000.0 * kDegToRad);
      ASSERT_LE(std::abs(sample.f_body_mps2[a]), 40.0 * kGravity);
    }
  }
  const auto& c = imu.counters();
  EXPECT_EQ(c.rejected(), c.not_configured + c.transfer_failed + c.no_response + c.checksum + c.diagnostic +
                              c.stale + c.saturated + c.out_of_range + c.stuck);
  // A random burst passes the 16-bit checksum with probability 1/65536 and
  // then needs DIAG_STAT = 0 (1/65536): none in 20000.
  EXPECT_EQ(ok, 0);
  EXPECT_GE(c.checksum, 19'990u);
  std::printf("[ fuzz ] 20000 garbage bursts: ok %d, checksum %llu, diagnostic %llu\n", ok,
              static_cast<unsigned long long>(c.checksum), static_cast<unsigned long long>(c.diagnostic));
}

// --- RT path -----------------------------------------------------------------------------

TEST_F(Adis16470Test, ThousandReadsAfterConfigureDoNotAllocate) {
  start();
  int ok = 0;
  std::size_t allocations = 0;
  const std::uint64_t transfers = chip.counters().transfers;
  {
    executive::AllocationScope scope;
    for (int i = 0; i < 1000; ++i) {
      feed();
      ok += read() == Adis16470ReadResult::kOk;
    }
    chip.inject(Adis16470Fault::kClockError);  // the rejection path too
    for (int i = 0; i < 10; ++i) {
      feed();
      ok += read() == Adis16470ReadResult::kOk;
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(ok, 1000);
  EXPECT_EQ(chip.counters().transfers - transfers, 1010u);  // one transfer per read, good or bad
  EXPECT_EQ(chip.counters().stall_violations, 0u);
  EXPECT_EQ(chip.counters().sclk_violations, 0u);
}

TEST_F(Adis16470Test, ReadImuIsTheDriversReadForTheImuThread) {
  start();
  drivers::ImuDriver& driver = imu;
  double pressure = -1.0;
  feed();
  EXPECT_TRUE(driver.read_imu(clock.now_ns(), sample, pressure));
  EXPECT_EQ(pressure, 0.0);  // no barometer
  EXPECT_FALSE(driver.read_imu(clock.now_ns(), sample, pressure));  // stale
  EXPECT_EQ(imu.counters().stale, 1u);
}

TEST_F(Adis16470Test, ReadSampleTimePerCall) {
  start();
  constexpr int kCalls = 20'000;
  double total_s = 0.0;
  int ok = 0;
  for (int i = 0; i < kCalls; ++i) {
    feed();
    const auto t0 = std::chrono::steady_clock::now();
    ok += read() == Adis16470ReadResult::kOk;
    total_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  EXPECT_EQ(ok, kCalls);
  std::printf("[ timing ] read_sample (driver + simulated chip, one burst): %.3f us per call\n",
              1e6 * total_s / kCalls);
}

}  // namespace
}  // namespace navbox::test
