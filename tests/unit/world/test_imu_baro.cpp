// IMU and barometer models: parameter conversions and noise statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/world/baro_model.hpp"
#include "sim/world/imu_model.hpp"
#include "sim/world/imu_noise.hpp"
#include "sim/world/thesis_flight.hpp"

namespace navbox::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ImuNoise, Adis16407Conversions) {
  const ImuNoise n = ImuNoise::adis16407();
  EXPECT_NEAR(n.gyro_noise_density_radps_per_rthz, 5.818e-4, 1e-7);  // 2.0 °/√h
  EXPECT_NEAR(n.accel_noise_density_mps2_per_rthz, 3.333e-3, 1e-6);  // 0.2 m/s/√h
  EXPECT_NEAR(n.gyro_bias_rw_radps_per_rts, 0.007 * kDeg / 10.0, 1e-12);
  EXPECT_NEAR(n.accel_bias_rw_mps2_per_rts, 0.2e-3 * 9.80665 / 10.0, 1e-12);
}

TEST(ImuNoise, Adis16470Conversions) {
  const ImuNoise n = ImuNoise::adis16470();
  EXPECT_NEAR(n.gyro_noise_density_radps_per_rthz, 9.890e-5, 1e-8);  // 0.34 °/√h
  EXPECT_NEAR(n.accel_noise_density_mps2_per_rthz, 6.167e-4, 1e-7);  // 0.037 m/s/√h
  EXPECT_NEAR(n.gyro_bias_rw_radps_per_rts, 8.0 / 3600.0 * kDeg / 10.0, 1e-12);  // 8 °/h
  EXPECT_NEAR(n.accel_bias_rw_mps2_per_rts, 13e-6 * 9.80665 / 10.0, 1e-12);      // 13 µg
  EXPECT_NEAR(n.gyro_bias_init_sigma_radps, 0.002 * kDeg, 1e-12);
}

TEST(ImuNoise, Paper4Table1PerSampleAt180Hz) {
  const ImuNoise n = ImuNoise::paper4_table1();
  EXPECT_NEAR(n.accel_noise_density_mps2_per_rthz * std::sqrt(180.0), 1e-2, 1e-15);
  EXPECT_NEAR(n.gyro_noise_density_radps_per_rthz * std::sqrt(180.0), 1e-3 * kDeg, 1e-15);
  const ImuModel imu(n, 180.0, 1);
  EXPECT_NEAR(imu.accel_sigma_mps2(), 1e-2, 1e-15);
  EXPECT_NEAR(imu.gyro_sigma_radps(), 1e-3 * kDeg, 1e-15);
}

TEST(ImuModel, NoiseFreeReportsTheTruth) {
  ThesisFlight flight(1, 250.0);
  ImuModel imu(ImuNoise::none(), 250.0, 3);
  for (int i = 0; i < 3'500; ++i) {  // through the flip
    const TruthState& s = flight.step();
    const estimation::ImuSample m = imu.measure(s);
    ASSERT_EQ(m.t_ns, s.t_ns);
    ASSERT_EQ(m.omega_body_radps, s.omega_body_radps);
    ASSERT_EQ(m.f_body_mps2, s.f_body_mps2);
  }
}

