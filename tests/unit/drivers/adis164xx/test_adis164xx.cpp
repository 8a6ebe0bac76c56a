// The real ADIS164xx driver against the simulated ADIS16407: probe, self
// test, configuration, scaling, the SPI protocol rules (stall time, SCLK),
// every injected fault, no allocation on the read path, and a MISO fuzz.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include "drivers/adis164xx/adis164xx_diag.hpp"
#include "sim/devices/adis16407/adis16407_register_map.hpp"
#include "rt_core/executive/allocation_counter.hpp"
#include "tests/unit/drivers/adis164xx/adis_test_bench.hpp"

namespace navbox::test {
namespace {

using drivers::AdisReadResult;
using sim::Adis16407Fault;
namespace reg = sim::adis16407;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kGyroLsbRadps = 0.05 * kDegToRad;
constexpr double kAccelLsbMps2 = 3.333e-3 * 9.80665;

class Adis164xxTest : public ::testing::Test {
 protected:
  void start(const drivers::Adis164xxConfig& config = {}) {
    ASSERT_TRUE(b.imu.probe()) << b.imu.last_error();
    ASSERT_TRUE(b.imu.configure(config)) << b.imu.last_error();
  }
  AdisReadResult read() { return b.imu.read_sample(b.clock.now_ns(), sample, info); }
  /// Feeds and reads n times; returns how many reads gave `result`.
  int feed_and_read(int n, AdisReadResult result) {
    int hits = 0;
    for (int i = 0; i < n; ++i) {
      b.feed();
      hits += read() == result;
    }
    return hits;
  }

