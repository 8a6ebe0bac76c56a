// One measuring thread of navbox-latency: the loop of cyclictest built from
// navbox's executive. It sleeps to absolute releases with a PeriodicTimer over
// the Linux clock, feeds every wake-up to a DeadlineMonitor, and keeps
// cyclictest's figures (µs, truncated like cyclictest's calcdiff) and its
// 1 µs histogram. Everything it touches is allocated by the constructor; the
// loop itself never allocates, locks or throws.
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "rt_core/executive/deadline_monitor.hpp"
#include "rt_core/executive/seqlock.hpp"

namespace navbox::latency {

/// What cyclictest prints per thread; published every cycle.
struct CyclicSummary {
  std::uint64_t cycles = 0;
  std::int64_t min_us = 1'000'000;  ///< cyclictest's initial min
  std::int64_t act_us = 0;
  std::int64_t max_us = 0;
  std::int64_t sum_us = 0;
  [[nodiscard]] std::int64_t avg_us() const { return cycles == 0 ? 0 : sum_us / static_cast<std::int64_t>(cycles); }
};

struct CyclicConfig {
  int index = 0;
  std::int64_t interval_ns = 1'000'000;
  std::uint64_t loops = 0;    ///< 0: until stop
  int histogram_us = 0;       ///< 0: no histogram
};

class CyclicMeasurement {
 public:
  CyclicMeasurement(const CyclicConfig& config, const std::atomic<bool>& stop);
  CyclicMeasurement(const CyclicMeasurement&) = delete;
  CyclicMeasurement& operator=(const CyclicMeasurement&) = delete;

  /// Thread entry for PosixRtThread::start (arg: a CyclicMeasurement*).
  static void body(void* self);

  // Any thread, while running:
  [[nodiscard]] CyclicSummary summary() const;
  [[nodiscard]] int tid() const { return tid_.load(std::memory_order_acquire); }
  [[nodiscard]] bool finished() const { return finished_.load(std::memory_order_acquire); }
  [[nodiscard]] const CyclicConfig& config() const { return config_; }

  // After the thread was joined:
  [[nodiscard]] const std::vector<std::uint64_t>& histogram() const { return histogram_; }
  [[nodiscard]] std::uint64_t histogram_overflows() const { return overflows_; }
  /// Cycle numbers of the first overflows (as many as the histogram has bins).
  [[nodiscard]] const std::vector<std::uint64_t>& overflow_cycles() const { return overflow_cycles_; }
  [[nodiscard]] std::size_t overflow_cycles_recorded() const { return overflow_cycles_used_; }
  [[nodiscard]] const executive::DeadlineMonitor& monitor() const { return monitor_; }
  /// The clock or the timer failed: the loop stopped early (message: static text).
  [[nodiscard]] const char* failure() const { return failure_; }

 private:
  void run() noexcept;

  CyclicConfig config_;
  const std::atomic<bool>& stop_;
  executive::DeadlineMonitor monitor_;
  executive::Seqlock<CyclicSummary> published_;
  std::vector<std::uint64_t> histogram_;
  std::vector<std::uint64_t> overflow_cycles_;
  std::size_t overflow_cycles_used_ = 0;
  std::uint64_t overflows_ = 0;
  std::atomic<int> tid_{0};
  std::atomic<bool> finished_{false};
  const char* failure_ = nullptr;
};

}  // namespace navbox::latency