TEST(ImuModel, WhiteNoiseAndBiasRandomWalkStatistics) {
  const double rate = 1000.0;
  const ImuNoise n = ImuNoise::adis16407();
  ImuModel imu(n, rate, 17);
  TruthState truth;
  truth.omega_body_radps = Eigen::Vector3d(0.1, -0.2, 0.3);
  truth.f_body_mps2 = Eigen::Vector3d(0.0, 0.0, 9.81);
  const int samples = 200'000;
  Eigen::Vector3d g_sum2 = Eigen::Vector3d::Zero(), a_sum2 = g_sum2, gb_sum2 = g_sum2,
                  ab_sum2 = g_sum2;
  Eigen::Vector3d gb_prev = imu.gyro_bias_radps(), ab_prev = imu.accel_bias_mps2();
  for (int i = 0; i < samples; ++i) {
    truth.t_ns += 1'000'000;
    const estimation::ImuSample m = imu.measure(truth);
    const Eigen::Vector3d gn = m.omega_body_radps - truth.omega_body_radps - imu.gyro_bias_radps();
    const Eigen::Vector3d an = m.f_body_mps2 - truth.f_body_mps2 - imu.accel_bias_mps2();
    g_sum2 += gn.cwiseAbs2();
    a_sum2 += an.cwiseAbs2();
    gb_sum2 += (imu.gyro_bias_radps() - gb_prev).cwiseAbs2();
    ab_sum2 += (imu.accel_bias_mps2() - ab_prev).cwiseAbs2();
    gb_prev = imu.gyro_bias_radps();
    ab_prev = imu.accel_bias_mps2();
  }
  const double dt = 1.0 / rate;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(g_sum2(k) / samples),
                n.gyro_noise_density_radps_per_rthz * std::sqrt(rate),
                0.01 * imu.gyro_sigma_radps());
    EXPECT_NEAR(std::sqrt(a_sum2(k) / samples),
                n.accel_noise_density_mps2_per_rthz * std::sqrt(rate),
                0.01 * imu.accel_sigma_mps2());
    EXPECT_NEAR(std::sqrt(gb_sum2(k) / samples), n.gyro_bias_rw_radps_per_rts * std::sqrt(dt),
                0.01 * n.gyro_bias_rw_radps_per_rts * std::sqrt(dt));
    EXPECT_NEAR(std::sqrt(ab_sum2(k) / samples), n.accel_bias_rw_mps2_per_rts * std::sqrt(dt),
                0.01 * n.accel_bias_rw_mps2_per_rts * std::sqrt(dt));
  }
}

TEST(ImuModel, InitialBiasSpreadAndDeterminism) {
  const ImuNoise n = ImuNoise::adis16407();
  double sum2 = 0.0;
  const int models = 2000;
  for (int i = 0; i < models; ++i) {
    const ImuModel imu(n, 1000.0, static_cast<std::uint64_t>(i));
    sum2 += imu.gyro_bias_radps().squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sum2 / (3 * models)), n.gyro_bias_init_sigma_radps,
              0.05 * n.gyro_bias_init_sigma_radps);
  ImuModel a(n, 1000.0, 5), b(n, 1000.0, 5);
  TruthState t;
  EXPECT_EQ(a.measure(t).f_body_mps2, b.measure(t).f_body_mps2);
}

TEST(BaroModel, RateNoiseAndStamps) {
  for (const double tick_hz : {1000.0, 180.0}) {
    BaroModel baro(BaroOptions{}, 4);
    TruthState truth;
    truth.p_nav_body_m.z() = 1.5;
    const auto dt_ns = std::llround(1e9 / tick_hz);
    int count = 0;
    double sum = 0.0, sum2 = 0.0;
    std::int64_t last_t = -1;
    for (std::int64_t k = 1; k <= static_cast<std::int64_t>(200.0 * tick_hz); ++k) {
      truth.t_ns = k * dt_ns;
      if (auto s = baro.update(truth)) {
        ++count;
        EXPECT_EQ(s->t_ns, truth.t_ns);
        EXPECT_DOUBLE_EQ(s->sigma_m, 0.3);
        if (last_t >= 0) {
          EXPECT_GE(s->t_ns - last_t, 40'000'000 - dt_ns);
          EXPECT_LE(s->t_ns - last_t, 40'000'000 + dt_ns);
        }
        last_t = s->t_ns;
        const double e = s->height_m - 1.5;
        sum += e;
        sum2 += e * e;
      }
    }
    EXPECT_NEAR(count, 5000, 2);  // 25 Hz for 200 s
    EXPECT_NEAR(sum / count, 0.0, 0.02);
    EXPECT_NEAR(std::sqrt(sum2 / count), 0.3, 0.015);
  }
}

}  // namespace
}  // namespace navbox::sim