  AdisBench b;
  hal::ImuSample sample;
  drivers::AdisSampleInfo info;
};

// --- probe -------------------------------------------------------------------------

TEST_F(Adis164xxTest, ProbeFindsAdis16407AndPicksFastSpi) {
  ASSERT_TRUE(b.imu.probe()) << b.imu.last_error();
  ASSERT_NE(b.imu.part(), nullptr);
  EXPECT_EQ(b.imu.part()->part, drivers::AdisPart::kAdis16407);
  EXPECT_EQ(b.imu.sclk_hz(), 1'000'000u);
  EXPECT_EQ(b.imu.stall_us(), 9u);
  EXPECT_EQ(b.chip.counters().stall_violations, 0u);
  EXPECT_EQ(b.chip.counters().sclk_violations, 0u);
}

TEST_F(Adis164xxTest, ProbeAbsentChipAllOnes) {
  b.chip.inject(Adis16407Fault::kAbsentAllOnes);
  const hal::Status s = b.imu.probe();
  EXPECT_EQ(s.code, hal::Errc::kNotFound);
  EXPECT_EQ(b.imu.part(), nullptr);
  EXPECT_NE(std::strstr(b.imu.last_error(), "PRODUCT_ID 0xFFFF, no IMU on /dev/spidev1.0?"),
            nullptr)
      << b.imu.last_error();
}

TEST_F(Adis164xxTest, ProbeAbsentChipAllZeros) {
  b.chip.inject(Adis16407Fault::kAbsentAllZeros);
  EXPECT_EQ(b.imu.probe().code, hal::Errc::kNotFound);
  EXPECT_NE(std::strstr(b.imu.last_error(), "PRODUCT_ID 0x0000"), nullptr) << b.imu.last_error();
}

TEST_F(Adis164xxTest, ProbeRejectsOtherPart) {
  b.chip.inject(Adis16407Fault::kWrongProductId);  // answers 0x4040 (ADIS16448)
  EXPECT_EQ(b.imu.probe().code, hal::Errc::kUnsupported);
  EXPECT_EQ(b.imu.part(), nullptr);
  EXPECT_NE(std::strstr(b.imu.last_error(), "0x4040"), nullptr) << b.imu.last_error();
  EXPECT_EQ(b.imu.read_sample(0, sample, info), AdisReadResult::kNotConfigured);
}

TEST(Adis164xxParts, ProductIdTable) {
  ASSERT_NE(drivers::find_adis_part(0x4010), nullptr);
  EXPECT_EQ(drivers::find_adis_part(0x4010)->part, drivers::AdisPart::kAdis16400);
  EXPECT_EQ(drivers::find_adis_part(0x4015)->part, drivers::AdisPart::kAdis16405);
  EXPECT_EQ(drivers::find_adis_part(0x4015)->burst.words, 12);
  EXPECT_EQ(drivers::find_adis_part(0x4017)->glob_cmd, 0x42);
  EXPECT_EQ(drivers::find_adis_part(0x4017)->burst.words, 14);
  EXPECT_EQ(drivers::find_adis_part(0x4040), nullptr);
  EXPECT_EQ(drivers::find_adis_part(0xFFFF), nullptr);
}

TEST(Adis164xxDiag, DecodesBitNames) {
  std::array<char, 128> text{};
  drivers::describe_adis_diag_stat(drivers::AdisPart::kAdis16407, 0x1020, text);
  EXPECT_STREQ(text.data(), "X gyroscope self-test failure, self-test error");
  drivers::describe_adis_diag_stat(drivers::AdisPart::kAdis16405, 0x0080, text);
  EXPECT_STREQ(text.data(), "unused");
  std::array<char, 8> small{};
  drivers::describe_adis_diag_stat(drivers::AdisPart::kAdis16407, 0xFFFF, small);
  EXPECT_EQ(std::strlen(small.data()), 7u);  // truncated, terminated
}

// --- self test and configuration ---------------------------------------------------

TEST_F(Adis164xxTest, SelfTestPassesAndWaits) {
  ASSERT_TRUE(b.imu.probe());
  const std::int64_t t0 = b.clock.now_ns();
  ASSERT_TRUE(b.imu.self_test()) << b.imu.last_error();
  EXPECT_GE(b.clock.now_ns() - t0, reg::kSelfTestNs);
  EXPECT_FALSE(b.chip.self_test_running());
}

TEST_F(Adis164xxTest, SelfTestFailureIsReportedWithDecodedBits) {
  ASSERT_TRUE(b.imu.probe());
  b.chip.inject(Adis16407Fault::kSelfTestFailure);
  const hal::Status s = b.imu.self_test();
  EXPECT_EQ(s.code, hal::Errc::kIo);
  EXPECT_NE(std::strstr(b.imu.last_error(), "X gyroscope self-test failure"), nullptr)
      << b.imu.last_error();
}

TEST_F(Adis164xxTest, ConfigureWritesRateRangeFilterAndDataReady) {
  start({.sample_rate_hz = 1000.0,
         .gyro_range_dps = 150,
         .filter_taps_log2 = 3,
         .data_ready_dio = 2,
         .data_ready_active_high = false});
  EXPECT_EQ(b.chip.peek(reg::kSmplPrd), 0x0000);  // 1638.4 SPS: lowest rate >= 1 kHz
  EXPECT_NEAR(b.imu.sample_rate_hz(), 1638.4, 0.1);
  EXPECT_NEAR(b.chip.sample_rate_hz(), b.imu.sample_rate_hz(), 1e-9);
  EXPECT_EQ(b.chip.peek(reg::kSensAvg), 0x0203);
  EXPECT_EQ(b.chip.peek(reg::kMscCtrl) & 0x7, reg::kMscDataReadyEnable | reg::kMscDataReadyDio2);

  struct Edges {
    int n = 0;
    std::uint8_t dio = 0;
    bool rising = true;
  } edges;
  b.chip.set_data_ready_callback(
      [](void* ctx, std::int64_t, std::uint8_t dio, bool rising) {
        auto* e = static_cast<Edges*>(ctx);
        ++e->n;
        e->dio = dio;
        e->rising = rising;
      },
      &edges);
  const std::uint64_t before = b.chip.data_ready_count();
  b.feed();
  EXPECT_EQ(b.chip.data_ready_count(), before + 1);
  EXPECT_EQ(edges.n, 1);
  EXPECT_EQ(edges.dio, 2);
  EXPECT_FALSE(edges.rising);
  // ±150 °/s: 0.025 °/s per LSB.
  b.feed(Eigen::Vector3d(1.0, 0.0, 0.0));
  ASSERT_EQ(read(), AdisReadResult::kOk);
  EXPECT_NEAR(sample.omega_body_radps.x(), 1.0, 0.05);
}

TEST_F(Adis164xxTest, LowPowerModeUsesSlowSpiAndLongStall) {
  start({.sample_rate_hz = 50.0});
  EXPECT_TRUE(b.chip.low_power_mode());
  EXPECT_EQ(b.imu.sclk_hz(), 300'000u);
  EXPECT_EQ(b.imu.stall_us(), 75u);
  EXPECT_GE(b.imu.sample_rate_hz(), 50.0);
  EXPECT_EQ(feed_and_read(20, AdisReadResult::kOk), 20);
  EXPECT_EQ(b.chip.counters().stall_violations, 0u);
  EXPECT_EQ(b.chip.counters().sclk_violations, 0u);
}

TEST_F(Adis164xxTest, ConfigureRejectsBadOptions) {
  ASSERT_TRUE(b.imu.probe());
  EXPECT_EQ(b.imu.configure({.gyro_range_dps = 200}).code, hal::Errc::kInvalidArgument);
  EXPECT_NE(std::strstr(b.imu.last_error(), "75, 150 or 300"), nullptr);
  EXPECT_EQ(b.imu.configure({.sample_rate_hz = 5000.0}).code, hal::Errc::kInvalidArgument);
  EXPECT_EQ(b.imu.configure({.filter_taps_log2 = 7}).code, hal::Errc::kInvalidArgument);
  EXPECT_EQ(b.imu.read_sample(0, sample, info), AdisReadResult::kNotConfigured);
  EXPECT_EQ(b.imu.counters().not_configured, 1u);
}

// --- scaling -------------------------------------------------------------------------

TEST_F(Adis164xxTest, ScalingRoundTripWithinOneLsbOverTheRange) {
  start();
  int checked = 0;
  for (int i = -40; i <= 40; ++i) {
    const double s = i / 40.0;
    const Eigen::Vector3d omega(s * 295.0 * kDegToRad, -s * 150.0 * kDegToRad, 0.3 * s);
    const Eigen::Vector3d f(s * 17.5 * 9.80665, 9.80665 * (1.0 - s), -s * 3.0);
    b.clock.advance_ns(b.chip.sample_period_ns());
    b.chip.set_measurement(b.clock.now_ns(), omega, f, 25.0 + 40.0 * s);
    ASSERT_EQ(read(), AdisReadResult::kOk) << drivers::describe(info.result) << " at i=" << i;
    EXPECT_EQ(sample.t_ns, b.clock.now_ns());
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(std::abs(sample.omega_body_radps[a] - omega[a]), 0.5 * kGyroLsbRadps + 1e-12);
      EXPECT_LE(std::abs(sample.f_body_mps2[a] - f[a]), 0.5 * kAccelLsbMps2 + 1e-12);
    }
    EXPECT_NEAR(info.temperature_c, 25.0 + 40.0 * s, 0.136 / 2 + 1e-9);
    EXPECT_NEAR(info.supply_v, 5.0, 2.418e-3);
    EXPECT_NEAR(info.pressure_mbar, 1013.25, 0.08 / 256.0);
    EXPECT_NEAR(info.b_body_gauss.z(), 0.4, 0.5e-3);
    ++checked;
  }
  EXPECT_EQ(checked, 81);
}

TEST_F(Adis164xxTest, SaturationIsRejectedNeverScaled) {
  start();
  b.feed(Eigen::Vector3d(500.0 * kDegToRad, 0.0, 0.0));     // beyond ±300 °/s and the 14-bit rail
  EXPECT_EQ(b.chip.peek(reg::kXGyroOut) & 0x3FFF, 0x1FFF);  // +8191: the rail
  EXPECT_EQ(read(), AdisReadResult::kDiagnostic);           // the chip flags overrange (EA)
  EXPECT_TRUE(info.diag_stat & (1u << reg::kDiagOverrange));
  EXPECT_EQ(b.imu.counters().diag_bits[reg::kDiagOverrange], 1u);

  // A rail word without the chip's flag (e.g. a chip that does not latch it).
  b.spi.tamper(1, 0x8000 | 0x2000);  // -8192 with ND
  b.feed();
  EXPECT_EQ(read(), AdisReadResult::kSaturated);
  b.spi.reset();
  b.spi.tamper(4, 0x8000 | 6000);  // 20 g: beyond the rated ±18 g
  b.feed();
  EXPECT_EQ(read(), AdisReadResult::kOutOfRange);
  EXPECT_EQ(b.imu.counters().saturated, 1u);
  EXPECT_EQ(b.imu.counters().out_of_range, 1u);
  EXPECT_EQ(b.imu.counters().ok, 0u);
}

// --- SPI protocol: stall time and SCLK -------------------------------------------------

TEST_F(Adis164xxTest, BurstNeedsNoStallButRegisterReadsDo) {
  ASSERT_TRUE(b.chip.configure({.mode = 3, .speed_hz = 1'000'000, .bits_per_word = 8}));
  b.feed();
  std::array<std::uint16_t, 14> expected{};
  for (int i = 0; i < 14; ++i)
    expected[static_cast<std::size_t>(i)] = b.chip.peek(static_cast<std::uint8_t>(2 + 2 * i));
  const std::array<std::uint8_t, 2> cmd{0x42, 0x00};
  std::array<std::uint8_t, 28> tx{}, rx{};
  const std::array<hal::SpiSegment, 2> burst{{{.tx = cmd, .rx = {}}, {.tx = tx, .rx = rx}}};
  ASSERT_TRUE(b.chip.transfer(burst));
  for (int i = 0; i < 14; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_EQ((rx[2 * k] << 8) | rx[2 * k + 1], expected[k]) << "word " << i;
  }
  EXPECT_EQ(b.chip.counters().stall_violations, 0u);
  EXPECT_EQ(b.chip.counters().bursts, 1u);
  // 0x3E00 is the burst command of the ADIS16400/16405 only; on the 16407 it reads SLP_CNT.
  const std::array<std::uint8_t, 2> cmd_16405{0x3E, 0x00};
  const std::array<hal::SpiSegment, 2> not_burst{
      {{.tx = cmd_16405, .rx = {}, .delay_after_us = 9}, {.tx = tx, .rx = rx}}};
  ASSERT_TRUE(b.chip.transfer(not_burst));
  EXPECT_EQ(b.chip.counters().bursts, 1u);

  // PROD_ID read: the answer comes in the next frame, after tSTALL = 9 µs.
  const std::array<std::uint8_t, 2> rd{0x56, 0x00}, zero{0x00, 0x00};
  std::array<std::uint8_t, 2> ans{};
  const std::array<std::uint8_t, 2> rd_smpl{0x3A, 0x00};
  for (std::uint16_t delay_us :
       {std::uint16_t{9}, std::uint16_t{8}, std::uint16_t{0}, std::uint16_t{9}}) {
    ans = {};
    // A well-timed read of another register first, so that stale data is not 0x4017.
    const std::array<hal::SpiSegment, 2> other{{{.tx = rd_smpl, .rx = {}, .delay_after_us = 9},
                                                {.tx = zero, .rx = ans, .delay_after_us = 9}}};
    ASSERT_TRUE(b.chip.transfer(other));
    ASSERT_EQ((ans[0] << 8) | ans[1], reg::kSmplPrdDefault);
    const std::array<hal::SpiSegment, 2> read_id{{{.tx = rd, .rx = {}, .delay_after_us = delay_us},
                                                  {.tx = zero, .rx = ans, .delay_after_us = 9}}};
    const std::uint64_t violations = b.chip.counters().stall_violations;
    ASSERT_TRUE(b.chip.transfer(read_id));
    const int got = (ans[0] << 8) | ans[1];
    if (delay_us >= 9) {
      EXPECT_EQ(got, 0x4017);
      EXPECT_EQ(b.chip.counters().stall_violations, violations);
    } else {
      EXPECT_NE(got, 0x4017) << "delay " << delay_us;  // stale: the command was lost
      EXPECT_EQ(b.chip.counters().stall_violations, violations + 1);
    }
  }
}

TEST_F(Adis164xxTest, SclkAboveTheBurstLimitCorruptsAndIsCounted) {
  ASSERT_TRUE(b.chip.configure({.mode = 3, .speed_hz = 2'000'000, .bits_per_word = 8}));
  b.feed();
  const std::uint16_t gyro_x = b.chip.peek(reg::kXGyroOut);
  const std::array<std::uint8_t, 2> cmd{0x42, 0x00};
  std::array<std::uint8_t, 28> tx{}, rx{};
  const std::array<hal::SpiSegment, 2> burst{{{.tx = cmd, .rx = {}}, {.tx = tx, .rx = rx}}};
  ASSERT_TRUE(b.chip.transfer(burst));
  EXPECT_EQ(b.chip.counters().sclk_violations, 1u);  // 2 MHz is fine for registers, not for burst
  EXPECT_NE((rx[2] << 8) | rx[3], gyro_x);
  // Wrong SPI mode: counted, data shifted.
  ASSERT_TRUE(b.chip.configure({.mode = 0, .speed_hz = 1'000'000, .bits_per_word = 8}));
  ASSERT_TRUE(b.chip.transfer(burst));
  EXPECT_EQ(b.chip.counters().mode_violations, 1u);
}

TEST_F(Adis164xxTest, DriverTransfersRespectTheChipsTimingRules) {
  start();
  ASSERT_TRUE(b.imu.self_test());
  EXPECT_EQ(feed_and_read(200, AdisReadResult::kOk), 200);
  const auto& c = b.chip.counters();
  EXPECT_EQ(c.stall_violations, 0u);
  EXPECT_EQ(c.sclk_violations, 0u);
  EXPECT_EQ(c.mode_violations, 0u);
  EXPECT_EQ(c.framing_errors, 0u);
  EXPECT_GE(c.bursts, 200u);
}

// --- faults ------------------------------------------------------------------------------

TEST_F(Adis164xxTest, StaleDataIsCountedNotReturned) {
  start();
  b.feed();
  ASSERT_EQ(read(), AdisReadResult::kOk);
  EXPECT_EQ(read(), AdisReadResult::kStale);  // read again before the next sample: ND = 0
  b.chip.inject(Adis16407Fault::kStaleData);
  EXPECT_EQ(feed_and_read(10, AdisReadResult::kStale), 10);
  EXPECT_EQ(b.imu.counters().stale, 11u);
  b.chip.clear(Adis16407Fault::kStaleData);
  EXPECT_EQ(feed_and_read(5, AdisReadResult::kOk), 5);
}

TEST_F(Adis164xxTest, StuckValuesAreRejectedAfterTheConfiguredRun) {
  start({.stuck_identical_samples = 3});
  EXPECT_EQ(feed_and_read(3, AdisReadResult::kOk), 3);
  b.chip.inject(Adis16407Fault::kStuckAtValue);  // ND keeps coming, values freeze
  b.feed();
  EXPECT_EQ(read(), AdisReadResult::kOk);  // second identical sample: could be real
  EXPECT_EQ(feed_and_read(10, AdisReadResult::kStuck), 10);
  EXPECT_EQ(b.imu.counters().stuck, 10u);
  b.chip.clear(Adis16407Fault::kStuckAtValue);
  EXPECT_EQ(feed_and_read(5, AdisReadResult::kOk), 5);
}

TEST_F(Adis164xxTest, DiagStatFaultsAreRejectedWithTheirBits) {
  start();
  struct Case {
    Adis16407Fault fault;
    int bit;
  } cases[] = {
      {Adis16407Fault::kSelfTestFailure, reg::kDiagSelfTest},
      {Adis16407Fault::kOverrange, reg::kDiagOverrange},
      {Adis16407Fault::kSpiErrorFlag, reg::kDiagSpiFail},
  };
  for (const Case& c : cases) {
    b.chip.inject(c.fault);
    const std::uint64_t before = b.imu.counters().diag_bits[static_cast<std::size_t>(c.bit)];
    EXPECT_EQ(feed_and_read(5, AdisReadResult::kDiagnostic), 5) << sim::describe(c.fault);
    EXPECT_TRUE(info.diag_stat & (1u << c.bit)) << sim::describe(c.fault);
    EXPECT_EQ(b.imu.counters().diag_bits[static_cast<std::size_t>(c.bit)], before + 5);
    b.chip.clear(c.fault);
    EXPECT_EQ(feed_and_read(3, AdisReadResult::kOk), 3) << "after " << sim::describe(c.fault);
  }
  EXPECT_EQ(b.imu.counters().diagnostic, 15u);
  EXPECT_EQ(b.imu.counters().diag_bits[reg::kDiagXGyroFail], 5u);
}

TEST_F(Adis164xxTest, LowSupplyIsFlaggedAndCounted) {
  start();
  b.chip.set_supply_v(4.6);
  EXPECT_EQ(feed_and_read(3, AdisReadResult::kDiagnostic), 3);
  EXPECT_TRUE(info.diag_stat & (1u << reg::kDiagSupplyLow));
  b.chip.set_supply_v(5.0);
  b.spi.tamper(0, 0x8000 | 1800);  // 4.35 V in SUPPLY_OUT without the chip's flag: garbage
  EXPECT_EQ(feed_and_read(2, AdisReadResult::kSupplyOutOfRange), 2);
  EXPECT_EQ(b.imu.counters().supply_out_of_range, 2u);
}

TEST_F(Adis164xxTest, InconsistentFlagsAreGarbage) {
  start();
  b.spi.tamper(5, 0x4000 | 0x8000 | 10);  // EA on one word only
  EXPECT_EQ(feed_and_read(2, AdisReadResult::kInconsistentFlags), 2);
  b.spi.reset();
  b.spi.tamper(2, 10);  // ND clear on one word only
  EXPECT_EQ(feed_and_read(2, AdisReadResult::kInconsistentFlags), 2);
  EXPECT_EQ(b.imu.counters().inconsistent_flags, 4u);
}

TEST_F(Adis164xxTest, ChipVanishingAfterStartIsNoResponse) {
  start();
  b.chip.inject(Adis16407Fault::kAbsentAllOnes);
  EXPECT_EQ(feed_and_read(4, AdisReadResult::kNoResponse), 4);
  b.chip.clear_faults();
  b.chip.inject(Adis16407Fault::kAbsentAllZeros);
  EXPECT_EQ(feed_and_read(4, AdisReadResult::kNoResponse), 4);
  EXPECT_EQ(b.imu.counters().no_response, 8u);
  EXPECT_EQ(b.imu.counters().ok, 0u);
}

TEST_F(Adis164xxTest, MisoGarbageFuzzNeverGivesAnOkSampleOutOfRange) {
  start();
  b.chip.inject(Adis16407Fault::kMisoGarbage);
  const double gyro_max = 300.0 * kDegToRad, accel_max = 18.0 * 9.80665;
  int ok = 0;
  for (int i = 0; i < 10'000; ++i) {
    b.feed();
    if (read() != AdisReadResult::kOk) continue;
    ++ok;
    for (int a = 0; a < 3; ++a) {
      ASSERT_TRUE(std::isfinite(sample.omega_body_radps[a]) &&
                  std::isfinite(sample.f_body_mps2[a]));
      ASSERT_LE(std::abs(sample.omega_body_radps[a]), gyro_max);
      ASSERT_LE(std::abs(sample.f_body_mps2[a]), accel_max);
    }
  }
  const auto& c = b.imu.counters();
  EXPECT_EQ(c.reads, 10'000u);
  EXPECT_EQ(c.ok, static_cast<std::uint64_t>(ok));
  EXPECT_LE(ok, 5);  // random words pass every check with probability ~1e-8
  EXPECT_EQ(c.rejected(), c.not_configured + c.transfer_failed + c.no_response +
                              c.inconsistent_flags + c.diagnostic + c.stale +
                              c.supply_out_of_range + c.saturated + c.out_of_range + c.stuck);
  std::printf(
      "[ fuzz ] 10000 garbage reads: ok %d, inconsistent %llu, diagnostic %llu, stale %llu, "
      "supply %llu\n",
      ok, static_cast<unsigned long long>(c.inconsistent_flags),
      static_cast<unsigned long long>(c.diagnostic), static_cast<unsigned long long>(c.stale),
      static_cast<unsigned long long>(c.supply_out_of_range));
}

TEST_F(Adis164xxTest, PlausibleLookingGarbageNeverGivesAnOkSampleOutOfRange) {
  // Worse than random bytes: ND set and EA clear on every word, random 14-bit
  // inertial fields. Only the range checks stand between these and the filter.
  start();
  std::uniform_int_distribution<int> field(0, 0x3FFF);
  const double gyro_max = 300.0 * kDegToRad, accel_max = 18.0 * 9.80665;
  int ok = 0;
  for (int i = 0; i < 10'000; ++i) {
    b.spi.reset();
    for (int w = 1; w <= 6; ++w) b.spi.tamper(w, static_cast<std::uint16_t>(0x8000 | field(b.rng)));
    b.feed();
    if (read() != AdisReadResult::kOk) continue;
    ++ok;
    for (int a = 0; a < 3; ++a) {
      ASSERT_LE(std::abs(sample.omega_body_radps[a]), gyro_max);
      ASSERT_LE(std::abs(sample.f_body_mps2[a]), accel_max);
    }
  }
  const auto& c = b.imu.counters();
  EXPECT_GT(c.out_of_range, 0u);
  EXPECT_EQ(c.ok + c.out_of_range + c.saturated + c.stuck, 10'000u);
  EXPECT_GT(ok, 0);  // in-range garbage cannot be told from data: the filter's gating must
  std::printf(
      "[ fuzz ] 10000 consistent-flag garbage reads: ok %d, beyond range %llu, saturated %llu\n",
      ok, static_cast<unsigned long long>(c.out_of_range),
      static_cast<unsigned long long>(c.saturated));
}

// --- RT path -----------------------------------------------------------------------------

TEST_F(Adis164xxTest, ThousandReadsAfterConfigureDoNotAllocate) {
  start();
  int ok = 0;
  std::size_t allocations = 0;
  {
    executive::AllocationScope scope;
    for (int i = 0; i < 1000; ++i) {
      b.feed();
      ok += read() == AdisReadResult::kOk;
    }
    b.chip.inject(Adis16407Fault::kOverrange);  // the rejection path (DIAG_STAT read) too
    for (int i = 0; i < 10; ++i) {
      b.feed();
      ok += read() == AdisReadResult::kOk;
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(ok, 1000);
}

TEST_F(Adis164xxTest, ReadSampleTimePerCall) {
  start();
  constexpr int kCalls = 20'000;
  double total_s = 0.0;
  int ok = 0;
  for (int i = 0; i < kCalls; ++i) {
    b.feed();
    const auto t0 = std::chrono::steady_clock::now();
    ok += read() == AdisReadResult::kOk;
    total_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  EXPECT_EQ(ok, kCalls);
  std::printf("[ timing ] read_sample (driver + simulated chip, one burst): %.3f us per call\n",
              1e6 * total_s / kCalls);
}

}  // namespace
}  // namespace navbox::test
