// The image sensor model: mean brightness ∝ exposure · gain, the spread of
// shot and read noise, clipping, determinism by (seed, seq, camera).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "sim/render/gaussian_quantiles.hpp"
#include "sim/render/sensor_noise.hpp"

namespace navbox::sim {
namespace {

constexpr std::size_t kPixels = 752 * 480;

struct Moments {
  double mean, stddev;
};

Moments moments(const std::vector<std::uint8_t>& v) {
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double ss = 0.0;
  for (const auto x : v) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / static_cast<double>(v.size() - 1))};
}

std::vector<std::uint8_t> expose(SensorNoise& sensor, std::uint8_t radiance, const ExposureSettings& e,
                                 std::uint64_t seq = 0, std::uint64_t camera = 0) {
  const std::vector<std::uint8_t> in(kPixels, radiance);
  std::vector<std::uint8_t> out(kPixels);
  sensor.expose(in.data(), out.data(), kPixels, e, seq, camera);
  return out;
}

TEST(SensorNoise, MeanBrightnessScalesWithExposureAndGain) {
  SensorNoise sensor(SensorNoiseModel{}, 3);
  const ExposureSettings base{.exposure_s = 2.0e-3, .gain_dn_per_e = 0.02};
  const double m1 = moments(expose(sensor, 128, base)).mean;
  const double m_exposure = moments(expose(sensor, 128, {.exposure_s = 4.0e-3, .gain_dn_per_e = 0.02})).mean;
  const double m_gain = moments(expose(sensor, 128, {.exposure_s = 2.0e-3, .gain_dn_per_e = 0.03})).mean;
  EXPECT_NEAR(m1, sensor.mean_dn(128, base), 0.05);
  EXPECT_NEAR(m_exposure / m1, 2.0, 0.01);
  EXPECT_NEAR(m_gain / m1, 1.5, 0.01);
}

TEST(SensorNoise, SpreadMatchesShotAndReadNoise) {
  SensorNoise sensor(SensorNoiseModel{.electrons_per_s_at_white = 2.0e6, .read_noise_e = 20.0, .full_well_e = 1e5}, 5);
  for (const std::uint8_t r : {std::uint8_t{10}, std::uint8_t{60}, std::uint8_t{200}}) {
    const ExposureSettings e{.exposure_s = 5.0e-3, .gain_dn_per_e = 0.02};  // radiance 255 → 200 DN: no clipping
    const double electrons = r / 255.0 * 2.0e6 * 5.0e-3;
    const double predicted = std::sqrt(0.02 * 0.02 * (electrons + 20.0 * 20.0) + 1.0 / 12.0);  // + rounding
    EXPECT_NEAR(sensor.sigma_dn(r, e), std::sqrt(predicted * predicted - 1.0 / 12.0), 1e-9);
    const Moments m = moments(expose(sensor, r, e));
    EXPECT_NEAR(m.stddev, predicted, 0.03 * predicted) << "radiance " << int(r);
    EXPECT_NEAR(m.mean, sensor.mean_dn(r, e), 0.05) << "radiance " << int(r);
  }
}

TEST(SensorNoise, ClipsAtTheFullWell) {
  SensorNoise sensor(SensorNoiseModel{.electrons_per_s_at_white = 2.0e6, .read_noise_e = 5.0, .full_well_e = 4000.0}, 1);
  const auto out = expose(sensor, 255, {.exposure_s = 10.0e-3, .gain_dn_per_e = 0.05});  // 20 000 e⁻ > 4000
  for (const auto x : out) ASSERT_EQ(x, 200);  // 4000 e⁻ · 0.05
}

TEST(SensorNoise, SameSeedAndSeqGiveTheSameImageOthersDoNot) {
  SensorNoise a(SensorNoiseModel{}, 42), b(SensorNoiseModel{}, 42), c(SensorNoiseModel{}, 43);
  const ExposureSettings e{};
  const auto a1 = expose(a, 100, e, 9), b1 = expose(b, 100, e, 9);
  EXPECT_EQ(a1, b1);
  EXPECT_NE(a1, expose(a, 100, e, 10));
  EXPECT_NE(a1, expose(c, 100, e, 9));
  EXPECT_NE(a1, expose(a, 100, e, 9, 1));  // the right camera draws its own noise
  EXPECT_EQ(a1, expose(a, 100, e, 9));     // and again: no hidden state between frames
}

TEST(SensorNoise, NoNoiseGivesTheMeanImage) {
  SensorNoise sensor(SensorNoiseModel{.noise = false}, 1);
  const ExposureSettings e{.exposure_s = 5.0e-3, .gain_dn_per_e = 0.0255};
  const auto out = expose(sensor, 100, e);
  for (const auto x : out) ASSERT_EQ(x, static_cast<std::uint8_t>(std::lround(sensor.mean_dn(100, e))));
}

TEST(GaussianQuantiles, AreStandardNormal) {
  GaussianQuantiles g(7);
  double s = 0.0, ss = 0.0, s4 = 0.0;
  const int n = 1'000'000;
  float z[GaussianQuantiles::kPerDraw];
  for (int i = 0; i < n; i += 5) {
    g.next5(z);
    for (float x : z) {
      s += x;
      ss += x * x;
      s4 += static_cast<double>(x) * x * x * x;
    }
  }
  EXPECT_NEAR(s / n, 0.0, 0.005);
  EXPECT_NEAR(ss / n, 1.0, 0.005);
  EXPECT_NEAR(s4 / n, 3.0, 0.06);  // kurtosis of a normal (truncated at 3.5 sigma: 2.95)
}

}  // namespace
}  // namespace navbox::sim
