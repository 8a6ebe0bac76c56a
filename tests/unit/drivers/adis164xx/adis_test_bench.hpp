// Test bench of the ADIS164xx driver: a virtual clock, the simulated
// ADIS16407 behind a tampering SPI wrapper (rewrites chosen burst words on
// their way back, to craft frames the chip itself never sends), and a noisy
// feed of measurements (real IMUs never repeat all six words).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <random>
#include <span>

#include "drivers/adis164xx/adis164xx.hpp"
#include "hal/interfaces/clock.hpp"
#include "sim/devices/adis16407/adis16407_model.hpp"

namespace navbox::test {

class VirtualClock final : public hal::Clock {
 public:
  [[nodiscard]] std::int64_t now_ns() const override { return now_ns_; }
  hal::Status sleep_until_ns(std::int64_t t_ns) override {
    if (t_ns > now_ns_) now_ns_ = t_ns;
    return hal::Status::success();
  }
  void advance_ns(std::int64_t dt_ns) { now_ns_ += dt_ns; }

 private:
  std::int64_t now_ns_ = 1'000'000'000;
};

/// Forwards to the chip; afterwards overwrites burst word `index` with
/// `value` while armed (a burst is the transfer whose second segment
/// receives 28 bytes).
class TamperingSpi final : public hal::SpiDevice {
 public:
  explicit TamperingSpi(mock::SpiChip& chip) : chip_(chip) {}
  hal::Status configure(const hal::SpiConfig& c) override { return chip_.configure(c); }
  hal::Status transfer(std::span<const hal::SpiSegment> segments) override {
    const hal::Status s = chip_.transfer(segments);
    if (s && segments.size() == 2 && segments[1].rx.size() == 28) {
      for (int k = 0; k < count_; ++k) {
        const auto i = static_cast<std::size_t>(index_[static_cast<std::size_t>(k)]);
        const std::uint16_t v = value_[static_cast<std::size_t>(k)];
        segments[1].rx[2 * i] = static_cast<std::uint8_t>(v >> 8);
        segments[1].rx[2 * i + 1] = static_cast<std::uint8_t>(v & 0xFF);
      }
    }
    return s;
  }
  void tamper(int index, std::uint16_t value) {
    index_[static_cast<std::size_t>(count_)] = index;
    value_[static_cast<std::size_t>(count_)] = value;
    ++count_;
  }
  void reset() { count_ = 0; }

 private:
  mock::SpiChip& chip_;
  std::array<int, 14> index_{};
  std::array<std::uint16_t, 14> value_{};
  int count_ = 0;
};

struct AdisBench {
  VirtualClock clock;
  sim::Adis16407Model chip{sim::Adis16407Model::Options{.clock = &clock}};
  TamperingSpi spi{chip};
  drivers::Adis164xx imu{spi, clock, "/dev/spidev1.0"};
  std::mt19937_64 rng{42};
  std::normal_distribution<double> normal{0.0, 1.0};

  /// One internal sample of the chip: the given truth plus white noise of a
  /// few LSB (0.01 rad/s ≈ 11 LSB gyro, 0.05 m/s² ≈ 1.5 LSB accel).
  void feed(const Eigen::Vector3d& omega_radps = Eigen::Vector3d::Zero(),
            const Eigen::Vector3d& f_mps2 = Eigen::Vector3d(0.0, 0.0, -9.80665)) {
    clock.advance_ns(chip.sample_period_ns());
    const Eigen::Vector3d n1(normal(rng), normal(rng), normal(rng));
    const Eigen::Vector3d n2(normal(rng), normal(rng), normal(rng));
    chip.set_measurement(clock.now_ns(), omega_radps + 0.01 * n1, f_mps2 + 0.05 * n2, 31.0);
  }
};

}  // namespace navbox::test
