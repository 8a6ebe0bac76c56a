// The imu thread's direct state (DESIGN.md "Threads": the imu thread runs one
// strapdown step per sample and publishes the direct state at 1 kHz). The
// filter thread owns the LR-INS and corrects its own direct state once per
// cycle; it then hands a snapshot {t_ns, x, g_nav} to the imu thread, which
// rebases on it and replays the samples it has integrated since t_ns with
// the same strapdown step. The result is exactly the state the filter would
// hold after those samples (the same code on the same inputs), available
// every millisecond instead of once per filter cycle, and it follows every
// feedback correction and reference switch of the filter one cycle late at
// most (the output predictor of PX4's EKF2, without its delay horizon: the
// LR-INS is not delayed, measurements are handled by clones).
//
// Fixed capacity, no allocation, no locks: the snapshot arrives through an
// SPSC ring the caller owns.
#pragma once

#include <cstdint>

#include "hal/common/fixed_ring.hpp"
#include "rt_core/estimation/inputs.hpp"
#include "rt_core/estimation/strapdown.hpp"

namespace navbox::estimation {

/// What the filter hands to the imu thread after each cycle.
struct FilterSnapshot {
  std::int64_t t_ns = 0;            ///< time of the last IMU sample the filter integrated
  std::uint32_t frame_id = 0;       ///< navigation frame (changes at every reference switch)
  DirectState<double> x{};
  math::Vec3<double> g_nav_mps2 = math::Vec3<double>(0.0, 0.0, -9.81);
};

struct OutputPredictorCounters {
  std::uint64_t samples = 0;
  std::uint64_t rebases = 0;
  std::uint64_t replayed_samples = 0;
  std::uint64_t stale_snapshots = 0;     ///< older than every sample held: rebased without replay
  std::uint64_t rejected_samples = 0;    ///< non-finite or not after the last sample
};

template <std::size_t HistoryCapacity = 128>
class OutputPredictor {
 public:
  /// Start from the filter's initial state (before the imu thread runs).
  void reset(const FilterSnapshot& s) {
    x_ = s.x;
    g_nav_ = s.g_nav_mps2;
    t_ns_ = s.t_ns;
    frame_id_ = s.frame_id;
    history_.clear();
    lost_until_ns_ = s.t_ns;
    initialized_ = true;
  }

  /// One strapdown step with the new sample; false (sample ignored, counted)
  /// for a non-finite sample or one not after the previous.
  bool add_sample(const ImuSample& sample) {
    if (!initialized_ || !sample.omega_body_radps.allFinite() || !sample.f_body_mps2.allFinite() ||
        sample.t_ns <= t_ns_) {
      ++counters_.rejected_samples;
      return false;
    }
    step(sample);
    if (history_.full()) {
      lost_until_ns_ = history_.front().t_ns;
      history_.pop();
    }
    history_.push(sample);
    ++counters_.samples;
    return true;
  }

  /// Rebase on the filter's state at s.t_ns and replay the samples after it.
  void rebase(const FilterSnapshot& s) {
    ++counters_.rebases;
    x_ = s.x;
    g_nav_ = s.g_nav_mps2;
    frame_id_ = s.frame_id;
    t_ns_ = s.t_ns;
    while (!history_.empty() && history_.front().t_ns <= s.t_ns) history_.pop();
    if (s.t_ns < lost_until_ns_) ++counters_.stale_snapshots;  // samples after s.t_ns fell out of the history
    for (std::size_t i = 0; i < history_.size(); ++i) {
      step(history_.at(i));
      ++counters_.replayed_samples;
    }
  }

  [[nodiscard]] const DirectState<double>& state() const { return x_; }
  [[nodiscard]] std::int64_t time_ns() const { return t_ns_; }
  [[nodiscard]] std::uint32_t frame_id() const { return frame_id_; }
  [[nodiscard]] const math::Vec3<double>& gravity_nav() const { return g_nav_; }
  [[nodiscard]] const OutputPredictorCounters& counters() const { return counters_; }

 private:
  void step(const ImuSample& sample) {
    const auto inc = corrected_increment<double>(x_, sample.omega_body_radps, sample.f_body_mps2);
    strapdown_step<double>(x_, inc, g_nav_, double(sample.t_ns - t_ns_) * 1e-9);
    t_ns_ = sample.t_ns;
  }

  DirectState<double> x_{};
  math::Vec3<double> g_nav_ = math::Vec3<double>(0.0, 0.0, -9.81);
  std::int64_t t_ns_ = 0;
  std::int64_t lost_until_ns_ = 0;  ///< newest sample dropped from the full history
  std::uint32_t frame_id_ = 0;
  bool initialized_ = false;
  FixedRing<ImuSample, HistoryCapacity> history_;
  OutputPredictorCounters counters_;
};

}  // namespace navbox::estimation
