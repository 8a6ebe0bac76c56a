// Fast standard-normal variates for the sensor models: the ziggurat method
// (Marsaglia & Tsang 2000, in Doornik's 128-layer "ZIGNOR" form, 2005).
// One 64-bit draw per variate on ~99 % of calls (53 bits for the uniform,
// 7 other bits for the layer), versus ~2.5 draws and a log for the polar
// method of std::normal_distribution: the IMU draws 12 variates per tick of
// a 24 h run. Works with any 64-bit UniformRandomBitGenerator
// (std::mt19937_64 here). Deterministic given the engine state.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace navbox::sim {

class UnitNormal {
 public:
  UnitNormal() : t_(&tables()) {}

  template <typename Engine64>
  double operator()(Engine64& rng) {
    for (;;) {
      const std::uint64_t bits = rng();
      const double u = 2.0 * unit_uniform(bits) - 1.0;  // [-1, 1)
      const auto i = static_cast<std::size_t>(bits & 0x7F);
      if (std::abs(u) < t_->r[i]) return u * t_->x[i];
      if (i == 0) return tail(rng, u < 0.0);
      const double x = u * t_->x[i];
      const double f0 = std::exp(-0.5 * (t_->x[i] * t_->x[i] - x * x));
      const double f1 = std::exp(-0.5 * (t_->x[i + 1] * t_->x[i + 1] - x * x));
      if (f1 + unit_uniform(rng()) * (f0 - f1) < 1.0) return x;
    }
  }

 private:
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;       // start of the tail
  static constexpr double kV = 9.91256303526217e-3;  // area of each layer

  struct Tables {
    std::array<double, kLayers + 1> x;
    std::array<double, kLayers> r;
  };

  static const Tables& tables() {
    static const Tables t = [] {
      Tables z{};
      double f = std::exp(-0.5 * kR * kR);
      z.x[0] = kV / f;
      z.x[1] = kR;
      z.x[kLayers] = 0.0;
      for (std::size_t i = 2; i < kLayers; ++i) {
        z.x[i] = std::sqrt(-2.0 * std::log(kV / z.x[i - 1] + f));
        f = std::exp(-0.5 * z.x[i] * z.x[i]);
      }
      for (std::size_t i = 0; i < kLayers; ++i) z.r[i] = z.x[i + 1] / z.x[i];
      return z;
    }();
    return t;
  }

  // The top 53 bits as a double in [0, 1).
  static double unit_uniform(std::uint64_t bits) {
    return static_cast<double>(bits >> 11) * 0x1.0p-53;
  }

  template <typename Engine64>
  static double tail(Engine64& rng, bool negative) {
    double x, y;
    do {
      x = std::log(1.0 - unit_uniform(rng())) / kR;  // 1 - u ∈ (0, 1]: log finite
      y = std::log(1.0 - unit_uniform(rng()));
    } while (-2.0 * y < x * x);
    return negative ? x - kR : kR - x;
  }

  const Tables* t_;
};

}  // namespace navbox::sim
